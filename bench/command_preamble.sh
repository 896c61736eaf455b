# Sourced (after `set -euo pipefail`) by the whole-process timing scripts (bench/commands.sh,
# run_command.sh, compare_command.sh, sheet_command.sh): their arguments [BUILD_DIR [BEFORE_TRES]], the runs per case
# (TRES_BENCH_N, default 20), the environment (MESA_SHADER_CACHE_DIR defaults to
# BUILD_DIR/.mesa_shader_cache), a scratch folder removed on exit, and the machine line.
# Defines: here, build, before, n, tres, work; bench/time_commands.py does the timing.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
before=${2:-}
n=${TRES_BENCH_N:-20}
tres=$build/bin/tres
[[ -x $tres ]] || { echo "no $tres: build first" >&2; exit 2; }
[[ -z $before || -x $before ]] || { echo "no executable $before" >&2; exit 2; }
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$build/.mesa_shader_cache} TZ=UTC LC_ALL=C.UTF-8
work=$(mktemp -d "/tmp/tres_bench_$(basename "$0" .sh).XXXXXX")
trap 'rm -rf "$work"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
