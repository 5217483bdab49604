"""Timing helper of the benchmark scripts (run as `python bench/NAME.py`, which puts this folder
on the path)."""

import statistics
import time


def median_time(f, runs=5):
    """The median wall time [s] of `runs` calls of f()."""
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)
