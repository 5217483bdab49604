"""Roller-gear cam benchmark: the exact solution (book 3.3.6) on a 1000 x 100 grid of (T, r2),
and on 10^6 points.

    python bench/roller_gear.py

For the main rib of the issue's 8-stop cam it times both flanks R8 (Eq 3-33), the exact
pressure angle (Eq 3-38) on the grid and on 10^6 random (T, r2), and the outer edge (Eq 3-37,
bisection of 1000 T at once). The baseline, in the same process, is the flanks evaluated one
point at a time (the outer edge: one T at a time), a Python loop over a sample, scaled: the
ratio is what vectorising gives. Medians of 5 runs.

Then, for specs/roller-gear-8stop.yaml, the solid (the mesh at 0.02 mm), the rollers'
simulation against it, the B-rep (with camtool[cad]) and the generating program with its
measurement, each against the ribs' checks (`design_roller_gear`) in the same process.
"""

import math
from pathlib import Path

import numpy as np
from timing import median_time

from camtool.geometry import roller_gear as rg
from camtool.motion.laws import get_law

SPEC = Path(__file__).resolve().parent.parent / "specs" / "roller-gear-8stop.yaml"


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
    solid_and_program()


def solid_and_program() -> None:
    from camtool.dialects.base import get_dialect
    from camtool.drawing.step import available, cam_step, globoid_blank
    from camtool.fitting.groove_surfaces import FLANK_FIT_SHARE, groove_surfaces
    from camtool.geometry import roller_gear_body as rb
    from camtool.geometry.roller_gear_design import design_roller_gear
    from camtool.nc.roller_gear import build_roller_gear_job
    from camtool.spec.load import load_spec
    from camtool.verify.roller_gear_cut import verify_roller_gear
    from camtool.verify.roller_gear_sim import GloboidTurret
    from camtool.verify.roller_sim import simulate

    spec = load_spec(SPEC)
    base = median_time(lambda: design_roller_gear(spec.cam), runs=3)
    g = design_roller_gear(spec.cam).geometry
    tol = spec.cam.mesh_tolerance_mm / 1000.0
    print(f"specs/roller-gear-8stop.yaml; baseline: the ribs' checks, {base:.2f} s")
    body = rb.cam_body(g, tol)
    steps = {"solid (mesh at 0.02 mm)": lambda: rb.cam_body(g, tol),
             "rollers simulated over 360 cam angles": lambda: simulate(body.vertices, body.faces, GloboidTurret.of(g), tol)}
    if available():
        steps["B-rep (--step)"] = lambda: cam_step(groove_surfaces(rb.groove_model(g), tol / FLANK_FIT_SHARE),
                                                   globoid_blank(g.center_distance_m, g.waist_radius_m, g.length_m),
                                                   "roller-gear cam")

    def program() -> None:
        job = build_roller_gear_job(spec.name, spec.machining, g)
        verify_roller_gear(get_dialect("fanuc").render(job.program), job, g)

    steps["generating program, read back and measured"] = program
    for name, f in steps.items():
        s = median_time(f, runs=1)
        print(f"  {name:45s} {s:8.2f} s   {s / base:6.1f}x the checks' time")


if __name__ == "__main__":
    main()
