"""The arc spline over four closed contours at five tolerances, against the greedy arc welder.

    python bench/fitting_tolerances.py

Contours (each a closed polyline, its first point repeated at the end):
- plate 1 of specs/parallel-4stop.yaml offset by a 8 mm cutter radius (bench/fitting.py);
- the speed issue's wavy tool path, 6946 points (bench/arcwelder.py);
- the disc cam of bench/fitting.py at 20001 points;
- an ellipse of semi-axes 30 and 12 mm at 8001 points.
For each, `fit_arc_spline` and the in-process greedy welder (camtool/fitting/weld.py, on the same
points) at 0.001, 0.002, 0.005, 0.01 and 0.02 mm: blocks, the largest deviation from the polyline
and CPU seconds; the last column is the arc spline's time over the welder's.
"""

import math
import time

import numpy as np

from arcwelder import tool_path
from fitting import cam_contour, parallel_cam_contour

from camtool.fitting.arcspline import fit_arc_spline
from camtool.fitting.biarc import tangents_of
from camtool.fitting.path import largest_distance_to_polyline
from camtool.fitting.weld import weld_arcs

TOLERANCES = (0.001, 0.002, 0.005, 0.01, 0.02)


def contours():
    Q, TQ = parallel_cam_contour()
    yield "parallel plate 1", Q, TQ
    P = tool_path()
    W = np.vstack([P, P[:1]])
    yield "wavy tool path", W, tangents_of(W)
    D, TD = cam_contour(20001)
    yield "disc cam", D, TD
    t = np.linspace(0.0, 2.0 * math.pi, 8001)
    E = np.stack([30.0 * np.cos(t), 12.0 * np.sin(t)], -1)
    yield "ellipse 30 x 12", E, tangents_of(E)


def cpu(f):
    t = time.process_time()
    out = f()
    return out, time.process_time() - t


def main():
    print(f"{'contour':18s} {'tol':>6s} | arc spline: blocks  dev      CPU s | welder: blocks  CPU s | time ratio")
    total = [0, 0.0, 0, 0.0]
    for name, Q, TQ in contours():
        for tol in TOLERANCES:
            els, t = cpu(lambda: fit_arc_spline(Q, TQ, tol, closed=True))
            welded, tw = cpu(lambda: weld_arcs(Q, tol))
            dev = largest_distance_to_polyline(els, Q[:-1], tol / 4)
            print(f"{name:18s} {tol:6g} | {len(els):16d}  {dev:.5f}  {t:5.2f} | {len(welded):14d}  {tw:5.3f} | {t / tw:8.0f}")
            total = [total[0] + len(els), total[1] + t, total[2] + len(welded), total[3] + tw]
    print(f"{'all':25s} | {total[0]:16d}           {total[1]:5.1f} | {total[2]:14d}  {total[3]:5.2f} | {total[1] / total[3]:8.0f}")


if __name__ == "__main__":
    main()
