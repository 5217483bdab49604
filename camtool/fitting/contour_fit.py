"""A contour fitted within a tolerance as the NC job writes it (book 11.2, appendices 2 and 3):
the fewest G1 arcs (`fitting.arcspline`), biarcs (`fitting.biarc`) or chords."""

from __future__ import annotations

import numpy as np

from ..search import last_true
from .arcspline import fit_arc_spline
from .biarc import fit_biarcs
from .contour import Contour
from .path import Element, Line

def fit_contour(c: Contour, fit: str, tolerance: float) -> list[Element]:
    """The contour as lines and arcs within `tolerance` [mm]: its own elements when it is made of
    them, else fitted by `fit` (arc_spline: the fewest G1 arcs; biarc; lines: chords)."""
    if c.exact is not None and fit != "lines":
        return list(c.exact)
    pts = np.vstack([c.points, c.points[:1]])
    tng = np.vstack([c.tangents, c.tangents[:1]])
    if fit == "lines":
        return _fit_lines(pts, tolerance)
    fitter = fit_arc_spline if fit == "arc_spline" else fit_biarcs
    return fitter(pts, tng, tolerance, breaks=c.corners, closed=True)



def _fit_lines(pts, tolerance):
    """Greedy chords within the tolerance (the sag of every sample)."""
    out, i, n = [], 0, len(pts)
    while i < n - 1:
        j = last_true(lambda j, i=i: _chord_ok(pts, i, j, tolerance), i + 1, n - 1)
        out.append(Line(tuple(pts[i]), tuple(pts[j])))
        i = j
    return out



def _chord_ok(pts, i, j, tol):
    a, b = pts[i], pts[j]
    d = b - a
    L = np.hypot(*d)
    if L == 0:
        return False
    mid = pts[i + 1 : j]
    return bool(np.all(np.abs(d[0] * (mid[:, 1] - a[1]) - d[1] * (mid[:, 0] - a[0])) / L <= tol))
