#!/usr/bin/env bash
# Every condition and example run by two tres binaries into two folders, and the folders
# compared byte for byte (`diff -r`): history.csv, history.units.json, scenario.resolved.yaml
# and summary.json (which carries the tres version; both binaries must report the same one).
# With --set variants that reach the resolved file's other branches (timer ignition and TRF,
# the judgement horizon, the distributed drag laws, a linear table, a later start, a finer dt).
# Exit 0 when everything is the same, 1 on a difference.
#
#   bench/run_outputs_same.sh BEFORE_TRES [AFTER_TRES]     (AFTER_TRES: build/bin/tres)
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
before=${1:?usage: bench/run_outputs_same.sh BEFORE_TRES [AFTER_TRES]}
after=${2:-$here/build/bin/tres}
export TZ=UTC LC_ALL=C.UTF-8
[[ "$("$before" --version)" == "$("$after" --version)" ]] || { echo "the two binaries report different versions" >&2; exit 2; }

work=$(mktemp -d /tmp/tres_run_outputs.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/before" "$work/after"

cd "$here"  # scenario_file and source are the paths as given: the same relative paths for both
n=0
run_both() {  # NAME SCENARIO [--set ...]
  local name=$1 scenario=$2
  shift 2
  for side in before after; do
    local exe=$before
    [[ $side == after ]] && exe=$after
    local code=0
    "$exe" run "$scenario" -o "$work/$side/$name" -q "$@" >"$work/$side/$name.out" 2>&1 || code=$?
    echo "exit $code" >>"$work/$side/$name.out"
  done
  n=$((n + 1))
}
for f in report/conditions/*.yaml examples/*.yaml; do
  run_both "$(basename "$(dirname "$f")")-$(basename "$f" .yaml)" "$f"
done
c1=report/conditions/condition-01.yaml
run_both set-timer "$c1" --set TRF=0.25s --set ignition=timer
run_both set-horizon "$c1" --set JUDGE_HORIZON=end
run_both set-distributed "$c1" --set ROCKET_AERO=distributed --set CREW_AERO=distributed
run_both set-linear "$c1" --set interpolation=linear --set start=0.35s --set dt=0.001s
run_both set-fast report/conditions/condition-12.yaml --set "airspeed=250 kt" --set THARV=63deg --set "WTM=90 kg"

failed=$(grep -L '^exit 0$' "$work"/after/*.out || true)
[[ -z $failed ]] || echo "runs that did not exit 0 (compared all the same): $failed"
if diff -r "$work/before" "$work/after" >"$work/diff.txt"; then
  echo "same: $n runs, $(find "$work/after" -type f | wc -l) files, $(du -sb "$work/after" | cut -f1) bytes"
else
  head -40 "$work/diff.txt"
  echo "DIFFERENT (above)"
  exit 1
fi
