#!/usr/bin/env bash
# Whole tres commands as a user runs them, one process each: the minimum wall time of N runs
# (the figure least disturbed by other work on the machine), the median, and the CPU time
# (user + system) of the fastest run. With a second tres binary (an unchanged build), both are
# run alternately in the same loop, so the two columns see the same load. Recorded in
# docs/performance.md, "Whole commands".
#
#   bench/commands.sh [BUILD_DIR [BEFORE_TRES]]     (N runs: TRES_BENCH_N, default 20)
#
# Cases: --version; validate and run of the static case (examples/condition-01.yaml: level,
# one table row); run of condition 1 (report/conditions/condition-01.yaml); plot sheet of
# condition 1 (1700 x 2200, one cold process: GL context, shaders, fonts, PNG); compare of two
# folders each holding one such sheet, one pixel different (decode, compare, diff picture, page).
# Needs python3 (standard library) for the timing; MESA_SHADER_CACHE_DIR defaults to
# BUILD_DIR/.mesa_shader_cache, warmed by one untimed run of each case. Each binary gets a model
# cache folder of its own (TRES_CACHE_DIR): the cache keeps one copy for one build, so two
# binaries sharing it would evict each other's and load the glTF with assimp every run.
# bench/run_command.sh times `tres run` alone, with page faults and instruction counts.
set -euo pipefail

# shellcheck source=command_preamble.sh
source "$(dirname "$0")/command_preamble.sh"

# Inputs: condition 1's run directory, its sheet, and the one-pixel-different copy.
"$tres" run "$here/report/conditions/condition-01.yaml" -o "$work/c01" -q
"$tres" plot sheet "$work/c01" -o "$work/sheet.png" >/dev/null
mkdir -p "$work/base" "$work/new"
cp "$work/sheet.png" "$work/base/fig-10.png"
"$build/bin/bench_change_one_pixel" "$work/sheet.png" "$work/new/fig-10.png"

echo "start: $(uptime)"
python3 - "$n" "$work" "$here" "$tres" "$before" <<'EOF'
import os, statistics, sys, time

n, work, here, tres, before = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5]
cases = [
    ("tres --version", ["--version"]),
    ("tres validate (static case)", ["validate", f"{here}/examples/condition-01.yaml"]),
    ("tres run (static case)", ["run", f"{here}/examples/condition-01.yaml", "-o", "{out}", "-q"]),
    ("tres run (condition 1)", ["run", f"{here}/report/conditions/condition-01.yaml", "-o", "{out}", "-q"]),
    ("tres plot sheet (condition 1)", ["plot", "sheet", f"{work}/c01", "-o", "{out}.png"]),
    ("tres compare (one sheet, 1 px)", ["compare", f"{work}/base", f"{work}/new", "-o", "{out}", "-q"]),
]
binaries = [("after", tres)] + ([("before", before)] if before else [])
envs = {exe: dict(os.environ, TRES_CACHE_DIR=f"{work}/cache-{b}") for b, exe in binaries}
counter = 0

def run_once(exe, args):
    global counter
    counter += 1
    out = f"{work}/out-{counter}"
    argv = [exe] + [a.replace("{out}", out) for a in args]
    devnull = os.open(os.devnull, os.O_WRONLY)
    t0 = time.perf_counter_ns()
    pid = os.posix_spawn(exe, argv, envs[exe], file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1),
                                                              (os.POSIX_SPAWN_DUP2, devnull, 2)])
    _, status, usage = os.wait4(pid, 0)
    wall = (time.perf_counter_ns() - t0) / 1e6
    os.close(devnull)
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1):  # compare exits 1 on a difference
        sys.exit(f"{' '.join(argv)}: exit {code}")
    return wall, (usage.ru_utime + usage.ru_stime) * 1e3

header = "| command | " + " | ".join(f"{b}: min wall | median | CPU" for b, _ in binaries) + " |"
print(header)
print("|---|" + "---:|---:|---:|" * len(binaries))
for name, args in cases:
    samples = {b: [] for b, _ in binaries}
    for _, exe in binaries:
        run_once(exe, args)  # warm: page cache, shader cache
    for _ in range(n):
        for b, exe in binaries:
            samples[b].append(run_once(exe, args))
    cells = []
    for b, _ in binaries:
        best = min(samples[b])
        cells.append(f"{best[0]:.1f} ms | {statistics.median(w for w, _ in samples[b]):.1f} ms | {best[1]:.1f} ms")
    print(f"| {name} | " + " | ".join(cells) + " |", flush=True)
EOF
echo "end: $(uptime)"
