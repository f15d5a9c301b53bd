#!/usr/bin/python3
"""Whole-process times of several builds of a program, run alternately in one sitting.

usage: bench/alternate_runs.py N PROGRAM... [-- ARGS...]
Runs each PROGRAM with ARGS (default: the 900-panel CSDL prediction of issue 14) N times, one
after the other in turn, so that the machine's drift touches each alike, and prints the load and
each program's smallest and median wall time. Speed claims compare programs in one such sitting
(docs/benchmarks.md), never times from different ones.
"""
import os
import statistics
import subprocess
import sys
import time

DEFAULT_ARGS = ["predict", "examples/csdl666.inp", "--gap-over-d", "0.2", "--no-estimate"]


def main(argv):
    if len(argv) < 3 or not argv[1].isdigit():
        sys.exit(__doc__)
    n = int(argv[1])
    rest = argv[2:]
    programs, args = (rest[:rest.index("--")], rest[rest.index("--") + 1:]) if "--" in rest \
        else (rest, DEFAULT_ARGS)
    times = {p: [] for p in programs}
    for _ in range(n):
        for p in programs:
            start = time.perf_counter()
            subprocess.run([p] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           check=True)
            times[p].append((time.perf_counter() - start) * 1000)
    with open("/proc/loadavg") as f:
        print("load", f.read().split()[0])
    for p in programs:
        print("%-40s min %7.1f  median %7.1f ms" % (p, min(times[p]), statistics.median(times[p])))


if __name__ == "__main__":
    main(sys.argv)
