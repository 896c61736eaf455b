#!/usr/bin/env bash
# tres installed and moved (README "Installing", docs/installing.md):
#
#   test_install.sh CMAKE BUILD_DIR SOURCE_DIR CXX_COMPILER GENERATOR
#
#  1. cmake --install BUILD_DIR into a temporary prefix a/, then a/ is moved to b/;
#  2. the installed binary holds neither SOURCE_DIR nor BUILD_DIR (nor their real paths);
#  3. with no TRES_* data variable set, b/bin/tres runs an installed condition, and its
#     summary.json is byte for byte the build tree's of the same scenario; b/bin/tres plot sheet
#     draws it; b/bin/tres report --only 1 --no-animations writes the report;
#  4. tres copied away from its share/tres fails with exit code 4, saying where it looked and
#     which variable to set, and runs when TRES_ASSETS_DIR is set;
#  5. a program of one's own (tests/install/consumer/) finds the moved tree with find_package(tres),
#     links tres::sim and tres::pipeline, and judges the same condition as tres run did.
# Temporary files are under one mktemp folder, removed at the end (kept on failure with
# TRES_KEEP_INSTALL_TEST=1).
set -euo pipefail
cmake=$1 build=$(cd "$2" && pwd) source=$(cd "$3" && pwd) cxx=$4 generator=$5
export TZ=UTC LC_ALL=C.UTF-8
unset TRES_ASSETS_DIR TRES_CONDITIONS_DIR TRES_SWEEPS_DIR
tmp=$(mktemp -d "${TMPDIR:-/tmp}/tres-install-test.XXXXXX")
if [[ ${TRES_KEEP_INSTALL_TEST:-0} != 1 ]]; then trap 'rm -rf "$tmp"' EXIT; fi
# Each tres here starts from no model cache of its own (the cache is keyed by build ID, and
# this test should not write into the user's ~/.cache).
export TRES_CACHE_DIR=$tmp/cache
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$build/.mesa_shader_cache}
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "--- $*"; }

step "install into a/, move to b/"
"$cmake" --install "$build" --prefix "$tmp/a" > "$tmp/install.log"
mv "$tmp/a" "$tmp/b"
b=$tmp/b
for f in bin/tres share/tres/models/aircraft.gltf share/tres/conditions/groups.json \
         share/tres/conditions/condition-01.yaml share/tres/sweeps/appendix.txt share/tres/examples/condition-01.yaml \
         include/tres/sim/simulation.hpp lib/cmake/tres/tresConfig.cmake lib/cmake/tres/tresConfigVersion.cmake; do
  [[ -e $b/$f ]] || fail "the installed tree has no $f"
done
[[ -e $b/share/tres/tres-build-tree.txt ]] && fail "the build tree's marker was installed"
[[ -n $(find "$b" -type l) ]] && fail "the installed tree holds symbolic links: $(find "$b" -type l | head -3)"

step "the installed binary names no source or build path"
for dir in "$source" "$build" "$(realpath "$source")" "$(realpath "$build")"; do
  if grep -a -F -q -- "$dir" "$b/bin/tres"; then
    fail "$b/bin/tres contains '$dir': $(grep -a -o -F -- "$dir" "$b/bin/tres" | head -1)"
  fi
done

step "tres run from the moved tree, and the build tree's of the same scenario"
scenario=b/share/tres/conditions/condition-01.yaml  # one path for both, relative to $tmp
cd "$tmp"
b/bin/tres run "$scenario" -o run-installed > run-installed.log
"$build/bin/tres" run "$scenario" -o run-build > run-build.log
cmp run-installed/summary.json run-build/summary.json || fail "the installed run's summary.json differs from the build tree's"
cmp run-installed/history.csv run-build/history.csv || fail "the installed run's history.csv differs from the build tree's"
grep -q '"success": true' run-installed/summary.json || fail "condition 1 does not succeed from the installed tree"

step "tres plot sheet from the moved tree"
b/bin/tres plot sheet run-installed -o sheet.png --figure 10
[[ -s sheet.png ]] || fail "sheet.png is missing or empty"
[[ $(head -c 8 sheet.png | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "sheet.png is not a PNG"

step "tres report --only 1 --no-animations from the moved tree"
b/bin/tres report -o report --only 1 --no-animations --jobs 2 > report.log
[[ -s report/index.html ]] || fail "the report has no index.html"
[[ -s report/runs/1/summary.json ]] || fail "the report has no run 1"
cmp report/runs/1/history.csv run-build/history.csv || fail "the report's run 1 differs from tres run's"

step "tres away from its data fails with exit code 4 and says what to set"
mkdir -p lonely/bin
cp b/bin/tres lonely/bin/
set +e
lonely/bin/tres run "$scenario" -o run-lonely 2> lonely.err
code=$?
set -e
[[ $code == 4 ]] || fail "tres without its data exited with $code, expected 4: $(cat lonely.err)"
grep -q "lonely/share/tres" lonely.err || fail "the message does not say where it looked: $(cat lonely.err)"
grep -q "TRES_ASSETS_DIR" lonely.err || fail "the message does not name TRES_ASSETS_DIR: $(cat lonely.err)"
[[ -e run-lonely ]] && fail "a failed run left run-lonely behind"
TRES_ASSETS_DIR=$b/share/tres lonely/bin/tres run "$scenario" -o run-lonely > run-lonely.log \
  || fail "TRES_ASSETS_DIR does not lead tres to the models"
cmp run-lonely/summary.json run-build/summary.json || fail "the run with TRES_ASSETS_DIR differs from the build tree's"

step "find_package(tres) from a program of one's own"
"$cmake" -S "$source/tests/install/consumer" -B consumer -G "$generator" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$b" > consumer-configure.log \
  || { cat consumer-configure.log; fail "the consumer does not configure against the installed tree"; }
grep -q "tres_DATA_DIR=$b/share/tres" consumer-configure.log || fail "tres_DATA_DIR is not the moved tree's share/tres"
"$cmake" --build consumer > consumer-build.log || { cat consumer-build.log; fail "the consumer does not build"; }
TRES_ASSETS_DIR=$b/share/tres consumer/tres_consumer "$scenario" > consumer.out
cat consumer.out
# The same libraries, the same scenario: the same event time as summary.json's events.emergence
# (both written to round trip; only main.cpp is compiled by the consumer).
emergence=$(sed -n 's/.*"emergence": \([0-9.e+-]*\).*/\1/p' run-installed/summary.json | head -1)
[[ -n $emergence ]] || fail "no events.emergence in summary.json"
awk -v a="$(sed -n 's/^emergence //p' consumer.out)" -v b="$emergence" \
  'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-12) }' || fail "the consumer's emergence differs from tres run's $emergence"
grep -q "^success true$" consumer.out || fail "the consumer's judgement is not a success"
echo "PASS"
