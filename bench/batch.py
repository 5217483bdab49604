"""`camtool batch` over every bundled spec: two workers against one (the specs one by one), in
the same process.

    python bench/batch.py

Wall seconds of `api.batch.run_batch(specs/, workers=N)` into a temporary folder, median of 3,
and the ratio to one worker.
"""

import tempfile
from pathlib import Path

from timing import median_time

from camtool.api.batch import find_specs, run_batch

SPECS = Path(__file__).resolve().parent.parent / "specs"


def main():
    specs = find_specs([SPECS])
    times = {}
    for workers in (1, 2):
        def run():
            with tempfile.TemporaryDirectory() as out:
                run_batch(specs, out, workers=workers)

        times[workers] = median_time(run, 3)
    print(f"batch of the {len(specs)} bundled specs (every job their sections allow)")
    for workers, t in times.items():
        print(f"  --jobs {workers}: {t:6.2f} s wall   x one worker {t / times[1]:.2f}")


if __name__ == "__main__":
    main()
