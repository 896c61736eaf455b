#!/usr/bin/env bash
# scripts/check-build.sh BUILD_DIR [sanitize|fuzz|all]: configures and builds the one checking
# folder shared by the `sanitize` and `fuzz` stages of ./test.sh (scripts/sanitize.sh,
# scripts/fuzz.sh): clang, AddressSanitizer + UndefinedBehaviorSanitizer, the libFuzzer targets,
# and of the test programs only those run under the sanitizers. docs/reliability.md says why
# one clang folder and what it costs.
#
# Sourced (by sanitize.sh and fuzz.sh), it only changes to the repository's root, sets TZ,
# LC_ALL and jobs, and defines check_labels, check_fuzz_targets, check_cxx,
# check_require_tools and check_build.
#
# Compile cost is kept down: -O1 -gline-tables-only (line numbers in sanitizer reports, no
# full debug info), no benchmarks, no render/animation/report/compare/sweep test programs, and
# only the targets asked for are built. TRES_CHECK_CXX=g++ builds the sanitizer tests with GCC
# instead (no fuzz targets; -O2 -g, see docs/reliability.md).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs=${TRES_JOBS:-$(nproc)}
export TZ=UTC LC_ALL=C.UTF-8

# Labels (tests/<dir>) run under the sanitizers; each is the program tres_test_<label>. The GL
# tests (render, animation) are left out: Mesa and llvmpipe's LLVM JIT are third-party code
# whose process-lifetime allocations LeakSanitizer may report, and tests/sanitizers/lsan.supp
# stays without entries. The report, compare and sweep tests spend their time in the renderer
# and ffmpeg; the ordinary `test` stage runs them.
check_labels=(sim cli verification regression judge_runs judge_forces judge_clearance assets conditions
              image limits fuzz_regressions)
check_fuzz_targets=(scenario sweep history)
check_cxx=${TRES_CHECK_CXX:-clang++}

# Fails, loudly, when the compiler or its sanitizer and libFuzzer runtimes are missing
# (Debian: clang, libclang-rt-14-dev; scripts/setup.sh --test installs them). With CI=true a
# missing tool is an error; elsewhere the caller may skip, saying so (exit code 2 here).
check_require_tools() {
  local what=$1 probe src
  probe=$(mktemp -d)
  local flags=(-fsanitize=address,undefined)
  if [[ $what == fuzz ]]; then
    flags+=(-fsanitize=fuzzer)
    src='extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }'
  else
    src='int main() { return 0; }'
  fi
  if command -v "$check_cxx" >/dev/null &&
     echo "$src" | "$check_cxx" "${flags[@]}" -x c++ - -o "$probe/a.out" 2>"$probe/err"; then
    rm -rf "$probe"
    return 0
  fi
  echo "!!! $what: cannot build with $check_cxx ${flags[*]} (apt-get install clang libclang-rt-14-dev)" >&2
  [[ -s $probe/err ]] && sed 's/^/!!!   /' "$probe/err" >&2
  rm -rf "$probe"
  if [[ ${CI:-} == true ]]; then
    echo "!!! $what: FAILED: the tools are missing and CI=true" >&2
    return 1
  fi
  return 2
}

# check_build BUILD_DIR sanitize|fuzz|all: configure (once; cmake reruns itself when needed) and
# build that stage's targets.
check_build() {
  local build=$1 what=${2:-all}
  local targets=()
  if [[ $what == sanitize || $what == all ]]; then
    targets+=(tres)
    for l in "${check_labels[@]}"; do targets+=("tres_test_$l"); done
  fi
  local flags fuzz=ON extra=""
  if [[ $check_cxx == *clang* ]]; then
    flags="-O1 -gline-tables-only"
  else
    # GCC 12: at -O1 -Wclobbered fires inside libstdc++ (image/src/png.cpp's setjmp code) and
    # -Wmaybe-uninitialized inside std::regex/std::function under ASan: both false positives.
    flags="-O2 -g"
    extra="-Wno-maybe-uninitialized"
    fuzz=OFF
    [[ $what == fuzz ]] && { echo "fuzz: needs clang (TRES_CHECK_CXX=$check_cxx)" >&2; return 1; }
  fi
  if [[ $fuzz == ON && ($what == fuzz || $what == all) ]]; then
    targets+=("${check_fuzz_targets[@]/#/tres_fuzz_}")
  fi
  cmake -S . -B "$build" -G Ninja \
    -DCMAKE_CXX_COMPILER="$check_cxx" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
    -DCMAKE_CXX_FLAGS="$extra" \
    -DTRES_SANITIZE=ON -DTRES_FUZZ=$fuzz -DTRES_BUILD_TESTS=ON -DTRES_BUILD_BENCH=OFF -DTRES_BUILD_RENDER=ON \
    -DTRES_WERROR=ON >/dev/null
  cmake --build "$build" -j "$jobs" --target "${targets[@]}"
}

if [[ ${BASH_SOURCE[0]} == "$0" ]]; then
  build=${1:?usage: scripts/check-build.sh BUILD_DIR [sanitize|fuzz|all]}
  what=${2:-all}
  rc=0
  check_require_tools "$([[ $what == sanitize ]] && echo sanitize || echo fuzz)" || rc=$?
  if ((rc == 2)); then
    echo "!!! check-build: SKIPPED: $check_cxx or its runtimes are missing (not CI, so not an error)" >&2
    exit 0
  fi
  ((rc == 0)) || exit "$rc"
  check_build "$build" "$what"
fi
