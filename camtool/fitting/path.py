"""Tool paths made of lines and circular arcs, the elements every NC dialect can write."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Line:
    start: tuple[float, float]
    end: tuple[float, float]

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    def sample(self, n: int) -> np.ndarray:
        s = np.linspace(0.0, 1.0, n)[:, None]
        return (1 - s) * np.asarray(self.start) + s * np.asarray(self.end)

    def distance(self, q) -> np.ndarray:
        """Distance from points q to the segment."""
        a, b = np.asarray(self.start), np.asarray(self.end)
        d = b - a
        L2 = float(d @ d)
        t = np.clip(((q - a) @ d) / L2, 0.0, 1.0) if L2 > 0 else np.zeros(len(q))
        return np.linalg.norm(q - (a + t[:, None] * d), axis=1)


@dataclass(frozen=True)
class Arc:
    """A circular arc from `start` to `end` about `center`, counter-clockwise if `ccw`."""

    start: tuple[float, float]
    end: tuple[float, float]
    center: tuple[float, float]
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

    def distance(self, q) -> np.ndarray:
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


def reversed_element(e):
    """The same element run the other way."""
    return Line(e.end, e.start) if isinstance(e, Line) else Arc(e.end, e.start, e.center, not e.ccw)


def start_tangent(e) -> np.ndarray:
    """Unit direction of travel at the start of a line or arc."""
    if isinstance(e, Line):
        d = np.asarray(e.end) - np.asarray(e.start)
        return d / np.hypot(*d)
    r = np.asarray(e.start) - np.asarray(e.center)
    t = np.array([-r[1], r[0]]) if e.ccw else np.array([r[1], -r[0]])
    return t / np.hypot(*t)


def end_tangent(e) -> np.ndarray:
    """Unit direction of travel at the end of a line or arc."""
    return -start_tangent(reversed_element(e))


def turn_angles_deg(points) -> np.ndarray:
    """Turning angle [deg] of a closed polyline at each vertex."""
    P = np.asarray(points, float)
    d_in = P - np.roll(P, 1, axis=0)
    d_out = np.roll(P, -1, axis=0) - P
    cross = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
    return np.degrees(np.abs(np.arctan2(cross, np.sum(d_in * d_out, axis=1))))


def path_length(elements) -> float:
    return float(sum(e.length for e in elements))


def sample_path(elements, step: float) -> np.ndarray:
    """Points along a path no more than `step` apart."""
    pts = []
    for e in elements:
        n = max(2, int(math.ceil(e.length / step)) + 1)
        pts.append(e.sample(n)[:-1])
    pts.append(np.asarray([elements[-1].end]))
    return np.concatenate(pts)


def distance_to_path(q, elements) -> np.ndarray:
    """Distance from points q to the nearest element of a path."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    best = np.full(len(q), np.inf)
    for e in elements:
        best = np.minimum(best, e.distance(q))
    return best


def offset_path(elements, radius: float, side: str):
    """The path of a cutter centre `radius` to the `side` ("left"/"right") of a G1 path of
    lines and arcs; a convex corner between elements gets an arc about the corner point."""
    out = []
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

    for e in elements:
        o = shifted(e)
        # a real corner opens a gap; word rounding leaves micrometres, which are no corner
        if out and math.dist(out[-1].end, o.start) > 1e-3 * max(1.0, radius):
            corner = e.start
            a = np.asarray(out[-1].end) - np.asarray(corner)
            b = np.asarray(o.start) - np.asarray(corner)
            turn = a[0] * b[1] - a[1] * b[0]
            prev = out[-1]
            if isinstance(prev, Line) and isinstance(o, Line) and _concave(prev, o, sign):
                # the offsets cross: trim both to the crossing
                x = _cross_point(prev, o)
                if x is not None:
                    out[-1] = Line(prev.start, x)
                    o = Line(x, o.end)
                    out.append(o)
                    continue
            out.append(Arc(prev.end, o.start, tuple(corner), turn > 0))
        out.append(o)
    return out


def compensated_path(entry, middle, exit, radius: float, side: str):
    """The tool-centre path of a compensated pass as a control makes it: `middle` (lines and
    arcs) offset by `radius` to `side`, reached by a straight start-up move from the
    uncompensated `entry` point and left by a straight move to the uncompensated `exit`."""
    off = offset_path(middle, radius, side) if radius > 0 else list(middle)
    out = [Line(tuple(entry), off[0].start), *off, Line(off[-1].end, tuple(exit))]
    return [e for e in out if e.length > 0]


def _concave(a: Line, b: Line, sign: float) -> bool:
    """Whether the turn from a into b bends towards the offset side."""
    u = np.asarray(a.end) - np.asarray(a.start)
    v = np.asarray(b.end) - np.asarray(b.start)
    return sign * (u[0] * v[1] - u[1] * v[0]) > 0


def _cross_point(a: Line, b: Line):
    p, r = np.asarray(a.start), np.asarray(a.end) - np.asarray(a.start)
    q, s = np.asarray(b.start), np.asarray(b.end) - np.asarray(b.start)
    den = r[0] * s[1] - r[1] * s[0]
    if abs(den) < 1e-15:
        return None
    t = ((q - p)[0] * s[1] - (q - p)[1] * s[0]) / den
    return tuple(p + t * r)


def distance_to_polyline(q, points, closed: bool = True) -> np.ndarray:
    """Distance from points q to a densely sampled polyline (closed unless `closed` is false):
    to the two segments at the nearest vertex."""
    from scipy.spatial import cKDTree

    P = np.asarray(points, float)
    q = np.atleast_2d(np.asarray(q, float))
    m = len(P)
    _, idx = cKDTree(P).query(q)
    best = np.full(len(q), np.inf)
    for a_i in (idx - 1, idx):
        if closed:
            a_i, b_i = a_i % m, (a_i + 1) % m
        else:
            a_i = np.clip(a_i, 0, m - 2)
            b_i = a_i + 1
        a, d = P[a_i], P[b_i] - P[a_i]
        L2 = np.einsum("ij,ij->i", d, d)
        s = np.clip(np.einsum("ij,ij->i", q - a, d) / np.where(L2 > 0, L2, 1), 0, 1)
        best = np.minimum(best, np.linalg.norm(q - (a + s[:, None] * d), axis=1))
    return best
