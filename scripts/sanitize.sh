#!/usr/bin/env bash
# scripts/sanitize.sh BUILD_DIR: builds tres and the unit and command-line test programs with
# AddressSanitizer and UndefinedBehaviorSanitizer in BUILD_DIR (scripts/check-build.sh: clang,
# -O1, the folder the fuzz targets share) and runs them with ctest. Any ASan, UBSan or LSan
# report fails the run (halt_on_error, -fno-sanitize-recover). The `sanitize` stage of
# ./test.sh; by hand: scripts/sanitize.sh build-check.
#
# The command-line tests run the sanitized `tres` as a child process with the same options, so
# a leak or an error in `tres run` fails the test through its exit code. Which tests, and why
# the GL tests are not among them: scripts/check-build.sh (check_labels), docs/reliability.md.
set -euo pipefail
source "$(dirname "$0")/check-build.sh"
build=${1:?usage: scripts/sanitize.sh BUILD_DIR}

rc=0
check_require_tools sanitize || rc=$?
if ((rc == 2)); then
  echo "!!! sanitize: SKIPPED: $check_cxx or its sanitizer runtimes are missing (not CI, so not an error)" >&2
  exit 0
fi
((rc == 0)) || exit "$rc"
check_build "$build" sanitize

supp=$PWD/tests/sanitizers
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:print_summary=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

regex="^($(IFS='|'; echo "${check_labels[*]}"))\$"
ctest --test-dir "$build" -j "$jobs" -L "$regex" --output-on-failure --timeout 900 --no-tests=error
