#!/usr/bin/env bash
# What a change did to every figure and number: builds two revisions of tres in git worktrees,
# regenerates their reports and compares them with `tres compare` (docs/compare.md, "Two
# versions"). Run from anywhere inside the repository.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: scripts/compare-versions.sh BASE_REV [NEW_REV] -o DIFF [options]

Builds BASE_REV and then NEW_REV (default HEAD) of this repository in one git worktree and one
build folder (Release, only the tres program; the second build is incremental), runs
`tres report` for each, and writes `tres compare BASE NEW -o DIFF`:
DIFF/index.html shows every figure and number that changed, DIFF/report.json the same for
machines. The same revision twice is built and reported once.

options:
  -o, --out DIFF        the comparison folder (required)
  --only RUNS           report only these runs, e.g. 1,8,8b (default: all 31)
  --sweeps              include the report's appendix (slow: about a minute per revision)
  --animations          include the animations (slow; compared as videos)
  --jobs N              threads for the builds and the reports (default: all cores)
  --work DIR            where the worktrees, builds and reports go (default: a temporary folder,
                        removed at the end unless --keep)
  --keep                keep the work folder
  -h, --help            this text

exit: 0 nothing changed, 1 something changed (see DIFF/index.html), 2 bad arguments or a
revision that does not exist, 3 a build or a report failed.
Environment: TRES_COMPARE=PATH uses that tres for the comparison itself (default: NEW_REV's).
EOF
}

die() { echo "compare-versions: $1" >&2; exit "${2:-2}"; }

base="" new="" out="" only="" jobs="" work="" keep=0 sweeps=0 animations=0
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    -o|--out) [ $# -ge 2 ] || die "$1 needs a folder"; out="$2"; shift 2 ;;
    --only) [ $# -ge 2 ] || die "--only needs a list of runs"; only="$2"; shift 2 ;;
    --jobs) [ $# -ge 2 ] || die "--jobs needs a number"; jobs="$2"; shift 2 ;;
    --work) [ $# -ge 2 ] || die "--work needs a folder"; work="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    --sweeps) sweeps=1; shift ;;
    --animations) animations=1; shift ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) if [ -z "$base" ]; then base="$1"; elif [ -z "$new" ]; then new="$1"; else die "too many revisions: '$1' (see --help)"; fi
       shift ;;
  esac
done
[ -n "$base" ] || { usage >&2; exit 2; }
[ -n "$out" ] || die "no comparison folder: give -o DIFF"
new="${new:-HEAD}"
if [ -n "$jobs" ] && ! [[ "$jobs" =~ ^[1-9][0-9]*$ ]]; then die "--jobs: '$jobs' is not a number of threads"; fi
jobs="${jobs:-$(nproc)}"

repo="$(git rev-parse --show-toplevel 2>/dev/null)" || die "not inside a git repository"
resolve() {
  git -C "$repo" rev-parse --verify --quiet "$1^{commit}" || die "'$1' is not a revision of $repo (try a commit, branch or tag)"
}
base_sha="$(resolve "$base")"
new_sha="$(resolve "$new")"

if [ -z "$work" ]; then work="$(mktemp -d "${TMPDIR:-/tmp}/tres-compare-versions.XXXXXX")"; fi
mkdir -p "$work"
work="$(cd "$work" && pwd)"
src="$work/src" build="$work/build"
cleanup() {
  [ -d "$src" ] && git -C "$repo" worktree remove --force "$src" >/dev/null 2>&1 || true
  git -C "$repo" worktree prune >/dev/null 2>&1 || true
  if [ "$keep" = 0 ]; then rm -rf "$work"; else echo "compare-versions: kept $work" >&2; fi
}
trap cleanup EXIT

launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

# One worktree and one build folder for both revisions, one after the other: the second build
# is then incremental (only what the change touched is compiled again).
git -C "$repo" worktree add --detach --force "$src" "$base_sha" >/dev/null 2>&1 || die "cannot make a worktree at $src" 3

# build_and_report SHA: the worktree at SHA, tres built, its report in $work/report-SHA.
build_and_report() {
  local sha="$1" short="${1:0:12}"
  local report="$work/report-$short"
  local t0=$SECONDS
  echo "compare-versions: $short: build, report" >&2
  git -C "$src" checkout --quiet --detach "$sha" || die "$short: cannot check it out in $src" 3
  cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >"$work/configure-$short.log" 2>&1 ||
    die "$short: configure failed (see $work/configure-$short.log; --keep keeps it)" 3
  cmake --build "$build" --target tres -j "$jobs" >"$work/build-$short.log" 2>&1 ||
    die "$short: build failed (see $work/build-$short.log; --keep keeps it)" 3
  local args=(report -o "$report" --jobs "$jobs" --conditions "$src/report/conditions")
  [ -n "$only" ] && args+=(--only "$only")
  [ "$animations" = 1 ] || args+=(--no-animations)
  [ "$sweeps" = 1 ] && args+=(--sweeps --sweeps-dir "$src/report/sweeps")
  (cd "$src" && "$build/bin/tres" "${args[@]}") >"$work/report-$short.log" 2>&1 ||
    die "$short: tres report failed (see $work/report-$short.log; --keep keeps it)" 3
  echo "compare-versions: $short: done in $((SECONDS - t0)) s" >&2
}

build_and_report "$base_sha"
[ "$new_sha" = "$base_sha" ] || build_and_report "$new_sha"

compare="${TRES_COMPARE:-$build/bin/tres}"
[ -x "$compare" ] || die "no tres to compare with at $compare" 3
set +e
"$compare" compare "$work/report-${base_sha:0:12}" "$work/report-${new_sha:0:12}" -o "$out" -q
code=$?
set -e
case "$code" in
  0) echo "compare-versions: ${base_sha:0:12} -> ${new_sha:0:12}: no change (see $out/index.html)" >&2 ;;
  1) echo "compare-versions: ${base_sha:0:12} -> ${new_sha:0:12}: changed (see $out/index.html)" >&2 ;;
  *) die "tres compare failed (exit $code)" 3 ;;
esac
exit "$code"
