#!/usr/bin/env bash
# scripts/fuzz.sh BUILD_DIR [SECONDS]: builds the libFuzzer targets (fuzz/) with clang, ASan and
# UBSan into BUILD_DIR (scripts/check-build.sh, the folder the sanitizer tests share) and runs
# each for SECONDS (default 30): the scenario parser, the sweep parser and the run-directory
# reader. The `fuzz` stage of ./test.sh; by hand, longer: scripts/fuzz.sh build-check 600.
# Seeds come from the repo's own files (report/conditions, examples, report/sweeps,
# fuzz/seeds, and every committed regression input); what a run discovers stays in
# BUILD_DIR/corpus/<target> for the next run.
#
# A crash, a sanitizer report, an input slower than the per-input timeout or a process above
# the memory limit fails the run: the input is saved as BUILD_DIR/artifacts/<target>/crash-*
# (or timeout-*, oom-*). Commit it under tests/fuzz_regressions/<target>/ and fix the bug;
# tests/fuzz_regressions replays every file there in the ordinary test suite.
set -euo pipefail
source "$(dirname "$0")/check-build.sh"
build=${1:?usage: scripts/fuzz.sh BUILD_DIR [SECONDS]}
seconds=${2:-30}

rc=0
check_require_tools fuzz || rc=$?
if ((rc == 2)); then
  echo "!!! fuzz: SKIPPED: $check_cxx or libFuzzer (libclang-rt-14-dev) is missing (not CI, so not an error)" >&2
  exit 0
fi
((rc == 0)) || exit "$rc"
check_build "$build" fuzz

# The harness's work folder (base.yaml, table.csv, run/) goes under BUILD_DIR, one per process.
export TMPDIR=$PWD/$build/fuzz-tmp
mkdir -p "$TMPDIR"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:print_summary=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
status=0
for t in "${check_fuzz_targets[@]}"; do
  corpus=$build/corpus/$t
  artifacts=$build/artifacts/$t/
  mkdir -p "$corpus" "$artifacts"
  seeds=(fuzz/seeds/"$t" tests/fuzz_regressions/"$t")
  case $t in
    scenario) repo_seeds=(report/conditions/*.yaml examples/*.yaml) ;;
    sweep) repo_seeds=(report/sweeps/*.yaml) ;;
    *) repo_seeds=() ;;
  esac
  for f in "${repo_seeds[@]}"; do  # seed-<folder>-<name>: the same name may be in two folders
    [[ -f $f ]] && cp -f "$f" "$corpus/seed-${f//\//-}"
  done
  existing=()
  for s in "${seeds[@]}"; do [[ -d $s ]] && existing+=("$s"); done
  echo "=== fuzz $t: ${seconds} s"
  t0=$SECONDS
  if ! "$build/bin/tres_fuzz_$t" "$corpus" "${existing[@]}" \
      -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
      -dict=fuzz/tres.dict -artifact_prefix="$artifacts" -print_final_stats=1 \
      </dev/null >"$build/fuzz-$t.log" 2>&1; then
    status=1
    tail -n 60 "$build/fuzz-$t.log"
    echo "!!! fuzz $t: FAILED; the input is in $artifacts (commit it under tests/fuzz_regressions/$t/)"
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+ *DONE' "$build/fuzz-$t.log" | sed "s/^/  $t: /" || true
  echo "  $t: $((SECONDS - t0)) s"
  rm -rf "${TMPDIR:?}"/tres-fuzz-*
done
exit $status
