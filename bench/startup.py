"""Startup time of the CLI, against a bare interpreter and a numpy import, in one process.

    python bench/startup.py [repeats]

Prints the median wall time of each command and the ratios to the bare interpreter, so that
the figures stay comparable on a noisy machine. `camtool --help` and `--version` must not
import numpy, scipy, ezdxf or matplotlib (tests/test_cli.py checks the imports).
"""

import statistics
import subprocess
import sys
import time

CASES = {
    "python -c pass (baseline)": [sys.executable, "-c", "pass"],
    "python -c 'import numpy'": [sys.executable, "-c", "import numpy"],
    "camtool --version": [sys.executable, "-m", "camtool", "--version"],
    "camtool --help": [sys.executable, "-m", "camtool", "--help"],
    "camtool laws cycloid --json": [sys.executable, "-m", "camtool", "laws", "cycloid", "--json"],
    "camtool laws --json (13 laws)": [sys.executable, "-m", "camtool", "laws", "--json"],
}


def median_time(cmd, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 15
    results = {}
    # interleave the cases so that machine noise spreads over all of them
    for _ in range(3):
        for name, cmd in CASES.items():
            results.setdefault(name, []).append(median_time(cmd, max(1, repeats // 3)))
    base = statistics.median(results["python -c pass (baseline)"])
    print(f"{'command':34s} {'median ms':>10s} {'x baseline':>11s}")
    for name, values in results.items():
        t = statistics.median(values)
        print(f"{name:34s} {t * 1e3:10.1f} {t / base:11.2f}")


if __name__ == "__main__":
    main()
