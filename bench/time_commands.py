#!/usr/bin/env python3
"""Times whole tres processes, as bench/run_command.sh does: each case N times per binary, the
binaries alternately in one loop (so their columns see the same load), after one untimed warm
run each (page cache, shader cache, model cache). Prints a Markdown table: the minimum wall time
(the figure least disturbed by other work), the median, and the CPU time (user + system, the
threads included) and page faults of the fastest run; `uptime` before each case.

    time_commands.py N WORK TRES BEFORE_TRES|"" NAME ARG... [-- NAME ARG...]

"{out}" in an argument becomes a fresh path under WORK for each run. Exit codes 0 and 1 are
accepted (compare exits 1 on a difference). Standard library only."""
import os
import statistics
import subprocess
import sys
import time


def main():
    n, work, tres, before = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
    cases, current = [], None
    for a in sys.argv[5:]:
        if a == "--":
            current = None
        elif current is None:
            current = (a, [])
            cases.append(current)
        else:
            current[1].append(a)
    binaries = [("after", tres)] + ([("before", before)] if before else [])
    envs = {b: dict(os.environ, TRES_CACHE_DIR=f"{work}/cache-{b}") for b, _ in binaries}
    counter = 0

    def run_once(b, exe, args):
        nonlocal counter
        counter += 1
        argv = [exe] + [a.replace("{out}", f"{work}/out-{counter}") for a in args]
        devnull = os.open(os.devnull, os.O_WRONLY)
        t0 = time.perf_counter_ns()
        pid = os.posix_spawn(exe, argv, envs[b], file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1),
                                                                (os.POSIX_SPAWN_DUP2, devnull, 2)])
        _, status, usage = os.wait4(pid, 0)
        wall = (time.perf_counter_ns() - t0) / 1e6
        os.close(devnull)
        code = os.waitstatus_to_exitcode(status)
        if code not in (0, 1):
            sys.exit(f"{' '.join(argv)}: exit {code}")
        return wall, (usage.ru_utime + usage.ru_stime) * 1e3, usage.ru_minflt

    print("| command | " + " | ".join(f"{b}: min wall | median | CPU | faults" for b, _ in binaries) + " |")
    print("|---|" + "---:|---:|---:|---:|" * len(binaries))
    for name, args in cases:
        load = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
        samples = {b: [] for b, _ in binaries}
        for b, exe in binaries:
            run_once(b, exe, args)  # warm
        for _ in range(n):
            for b, exe in binaries:
                samples[b].append(run_once(b, exe, args))
        cells = []
        for b, _ in binaries:
            best = min(samples[b])
            med = statistics.median(s[0] for s in samples[b])
            cells.append(f"{best[0]:.1f} ms | {med:.1f} ms | {best[1]:.1f} ms | {best[2]}")
        print(f"| {name} ({n} runs; {load.split('load average: ')[-1]}) | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
