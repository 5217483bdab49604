"""A plate cam's contour as the NC job takes it (book 11.2): a closed curve in mm, sampled
densely, counter-clockwise with the body on its left, with its corners and, when it is made of
lines and arcs, those exactly (`Contour`); made from lines and arcs, from a plate of a parallel
cam or from points; its curvature, its concave radii, and its offsets by the cutter's radius."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..errors import BadInput
from ..geometry.plane import closed_curvature, is_ccw, spikes, turn_angles_deg
from ..spec.model import ArcTo, LineTo
from .biarc import tangents_of
from .path import Arc, Element, Line, end_tangent, halves, reversed_element, start_tangent

if TYPE_CHECKING:
    from ..geometry.design import ParallelDesign

@dataclass
class Contour:
    """A closed curve: points (counter-clockwise, body on the left, last point not repeated),
    unit tangents, and the indices of corners (tangent breaks)."""

    points: np.ndarray
    tangents: np.ndarray
    corners: list[int] = field(default_factory=list)
    exact: list | None = None  # the contour as lines and arcs, when it is made of them

    @staticmethod
    def from_points(pts: ArrayLike, corner_deg: float = 20.0, corners: Iterable[int] | None = None) -> Contour:
        """A contour from points. Corners are given, or found where the polyline turns by more
        than `corner_deg` and by more than three times as much as at both neighbours."""
        P = np.asarray(pts, float)
        n0 = len(P)
        if np.allclose(P[0], P[-1]):
            P = P[:-1]
        flip = not is_ccw(P)
        if flip:
            P = P[::-1]
        if corners is None:
            turn = turn_angles_deg(P)
            corners = list(np.nonzero((turn > corner_deg) | spikes(turn))[0])
        elif flip:
            m = len(P)
            corners = sorted((m - 1 - int(c)) % m for c in corners if c < n0)
        return Contour(P, tangents_of(P, closed=True), [int(c) for c in corners])

    def lead_start(self, clear: float = 0.0) -> int:
        """The index at which to start the contour: its rightmost point, for open space for the
        lead-in, among the points at least `clear` (mm along the contour) from every corner (a
        lead onto a corner has no room beside it); the rightmost of all when no point is that far
        from the corners."""
        P = self.points
        x = P[:, 0]
        if not self.corners or clear <= 0:
            return int(np.argmax(x))
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(np.vstack([P, P[:1]]), axis=0), axis=1))])
        total, s = s[-1], s[:-1]
        gap = np.abs(s[:, None] - s[self.corners][None, :])
        away = np.min(np.minimum(gap, total - gap), axis=1) >= min(clear, total / (4 * len(self.corners)))
        return int(np.argmax(np.where(away, x, -np.inf))) if np.any(away) else int(np.argmax(x))

    def starting_at(self, k: int) -> Contour:
        """The same curve, its points numbered from point k."""
        n = len(self.points)
        return Contour(np.roll(self.points, -k, axis=0), np.roll(self.tangents, -k, axis=0),
                       sorted((i - k) % n for i in self.corners), self.exact)


#: Points per element with which a contour of lines and arcs is sampled to find its orientation
#: (the sense of an arc's bulge is decided by them; the area's sign follows).
ORIENTATION_SAMPLES = 9

#: Spacing [mm] of the points of a contour of lines and arcs (its corners and curvature are read
#: from them; the fit runs on the exact elements).
ELEMENT_SAMPLE_MM = 0.01


def contour_from_elements(start: Sequence[float], elements: Sequence[LineTo | ArcTo]) -> Contour:
    """A contour of lines and arcs from the spec (start point, then `to` / `center` + `dir`)."""
    exact: list[Line | Arc] = []
    p = tuple(map(float, start))
    for e in elements:
        q = tuple(map(float, e.to))
        if isinstance(e, ArcTo):
            r0, r1 = math.dist(p, e.center), math.dist(q, e.center)
            if abs(r0 - r1) > 1e-4 + 1e-7 * r0:
                raise BadInput(f"machining.contour.elements: arc to {q} is not centred on {tuple(e.center)} "
                               f"(radii {r0:.4f} and {r1:.4f})")
            exact.append(Arc(p, q, tuple(map(float, e.center)), e.dir == "ccw"))
        else:
            exact.append(Line(p, q))
        p = q
    if math.dist(p, tuple(start)) > 1e-6:
        raise BadInput("machining.contour.elements: the contour does not close on its start point")
    # the orientation needs only a few points per element; the contour, its points every 0.01 mm
    if not is_ccw(np.concatenate([e.sample(ORIENTATION_SAMPLES)[:-1] for e in exact])):
        exact = [reversed_element(e) for e in reversed(exact)]
    exact = _seam_on_smooth(exact)
    pts = np.concatenate([e.sample(max(8, int(e.length / ELEMENT_SAMPLE_MM)))[:-1] for e in exact])
    c = Contour.from_points(pts)
    c.exact = exact
    return c


def _seam_on_smooth(exact: list) -> list:
    """The closed run of lines and arcs started where it is smooth: where it closes on a corner,
    at the middle of its longest element instead. The leads go at the start, and a lead onto a
    corner has no room beside it and leaves the corner's offset arc out of the path."""
    if float(start_tangent(exact[0]) @ end_tangent(exact[-1])) > math.cos(math.radians(1.0)):
        return exact
    k = max(range(len(exact)), key=lambda i: exact[i].length)
    first, second = halves(exact[k])
    return [second, *exact[k + 1:], *exact[:k], first]


#: Chord of the true profile sampled from a synthesised cam: a share of the NC tolerance, and no
#: finer than TRUE_CHORD_MM (the arc spline needs the dense truth: at 1 % of 0.01 mm it uses 21
#: arcs on plate 1 of specs/parallel-4stop.yaml where 1e-5 mm chords let it find 18).
TRUE_CHORD_SHARE = 0.001

TRUE_CHORD_MM = 1e-5


def plate_contour(design: ParallelDesign, number: int, tolerance_mm: float) -> Contour:
    """Plate `number` of a designed parallel cam as drawn, in mm: the true profile sampled far
    denser than a fit to `tolerance_mm` (chords of TRUE_CHORD_SHARE of it, TRUE_CHORD_MM at the
    finest), with its corners where two rollers' paths meet."""
    from ..geometry.parallel import contour_points

    chord_mm = max(TRUE_CHORD_MM, TRUE_CHORD_SHARE * tolerance_mm)
    pts, piece = contour_points(design.geometry, design.plates[number - 1], chord_mm / 1000.0)
    return Contour.from_points(design.drawn(pts), corners=piece_corners(pts, piece))


def piece_corners(pts: np.ndarray, piece: np.ndarray, min_turn_deg: float = 0.5) -> list[int]:
    """Junctions of the contour's pieces where the direction jumps (the tips where two rollers'
    paths meet); tangent junctions (onto the dwell arcs) are not corners."""
    turn = turn_angles_deg(pts)
    return [int(i) for i in np.nonzero(piece != np.roll(piece, 1))[0] if turn[i] > min_turn_deg]


def curvature(c: Contour) -> np.ndarray:
    """Signed curvature [1/mm] at each point of a contour (positive where it turns left, towards
    the body of a ccw contour), from the circle through each point and its neighbours."""
    return closed_curvature(c.points)


def concave_radii(c: Contour, tool: str = "out") -> tuple[float, int]:
    """Smallest radius of the parts of the contour that bend round a cutter on its `tool` side
    ("out": the right of the ccw contour, a disc cam; "in": its left, a pocket; "both"), and where."""
    kappa = curvature(c)
    concave = {"out": kappa < 0, "in": kappa > 0, "both": kappa != 0}[tool]
    concave[c.corners] = False
    if not np.any(concave):
        return math.inf, -1
    i = int(np.argmax(np.where(concave, np.abs(kappa), 0)))
    return 1.0 / abs(kappa[i]), i


def reversed_contour(c: Contour) -> Contour:
    """The same points run clockwise (not normalised): its right is the ccw contour's left."""
    n = len(c.points)
    idx = (n - 1 - np.arange(n)) % n
    return Contour(c.points[idx], -c.tangents[idx], sorted(int((n - 1 - i) % n) for i in c.corners))


def offset_contour(c: Contour, radius: float, tool: str = "out") -> Contour:
    """The tool-centre curve of a cutter of `radius` running outside the contour ("out") or
    inside it ("in"); convex corners (seen from the cutter) get an arc of the cutter radius about
    the corner."""
    src = c if tool == "out" else reversed_contour(c)
    P, T = src.points, src.tangents
    normal_out = np.stack([T[:, 1], -T[:, 0]], -1)  # right of the direction of travel
    pts = []
    n = len(P)
    corners = set(src.corners)
    for i in range(n):
        if i in corners:
            tin = P[i] - P[i - 1]
            tout = P[(i + 1) % n] - P[i]
            nin = np.array([tin[1], -tin[0]]) / np.hypot(*tin)
            nout = np.array([tout[1], -tout[0]]) / np.hypot(*tout)
            a0, a1 = math.atan2(nin[1], nin[0]), math.atan2(nout[1], nout[0])
            sweep = (a1 - a0) % (2 * math.pi)
            if sweep > math.pi:  # a concave corner: no arc
                pts.append(P[i] + radius * nin)
                continue
            for a in np.linspace(a0, a0 + sweep, max(3, int(sweep * radius / 0.01))):
                pts.append(P[i] + radius * np.array([math.cos(a), math.sin(a)]))
        else:
            pts.append(P[i] + radius * normal_out[i])
    return Contour.from_points(_without_loops(np.array(pts)))


def _without_loops(pts: np.ndarray) -> np.ndarray:
    """A closed offset polyline with the loops cut off that it makes where the contour bends
    round the cutter more tightly than its radius (at a corner, or a tight concave stretch): the
    boundary of the largest face of the noded polyline (shapely, exact noding)."""
    import shapely

    ring = shapely.LinearRing(pts)
    if ring.is_simple:
        return pts
    faces = list(shapely.polygonize([shapely.unary_union(ring)]).geoms)
    if not faces:
        return pts
    main = max(faces, key=lambda f: f.area)
    return np.asarray(main.exterior.coords)[:-1]


def offset_exact(exact: Sequence[Element], distance: float) -> list[Element] | None:
    """A ccw contour of lines and arcs offset by `distance` to its right (outwards; negative:
    inwards), or None where an arc would vanish or the joints are not tangent."""
    out: list[Line | Arc] = []
    for e in exact:
        if isinstance(e, Line):
            d = np.asarray(e.end) - np.asarray(e.start)
            n = np.array([d[1], -d[0]]) / np.hypot(*d)
            out.append(Line(tuple(np.asarray(e.start) + distance * n), tuple(np.asarray(e.end) + distance * n)))
        else:
            c = np.asarray(e.center)
            r = e.radius + (distance if e.ccw else -distance)
            if r <= 0:
                return None
            s = c + (np.asarray(e.start) - c) * r / e.radius
            t = c + (np.asarray(e.end) - c) * r / e.radius
            out.append(Arc(tuple(s), tuple(t), e.center, e.ccw))
    for a, b in zip(out, out[1:] + out[:1]):
        if math.dist(a.end, b.start) > 1e-6:
            return None  # not tangent-continuous: fall back to the sampled offset
    return out


def offset_both(c: Contour, distance: float, tool: str) -> Contour:
    """`offset_contour`, carrying the exact lines and arcs along where the contour has them."""
    out = offset_contour(c, distance, tool) if distance > 0 else Contour(c.points, c.tangents, list(c.corners))
    if c.exact is not None:
        out.exact = offset_exact(c.exact, distance if tool == "out" else -distance)
    return out
