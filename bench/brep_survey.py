"""Survey of the B-rep solid (`--step`) on random feasible barrel and roller-gear designs: how
many give one valid solid whose volume is the mesh's within 0.5 % (docs/roller-gear.md,
docs/barrel.md, "The B-rep").

    python bench/brep_survey.py [SEED [COUNT]]

Each family draws COUNT designs that the spec accepts and that pass every check (pressure
angle, undercut, the simulated rollers): the barrel's as bench/barrel_survey.py draws them, the
roller gear's with 3 to 12 stops, one or two threads, theta_h 100-240 deg, c1 80-200 mm, l / c1
0.35-0.6 and rollers of a third to a half of their spacing. It prints each design's B-rep
verdict and the counts.
"""

from __future__ import annotations

import math
import random
import sys
import time

from barrel_survey import LAWS, design as barrel_design

from camtool.api import profile
from camtool.errors import BadInput


def roller_gear_design(rng: random.Random) -> dict:
    stops, threads = rng.randint(3, 12), rng.choice([1, 1, 1, 2])
    c1 = rng.uniform(80.0, 200.0)
    l = c1 * rng.uniform(0.35, 0.6)
    spacing = 2.0 * math.pi * l / (stops * threads)
    b6 = spacing * rng.uniform(1.0 / 6.0, 0.25)
    return dict(kind="roller_gear", stops=stops, threads=threads, index_angle_deg=rng.uniform(100.0, 240.0),
                center_distance_mm=c1, roller_pitch_radius_mm=l, roller_radius_mm=b6,
                roller_length_mm=b6 * rng.uniform(1.0, 1.5), motion={"law": rng.choice(LAWS)},
                hand=rng.choice(["right", "left"]))


def main() -> None:
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    rng = random.Random(seed)
    for family, draw in (("roller_gear", roller_gear_design), ("barrel", barrel_design)):
        tally = {"designs": 0, "valid": 0}
        drawn = 0
        while tally["designs"] < count and drawn < 50 * count:
            drawn += 1
            cam = draw(rng)
            if cam is None:
                continue
            try:
                checked = profile({"name": "survey", "cam": cam}, solid=False)
            except BadInput:
                continue
            if not checked.passed:
                continue
            start = time.perf_counter()
            r = profile({"name": "survey", "cam": cam}, step=True)
            if not r.passed:
                continue  # the solid's own simulation failed: not a design the synthesis accepts
            tally["designs"] += 1
            step = r.document["solid"]["step"]
            ok = r.brep is not None
            tally["valid"] += ok
            print(f"{family} {'ok  ' if ok else 'FAIL'} {time.perf_counter() - start:5.1f} s "
                  f"{step.get('volume_against_mesh', float('nan')):+.4%} {step['problems'][:1]} {cam}", flush=True)
        print(family, tally, flush=True)


if __name__ == "__main__":
    main()
