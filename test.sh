#!/usr/bin/env bash
# Installs what is missing, builds (warnings are errors), and runs the whole test suite with
# ctest; then the same tests under the sanitizers and the fuzz targets, in a second (clang)
# build folder. Prints the time of each stage.
set -euo pipefail
cd "$(dirname "$0")"
jobs=$(nproc)
build=${TRES_BUILD_DIR:-build}
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$PWD/$build/.mesa_shader_cache}
export TZ=UTC LC_ALL=C.UTF-8

declare -a stage_names stage_secs
stage() {  # stage NAME COMMAND...
  local name=$1; shift
  local t0=$SECONDS
  echo "=== $name"
  "$@"
  stage_names+=("$name"); stage_secs+=($((SECONDS - t0)))
  echo "=== $name: $((SECONDS - t0)) s"
}
summary() {
  echo "=== stage times"
  for i in "${!stage_names[@]}"; do printf '  %-12s %5d s\n' "${stage_names[$i]}" "${stage_secs[$i]}"; done
}
trap summary EXIT

stage setup bash scripts/setup.sh --test
stage configure cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRES_WERROR=ON
stage build cmake --build "$build" -j "$jobs"
stage test ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 900
# The figures against the committed baselines of this stack (exact), or perceptually where
# no baseline has this stack's fingerprint. Update on purpose: scripts/update-figure-baselines.sh
stage figures bash scripts/check-figures.sh "$build"
# One more build folder, with clang: AddressSanitizer + UndefinedBehaviorSanitizer for the unit
# and command-line tests, and the libFuzzer targets, each run for a bounded time. Why one clang
# folder, and what each stage costs: docs/reliability.md.
check=${TRES_CHECK_DIR:-$build-check}
stage check-build bash scripts/check-build.sh "$check"
stage sanitize bash scripts/sanitize.sh "$check"
stage fuzz bash scripts/fuzz.sh "$check" "${TRES_FUZZ_SECONDS:-30}"
