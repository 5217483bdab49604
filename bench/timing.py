"""Timing helper of the benchmark scripts (run as `python bench/NAME.py`, which puts this folder
on the path)."""

import statistics
import time


def median_time(f, runs=5, clock=time.perf_counter):
    """The median time [s] of `runs` calls of f(), by `clock` (wall time; time.process_time for
    the CPU)."""
    times = []
    for _ in range(runs):
        t = clock()
        f()
        times.append(clock() - t)
    return statistics.median(times)
