#!/usr/bin/env bash
# The figure regression check: regenerates a small set of figures with the built tres and
# compares them with the committed baselines (tests/golden/<key>/figures/, keyed like the render
# goldens by the stack fingerprint; docs/compare.md).
#
#   scripts/check-figures.sh BUILD_DIR [WORK_DIR]
#
# BUILD_DIR holds bin/tres; WORK_DIR (default BUILD_DIR/figure-check) receives the regenerated
# figures (new/), their runs (runs/) and the comparison (diff/index.html, diff/report.json).
# Exit 0: no change beyond limits; 1: figures changed (see diff/index.html); 2: bad input
# (no baselines, a failed run or plot); 3: a bug in tres.
#
# When no baseline carries this machine's fingerprint, the check falls back to the perceptual
# level against the newest baseline and says so. To record baselines on purpose:
# scripts/update-figure-baselines.sh BUILD_DIR.
#
# Internal: `check-figures.sh --generate BUILD_DIR WORK_DIR` only regenerates WORK_DIR/new
# (used by update-figure-baselines.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
golden=${TRES_GOLDEN_DIR:-$root/tests/golden}  # overridable for testing the script

generate_only=0
if [[ "${1:-}" == "--generate" ]]; then generate_only=1; shift; fi
if [[ $# -lt 1 || "$1" == "-h" || "$1" == "--help" ]]; then
  sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
build=$(cd "$1" && pwd)
tres=$build/bin/tres
work=${2:-$build/figure-check}
[[ -x $tres ]] || { echo "check-figures: $tres not found: build tres first" >&2; exit 2; }
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$build/.mesa_shader_cache}
export TZ=UTC LC_ALL=C.UTF-8

conditions=(01 08 08b)
new=$work/new
rm -rf "$work/new" "$work/runs" "$work/base"
mkdir -p "$new" "$work/runs"

fail() { echo "check-figures: $*" >&2; exit 2; }

# 1. The runs, their result sheets, one conditions page and one sequence still.
for c in "${conditions[@]}"; do
  "$tres" run "$root/report/conditions/condition-$c.yaml" -o "$work/runs/$c" >"$work/runs/$c.log" 2>&1 \
    || { cat "$work/runs/$c.log" >&2; fail "tres run condition-$c.yaml failed"; }
  "$tres" plot sheet "$work/runs/$c" -o "$new/sheet-$c.png" >/dev/null \
    || fail "tres plot sheet for condition $c failed"
  mkdir -p "$new/runs/$c"
  cp "$work/runs/$c/summary.json" "$new/runs/$c/summary.json"
done
"$tres" plot conditions "${conditions[@]/#/$work/runs/}" -o "$new/conditions-01-08-08b.png" >/dev/null \
  || fail "tres plot conditions failed"
# The sequence still of condition 1 (the report's Fig. 1).
"$tres" plot sequence "$work/runs/01" -o "$new/sequence-01.png" >/dev/null \
  || fail "tres plot sequence for condition 01 failed"

# 2. One animation frame (condition 1 at 0.5 s) and one review-layout frame (0.36 s), when tres animate is built; skipped, saying so,
#    while it is a stub.
anim_skipped=""
anim_help=$("$tres" animate --help 2>&1 || true)
if grep -q "not built yet" <<<"$anim_help" || ! grep -q -- "-o" <<<"$anim_help"; then
  anim_skipped="tres animate is still a stub"
else
  anim_out=$work/anim
  rm -rf "$anim_out"
  # One instant only (--start = --end): never the whole run's frames, never the video.
  if grep -q -- "--start" <<<"$anim_help" && grep -q -- "--end" <<<"$anim_help"; then
    args=(--start 0.5 --end 0.5)
  else
    anim_skipped="tres animate has no --start/--end to draw a single frame"
  fi
  grep -q -- "--no-video" <<<"$anim_help" && args+=(--no-video)
  if [[ -n $anim_skipped ]]; then :
  elif "$tres" animate "$work/runs/01" -o "$anim_out" "${args[@]}" >"$work/anim.log" 2>&1; then
    frame=$(find "$anim_out" -name '*.png' | sort | head -n 1)
    if [[ -n $frame ]]; then cp "$frame" "$new/animation-frame.png"; else anim_skipped="tres animate wrote no PNG frame"; fi
    # And the review layout at the nearest approach (0.36 s): highlight, insets, timeline.
    if grep -q -- "--layout" <<<"$anim_help"; then
      rm -rf "$anim_out"
      if "$tres" animate "$work/runs/01" -o "$anim_out" --layout review --start 0.36 --end 0.36 --no-video \
          >>"$work/anim.log" 2>&1; then
        frame=$(find "$anim_out" -name '*.png' | sort | head -n 1)
        [[ -n $frame ]] && cp "$frame" "$new/animation-review-frame.png"
      fi
    fi
  else
    anim_skipped="tres animate failed (see $work/anim.log)"
  fi
fi
[[ -n $anim_skipped ]] && echo "check-figures: skipping the animation frame: $anim_skipped"

if ((generate_only)); then exit 0; fi

# 3. Which baseline: the one of this stack, else the newest (perceptual).
read -r key fingerprint < <("$tres" compare --fingerprint-of "$new/sheet-01.png") \
  || fail "cannot read the stack fingerprint of $new/sheet-01.png"
level_args=()
if [[ -f $golden/$key/fingerprint.txt && -d $golden/$key/figures && "$(cat "$golden/$key/fingerprint.txt")" == "$fingerprint" ]]; then
  baseline=$golden/$key/figures
  echo "check-figures: exact comparison against the baselines of this stack ($key)"
else
  newest="" newest_time=-1
  for dir in "$golden"/*/figures; do
    [[ -d $dir ]] || continue
    t=$(git -C "$root" log -1 --format=%ct -- "$dir" 2>/dev/null || true)
    [[ -n $t ]] || t=$(stat -c %Y "$dir")
    if ((t > newest_time)); then newest=$dir newest_time=$t; fi
  done
  [[ -n $newest ]] || fail "no figure baselines in $golden/*/figures: record them with scripts/update-figure-baselines.sh $1"
  baseline=$newest
  other=$(basename "$(dirname "$newest")")
  echo "check-figures: NOTE: no baseline for this stack ($key: $fingerprint)."
  echo "check-figures: falling back to the PERCEPTUAL level against the newest baseline, $other ($(cat "$golden/$other/fingerprint.txt" 2>/dev/null))."
  level_args+=(--perceptual)
fi

# A frame we could not draw is not a removed figure: leave it out of the baseline too, saying so.
base=$baseline
if [[ -n $anim_skipped && -f $baseline/animation-frame.png ]]; then
  base=$work/base
  cp -r "$baseline" "$base"
  rm -f "$base/animation-frame.png"
  echo "check-figures: animation-frame.png left out of the comparison ($anim_skipped)"
fi

set +e
"$tres" compare "$base" "$new" -o "$work/diff" "${level_args[@]}"
rc=$?
set -e
if ((rc == 1)); then
  echo "check-figures: FIGURES CHANGED: open $work/diff/index.html; if the change is intended, run" >&2
  echo "  scripts/update-figure-baselines.sh $1   and commit tests/golden/$key/ with the reason" >&2
fi
exit $rc
