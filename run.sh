#!/usr/bin/env bash
# Installs what is missing, builds the tres program in Release (not the tests or benchmarks:
# ./test.sh builds those) and regenerates the whole report (all 31 runs, Figs. 1-40, one
# animation per run, index.html, report.json, and the appendix of envelope sweeps: 1016 more
# runs) into out/report/. Extra arguments go to `tres report` (e.g. --jobs 2, --only 1,8,8b,
# --no-animations, --force).
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target tres
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$PWD/build/.mesa_shader_cache}
build/bin/tres report -o out/report --sweeps "$@"
echo "open out/report/index.html"
