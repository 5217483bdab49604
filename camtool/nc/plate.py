"""Milling programs for plate cams (book 11.2): contour, fitting, lead-in/out, depth passes,
cutter compensation or tool-centre path, and the gouge check.

The contour is a closed curve in mm, sampled densely (`Contour`). With compensation (G41/G42)
the program traces the fitted contour and the control offsets the tool; without it, the
contour is first offset by the cutter radius and the tool-centre path is fitted.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .blocks import ArcMove, CallSub, Comment, CompOff, CompOn, Coolant, Feed, Program, Rapid, Spindle
from .. import progress
from ..search import last_true
from ..errors import BadInput, CheckFailed, checked
from ..fitting.arcspline import fit_arc_spline
from ..fitting.biarc import fit_biarcs, tangents_of
from ..fitting.path import (
    Arc, Element, Line, Point, compensated_path, distance_to_polylines, end_tangent, halves, reversed_element,
    start_tangent,
)
from ..geometry.plane import closed_curvature, is_ccw, spikes, turn_angles_deg
from ..spec.model import ArcTo, LineTo

if TYPE_CHECKING:
    from ..geometry.design import ParallelDesign
    from ..spec.model import PlateMachining

CLEARANCE_Z_MM = 5.0
#: Longest contour, in tolerances, that a job fits: the fit and its verification grow with the
#: contour's length over the tolerance (plate 1 of specs/parallel-4stop.yaml, 450 mm: 3 s at
#: 0.01 mm, 11 s at 0.001 mm; a 8400 mm contour at 0.006 mm, 1.4e6 tolerances, 49 s and 1 GB), so
#: this keeps a job well inside a minute.
MAX_LENGTH_PER_TOLERANCE = 1.0e6
#: Chord of the true profile sampled from a synthesised cam: a share of the NC tolerance, and no
#: finer than TRUE_CHORD_MM (the arc spline needs the dense truth: at 1 % of 0.01 mm it uses 21
#: arcs on plate 1 of specs/parallel-4stop.yaml where 1e-5 mm chords let it find 18).
TRUE_CHORD_SHARE = 0.001
TRUE_CHORD_MM = 1e-5
#: Share of the tolerance the fit may use; the rest covers word rounding and the control's offset.
FIT_SHARE = 0.85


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


@dataclass
class Wall:
    """One closed wall of the part and how one pass cuts it.

    The programmed path (`elements`, in the order of travel, starting and ending at `start`) is
    the contour itself under cutter compensation, or the tool-centre curve without it. The leads
    run from `entry` (where the tool plunges, compensation off) onto `start`, and from `start`
    to `exit`; compensation comes on with the first lead-in element and goes off with the last
    lead-out element, both straight."""

    name: str
    elements: list
    lead_in: list
    lead_out: list
    side: str | None  # "left" (G41), "right" (G42), or None: the path is the tool centre
    register: int | None  # the offset register (D) of the pass
    offset_mm: float  # what the control offsets the path by (the register's value)
    tool_centre_true: np.ndarray  # the true tool-centre curve (closed, ccw)
    wall_true: np.ndarray  # the true wall it cuts (closed, ccw)
    path_true: np.ndarray  # the true curve the programmed path follows (closed, ccw)

    @property
    def start(self) -> Point:
        return self.elements[0].start

    @property
    def entry(self) -> Point:
        return self.lead_in[0].start

    @property
    def exit(self) -> Point:
        return self.lead_out[-1].end


@dataclass
class PlateJob:
    program: Program
    walls: list[Wall]
    cut: str
    cutter_radius: float
    depths: list[float]
    feed_mm_min: float
    registers: dict  # offset register -> value [mm] to set on the control
    material: "Material"  # where the part's material is, for the gouge check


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


def _start_index(c: Contour, clear: float = 0.0) -> int:
    """Start the contour at its rightmost point, for open space for the lead-in, among the points
    at least `clear` (mm along the contour) from every corner (a lead onto a corner has no room
    beside it); the rightmost of all when no point is that far from the corners."""
    P = c.points
    x = P[:, 0]
    if not c.corners or clear <= 0:
        return int(np.argmax(x))
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(np.vstack([P, P[:1]]), axis=0), axis=1))])
    total, s = s[-1], s[:-1]
    gap = np.abs(s[:, None] - s[c.corners][None, :])
    away = np.min(np.minimum(gap, total - gap), axis=1) >= min(clear, total / (4 * len(c.corners)))
    return int(np.argmax(np.where(away, x, -np.inf))) if np.any(away) else int(np.argmax(x))


def _rotate(c: Contour, k: int) -> Contour:
    n = len(c.points)
    P = np.roll(c.points, -k, axis=0)
    T = np.roll(c.tangents, -k, axis=0)
    return Contour(P, T, sorted((i - k) % n for i in c.corners), c.exact)


def refuse_tight_concave_arcs(elements: Iterable[Element], offset: float, fit: str, side: str = "right") -> None:
    """The fitted path must stay millable under cutter compensation: no arc that bends round the
    cutter (on `side` of the path as it runs) with a radius as small as the offset."""
    for e in elements:
        if isinstance(e, Arc) and e.ccw == (side == "left") and e.radius <= offset:
            raise CheckFailed(
                f"the {fit} fit made a concave arc of radius {e.radius:.3f} mm at "
                f"({e.start[0]:.3f}, {e.start[1]:.3f}), "
                f"tighter than the offset {offset:g} mm; use fit: biarc (it keeps the curve's own tangents) "
                f"or compensation: none"
            )


#: Lead sizes tried, largest first: the lead arc's radius is the offset plus LEAD_RADIUS_MM
#: times the factor, and the entry line the offset plus (offset + LEAD_RADIUS_MM) times it.
LEAD_SCALES = (1.0, 0.5, 0.25, 0.1)
#: Radius of a lead arc beyond the cutter offset, at scale 1 [mm].
LEAD_RADIUS_MM = 2.0
#: Least length of a lead beyond the cutter (a groove's straight lead, a tool-centre lead arc) [mm].
LEAD_CLEARANCE_MM = 0.1


def _walls_to_cut(contour: Contour, m, R: float):
    """(name, wall, tool side of the ccw reference contour, offset of the tool centre from the
    reference) of each wall of the cut, and the gouge check of the reference contour."""
    if m.cut == "groove":
        half = m.groove_width_mm / 2.0
        tight, at = concave_radii(contour, "both")
        if checked(tight, "the centre line's smallest radius", allow_inf=True) <= half:
            x, y = contour.points[at]
            raise BadInput(
                f"machining.groove_width_mm: the groove's centre line turns with a radius of {tight:.3f} mm at "
                f"({x:.3f}, {y:.3f}), less than half the width {half:g} mm, so a wall would cross itself; "
                f"use a groove narrower than {2 * tight:.3f} mm"
            )
        a = half - R
        if a < -1e-9:
            raise BadInput(
                f"machining.cutter_diameter_mm: {m.cutter_diameter_mm:g} mm is wider than the groove "
                f"({m.groove_width_mm:g} mm); use a cutter of at most the groove width"
            )
        if a <= 1e-9:  # the cutter is the groove's width: one pass along the centre line
            return [("groove", contour, "in", 0.0)]
        return [("inner wall", offset_both(contour, half, "in"), "in", a),
                ("outer wall", offset_both(contour, half, "out"), "out", a)]
    tool = "out" if m.cut == "outside" else "in"
    concave, at = concave_radii(contour, tool)
    if checked(concave, "the contour's smallest concave radius", allow_inf=True) < R:
        x, y = contour.points[at]
        raise CheckFailed(
            f"gouge: the contour bends round the cutter with a radius of {concave:.3f} mm at ({x:.3f}, {y:.3f}), "
            f"below the cutter radius {R:g} mm; use a cutter of diameter < {2 * concave:.3f} mm"
        )
    return [("contour", contour, tool, R)]


@dataclass
class Material:
    """Where the part's material is [mm]: inside or outside closed walls (polylines), as shapely
    geometry for the inside test, and the walls themselves for the distance."""

    region: object
    walls: list

    def clearance(self, points: ArrayLike, within: float = math.inf) -> float:
        """Smallest distance [mm] from tool-centre points to the material (0 inside it); inf
        where every point is farther than `within` (a clearance of interest is below it)."""
        import shapely

        P = np.asarray(points, float)
        if not self.walls or len(P) == 0:
            return math.inf
        if shapely.contains_xy(self.region, P[:, 0], P[:, 1]).any():
            return 0.0
        return float(distance_to_polylines(P, self.walls, within=within).min())


def _require_simple(points, what: str, fix: str) -> None:
    """BadInput unless the closed polyline `points` is simple (crosses and touches itself nowhere)."""
    import shapely

    ring = shapely.LinearRing(np.asarray(points, float))
    if not ring.is_simple:
        reason = shapely.is_valid_reason(shapely.Polygon(ring))
        xy = reason.split("[", 1)[1].rstrip("]").split() if "[" in reason else []
        where = f" near ({float(xy[0]):.3f}, {float(xy[1]):.3f})" if len(xy) >= 2 else ""
        raise BadInput(f"{what} crosses itself{where}; {fix}")


def _material(cut: str, walls) -> Material:
    """The part's material: the body of a disc cam, everything about a pocket, or everything but
    the groove; a groove cut in one pass is the cutter's own sweep and is not checked."""
    import shapely

    polys = {name: shapely.Polygon(w) for name, w in walls}
    if cut == "outside":
        region = polys["contour"]
    elif "groove" in polys:
        return Material(shapely.Polygon(), [])
    else:
        P = np.concatenate([w for _, w in walls])
        span = float(np.ptp(P, axis=0).max()) + 100.0
        box = shapely.box(*(P.min(axis=0) - span), *(P.max(axis=0) + span))
        hole = polys["contour"] if cut == "inside" else polys["outer wall"].difference(polys["inner wall"])
        region = box.difference(hole)
    shapely.prepare(region)
    return Material(region, [w for _, w in walls])


def _leads(elements, side: str | None, offset: float, tool_dir: str, arcs: bool, scale: float, groove: bool):
    """Lead-in and lead-out of a closed path that starts at its first element: for a disc cam or
    a pocket, a straight entry along the normal on the cutter's side and a tangent quarter arc
    onto the contour (arcs=False: straight); in a groove, straight lines along the tangent."""
    p0 = np.asarray(elements[0].start)
    t0, t1 = start_tangent(elements[0]), end_tangent(elements[-1])
    left = tool_dir == "left"
    if groove:
        L = offset + LEAD_RADIUS_MM * scale + LEAD_CLEARANCE_MM
        q_in, q_out = p0 - L * t0, p0 + L * t1
        return [Line(tuple(q_in), tuple(p0))], [Line(tuple(p0), tuple(q_out))]
    r_lead = offset + LEAD_RADIUS_MM * scale if side else LEAD_RADIUS_MM * scale + LEAD_CLEARANCE_MM
    lead = offset + (offset + LEAD_RADIUS_MM) * scale if side else (offset + LEAD_RADIUS_MM) * scale
    n_in = np.array([-t0[1], t0[0]]) if left else np.array([t0[1], -t0[0]])
    n_out = np.array([-t1[1], t1[0]]) if left else np.array([t1[1], -t1[0]])
    centre = p0 + r_lead * n_in
    q_in = centre - r_lead * t0
    centre_out = p0 + r_lead * n_out
    q_out = centre_out + r_lead * t1
    middle_in: list[Line | Arc]
    middle_out: list[Line | Arc]
    if arcs:
        middle_in = [Arc(tuple(q_in), tuple(p0), tuple(centre), left)]
        middle_out = [Arc(tuple(p0), tuple(q_out), tuple(centre_out), left)]
    else:
        middle_in, middle_out = [Line(tuple(q_in), tuple(p0))], [Line(tuple(p0), tuple(q_out))]
    return ([Line(tuple(q_in + lead * n_in), tuple(q_in)), *middle_in],
            [*middle_out, Line(tuple(q_out), tuple(q_out + lead * n_out))])


def _room(w_elements, lead_in, lead_out, side, offset, R, material, tolerance) -> bool:
    """Whether the tool centre of a whole pass, leads included, keeps the cutter radius (less the
    tolerance) from the material."""
    middle = [*lead_in[1:], *w_elements, *lead_out[:-1]]
    if side:
        tool = compensated_path(lead_in[0].start, middle, lead_out[-1].end, offset, side)
    else:
        tool = [*lead_in, *w_elements, *lead_out]
    return material.clearance(np.concatenate([e.sample(16) for e in tool]), within=2.0 * R) >= R - tolerance


@dataclass
class PlatePlan:
    """What a plate job will do, settled before any fitting: every input rule (exit 2) and the
    gouge check of the contour (exit 3) have passed once this exists."""

    contour: Contour  # the reference contour, started where the leads go
    targets: list  # (name, wall, tool side of the reference, offset of the tool centre)
    depths: list[float]
    fit_tolerance: float
    material: "Material"
    clockwise: bool  # the direction of travel about the ccw reference

    def directed(self, elements: Sequence[Element]) -> list[Element]:
        """A ccw path turned into the direction of travel."""
        return [reversed_element(e) for e in reversed(elements)] if self.clockwise else list(elements)

    def side_of(self, tool: str) -> str:
        """The cutter's side of the path as it runs ("left"/"right") for a tool side of the ccw
        reference ("in" is its left)."""
        left = (tool == "in") != self.clockwise
        return "left" if left else "right"


def plan_plate_job(contour: Contour, m: PlateMachining, resolution: float = 1e-4) -> PlatePlan:
    """Check the machining section `m` against `contour` (mm) and settle the walls, the depths,
    the fit's share of the tolerance and the direction of travel. `resolution` is the dialect's
    least increment, which the rounding of the words takes from the tolerance."""
    R = m.cutter_diameter_mm / 2.0
    depth = m.depth_mm if m.depth_mm is not None else 1.0
    passes = m.depth_passes_mm or [depth]
    if m.depth_mm is not None and abs(sum(passes) - m.depth_mm) > 1e-9:
        raise BadInput(f"machining.depth_passes_mm: the passes add up to {sum(passes):g}, not depth_mm {m.depth_mm:g}")
    depths = list(-np.cumsum(passes))
    # keep a margin for the rounding of the words (half a diagonal increment) and the control's offset
    fit_tol = min(m.tolerance_mm * FIT_SHARE, m.tolerance_mm - 0.75 * resolution)
    if fit_tol <= 0.1 * m.tolerance_mm:
        raise BadInput(
            f"machining.tolerance_mm: {m.tolerance_mm:g} mm leaves no room for the fit at words of {resolution:g} mm; "
            f"allow at least {2 * resolution:g} mm"
        )
    length = float(np.sum(np.linalg.norm(np.diff(np.vstack([contour.points, contour.points[:1]]), axis=0), axis=1)))
    if length / m.tolerance_mm > MAX_LENGTH_PER_TOLERANCE:
        raise BadInput(
            f"machining.tolerance_mm: the contour is {length:.0f} mm long, {length / m.tolerance_mm:.3g} tolerances; "
            f"camtool fits at most {MAX_LENGTH_PER_TOLERANCE:.3g} (about a minute of work): allow at least "
            f"{length / MAX_LENGTH_PER_TOLERANCE:.2g} mm"
        )
    if m.cut == "groove" and m.compensation != "none" and m.program_number + 1 > 9999:
        raise BadInput("machining.program_number: a groove's contour goes into subprogram number + 1; "
                       "use a number below 9999")
    if contour.exact is None:
        contour = _rotate(contour, _start_index(contour, 2.0 * R))
    _require_simple(contour.points, "machining.contour: the contour",
                    "make a closed contour that does not cross itself")
    targets = _walls_to_cut(contour, m, R)
    for name, wall, _, _ in targets:
        if name != "contour":
            _require_simple(wall.points, f"machining.groove_width_mm: the groove's {name}", "use a narrower groove")
    material = _material(m.cut, [(n, w.points) for n, w, _, _ in targets])
    # the direction of travel about the ccw reference: climb milling with M03 keeps the material
    # on the cutter's right (outside: clockwise; a pocket: counter-clockwise; a groove's inner wall:
    # clockwise)
    climb = m.compensation != "g42"
    clockwise = climb if m.cut in ("outside", "groove") else not climb
    return PlatePlan(contour, targets, depths, fit_tol, material, clockwise)


def _wall(plan: "PlatePlan", m, target, register: int | None, shared, arcs: bool) -> Wall:
    """One wall's pass: its programmed path (the shared one under compensation, with offset
    register `register`, else its own fitted tool-centre curve), its side, and leads that fit
    beside the material."""
    wall_name, wall, tool, off = target
    contour, R = plan.contour, m.cutter_diameter_mm / 2.0
    tool_true = offset_both(contour, off, tool) if off > 0 else contour
    if shared is not None:
        elements, side = shared, plan.side_of(tool)
        refuse_tight_concave_arcs(elements, off, m.fit, side)
    else:
        target_curve = tool_true
        if tool_true.exact is None:
            target_curve = _rotate(tool_true, _start_index(tool_true, 2.0 * R))
        elements, side, register = plan.directed(fit_contour(target_curve, m.fit, plan.fit_tolerance)), None, None
    for scale in LEAD_SCALES:
        lead_in, lead_out = _leads(elements, side, off if side else 0.0, side or plan.side_of(tool), arcs, scale,
                                   m.cut == "groove")
        if _room(elements, lead_in, lead_out, side, off, R, plan.material, m.tolerance_mm):
            break
    else:
        raise CheckFailed(
            f"no room for the lead-in of the {wall_name}: even the smallest lead would cut into the material "
            f"near ({elements[0].start[0]:.3f}, {elements[0].start[1]:.3f}); use a smaller cutter"
        )
    return Wall(wall_name, elements, lead_in, lead_out, side, register, off if side else 0.0,
                tool_true.points, wall.points, contour.points if side else tool_true.points)


def build_plate_job(name: str, contour: Contour, m: PlateMachining, arcs: bool = True,
                    resolution: float = 1e-4) -> PlateJob:
    """The program for milling `contour` (mm) with the machining section `m` (`plan_plate_job`);
    `arcs=False` (a control that moves in straight increments only) takes straight leads.

    `m.cut` says which side the material is on: `outside` (a disc cam, the cutter outside the
    contour), `inside` (a pocket wall, the cutter inside) or `groove` (the contour is the centre
    line of a groove of `m.groove_width_mm`; both walls are cut, as in Table 11-3).
    `m.compensation` chooses climb (g41) or conventional (g42) milling, with M03: outside that
    runs clockwise, inside counter-clockwise; a groove runs clockwise for g41, which climbs its
    inner wall (and so mills the outer wall conventionally), as 11.2 example 1 does. Without
    compensation (`none`) the tool-centre curves are programmed, climbing.
    """
    plan = plan_plate_job(contour, m, resolution)
    contour, targets, depths = plan.contour, plan.targets, plan.depths
    shared = None
    walls, registers = [], {}
    with progress.task(f"fitting the {m.fit.replace('_', ' ')}", total=len(targets)) as bar:
        if m.compensation != "none" and any(off > 0 for *_, off in targets):
            shared = plan.directed(fit_contour(contour, m.fit, plan.fit_tolerance))  # one programmed path for every wall
        for k, target in enumerate(targets):
            bar.advance(0, f"fitting the {target[0]}" if shared is None else "leads")
            walls.append(_wall(plan, m, target, k + 1, shared, arcs))
            if walls[-1].register is not None:
                registers[walls[-1].register] = walls[-1].offset_mm
            bar.advance()
    R = m.cutter_diameter_mm / 2.0

    prog = Program(m.program_number, name)
    sub = None
    if shared is not None and len(walls) > 1:
        sub = Program(m.program_number + 1, "contour", blocks=[_block(e) for e in shared])
        prog.subprograms.append(sub)
    b = prog.blocks
    b.append(Comment(f"camtool {m.cut} cut, cutter D{m.cutter_diameter_mm:g}, tolerance {m.tolerance_mm:g} mm"))
    for r, v in registers.items():
        b.append(Comment(f"set offset D{r} = {v:.4f} mm for the {walls[r - 1].name}"))
    b.append(Spindle(m.spindle_rpm))
    b.append(Coolant(True))
    first = walls[0]
    takeup = _takeup(m, np.subtract(first.lead_in[0].end, first.entry))
    b.append(Rapid(z=CLEARANCE_Z_MM))
    b.extend(_approach(first.entry, takeup, m.feed_mm_min))
    for z in depths:
        b.append(Feed(z=float(z), feed=m.feed_mm_min / 2))
        for k, w in enumerate(walls):
            if k:
                b.append(Feed(float(w.entry[0]), float(w.entry[1]), feed=m.feed_mm_min))
            if w.side and w.register is not None:
                b.append(CompOn(w.side, w.register))
            b.append(Feed(float(w.lead_in[0].end[0]), float(w.lead_in[0].end[1]), feed=m.feed_mm_min))
            b.extend(_block(e) for e in w.lead_in[1:])
            b.extend([CallSub(sub.number)] if sub is not None else (_block(e) for e in w.elements))
            b.extend(_block(e) for e in w.lead_out[:-1])
            if w.side:
                b.append(CompOff())
            b.append(Feed(float(w.exit[0]), float(w.exit[1])))
        b.append(Rapid(z=CLEARANCE_Z_MM))
        b.append(Rapid(float(first.entry[0]), float(first.entry[1])))
    if takeup is not None:
        # back to the origin, taking up the backlash the same way (11.1.7 item 1)
        b.append(Comment("backlash take-up, return to the origin"))
        b.extend(_approach(np.zeros(2), takeup, m.feed_mm_min))
    elif not arcs:
        b.append(Rapid(0.0, 0.0))
    if not arcs:
        # an incremental control ends where it started: every axis back to zero (11.1.7 item 1)
        b.append(Rapid(z=0.0))
    b.append(Coolant(False))
    return PlateJob(prog, walls, m.cut, R, depths, m.feed_mm_min, registers, plan.material)


def _block(e):
    if isinstance(e, Line):
        return Feed(float(e.end[0]), float(e.end[1]))
    i, j = e.center[0] - e.start[0], e.center[1] - e.start[1]
    return ArcMove(float(e.end[0]), float(e.end[1]), float(i), float(j), not e.ccw, e.radius, math.degrees(e.sweep))


def _takeup(m, feed_direction):
    """Per-axis overshoot (mm, signed against the feed direction) for backlash take-up, or None."""
    bt = m.backlash_takeup_mm
    if bt is None or not (bt.x or bt.y):
        return None
    sx = 1.0 if feed_direction[0] >= 0 else -1.0
    sy = 1.0 if feed_direction[1] >= 0 else -1.0
    return np.array([-(bt.x or 0.0) * sx, -(bt.y or 0.0) * sy])


def _approach(point, takeup, feed):
    """Blocks that bring the tool to `point`, with take-up: overshoot against the feed
    direction, then return along it (book 11.1.7 items 1-2)."""
    point = np.asarray(point, float)
    if takeup is None:
        return [Rapid(float(point[0]), float(point[1]))]
    over = point + takeup
    return [Comment("backlash take-up"), Rapid(float(over[0]), float(over[1])),
            Feed(float(point[0]), float(point[1]), feed=feed)]
