"""Fitting benchmark: block count and time of camtool's fitters against a greedy arc welder.

    python bench/fitting.py [tolerance_mm ...]      (default 0.01 0.001)

Two smooth plate-cam tool-centre contours, milled with a 16 mm cutter, at each tolerance:
- a disc cam (base radius 40 mm, 12 mm harmonic rise and return), sampled at 10^5 points;
- plate 1 of specs/parallel-4stop.yaml (modified-sine parallel cam), offset by the cutter radius.
camtool's arc spline (the default fit) and biarcs fit the dense samples. The baseline is a
greedy arc welder of the ArcWelder kind (camtool/fitting/weld.py) on a 0.05 mm polyline of the
same contour: each arc through the first, middle and last point of a run, extended while every
point of the run stays within the tolerance; it is not tangent-continuous. Everything runs in this process, and every
deviation is measured against the true contour, so the block counts and the time ratios compare.
"""

import math
import time

import numpy as np

from camtool.fitting.arcspline import fit_arc_spline
from camtool.fitting.biarc import fit_biarcs
from camtool.fitting.path import sample_path
from camtool.fitting.weld import weld_arcs
from camtool.fitting.path import distance_to_polyline


def cam_contour(n, cutter_radius=8.0):
    t = np.linspace(0.0, 2.0 * math.pi, n)
    r = 40.0 + 6.0 * (1.0 - np.cos(t))
    dr = 6.0 * np.sin(t)
    P = np.stack([r * np.cos(t), r * np.sin(t)], -1)
    T = np.stack([dr * np.cos(t) - r * np.sin(t), dr * np.sin(t) + r * np.cos(t)], -1)
    T /= np.linalg.norm(T, axis=1)[:, None]
    N = np.stack([T[:, 1], -T[:, 0]], -1)  # outward for a ccw contour
    Q = P + cutter_radius * N
    TQ = np.gradient(Q, axis=0)
    TQ /= np.linalg.norm(TQ, axis=1)[:, None]
    return Q, TQ


def parallel_cam_contour(cutter_radius=8.0):
    """Plate 1 of specs/parallel-4stop.yaml, offset outwards by the cutter radius (mm)."""
    from pathlib import Path

    from camtool.kinds.plate import spec_contour
    from camtool.fitting.contour import offset_contour
    from camtool.spec.load import load_spec
    from camtool.spec.model import PlateMachining

    path = Path(__file__).resolve().parent.parent / "specs" / "parallel-4stop.yaml"
    m = PlateMachining(cutter_diameter_mm=2 * cutter_radius, contour={"source": "cam1"})
    c = offset_contour(spec_contour(load_spec(path), m, path.parent), cutter_radius)
    Q = np.vstack([c.points, c.points[:1]])
    return Q, np.vstack([c.tangents, c.tangents[:1]])


def resample(P, step):
    """The closed curve P as a polyline of chords `step` long."""
    S = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    s = np.linspace(0.0, S[-1], int(S[-1] / step) + 1)
    return np.stack([np.interp(s, S, P[:, 0]), np.interp(s, S, P[:, 1])], -1)


def compare(title, dense, tang, ref, tol=0.01):
    print(title)
    rows = []
    for name, fit in (("camtool arc spline", lambda: fit_arc_spline(dense, tang, tol, closed=True)),
                      ("camtool biarcs", lambda: fit_biarcs(dense, tang, tol)),
                      ("greedy arc welder, 0.05 mm", lambda: weld_arcs(resample(dense, 0.05), tol))):
        t0 = time.process_time()
        els = fit()
        t = time.process_time() - t0
        dev = distance_to_polyline(sample_path(els, tol / 10), ref).max()
        rows.append((name, len(els), dev, t))
        print(f"  {name:28s} blocks {len(els):4d}  max deviation {dev:.5f} mm  CPU {t:.2f} s")
    (_, n_ours, _, t_ours), (_, n_bi, _, t_bi), (_, n_base, _, t_base) = rows
    print(f"  arc spline / welder: blocks {n_ours / n_base:.2f}, time {t_ours / t_base:.2f}; "
          f"arc spline / biarcs: blocks {n_ours / n_bi:.2f}, time {t_ours / t_bi:.2f}")


def main():
    import sys

    tolerances = [float(a) for a in sys.argv[1:]] or [0.01, 0.001]
    dense, tang = cam_contour(100_000)
    ref = cam_contour(400_001)[0][:-1]  # the closed reference without its repeated end point
    Q, TQ = parallel_cam_contour()
    for tol in tolerances:
        compare(f"disc cam, 10^5 points, {tol} mm", dense, tang, ref, tol)
        compare(f"parallel cam plate 1 (specs/parallel-4stop.yaml), {len(Q)} points, {tol} mm", Q, TQ, Q[:-1], tol)


if __name__ == "__main__":
    main()
