"""Parabolic ("Newton") densification of a list curve to a chord tolerance (book appendix 1).

A list-curve cam (11.2.2 (3)) is given by points only. Appendix 1 runs a parabola through three
neighbouring points, as y(x) or x(y) whichever is single-valued, and subdivides each interval until
the chord lies within the tolerance of the parabola. camtool does the same with a parametric
quadratic in chord length, which needs no switching between y(x) and x(y). Between P_i and P_{i+1}
it averages the quadratics through (P_{i-1}, P_i, P_{i+1}) and (P_i, P_{i+1}, P_{i+2}), so the
interpolant is the same from both sides of every point.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import BadInput


def _quad(p0, p1, p2, s0, s1, s2, s):
    """Lagrange quadratic through (s_k, p_k), evaluated at s (row-wise)."""
    l0 = (s - s1) * (s - s2) / ((s0 - s1) * (s0 - s2))
    l1 = (s - s0) * (s - s2) / ((s1 - s0) * (s1 - s2))
    l2 = (s - s0) * (s - s1) / ((s2 - s0) * (s2 - s1))
    return l0[:, None] * p0 + l1[:, None] * p1 + l2[:, None] * p2


def interpolate(points: ArrayLike, u: ArrayLike, closed: bool = True) -> np.ndarray:
    """Points of the interpolant at fractional indices u (u = i + f, f in [0, 1))."""
    P = np.asarray(points, float)
    n = len(P)
    i = np.floor(u).astype(int)
    f = u - i
    idx = (lambda k: k % n) if closed else (lambda k: np.clip(k, 0, n - 1))
    pm, p0, p1, p2 = P[idx(i - 1)], P[idx(i)], P[idx(i + 1)], P[idx(i + 2)]
    dm = np.linalg.norm(p0 - pm, axis=1)
    d0 = np.linalg.norm(p1 - p0, axis=1)
    d1 = np.linalg.norm(p2 - p1, axis=1)
    s = f * d0
    left = _quad(pm, p0, p1, -dm, np.zeros_like(d0), d0, s)
    right = _quad(p0, p1, p2, np.zeros_like(d0), d0, d0 + d1, s)
    if not closed:  # at the open ends only one quadratic exists
        left = np.where((i == 0)[:, None], right, left)
        right = np.where((i >= n - 2)[:, None], left, right)
    return 0.5 * (left + right)


#: Most points a densified list curve may have (memory and time stay bounded).
MAX_DENSE_POINTS = 2_000_000


def densify(points: ArrayLike, tolerance: float, closed: bool = True, max_rounds: int = 30) -> np.ndarray:
    """Insert interpolated points until every chord lies within `tolerance` of the interpolant."""
    P = np.asarray(points, float)
    if closed and np.allclose(P[0], P[-1]):
        P = P[:-1]
    n = len(P)
    # work on fractional indices of the original points
    u = np.arange(n, dtype=float) if closed else np.arange(n, dtype=float)
    for _ in range(max_rounds):
        nxt = np.append(u[1:], u[0] + n) if closed else u[1:]
        cur = u if closed else u[:-1]
        mid = 0.5 * (cur + nxt)
        a = interpolate(P, cur % n if closed else cur, closed)
        b = interpolate(P, nxt % n if closed else np.minimum(nxt, n - 1 - 1e-12), closed)
        m = interpolate(P, mid % n if closed else mid, closed)
        d = b - a
        L = np.linalg.norm(d, axis=1)
        sag = np.abs(d[:, 0] * (m[:, 1] - a[:, 1]) - d[:, 1] * (m[:, 0] - a[:, 0])) / np.where(L > 0, L, 1)
        bad = sag > tolerance
        if not np.any(bad):
            break
        if len(u) + int(bad.sum()) > MAX_DENSE_POINTS:
            raise BadInput(
                f"machining.contour.points: following the list curve within {tolerance:.3g} mm needs more than "
                f"{MAX_DENSE_POINTS} points; allow a larger machining.tolerance_mm"
            )
        u = np.sort(np.concatenate([u, mid[bad]]))
    return interpolate(P, u % n if closed else np.minimum(u, n - 1 - 1e-12), closed)
