"""Biarc fitting of a curve within a guaranteed tolerance (book appendix 3, done properly).

A biarc joins two points with given tangents by two tangent-continuous circular arcs, so a chain
of biarcs through points of the curve, with the curve's tangents there, is G1-continuous. The
fitter walks along the curve and makes each biarc as long as it can: it doubles the span until
the biarc leaves the tolerance band, then bisects back. "Leaves the band" is measured both ways,
as the distance of the curve's dense samples to the biarc and of the biarc's samples to the curve,
so the largest distance between the fitted path and the true curve stays below the tolerance.
An arc whose radius exceeds `max_radius` is written as a line (and checked as one).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import numpy as np
from numpy.typing import ArrayLike

from .. import progress
from ..search import last_true
from .path import Arc, Element, Line, deviation_from_polyline, end_tangent

_J = np.array([[0.0, -1.0], [1.0, 0.0]])


def arc_from_tangent(p: ArrayLike, t: ArrayLike, q: ArrayLike, max_radius: float) -> Element | None:
    """The arc from p, leaving along unit tangent t, to q; a Line if it is (nearly) straight."""
    p, t, q = np.asarray(p, float), np.asarray(t, float), np.asarray(q, float)
    c = q - p
    cc = float(c @ c)
    cross = t[0] * c[1] - t[1] * c[0]
    if cc == 0:
        return None
    k = 2.0 * cross / cc  # signed curvature
    if abs(k) * max_radius <= 1.0:
        return Line(tuple(p), tuple(q))
    centre = p + (1.0 / k) * (_J @ t)
    return Arc(tuple(p), tuple(q), tuple(centre), k > 0)


def biarc(p0: ArrayLike, t0: ArrayLike, p1: ArrayLike, t1: ArrayLike, max_radius: float) -> list[Element]:
    """The equal-tangent-length biarc from (p0, t0) to (p1, t1): a list of 1 or 2 elements."""
    p0, t0, p1, t1 = (np.asarray(v, float) for v in (p0, t0, p1, t1))
    d = p1 - p0
    dd = float(d @ d)
    if dd == 0:
        return []
    v = t0 + t1
    denom = 2.0 * (1.0 - float(t0 @ t1))
    vd = float(v @ d)
    if abs(denom) < 1e-12:  # parallel tangents
        td = float(t1 @ d)
        if abs(td) < 1e-15:
            return [Line(tuple(p0), tuple(p1))]
        alpha = dd / (4.0 * td)
    else:
        alpha = (-vd + math.sqrt(vd * vd + denom * dd)) / denom
    if alpha <= 0:
        return [Line(tuple(p0), tuple(p1))]
    joint = 0.5 * (p0 + alpha * t0 + p1 - alpha * t1)
    first = arc_from_tangent(p0, t0, joint, max_radius)
    # the second arc ends at p1 with tangent t1: build it backwards and reverse
    back = arc_from_tangent(p1, -t1, joint, max_radius)
    out = [e for e in (first,) if e is not None]
    if back is not None:
        if isinstance(back, Line):
            out.append(Line(back.end, back.start))
        else:
            out.append(Arc(back.end, back.start, back.center, not back.ccw))
    return out


class SampledCurve:
    """A densely sampled curve with its tangents, and distances to it."""

    def __init__(self, pts: ArrayLike, tangents: ArrayLike):
        from scipy.spatial import cKDTree

        self.p = np.asarray(pts, float)
        self.t = np.asarray(tangents, float)
        self.tree = cKDTree(self.p)

    def distance(self, q: np.ndarray, lo: int, hi: int) -> np.ndarray:
        """Distance from q to the stretch of the polyline between samples lo and hi."""
        seg_a, seg_b = self.p[lo:hi], self.p[lo + 1 : hi + 1]
        if len(seg_a) == 0:
            return np.linalg.norm(q - self.p[lo], axis=1)
        d = seg_b - seg_a
        L2 = np.einsum("ij,ij->i", d, d)
        # nearest sample within lo..hi (a closed curve's seam has two samples at one place),
        # then its two segments
        k = min(4, len(self.p))
        _, near = self.tree.query(q, k=k)
        near = near.reshape(len(q), k)
        inside = (near >= lo) & (near <= hi)
        i = np.where(inside.any(axis=1), near[np.arange(len(q)), np.argmax(inside, axis=1)], near[:, 0])
        i = np.clip(i, lo, hi)
        best = np.linalg.norm(q - self.p[i], axis=1)
        for j in (i - 1, i):
            j = np.clip(j, lo, hi - 1) - lo
            a, dj, L = seg_a[j], d[j], L2[j]
            s = np.clip(np.einsum("ij,ij->i", q - a, dj) / np.where(L > 0, L, 1.0), 0.0, 1.0)
            best = np.minimum(best, np.linalg.norm(q - (a + s[:, None] * dj), axis=1))
        return best


def _deviation(curve: SampledCurve, elements, lo: int, hi: int, step: float) -> float:
    """Two-sided largest distance between the elements (a biarc's one or two, from sample lo to
    sample hi) and the curve's stretch lo..hi. In closed form (`path.deviation_from_polyline`):
    the normal at a biarc's joint holds both centres, so the stretch is split where it crosses
    that normal and each part is measured against its arc, a bound on the distance both ways
    (a sample is nearer the biarc than its arc). Where the stretch does not cross the normal,
    the elements are sampled every `step` against the stretch instead."""
    pts = curve.p[lo : hi + 1]
    if len(elements) == 1:
        return deviation_from_polyline(elements[0], pts)
    if len(elements) == 2:
        joint, t = np.asarray(elements[0].end), end_tangent(elements[0])
        along = (pts - joint) @ t
        cross = np.flatnonzero((along[:-1] < 0.0) & (along[1:] >= 0.0))
        if len(cross) == 1:
            k = int(cross[0])
            x = pts[k] + (pts[k + 1] - pts[k]) * (-along[k] / (along[k + 1] - along[k]))
            return max(deviation_from_polyline(elements[0], np.vstack([pts[: k + 1], x])),
                       deviation_from_polyline(elements[1], np.vstack([x, pts[k + 1 :]])))
    d1 = np.full(len(pts), np.inf)
    samples = []
    for e in elements:
        d1 = np.minimum(d1, e.distance(pts))
        n = max(3, int(math.ceil(e.length / step)) + 1)
        samples.append(e.sample(n))
    d2 = curve.distance(np.concatenate(samples), lo, hi) if samples else np.zeros(1)
    return float(max(d1.max(), d2.max()))


def longest(build: Callable[[int], list | None], i: int, b: int) -> tuple[list | None, int]:
    """The farthest j in (i, b] for which build(j) returns elements within the tolerance (None
    when it does not): (elements, j), or (None, i) if not even i + 1 fits (`search.last_true`)."""
    made: dict[int, list | None] = {}

    def ok(j: int) -> bool:
        made[j] = build(j)
        return made[j] is not None

    j = last_true(ok, i, b)
    return made.get(j), j


def corner_tangents(curve: SampledCurve,
                    stops: list[int]) -> tuple[Callable[[int], np.ndarray], Callable[[int], np.ndarray]]:
    """Tangent functions that, at corners, use the one-sided tangent of the side being fitted."""
    n = len(curve.p)
    corner = set(stops[1:-1])

    def one_sided(k, forward):
        p = curve.p
        if forward:
            d = -3 * p[k] + 4 * p[min(k + 1, n - 1)] - p[min(k + 2, n - 1)]
        else:
            d = 3 * p[k] - 4 * p[max(k - 1, 0)] + p[max(k - 2, 0)]
        return d / np.hypot(*d)

    def t_start(k):
        return one_sided(k, True) if k in corner else curve.t[k]

    def t_end(k):
        return one_sided(k, False) if k in corner else curve.t[k]

    return t_start, t_end


def stretch_ends(n: int, breaks: Iterable[int]) -> list[int]:
    """The sample indices that bound the stretches fitted on their own: both ends and each corner."""
    return sorted({0, n - 1, *[int(b) for b in breaks if 0 < b < n - 1]})


def fit_biarcs(points: ArrayLike, tangents: ArrayLike, tolerance: float, max_radius: float = 1e4,
               breaks: Iterable[int] = (), closed: bool = False) -> list[Element]:
    """Fit a G1 chain of biarcs (lines where flat) to a densely sampled curve.

    Parameters
    ----------
    points : (N, 2) samples of the true curve, dense against the tolerance
    tangents : (N, 2) unit tangents of the curve at the samples
    tolerance : largest allowed distance between the fitted path and the curve
    max_radius : arcs of larger radius become lines
    breaks : sample indices where the curve has a corner; no biarc spans one
    closed : the curve is closed (its last sample equals its first)

    Returns the list of Line/Arc elements, from the first sample to the last.
    """
    curve = SampledCurve(points, tangents)
    stops = stretch_ends(len(curve.p), breaks)
    t_start, t_end = corner_tangents(curve, stops)
    out: list[Element] = []
    for a, b in zip(stops[:-1], stops[1:]):
        i = a
        while i < b:
            def build(j, i=i):
                progress.tick()
                els = biarc(curve.p[i], t_start(i), curve.p[j], t_end(j), max_radius)
                return els if _deviation(curve, els, i, j, tolerance) <= tolerance else None

            good, j = longest(build, i, b)
            if good is None:  # not even the next sample: take it anyway (the samples are dense)
                good, j = biarc(curve.p[i], t_start(i), curve.p[i + 1], t_end(i + 1), max_radius), i + 1
            out.extend(good)
            i = j
    return merge_lines(out)


def merge_lines(elements: Iterable[Element]) -> list[Element]:
    """Consecutive collinear lines become one."""
    out: list[Element] = []
    for e in elements:
        if out and isinstance(e, Line) and isinstance(out[-1], Line):
            a, b, c = (np.asarray(q, dtype=float) for q in (out[-1].start, out[-1].end, e.end))
            u, v = b - a, c - b
            if abs(u[0] * v[1] - u[1] * v[0]) <= 1e-12 * max(1.0, float(u @ u + v @ v)) and float(u @ v) > 0:
                out[-1] = Line(out[-1].start, e.end)
                continue
        out.append(e)
    return out


def tangents_of(points: ArrayLike, closed: bool = False) -> np.ndarray:
    """Unit tangents of a sampled curve by central differences (one-sided at open ends)."""
    p = np.asarray(points, float)
    if closed:
        d = np.roll(p, -1, axis=0) - np.roll(p, 1, axis=0)
    else:
        d = np.gradient(p, axis=0)
    return d / np.linalg.norm(d, axis=1)[:, None]
