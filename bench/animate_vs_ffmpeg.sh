#!/usr/bin/env bash
# Issue 15, item 6: how much longer `tres animate --no-frames` takes than ffmpeg alone
# encoding the same frames. Both are timed side by side in one run, alternately, so they see
# the same load; recorded in docs/performance.md, "Animation".
#
#   bench/animate_vs_ffmpeg.sh [BUILD_DIR [REPEATS]]     (REPEATS default 3; extra tres
#                                                        animate flags in TRES_ANIMATE_ARGS)
#
# The case: condition 1 (report/conditions/condition-01.yaml), `tres animate`'s default
# camera and slow motion, 960x540 at 30 fps. The frames ffmpeg encodes alone are this run's
# own video decoded to raw RGBA beforehand (not timed: a raw file in the page cache), and the
# encoder settings are animate's (libx264 -preset veryfast, yuv420p, +faststart), so the
# difference is what tres spends drawing and handing over the frames. Prints each repetition
# with `uptime`, then the medians, their ratio, and the median of the paired ratios.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
repeats=${2:-3}
tres=$build/bin/tres
size=960x540
fps=30
[[ -x $tres ]] || { echo "no $tres: build first" >&2; exit 2; }
command -v ffmpeg >/dev/null || { echo "no ffmpeg on PATH" >&2; exit 2; }
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$build/.mesa_shader_cache} TZ=UTC LC_ALL=C.UTF-8
read -r -a extra <<<"${TRES_ANIMATE_ARGS:-}"

work=$(mktemp -d /tmp/tres_bench_animate.XXXXXX)
trap 'rm -rf "$work"' EXIT

"$tres" run "$here/report/conditions/condition-01.yaml" -o "$work/c01" -q
animate=("$tres" animate "$work/c01" --size "$size" --fps "$fps" --no-frames "${extra[@]}")
# Untimed: warms the shader and page caches and gives the video whose frames ffmpeg re-encodes.
"${animate[@]}" -o "$work/warm" >/dev/null
ffmpeg -hide_banner -loglevel error -y -i "$work/warm/animation.mp4" -f rawvideo -pix_fmt rgba "$work/frames.rgba"
bytes=$(stat -c %s "$work/frames.rgba")
frames=$((bytes / (960 * 540 * 4)))
encode=(ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s "$size" -r "$fps" -i "$work/frames.rgba"
        -an -c:v libx264 -preset veryfast -pix_fmt yuv420p -movflags +faststart -f mp4)
"${encode[@]}" "$work/warm-ffmpeg.mp4"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "case: condition 1, $size, $fps fps, $frames frames; tres animate ${extra[*]:-}"
seconds() {  # wall seconds of "$@", output discarded
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
tres_s=() ffmpeg_s=() ratios=()
for ((i = 1; i <= repeats; i++)); do
  load=$(uptime | sed 's/.*load average: //')
  # Alternate which goes first, so neither always follows the other's page-cache traffic.
  if ((i % 2 == 1)); then
    t=$(seconds "${animate[@]}" -o "$work/a$i"); f=$(seconds "${encode[@]}" "$work/f$i.mp4")
  else
    f=$(seconds "${encode[@]}" "$work/f$i.mp4"); t=$(seconds "${animate[@]}" -o "$work/a$i")
  fi
  [[ -f $work/a$i/animation.mp4 && -f $work/f$i.mp4 ]] || { echo "repetition $i wrote no video" >&2; exit 1; }
  printf 'run %d: tres animate %.2f s, ffmpeg alone %.2f s, ratio %.2f (load %s)\n' "$i" "$t" "$f" \
    "$(echo "$t / $f" | bc -l)" "$load"
  tres_s+=("$t") ffmpeg_s+=("$f") ratios+=("$(echo "$t / $f" | bc -l)")
  rm -rf "$work/a$i" "$work/f$i.mp4"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
mt=$(median "${tres_s[@]}") mf=$(median "${ffmpeg_s[@]}")
printf 'median: tres animate %.2f s, ffmpeg alone %.2f s, ratio of the medians %.2f (goal <= 2.5)\n' "$mt" "$mf" \
  "$(echo "$mt / $mf" | bc -l)"
# Each pair ran back to back, so its ratio saw one load; the median of those resists a load
# that changed between repetitions.
printf 'median of the %d paired ratios: %.2f\n' "$repeats" "$(median "${ratios[@]}")"
echo "end: $(uptime)"
