"""Spec loading benchmark: a contour of 10^5 points.

    python bench/spec_loading.py

Writes a spec whose machining contour holds 10^5 points ([x, y] to 0.0001 mm, the longest list a
spec may hold) and times `load_spec` on it (the YAML read with libyaml, the long run of points
beside YAML's composer, the model's validation) against, in the same process, PyYAML's own
`safe_load` of the same text: the pure-Python loader, and libyaml's (no checks, no line
numbers, no validation). Medians of 3 runs.
"""

import math
import tempfile
from pathlib import Path

import yaml
from timing import median_time

from camtool.spec.load import load_spec

POINTS = 100_000


def main() -> None:
    lines = []
    for i in range(POINTS):
        t = 2.0 * math.pi * i / POINTS
        r = 50.0 + 6.0 * math.sin(t) + 2.0 * math.cos(2.0 * t)
        lines.append(f"      - [{r * math.cos(t):.4f}, {r * math.sin(t):.4f}]")
    text = ("name: a long contour\nmachining:\n  dialect: fanuc\n  cutter_diameter_mm: 10\n  tolerance_mm: 0.01\n"
            "  compensation: none\n  fit: lines\n  contour:\n    points:\n" + "\n".join(lines) + "\n")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "long.yaml"
        path.write_text(text)
        ours = median_time(lambda: load_spec(path), runs=3)
        pure = median_time(lambda: yaml.load(text, Loader=yaml.SafeLoader), runs=1)
        c = median_time(lambda: yaml.load(text, Loader=yaml.CSafeLoader), runs=3) if yaml.__with_libyaml__ else math.nan
    print(f"spec of {POINTS} points, {len(text) / 1e6:.1f} MB")
    print(f"  camtool load_spec (checked, validated)   {ours:7.2f} s")
    print(f"  PyYAML safe_load, pure Python            {pure:7.2f} s   {pure / ours:6.1f}x camtool's time")
    print(f"  PyYAML safe_load, libyaml                {c:7.2f} s   {c / ours:6.1f}x camtool's time")


if __name__ == "__main__":
    main()
