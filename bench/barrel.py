"""Barrel cam benchmark: the exact solution (book 3.3.4) on a 1000 x 100 grid of (T, l3).

    python bench/barrel.py

For the main groove of specs/barrel-6stop.yaml it times, over 1000 values of T (the index) and
100 of l3 (along the roller):
- both flanks R8 (Eq 3-21);
- the exact pressure angle (Eq 3-23);
- the flank radius in the roller's section with undercut (the flank's normal curvature, from
  five more evaluations of the flank per point);
- the outer edge (Eq 3-22, bisection of the 1000 T at once);
and, at the spec's mesh tolerance, the cam's solid (manifold3d), the simulation of the
rollers through a cam turn against it, and (with camtool[cad]) the B-rep solid of --step.
The baseline, in the same process, is the flanks evaluated one point at a time (a Python loop
over a sample of the grid, scaled to the whole grid): the ratio is what vectorising over the
grid gives. Medians of 5 runs.
"""

import math
import time
from pathlib import Path

import numpy as np
from timing import median_time

from camtool.geometry import barrel as b
from camtool.geometry.barrel_design import barrel_geometry
from camtool.spec.load import load_spec

SPEC = Path(__file__).resolve().parent.parent / "specs" / "barrel-6stop.yaml"


def main() -> None:
    g = barrel_geometry(load_spec(SPEC).cam)
    tau_0 = float(g.start_angle(2))
    T = np.linspace(0.0, 1.0, 1000)[:, None]
    l3 = np.linspace(*g.contact_band_m, 100)[None, :]
    cases = {
        "both flanks R8 (Eq 3-21)": lambda: [b.flank_points(g, T, l3, tau_0, f) for f in (b.PRESSING, b.RELEASING)],
        "exact pressure angle (Eq 3-23)": lambda: b.pressure_angle(g, T, l3, tau_0),
        "flank radius and undercut, both flanks": lambda: [b.flank_section_radius(g, T, l3, tau_0, f)
                                                           for f in (b.PRESSING, b.RELEASING)],
        "outer edge, both flanks (Eq 3-22)": lambda: [b.outer_edge_l3(g, T[:, 0], tau_0, f)
                                                      for f in (b.PRESSING, b.RELEASING)],
    }
    sample = [(float(t), float(x)) for t in T[::50, 0] for x in l3[0, ::10]]  # 200 points

    def one_by_one():
        for t, x in sample:
            for f in (b.PRESSING, b.RELEASING):
                b.flank_points(g, t, x, tau_0, f)

    loop = median_time(one_by_one, runs=3) * (T.size * l3.size) / len(sample)
    print(f"grid {T.size} x {l3.size} = {T.size * l3.size} points, main groove of {SPEC.name}")
    print(f"baseline: both flanks one point at a time, scaled to the grid: {loop:.2f} s")
    for name, f in cases.items():
        s = median_time(f)
        print(f"  {name:42s} {s * 1000:8.1f} ms   {loop / s:8.0f}x the baseline's speed")
    from camtool.geometry.barrel_body import cam_body
    from camtool.geometry.barrel_design import design_barrel
    from camtool.verify.barrel_sim import Turret
    from camtool.verify.roller_sim import simulate

    cam = load_spec(SPEC).cam
    tol = design_barrel(cam).mesh_tolerance_m
    t0 = time.perf_counter()
    body = cam_body(g, tol)
    t1 = time.perf_counter()
    r = simulate(body.vertices, body.faces, Turret.of(g), tol)
    t2 = time.perf_counter()
    print(f"solid at {tol * 1000:g} mm: {len(body.faces)} triangles in {t1 - t0:.2f} s; simulation of "
          f"{r.positions} cam angles in {t2 - t1:.2f} s: gap {r.max_gap_m * 1000:.4f} mm, "
          f"penetration {r.max_penetration_m * 1000:.4f} mm")
    from camtool.drawing.step import available, cam_step, cylinder_blank
    from camtool.geometry.barrel_body import groove_model
    from camtool.fitting.groove_surfaces import FLANK_FIT_SHARE, groove_surfaces

    if available():
        surfaces = groove_surfaces(groove_model(g), tol / FLANK_FIT_SHARE)
        t3 = time.perf_counter()
        solid = cam_step(surfaces, cylinder_blank(g.outer_radius_m, body.x_range_m), "barrel cam")
        t4 = time.perf_counter()
        print(f"B-rep (--step): flanks fitted within {surfaces.flank_deviation_m * 1000:.5f} mm in {t3 - t2:.2f} s; "
              f"the kernel's solid ({solid.faces} faces, {'valid' if solid.valid else 'INVALID'}) in {t4 - t3:.2f} s, "
              f"{(t4 - t2) / (t1 - t0):.1f}x the mesh's time")
    assert math.isfinite(loop)


if __name__ == "__main__":
    main()
