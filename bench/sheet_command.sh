#!/usr/bin/env bash
# A cold `tres plot sheet` as a whole process (issue 18, item 2): condition 1's run directory
# (report/conditions/condition-01.yaml) drawn as the 1700 x 2200 result sheet by one process
# (read and check the run, the aircraft's model copy, open OSMesa and LLVM, context, program,
# fonts, layout, draw, PNG). Min and median wall time of N runs, CPU and page faults of the
# fastest; with a second tres (an unchanged build) both alternately. Mesa's shader cache is warm
# (the untimed first run); set MESA_SHADER_CACHE_DISABLE=true to time it cold. Recorded in
# docs/performance.md, "Plot sheets".
#
#   bench/sheet_command.sh [BUILD_DIR [BEFORE_TRES]]     (N runs: TRES_BENCH_N, default 20)
set -euo pipefail
source "$(dirname "$0")/command_preamble.sh"

"$tres" run "$here/report/conditions/condition-01.yaml" -o "$work/c01" -q

echo "start: $(uptime)"
python3 "$here/bench/time_commands.py" "$n" "$work" "$tres" "$before" \
  "tres plot sheet (condition 1)" plot sheet "$work/c01" -o "{out}.png"
echo "end: $(uptime)"
