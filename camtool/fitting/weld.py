"""Greedy arc welding of a polyline: the split the arc spline starts from, and the baseline that
`bench/fitting.py` compares block counts with.

Each arc runs through three points of the polyline, its first, middle and last, and is made as
long as every point between stays within the tolerance of it (the doubling-and-bisecting search
of the biarc fitter). Where three points are collinear the piece is a chord. This is how arc
welders of the ArcWelder kind turn G1 polylines into G2/G3 moves; the arcs meet at points of the
polyline but not tangentially.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .biarc import longest
from .path import Arc, Element, Line


def _circle(a, b, c):
    """Centre of the circle through a, b and c, or None if they are (nearly) collinear."""
    d = 2.0 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]))
    scale = max(float(np.ptp(np.array([a, b, c]))), 1e-300)
    if abs(d) < 1e-12 * scale * scale:
        return None
    sq = [float(p @ p) for p in (a, b, c)]
    return np.array([sq[0] * (b[1] - c[1]) + sq[1] * (c[1] - a[1]) + sq[2] * (a[1] - b[1]),
                     sq[0] * (c[0] - b[0]) + sq[1] * (a[0] - c[0]) + sq[2] * (b[0] - a[0])]) / d


def _fits(P, i: int, j: int, tol: float) -> bool:
    a, b, c = P[i], P[(i + j) // 2], P[j]
    run = P[i : j + 1]
    centre = _circle(a, b, c)
    if centre is None:
        chord = float(np.hypot(*(c - a)))
        reach = float(np.hypot(*(run - a).T).max())
        if chord <= 1e-9 * reach:
            # the run comes back to its first point (a closed curve's seam): no chord to measure
            # the run from, only the point
            return bool(reach <= tol)
        u = (c - a) / chord
        return bool(np.abs((run - a) @ np.array([-u[1], u[0]])).max() <= tol)
    r = np.linalg.norm(run - centre, axis=1)
    return bool(np.abs(r - np.hypot(*(a - centre))).max() <= tol)


def weld_joints(points: ArrayLike, tol: float) -> np.ndarray:
    """Indices of the polyline points where the welded arcs meet, first and last included."""
    P = np.asarray(points, float)
    joints, i, n = [0], 0, len(P)
    while i < n - 1:
        def fits(j: int, i: int = i) -> list | None:
            return [True] if _fits(P, i, j, tol) else None

        _, j = longest(fits, i, n - 1)
        i = max(j, i + 1)
        joints.append(i)
    return np.array(joints)


def weld_arcs(points: ArrayLike, tol: float) -> list[Element]:
    """The welded path: arcs (chords where the points are collinear) from point to point."""
    P = np.asarray(points, float)
    out: list[Element] = []
    joints = weld_joints(P, tol)
    for i, j in zip(joints[:-1], joints[1:]):
        centre = _circle(P[i], P[(i + j) // 2], P[j]) if j > i + 1 else None
        if centre is None:
            out.append(Line(tuple(P[i]), tuple(P[j])))
            continue
        u, v = P[(i + j) // 2] - P[i], P[j] - P[i]
        out.append(Arc(tuple(P[i]), tuple(P[j]), tuple(centre), bool(u[0] * v[1] - u[1] * v[0] > 0)))
    return out
