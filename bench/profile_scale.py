"""`camtool profile` at scale: specs/parallel-4stop.yaml with `cam.points` 10^5 and 2 x 10^5,
against the bundled spec as it is (about 7600 points a plate) in the same process.

    python bench/profile_scale.py

For each: the CPU seconds of `api.profile` (synthesis, checks and the conjugacy simulation), of
`geometry.design.design_parallel` alone, and of `verify.conjugacy.simulate_design`, medians of
3 runs, and the whole profile's time over the bundled spec's.
"""

import tempfile
import time
from pathlib import Path

from timing import median_time

from camtool import api
from camtool.geometry.design import design_parallel
from camtool.spec.load import load_spec
from camtool.verify.conjugacy import simulate_design

SPEC = Path(__file__).resolve().parent.parent / "specs" / "parallel-4stop.yaml"


def cpu(f):
    return median_time(f, 3, time.process_time)


def main():
    text = SPEC.read_text()
    with tempfile.TemporaryDirectory() as tmp:
        rows = []
        for points in (None, 100_000, 200_000):
            path = SPEC if points is None else Path(tmp) / f"points-{points}.yaml"
            if points is not None:
                path.write_text(text.replace("\ncam:\n", f"\ncam:\n  points: {points}\n", 1))
            spec = load_spec(path)
            design = design_parallel(spec)
            rows.append((points, cpu(lambda: api.profile(path)), cpu(lambda: design_parallel(spec)),
                         cpu(lambda: simulate_design(design)), len(design.contours[1])))
    base = rows[0][1]
    print(f"{'cam.points':>12s} {'plate 1 points':>15s} | profile CPU s  x bundled | synthesis s | simulation s")
    for points, whole, synth, sim, n in rows:
        label = "bundled" if points is None else f"{points}"
        print(f"{label:>12s} {n:15d} | {whole:13.3f} {whole / base:10.2f} | {synth:11.3f} | {sim:12.3f}")


if __name__ == "__main__":
    main()
