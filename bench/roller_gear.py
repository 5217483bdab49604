"""Roller-gear cam benchmark: the exact solution (book 3.3.6) on a 1000 x 100 grid of (T, r2),
and on 10^6 points.

    python bench/roller_gear.py

For the main rib of the issue's 8-stop cam it times both flanks R8 (Eq 3-33), the exact
pressure angle (Eq 3-38) on the grid and on 10^6 random (T, r2), and the outer edge (Eq 3-37,
bisection of 1000 T at once). The baseline, in the same process, is the flanks evaluated one
point at a time (the outer edge: one T at a time), a Python loop over a sample, scaled: the
ratio is what vectorising gives. Medians of 5 runs.
"""

import math

import numpy as np
from timing import median_time

from camtool.geometry import roller_gear as rg
from camtool.motion.laws import get_law


def main() -> None:
    g = rg.RollerGearGeometry(stops=8, threads=1, index_angle_rad=math.radians(120.0), center_distance_m=0.130,
                              pitch_radius_m=0.065, roller_radius_m=0.012, roller_length_m=0.014,
                              outer_radius_m=0.072, length_m=2 * 0.058 * math.sin(math.pi / 4), law=get_law("modified_sine"))
    tau_0 = float(g.start_angle(2))
    lo, hi = g.roller_span_m
    T = np.linspace(0.0, 1.0, 1000)[:, None]
    r2 = np.linspace(lo, hi, 100)[None, :]
    rng = np.random.default_rng(1)
    Tp, rp = rng.uniform(0.0, 1.0, 10**6), rng.uniform(lo, hi, 10**6)
    sample = [(float(t), float(x)) for t in T[::50, 0] for x in r2[0, ::10]]

    def one_by_one():
        for t, x in sample:
            for f in (rg.PRESSING, rg.RELEASING):
                rg.flank_points(g, t, x, tau_0, f)

    per_point = median_time(one_by_one, runs=3) / len(sample)
    print(f"main rib of an 8-stop roller-gear cam; baseline: both flanks one point at a time, "
          f"{per_point * 1e6:.1f} us a point")
    cases = {
        "both flanks R8 (Eq 3-33), 1000 x 100": (lambda: [rg.flank_points(g, T, r2, tau_0, f)
                                                          for f in (rg.PRESSING, rg.RELEASING)], T.size * r2.size),
        "exact pressure angle (Eq 3-38), 1000 x 100": (lambda: rg.pressure_angle(g, T, r2, tau_0), T.size * r2.size),
        "both flanks R8, 10^6 points": (lambda: [rg.flank_points(g, Tp, rp, tau_0, f)
                                                 for f in (rg.PRESSING, rg.RELEASING)], Tp.size),
        "exact pressure angle, 10^6 points": (lambda: rg.pressure_angle(g, Tp, rp, tau_0), Tp.size),
    }
    for name, (f, points) in cases.items():
        s = median_time(f)
        print(f"  {name:45s} {s * 1000:8.1f} ms   {per_point * points / s:8.0f}x the baseline's speed")
    # the outer edge against its own baseline: one T at a time
    edge_sample = T[::50, 0]
    per_T = median_time(lambda: [rg.outer_edge_r2(g, np.array([t]), tau_0, f) for t in edge_sample
                                 for f in (rg.PRESSING, rg.RELEASING)], runs=3) / len(edge_sample)
    s = median_time(lambda: [rg.outer_edge_r2(g, T[:, 0], tau_0, f) for f in (rg.PRESSING, rg.RELEASING)])
    print(f"  {'outer edge, both flanks (Eq 3-37), 1000 T':45s} {s * 1000:8.1f} ms   {per_T * T.size / s:8.0f}x "
          "one T at a time")


if __name__ == "__main__":
    main()
