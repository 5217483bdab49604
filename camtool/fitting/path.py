"""Tool paths made of lines and circular arcs, the elements every NC dialect can write."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Union

import numpy as np

from .circles import circle_intersections, line_circle_intersections


#: A point of the plane as the elements hold it: (x, y).
Point = tuple[float, ...]


@dataclass(frozen=True)
class Line:
    start: Point
    end: Point

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    def sample(self, n: int) -> np.ndarray:
        s = np.linspace(0.0, 1.0, n)[:, None]
        return (1 - s) * np.asarray(self.start) + s * np.asarray(self.end)

    def distance(self, q: np.ndarray) -> np.ndarray:
        """Distance from points q to the segment."""
        a, b = np.asarray(self.start), np.asarray(self.end)
        d = b - a
        L2 = float(d @ d)
        t = np.clip(((q - a) @ d) / L2, 0.0, 1.0) if L2 > 0 else np.zeros(len(q))
        return np.linalg.norm(q - (a + t[:, None] * d), axis=1)


@dataclass(frozen=True)
class Arc:
    """A circular arc from `start` to `end` about `center`, counter-clockwise if `ccw`."""

    start: Point
    end: Point
    center: Point
    ccw: bool

    @property
    def radius(self) -> float:
        return math.dist(self.start, self.center)

    @property
    def sweep(self) -> float:
        """Swept angle in (0, 2 pi], positive."""
        a0 = math.atan2(self.start[1] - self.center[1], self.start[0] - self.center[0])
        a1 = math.atan2(self.end[1] - self.center[1], self.end[0] - self.center[0])
        s = (a1 - a0) if self.ccw else (a0 - a1)
        s %= 2 * math.pi
        return s if s > 1e-12 else 2 * math.pi

    @property
    def length(self) -> float:
        return self.radius * self.sweep

    def sample(self, n: int) -> np.ndarray:
        a0 = math.atan2(self.start[1] - self.center[1], self.start[0] - self.center[0])
        a = a0 + (1 if self.ccw else -1) * self.sweep * np.linspace(0.0, 1.0, n)
        return np.asarray(self.center) + self.radius * np.stack([np.cos(a), np.sin(a)], -1)

    def distance(self, q: np.ndarray) -> np.ndarray:
        c = np.asarray(self.center)
        w = q - c
        a0 = math.atan2(self.start[1] - c[1], self.start[0] - c[0])
        ang = np.arctan2(w[:, 1], w[:, 0])
        rel = ((ang - a0) if self.ccw else (a0 - ang)) % (2 * math.pi)
        inside = rel <= self.sweep
        radial = np.abs(np.linalg.norm(w, axis=1) - self.radius)
        ends = np.minimum(np.linalg.norm(q - np.asarray(self.start), axis=1),
                          np.linalg.norm(q - np.asarray(self.end), axis=1))
        return np.where(inside, radial, ends)


#: A tool-path element.
Element = Union[Line, Arc]


def reversed_element(e: Element) -> Element:
    """The same element run the other way."""
    return Line(e.end, e.start) if isinstance(e, Line) else Arc(e.end, e.start, e.center, not e.ccw)


def halves(e: Element) -> tuple[Element, Element]:
    """A line or arc split at the middle of its length."""
    if isinstance(e, Line):
        m = tuple((np.asarray(e.start) + np.asarray(e.end)) / 2.0)
        return Line(e.start, m), Line(m, e.end)
    a0 = math.atan2(e.start[1] - e.center[1], e.start[0] - e.center[0])
    a = a0 + (0.5 if e.ccw else -0.5) * e.sweep
    m = (e.center[0] + e.radius * math.cos(a), e.center[1] + e.radius * math.sin(a))
    return Arc(e.start, m, e.center, e.ccw), Arc(m, e.end, e.center, e.ccw)


def start_tangent(e: Element) -> np.ndarray:
    """Unit direction of travel at the start of a line or arc."""
    if isinstance(e, Line):
        d = np.asarray(e.end) - np.asarray(e.start)
        return d / np.hypot(*d)
    r = np.asarray(e.start) - np.asarray(e.center)
    t = np.array([-r[1], r[0]]) if e.ccw else np.array([r[1], -r[0]])
    return t / np.hypot(*t)


def end_tangent(e: Element) -> np.ndarray:
    """Unit direction of travel at the end of a line or arc."""
    return -start_tangent(reversed_element(e))


def path_length(elements: Sequence[Element]) -> float:
    return float(sum(e.length for e in elements))


def sample_path(elements: Sequence[Element], step: float) -> np.ndarray:
    """Points along a path no more than `step` apart."""
    pts = []
    for e in elements:
        n = max(2, int(math.ceil(e.length / step)) + 1)
        pts.append(e.sample(n)[:-1])
    pts.append(np.asarray([elements[-1].end]))
    return np.concatenate(pts)


def deviation_from_polyline(e: Element, points: np.ndarray) -> float:
    """The largest distance, both ways, between an element and a polyline that runs from the
    element's start to its end, in closed form: the polyline's points from the element, and the
    element's points from the polyline. Each point of the element faces a point of the polyline
    along its normal (the polyline's angle about an arc's centre, or its place along a line, runs
    from one end of the element to the other), so both are the polyline's largest offset from
    the element's circle or line. Along a segment the distance from the centre is convex, largest
    at a vertex; a chord dips towards the centre by at most the radius less the centre's distance
    from the segment. A line's offset is linear along a segment, largest at a vertex."""
    P = np.asarray(points, float)
    worst = float(e.distance(P).max())
    if isinstance(e, Arc) and len(P) > 1:
        c = np.asarray(e.center)
        a, d = P[:-1] - c, np.diff(P, axis=0)
        L2 = np.einsum("ij,ij->i", d, d)
        t = np.clip(-np.einsum("ij,ij->i", a, d) / np.where(L2 > 0, L2, 1.0), 0.0, 1.0)
        nearest = np.linalg.norm(a + t[:, None] * d, axis=1)
        worst = max(worst, float(np.max(e.radius - nearest)))
    return worst


#: How many of `largest_distance_to_polyline`'s fine samples the first, coarse pass takes one of.
COARSE_STRIDE = 16


def largest_distance_to_polyline(elements: Sequence[Element], points: np.ndarray, step: float,
                                 closed: bool = True) -> float:
    """The largest distance from a path to a densely sampled polyline, as sampling the path every
    `step` finds it, in two passes: every COARSE_STRIDE-th of those samples first, then all of
    them in each interval between two coarse samples that could hold the largest value. Between
    two coarse samples the distance from a smooth element to the polyline rises above the higher
    of them by at most `_rise_between` (its curvature bound, with the polyline's ripple between
    its vertices): an interval whose higher end lies lower than the largest coarse value by more
    cannot hold the largest. So the second pass finds the very largest value the samples at
    `step` everywhere find, at a small share of the queries. (Searching only about the coarse
    local maxima is not enough: on a polyline whose chord sag is larger than the distance's fall
    over a coarse step, its ripple can move the largest value intervals away from the highest
    coarse sample.)"""
    fine, coarse = [], []
    for e in elements:
        n = max(2, int(math.ceil(e.length / step)) + 1)
        fine.append(e.sample(n))
        idx = np.arange(0, n, COARSE_STRIDE)
        coarse.append(idx if idx[-1] == n - 1 else np.append(idx, n - 1))
    d = distance_to_polyline(np.concatenate([f[c] for f, c in zip(fine, coarse)]), points, closed)
    floor = d.max() - _rise_between(elements, points, closed, COARSE_STRIDE * step)
    picked, at = [], 0
    for f, c in zip(fine, coarse):
        here = d[at : at + len(c)]
        at += len(c)
        for j in np.flatnonzero(np.maximum(here[:-1], here[1:]) >= floor):
            picked.append(f[c[j] + 1 : c[j + 1]])
    near = distance_to_polyline(np.concatenate(picked), points, closed) if picked else d[:0]
    return float(max(d.max(), near.max(initial=0.0)))


def _rise_between(elements: Sequence[Element], points: np.ndarray, closed: bool, h: float) -> float:
    """How far the distance from the path to the polyline can rise between two samples h apart
    above the higher of them: K h^2 / 8 for a distance whose second derivative along the path
    is at most K, the sum of the largest curvatures of the path (1/R of its arcs) and of the
    polyline (each vertex's turn over its segments' mean length), with twice the polyline's
    largest chord sag for its ripple. A sharp corner in the polyline makes it large, and then
    every coarse peak is searched."""
    P = np.asarray(points, float)
    if closed:  # round the seam, a repeated first point taken once
        P = P[:-1] if len(P) > 2 and np.array_equal(P[0], P[-1]) else P
        P = np.vstack([P[-1:], P, P[:1]])
    seg = np.diff(P, axis=0)
    L = np.linalg.norm(seg, axis=1)
    if len(L) < 2 or not np.all(L > 0):
        return math.inf
    a, b = seg[:-1], seg[1:]
    turn = np.abs(np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], np.einsum("ij,ij->i", a, b)))
    kappa = turn / (0.5 * (L[:-1] + L[1:]))
    k_poly = float(kappa.max(initial=0.0))
    k_path = max((1.0 / e.radius for e in elements if isinstance(e, Arc)), default=0.0)
    sag = float(np.max(np.maximum(L[:-1], L[1:]) ** 2 * kappa)) / 8.0
    return (k_poly + k_path) * h * h / 8.0 + 2.0 * sag


def distance_to_path(q: np.ndarray, elements: Sequence[Element]) -> np.ndarray:
    """Distance from points q to the nearest element of a path."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    best = np.full(len(q), np.inf)
    for e in elements:
        best = np.minimum(best, e.distance(q))
    return best


def offset_path(elements: Sequence[Element], radius: float, side: str) -> list[Element]:
    """The path of a cutter centre `radius` to the `side` ("left"/"right") of a G1 path of
    lines and arcs, as a control makes it: a convex corner between elements gets an arc about
    the corner point; at a concave one (the path turns towards the cutter) both offsets are
    trimmed to where they cross."""
    out: list[Line | Arc] = []
    sign = 1.0 if side == "left" else -1.0

    def shifted(e):
        if isinstance(e, Line):
            d = np.asarray(e.end) - np.asarray(e.start)
            n = sign * np.array([-d[1], d[0]]) / np.hypot(*d)
            return Line(tuple(np.asarray(e.start) + radius * n), tuple(np.asarray(e.end) + radius * n))
        c = np.asarray(e.center)
        # the left of a ccw arc is its centre side
        r = e.radius - sign * radius if e.ccw else e.radius + sign * radius
        s = c + (np.asarray(e.start) - c) * r / e.radius
        t = c + (np.asarray(e.end) - c) * r / e.radius
        return Arc(tuple(s), tuple(t), e.center, e.ccw)

    previous: Element | None = None
    for e in elements:
        o = shifted(e)
        # a real corner opens a gap; word rounding leaves micrometres, which are no corner
        if previous is not None and out and math.dist(out[-1].end, o.start) > 1e-3 * max(1.0, radius):
            corner = e.start
            t_in, t_out = end_tangent(previous), start_tangent(e)
            turn = t_in[0] * t_out[1] - t_in[1] * t_out[0]
            prev = out[-1]
            x = _crossing(prev, o, corner) if sign * turn > 0 else None
            if x is not None:  # concave: the offsets cross; trim both to the crossing
                out[-1] = _ending_at(prev, x)
                o = _starting_at(o, x)
            else:
                a = np.asarray(prev.end) - np.asarray(corner)
                b = np.asarray(o.start) - np.asarray(corner)
                out.append(Arc(prev.end, o.start, tuple(corner), a[0] * b[1] - a[1] * b[0] > 0))
        out.append(o)
        previous = e
    return [e for e in out if e.length > 0]


def compensated_path(entry: Point, middle: Sequence[Element], exit: Point, radius: float,
                     side: str) -> list[Element]:
    """The tool-centre path of a compensated pass as a control makes it: `middle` (lines and
    arcs) offset by `radius` to `side`, reached by a straight start-up move from the
    uncompensated `entry` point and left by a straight move to the uncompensated `exit`."""
    off = offset_path(middle, radius, side) if radius > 0 else list(middle)
    out = [Line(tuple(entry), off[0].start), *off, Line(off[-1].end, tuple(exit))]
    return [e for e in out if e.length > 0]


def _ending_at(e, x):
    return Line(e.start, tuple(x)) if isinstance(e, Line) else Arc(e.start, tuple(x), e.center, e.ccw)


def _starting_at(e, x):
    return Line(tuple(x), e.end) if isinstance(e, Line) else Arc(tuple(x), e.end, e.center, e.ccw)


def _circle_points(e):
    """(centre, radius) of an arc, or None for a line."""
    return None if isinstance(e, Line) else (np.asarray(e.center, float), e.radius)


def _crossing(a, b, near):
    """The crossing of the offset elements a (ending) and b (starting) nearest to the corner
    `near`, from the full line or circle of each; None where they do not meet."""
    ca, cb = _circle_points(a), _circle_points(b)
    pts = []
    if ca is None and cb is None:
        x = _cross_point(a, b)
        pts = [np.asarray(x)] if x is not None else []
    elif ca is None or cb is None:
        line, (c, r) = (a, cb) if ca is None else (b, ca)
        pts = line_circle_intersections(line.start, np.subtract(line.end, line.start), c, r)
    else:
        pts = circle_intersections(*ca, *cb)
    if not pts:
        return None
    best = min(pts, key=lambda q: math.dist(q, near))
    return tuple(best) if math.dist(best, near) < 10 * max(a.length, b.length, 1e-9) else None


def _cross_point(a: Line, b: Line):
    p, r = np.asarray(a.start), np.asarray(a.end) - np.asarray(a.start)
    q, s = np.asarray(b.start), np.asarray(b.end) - np.asarray(b.start)
    den = r[0] * s[1] - r[1] * s[0]
    if abs(den) < 1e-15:
        return None
    t = ((q - p)[0] * s[1] - (q - p)[1] * s[0]) / den
    return tuple(p + t * r)


def distance_to_polyline(q: np.ndarray, points: np.ndarray, closed: bool = True) -> np.ndarray:
    """Distance from points q to a densely sampled polyline (closed unless `closed` is false):
    to the two segments at the nearest vertex."""
    return distance_to_polylines(q, [points], closed)


def distance_to_polylines(q: np.ndarray, polylines: Sequence[np.ndarray], closed: bool = True,
                          within: float = math.inf) -> np.ndarray:
    """Distance from points q to the nearest of several densely sampled polylines: one k-d tree
    over all their vertices, then the two segments at the nearest vertex of its own polyline. (A
    tree per polyline costs far more: a point far from a polyline makes its nearest-vertex search
    visit much of it.) Points farther than `within` from every vertex get inf, which spares the
    search for the far ones where only near distances matter (clearances). A closed polyline may
    end with its first point again."""
    from scipy.spatial import cKDTree

    lines = [np.asarray(p, float) for p in polylines]
    if closed:  # a closed polyline may repeat its first point: one vertex, not two the tree splits
        lines = [p[:-1] if len(p) > 2 and np.array_equal(p[0], p[-1]) else p for p in lines]
    P = np.concatenate(lines)
    start = np.repeat(np.cumsum([0] + [len(p) for p in lines[:-1]]), [len(p) for p in lines])
    size = np.repeat([len(p) for p in lines], [len(p) for p in lines])
    q = np.atleast_2d(np.asarray(q, float))
    best = np.full(len(q), np.inf)
    # a point within `within` of a segment is within it plus half the segment of a vertex
    longest = max(float(np.max(np.linalg.norm(np.diff(p, axis=0), axis=1), initial=0.0)) for p in lines)
    _, k = cKDTree(P).query(q, distance_upper_bound=within + 0.5 * longest)
    hit = k < len(P)
    if not hit.all():
        best[hit] = distance_to_polylines(q[hit], lines, closed) if hit.any() else best[hit]
        return best
    first, m = start[k], size[k]
    local = k - first
    for a_i in (local - 1, local):
        if closed:
            a_i, b_i = a_i % m, (a_i + 1) % m
        else:
            a_i = np.clip(a_i, 0, m - 2)
            b_i = a_i + 1
        a, d = P[first + a_i], P[first + b_i] - P[first + a_i]
        L2 = np.einsum("ij,ij->i", d, d)
        s = np.clip(np.einsum("ij,ij->i", q - a, d) / np.where(L2 > 0, L2, 1), 0, 1)
        best = np.minimum(best, np.linalg.norm(q - (a + s[:, None] * d), axis=1))
    return best
