#!/usr/bin/env bash
# scripts/compare-versions.sh on a small test repository: two commits of a stand-in project
# whose "tres" (a shell script built by a custom CMake target) writes a report.json from a
# number in its conditions folder. The real tres compares (TRES_COMPARE). Checks: a changed
# number is exit 1 and a "changed" verdict naming report.json; the same commit twice is exit 0
# ("unchanged", one build); a revision that does not exist is exit 2 naming it; --help is exit 0;
# no worktree is left behind.
set -euo pipefail
script="$1"   # scripts/compare-versions.sh
tres="$2"     # the tres that compares
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $1" >&2; exit 1; }

repo="$tmp/repo"
mkdir -p "$repo/report/conditions"
cd "$repo"
git init -q .
git config user.email test@example.invalid
git config user.name test
cat > CMakeLists.txt <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(standin NONE)
add_custom_target(tres ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/tres.sh ${CMAKE_BINARY_DIR}/bin/tres)
CMAKE
cat > tres.sh <<'SH'
#!/usr/bin/env bash
# A stand-in for `tres report -o DIR ... --conditions C`: DIR/report.json from C/number.txt.
set -eu
[ "$1" = report ] || exit 2
shift
out="" cond=""
while [ $# -gt 0 ]; do case "$1" in -o) out="$2"; shift 2 ;; --conditions) cond="$2"; shift 2 ;; *) shift ;; esac; done
mkdir -p "$out"
printf '{"miss_ft": %s}\n' "$(cat "$cond/number.txt")" > "$out/report.json"
SH
chmod +x tres.sh
echo 8.91 > report/conditions/number.txt
git add -A && git commit -qm one
echo 8.95 > report/conditions/number.txt
git commit -qam two

export TRES_COMPARE="$tres"
set +e
bash "$script" HEAD~1 HEAD -o "$tmp/diff" --jobs 1 2> "$tmp/err"; code=$?
set -e
[ "$code" = 1 ] || { cat "$tmp/err" >&2; fail "a changed number: exit $code, expected 1"; }
grep -q '"verdict": "changed"' "$tmp/diff/report.json" || fail "no changed verdict in DIFF/report.json"
grep -q 'report.json' "$tmp/diff/index.html" || fail "the page does not name report.json"
grep -q 'changed (see' "$tmp/err" || fail "no 'changed' line on stderr"

set +e
bash "$script" HEAD HEAD -o "$tmp/same" --jobs 1 2> "$tmp/err"; code=$?
set -e
[ "$code" = 0 ] || { cat "$tmp/err" >&2; fail "the same commit twice: exit $code, expected 0"; }
grep -q '"verdict": "unchanged"' "$tmp/same/report.json" || fail "no unchanged verdict"
[ "$(grep -c ": build, report" "$tmp/err")" = 1 ] || fail "the same commit was built twice"

set +e
bash "$script" no-such-rev -o "$tmp/bad" 2> "$tmp/err"; code=$?
set -e
[ "$code" = 2 ] || fail "a bad revision: exit $code, expected 2"
grep -q "'no-such-rev' is not a revision" "$tmp/err" || fail "the bad revision is not named: $(cat "$tmp/err")"
bash "$script" --help | grep -q 'usage: scripts/compare-versions.sh BASE_REV' || fail "--help"
[ "$(git worktree list | wc -l)" = 1 ] || fail "worktrees left behind: $(git worktree list)"
echo "compare-versions: all checks passed"
