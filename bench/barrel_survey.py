"""Survey of random barrel cams within the pressure-angle limit: how many make a solid that the
rollers, simulated through a cam turn, find right (docs/barrel.md, "Where the solid is not the
groove").

    python bench/barrel_survey.py [SEED [COUNT]]

Each design draws 3 to 12 stops, Gm 1 to 3, a hand, one of five laws, the turret, the roller and
theta_h at random, and takes R_c from Fig 3-21 for a largest pressure angle of 45 deg (plus half
the roller's length, so that its inner end meets it); designs the spec refuses are drawn again.
It prints each design's simulation and the counts.
"""

from __future__ import annotations

import math
import random
import sys

from camtool.api import profile
from camtool.errors import BadInput
from camtool.geometry.barrel import effective_radius_for
from camtool.motion.laws import get_law

LAWS = ["modified_sine", "cycloid", "modified_trapezoid", "simple_harmonic", "modified_constant_velocity"]


def design(rng: random.Random) -> dict | None:
    stops, threads = rng.choice([3, 4, 6, 8, 10, 12]), rng.choice([1, 1, 2, 3])
    b2 = rng.uniform(50.0, 150.0)
    b6 = rng.uniform(4.0, 12.0) / math.sqrt(threads)
    cam = dict(kind="barrel", stops=stops, threads=threads, index_angle_deg=rng.uniform(100.0, 240.0),
               center_distance_mm=b2 * rng.uniform(0.8, 1.15), roller_pitch_radius_mm=b2, roller_radius_mm=b6,
               roller_length_mm=rng.uniform(1.2, 2.2) * b6, motion={"law": rng.choice(LAWS)},
               hand=rng.choice(["right", "left"]))
    try:
        R_c = effective_radius_for(get_law(cam["motion"]["law"]), math.radians(45.0), stops, threads,
                                   math.radians(cam["index_angle_deg"]), b2 / 1000.0)
    except ValueError:
        return None
    cam["effective_radius_mm"] = R_c * 1000.0 + cam["roller_length_mm"] / 2.0
    return cam


def main() -> None:
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    rng = random.Random(seed)
    tally = {"designs": 0, "solid": 0, "passed": 0, "roller in material": 0, "carrier without a flank": 0}
    while tally["designs"] < count:
        cam = design(rng)
        if cam is None:
            continue
        try:
            r = profile({"name": "survey", "cam": cam})
        except BadInput:
            continue
        tally["designs"] += 1
        if r.simulation is None:
            print("no solid (undercut):", cam)
            continue
        tally["solid"] += 1
        s = r.simulation
        tol = r.body.tolerance_m
        ok = s.max_gap_m <= tol and s.max_penetration_m <= tol
        tally["passed"] += ok
        tally["roller in material"] += s.max_penetration_m > tol
        tally["carrier without a flank"] += s.max_gap_m > tol
        print(f"{'ok  ' if ok else 'FAIL'} gap {s.max_gap_m * 1000:.4f} mm, penetration {s.max_penetration_m * 1000:.4f} mm:"
              f" {cam}")
    print(tally)


if __name__ == "__main__":
    main()
