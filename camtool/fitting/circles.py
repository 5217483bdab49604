"""Tangents and fillets of lines and circles, for contours made of lines and arcs (book 11.2.2).

Every function returns all solutions (the "branches"); the caller picks the one its contour
needs. Points are (x, y) tuples or arrays; lengths in any one unit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class Tangent:
    """A line touching circle 1 at `a` and circle 2 at `b`."""

    a: tuple[float, float]
    b: tuple[float, float]


@dataclass(frozen=True)
class Fillet:
    """A circle of radius `radius` about `center`, touching the first element at `t1` and the
    second at `t2`."""

    center: tuple[float, float]
    radius: float
    t1: tuple[float, float]
    t2: tuple[float, float]


def _v(p: ArrayLike) -> np.ndarray:
    return np.asarray(p, dtype=float)


def common_tangents(c1: ArrayLike, r1: float, c2: ArrayLike, r2: float, internal: bool = False) -> list[Tangent]:
    """The two external (or, with `internal`, the two crossing) tangents of two circles.

    With n the unit normal of the tangent line, the signed distances of the centres to it are
    r1 and r2 (external: same side) or r1 and -r2 (internal), so n . (c2 - c1) = r2 - r1 or
    -(r1 + r2). The tangent points are c_i - r_i n (internal: c2 + r2 n). This is the book's
    construction (11.2.2, theta = arcsin((r2 - r1)/O1O2)) in vector form.
    """
    c1, c2 = _v(c1), _v(c2)
    D = c2 - c1
    d = float(np.hypot(*D))
    if d == 0:
        return []
    along = (-(r1 + r2) if internal else (r2 - r1)) / d
    if abs(along) > 1:
        return []
    u = D / d
    perp = np.array([-u[1], u[0]])
    out = []
    for s in (+1.0, -1.0):
        n = along * u + s * math.sqrt(1.0 - along**2) * perp
        a = c1 - r1 * n
        b = c2 + r2 * n if internal else c2 - r2 * n
        out.append(Tangent(tuple(a), tuple(b)))
    return out


def circle_intersections(c1: ArrayLike, d1: float, c2: ArrayLike, d2: float) -> list[np.ndarray]:
    """Where the circles (c1, d1) and (c2, d2) meet: two points, one where they touch, none."""
    c1, c2 = _v(c1), _v(c2)
    D = c2 - c1
    d = float(np.hypot(*D))
    if d == 0 or d > d1 + d2 or d < abs(d1 - d2):
        return []
    a = (d1**2 - d2**2 + d**2) / (2 * d)
    h = math.sqrt(max(d1**2 - a**2, 0.0))
    u = D / d
    p = c1 + a * u
    perp = np.array([-u[1], u[0]])
    return [p + h * perp, p - h * perp] if h > 0 else [p]


def fillet_circle_circle(c1: ArrayLike, r1: float, c2: ArrayLike, r2: float, radius: float, inside1: bool,
                         inside2: bool) -> list[Fillet]:
    """Circles of `radius` tangent to both circles: inside circle i (touching it from within,
    centre at |r_i - R| from c_i) or outside it (centre at r_i + R). Both branches.

    The book's "clockwise transition" (顺圆过渡) of example 1 is the fillet inside both circles:
    its centre is an intersection of the circles of radii |R - r1| and |R - r2| (11.2.2).
    """
    d1 = abs(r1 - radius) if inside1 else r1 + radius
    d2 = abs(r2 - radius) if inside2 else r2 + radius
    out = []
    for o in circle_intersections(c1, d1, c2, d2):
        t = []
        for c, r, inside in ((_v(c1), r1, inside1), (_v(c2), r2, inside2)):
            u = (o - c) / np.hypot(*(o - c))
            # a fillet larger than the circle holds it inside: the contact is on the far side
            t.append(tuple(c - r * u if inside and radius > r else c + r * u))
        out.append(Fillet(tuple(o), radius, t[0], t[1]))
    return out


def line_circle_intersections(p: ArrayLike, direction: ArrayLike, c: ArrayLike, r: float) -> list[np.ndarray]:
    """Where the line through p along `direction` meets the circle (c, r), in the direction's
    order: two points, one where it touches, none."""
    p, c = _v(p), _v(c)
    d = _v(direction)
    length = float(np.hypot(*d))
    if length == 0:
        return []
    u = d / length
    w = p - c
    b = float(np.dot(w, u))
    disc = b * b - (float(np.dot(w, w)) - r * r)
    if disc < 0:
        return []
    return [p + s * u for s in sorted({-b + math.sqrt(disc), -b - math.sqrt(disc)})]


def fillet_line_circle(p: ArrayLike, direction: ArrayLike, c: ArrayLike, r: float, radius: float,
                       inside: bool) -> list[Fillet]:
    """Circles of `radius` tangent to the line through p along `direction` and to the circle
    (c, r), inside or outside it; both sides of the line, all branches (11.2.2)."""
    p, c = _v(p), _v(c)
    d = _v(direction)
    u = d / np.hypot(*d)
    n = np.array([-u[1], u[0]])
    dc = abs(r - radius) if inside else r + radius
    out = []
    for side in (+1.0, -1.0):
        q = p + side * radius * n  # the centre lies on this parallel line, at dc from c
        for o in line_circle_intersections(q, u, c, dc):
            on_line = o - side * radius * n
            uc = (o - c) / np.hypot(*(o - c))
            out.append(Fillet(tuple(o), radius, tuple(on_line), tuple(c + r * uc)))
    return out
