#!/usr/bin/env bash
# `tres compare` as a whole process (issue 18, item 6): two folders each holding one 1700 x 2200
# result sheet (condition 1's), one pixel inverted in the second (bench_change_one_pixel), so the
# command decodes both PNGs, compares them, writes the diff picture and the page. Min and median
# wall time of N runs, CPU and page faults of the fastest; with a second tres (an unchanged build)
# both alternately. Recorded in docs/performance.md, "Comparison".
#
#   bench/compare_command.sh [BUILD_DIR [BEFORE_TRES]]     (N runs: TRES_BENCH_N, default 20)
set -euo pipefail
source "$(dirname "$0")/command_preamble.sh"

"$tres" run "$here/report/conditions/condition-01.yaml" -o "$work/c01" -q
"$tres" plot sheet "$work/c01" -o "$work/sheet.png" >/dev/null
mkdir -p "$work/base" "$work/new"
cp "$work/sheet.png" "$work/base/fig-10.png"
"$build/bin/bench_change_one_pixel" "$work/sheet.png" "$work/new/fig-10.png"

echo "start: $(uptime)"
python3 "$here/bench/time_commands.py" "$n" "$work" "$tres" "$before" \
  "tres compare (one sheet, 1 px)" compare "$work/base" "$work/new" -o "{out}" -q
echo "end: $(uptime)"
