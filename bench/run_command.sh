#!/usr/bin/env bash
# `tres run` as a whole process (issue 18, item 1): the static case (examples/condition-01.yaml:
# level, one table row) and condition 1 (report/conditions/condition-01.yaml), each simulated,
# judged and written (history.csv, history.units.json, scenario.resolved.yaml, summary.json).
# For each: the minimum wall time of N runs (the figure least disturbed by other work), the
# median, the CPU time (user + system) and the page faults of the fastest run; with a second
# binary (an unchanged build) both run alternately in one loop, so the columns see the same
# load. Each binary gets a model cache folder of its own (TRES_CACHE_DIR), warmed by one untimed
# run: the cache keeps one copy for one build, so two binaries sharing one would evict each
# other's and both would load the glTF with assimp every time. With TRES_BENCH_CALLGRIND=1 it
# also counts each binary's instructions (valgrind; independent of the load). Recorded in
# docs/performance.md, "Whole commands".
#
#   bench/run_command.sh [BUILD_DIR [BEFORE_TRES]]     (N runs: TRES_BENCH_N, default 20)
set -euo pipefail

# shellcheck source=command_preamble.sh
source "$(dirname "$0")/command_preamble.sh"
echo "start: $(uptime)"
python3 - "$n" "$work" "$here" "$tres" "$before" "${TRES_BENCH_CALLGRIND:-0}" <<'PY'
import os, statistics, subprocess, sys, time

n, work, here, tres, before, callgrind = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6] == "1"
cases = [
    ("tres run (static case)", f"{here}/examples/condition-01.yaml"),
    ("tres run (condition 1)", f"{here}/report/conditions/condition-01.yaml"),
]
binaries = [("after", tres)] + ([("before", before)] if before else [])
envs = {b: dict(os.environ, TRES_CACHE_DIR=f"{work}/cache-{b}") for b, _ in binaries}
counter = 0

def argv_for(exe, scenario):
    global counter
    counter += 1
    return [exe, "run", scenario, "-o", f"{work}/out-{counter}", "-q"]

def run_once(b, exe, scenario):
    argv = argv_for(exe, scenario)
    t0 = time.perf_counter_ns()
    pid = os.posix_spawn(exe, argv, envs[b])
    _, status, usage = os.wait4(pid, 0)
    wall = (time.perf_counter_ns() - t0) / 1e6
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(argv)}: exit {os.waitstatus_to_exitcode(status)}")
    return wall, (usage.ru_utime + usage.ru_stime) * 1e3, usage.ru_minflt

print("| command | " + " | ".join(f"{b}: min wall | median | CPU | faults" for b, _ in binaries) + " |")
print("|---|" + "---:|---:|---:|---:|" * len(binaries))
for name, scenario in cases:
    samples = {b: [] for b, _ in binaries}
    for b, exe in binaries:
        run_once(b, exe, scenario)  # warm: page cache, the model cache
    for _ in range(n):
        for b, exe in binaries:
            samples[b].append(run_once(b, exe, scenario))
    cells = []
    for b, _ in binaries:
        best = min(samples[b])
        cells.append(f"{best[0]:.1f} ms | {statistics.median(s[0] for s in samples[b]):.1f} ms | {best[1]:.1f} ms | {best[2]}")
    print(f"| {name} | " + " | ".join(cells) + " |", flush=True)

if callgrind:
    print()
    print("| command | " + " | ".join(f"{b}: instructions" for b, _ in binaries) + " |")
    print("|---|" + "---:|" * len(binaries))
    for name, scenario in cases:
        cells = []
        for b, exe in binaries:
            r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + argv_for(exe, scenario),
                               env=envs[b], capture_output=True, text=True, check=True)
            refs = [l for l in r.stderr.splitlines() if "refs:" in l][-1].split()[-1]
            cells.append(f"{int(refs.replace(',', '')) / 1e6:.1f} M")
        print(f"| {name} | " + " | ".join(cells) + " |", flush=True)
PY
echo "end: $(uptime)"
