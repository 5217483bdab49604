"""Milling programs for plate cams (book 11.2): contour, fitting, lead-in/out, depth passes,
cutter compensation or tool-centre path, and the gouge check.

The contour is a closed curve in mm, sampled densely (`Contour`). With compensation (G41/G42)
the program traces the fitted contour and the control offsets the tool; without it, the
contour is first offset by the cutter radius and the tool-centre path is fitted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..dialects.base import ArcMove, Comment, CompOff, CompOn, Coolant, Feed, Program, Rapid, Spindle
from ..errors import BadInput, CheckFailed
from ..fitting.arcspline import fit_arc_spline
from ..fitting.biarc import fit_biarcs, tangents_of
from ..fitting.path import Arc, Line, end_tangent, reversed_element, start_tangent, turn_angles_deg

CLEARANCE_Z_MM = 5.0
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
    def from_points(pts, corner_deg: float = 20.0, corners=None) -> "Contour":
        """A contour from points. Corners are given, or found where the polyline turns by more
        than `corner_deg` and by more than three times as much as at both neighbours."""
        P = np.asarray(pts, float)
        n0 = len(P)
        if np.allclose(P[0], P[-1]):
            P = P[:-1]
        area = 0.5 * np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1])
        flip = area < 0
        if flip:
            P = P[::-1]
        if corners is None:
            turn = turn_angles_deg(P)
            spike = turn > 3.0 * np.maximum(np.roll(turn, 1), np.roll(turn, -1))
            corners = list(np.nonzero((turn > corner_deg) | (spike & (turn > 0.5)))[0])
        elif flip:
            m = len(P)
            corners = sorted((m - 1 - int(c)) % m for c in corners if c < n0)
        return Contour(P, tangents_of(P, closed=True), [int(c) for c in corners])


def contour_from_elements(start, elements) -> Contour:
    """A contour of lines and arcs from the spec (start point, then `to` / `center` + `dir`)."""
    exact, p = [], tuple(map(float, start))
    for e in elements:
        q = tuple(map(float, e.to))
        if hasattr(e, "center"):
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
    pts = np.concatenate([e.sample(max(8, int(e.length / 0.01))) [:-1] for e in exact])
    area = 0.5 * np.sum(pts[:, 0] * np.roll(pts[:, 1], -1) - np.roll(pts[:, 0], -1) * pts[:, 1])
    if area < 0:
        exact = [reversed_element(e) for e in reversed(exact)]
        pts = np.concatenate([e.sample(max(8, int(e.length / 0.01)))[:-1] for e in exact])
    c = Contour.from_points(pts)
    c.exact = exact
    return c


def concave_radii(c: Contour) -> tuple[float, int]:
    """Smallest radius of the concave parts (body on the left, so right turns) and where."""
    P = c.points
    a, b, d = np.roll(P, 1, axis=0), P, np.roll(P, -1, axis=0)
    cross = (b[:, 0] - a[:, 0]) * (d[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (d[:, 0] - a[:, 0])
    den = np.linalg.norm(b - a, axis=1) * np.linalg.norm(d - b, axis=1) * np.linalg.norm(d - a, axis=1)
    kappa = 2 * cross / np.maximum(den, 1e-300)
    concave = kappa < 0
    concave[c.corners] = False
    if not np.any(concave):
        return math.inf, -1
    i = int(np.argmin(np.where(concave, kappa, 0)))
    return 1.0 / abs(kappa[i]), i


def offset_contour(c: Contour, radius: float) -> Contour:
    """The tool-centre curve of a cutter of `radius` running outside the contour; convex corners
    get an arc of the cutter radius about the corner."""
    P, T = c.points, c.tangents
    normal_out = np.stack([T[:, 1], -T[:, 0]], -1)  # right of a ccw contour
    pts = []
    n = len(P)
    corners = set(c.corners)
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
    return Contour.from_points(np.array(pts))


@dataclass
class PlateJob:
    program: Program
    path: list  # the fitted XY elements of one pass (programmed path)
    tool_centre_true: np.ndarray  # the true tool-centre curve, for verification
    contour_true: np.ndarray
    comp: str
    cutter_radius: float
    depths: list[float]
    feed_mm_min: float


def _fit(c: Contour, fit: str, tolerance: float):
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
        j = i + 1
        step = 1
        while j + step < n and _chord_ok(pts, i, j + step, tolerance):
            j += step
            step *= 2
        while step > 1:
            step //= 2
            if j + step < n and _chord_ok(pts, i, j + step, tolerance):
                j += step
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


def _start_index(c: Contour) -> int:
    """Start the contour at its rightmost point: open space for the lead-in."""
    return int(np.argmax(c.points[:, 0]))


def _rotate(c: Contour, k: int) -> Contour:
    n = len(c.points)
    P = np.roll(c.points, -k, axis=0)
    T = np.roll(c.tangents, -k, axis=0)
    return Contour(P, T, sorted((i - k) % n for i in c.corners), c.exact)


def refuse_tight_concave_arcs(elements, cutter_radius: float, fit: str):
    """The fitted path must stay millable under cutter compensation: no concave (clockwise, on a
    ccw contour) arc as tight as the cutter."""
    for e in elements:
        if isinstance(e, Arc) and not e.ccw and e.radius <= cutter_radius:
            raise CheckFailed(
                f"the {fit} fit made a concave arc of radius {e.radius:.3f} mm at "
                f"({e.start[0]:.3f}, {e.start[1]:.3f}), "
                f"tighter than the cutter radius {cutter_radius:g} mm; use fit: biarc (it keeps the curve's own tangents) "
                f"or compensation: none"
            )


def build_plate_job(name: str, contour: Contour, m, arcs: bool = True, resolution: float = 1e-4) -> PlateJob:
    """The program for milling `contour` (mm) with the machining section `m`; `arcs=False`
    (a control that moves in straight increments only) takes straight leads. `resolution` is the
    dialect's least increment, which the rounding of the words takes from the tolerance."""
    R = m.cutter_diameter_mm / 2.0
    concave, at = concave_radii(contour)
    if concave < R:
        x, y = contour.points[at]
        raise CheckFailed(
            f"gouge: the contour's concave radius {concave:.3f} mm at ({x:.3f}, {y:.3f}) is below the cutter radius "
            f"{R:g} mm; use a cutter of diameter < {2 * concave:.3f} mm"
        )
    depth = m.depth_mm if m.depth_mm is not None else 1.0
    passes = m.depth_passes_mm or [depth]
    if m.depth_mm is not None and abs(sum(passes) - m.depth_mm) > 1e-9:
        raise BadInput(f"machining.depth_passes_mm: the passes add up to {sum(passes):g}, not depth_mm {m.depth_mm:g}")
    depths = list(-np.cumsum(passes))

    if contour.exact is None:
        contour = _rotate(contour, _start_index(contour))
    if m.compensation == "none":
        target = offset_contour(contour, R)
        target.exact = _offset_exact(contour.exact, R) if contour.exact is not None else None
        if target.exact is None:
            target = _rotate(target, _start_index(target))
    else:
        target = contour
    # keep a margin for the rounding of the words (half a diagonal increment) and the control's offset
    fit_tol = min(m.tolerance_mm * FIT_SHARE, m.tolerance_mm - 0.75 * resolution)
    if fit_tol <= 0.1 * m.tolerance_mm:
        raise BadInput(
            f"machining.tolerance_mm: {m.tolerance_mm:g} mm leaves no room for the fit at words of {resolution:g} mm; "
            f"allow at least {2 * resolution:g} mm"
        )
    elements = _fit(target, m.fit, fit_tol)
    if m.compensation != "none":
        refuse_tight_concave_arcs(elements, R, m.fit)
    # climb milling outside the part: clockwise with the tool on the left (G41); G42 runs ccw
    ccw = m.compensation == "g42"
    if not ccw:
        elements = [reversed_element(e) for e in reversed(elements)]
    p0 = np.asarray(elements[0].start)
    t0 = start_tangent(elements[0])
    n_out = np.array([t0[1], -t0[0]]) if ccw else np.array([-t0[1], t0[0]])
    # tangent lead arcs (radius r_lead) outside the part, reached by straight lines longer than
    # the cutter radius: the control then offsets a smooth path and cuts the whole contour
    r_lead = R + 2.0
    lead = 2.0 * R + 2.0
    centre = p0 + r_lead * n_out
    q_in = centre - r_lead * t0
    lead_in = q_in + lead * n_out
    r0 = p0 - centre  # at p0 the lead arc runs along t0
    arc_in = Arc(tuple(q_in), tuple(p0), tuple(centre), bool(r0[0] * t0[1] - r0[1] * t0[0] > 0))
    # the lead-out leaves along the last element's end tangent (a chord path need not close smoothly)
    t1 = end_tangent(elements[-1])
    n1 = np.array([t1[1], -t1[0]]) if ccw else np.array([-t1[1], t1[0]])
    centre_out = p0 + r_lead * n1
    q_out = centre_out + r_lead * t1
    lead_out = q_out + lead * n1
    arc_out = Arc(tuple(p0), tuple(q_out), tuple(centre_out), arc_in.ccw)
    leads = (arc_in, arc_out) if arcs else (Line(tuple(q_in), tuple(p0)), Line(tuple(p0), tuple(q_out)))

    prog = Program(m.program_number, name)
    b = prog.blocks
    b.append(Comment(f"camtool plate cam, cutter D{m.cutter_diameter_mm:g}, tolerance {m.tolerance_mm:g} mm"))
    b.append(Spindle(m.spindle_rpm))
    b.append(Coolant(True))
    takeup = _takeup(m, q_in - lead_in)
    b.append(Rapid(z=CLEARANCE_Z_MM))
    b.extend(_approach(lead_in, takeup, m.feed_mm_min))
    side = {"g41": "left", "g42": "right"}.get(m.compensation)
    for z in depths:
        b.append(Feed(z=float(z), feed=m.feed_mm_min / 2))
        if side:
            b.append(CompOn(side, 1))
        b.append(Feed(float(q_in[0]), float(q_in[1]), feed=m.feed_mm_min))
        for e in [leads[0], *elements, leads[1]]:
            b.append(_block(e))
        if side:
            b.append(CompOff())
        b.append(Feed(float(lead_out[0]), float(lead_out[1])))
        b.append(Rapid(z=CLEARANCE_Z_MM))
        b.append(Rapid(float(lead_in[0]), float(lead_in[1])))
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
    true_tool = offset_contour(contour, R).points
    return PlateJob(prog, elements, true_tool, contour.points, m.compensation, R, depths, m.feed_mm_min)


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


def _offset_exact(exact, R):
    """Offset a ccw contour of lines and arcs outwards by R (tangent-continuous joints only)."""
    out = []
    for e in exact:
        if isinstance(e, Line):
            d = np.asarray(e.end) - np.asarray(e.start)
            n = np.array([d[1], -d[0]]) / np.hypot(*d)
            out.append(Line(tuple(np.asarray(e.start) + R * n), tuple(np.asarray(e.end) + R * n)))
        else:
            c = np.asarray(e.center)
            r = e.radius + (R if e.ccw else -R)
            if r <= 0:
                return None
            s = c + (np.asarray(e.start) - c) * r / e.radius
            t = c + (np.asarray(e.end) - c) * r / e.radius
            out.append(Arc(tuple(s), tuple(t), e.center, e.ccw))
    for a, b in zip(out, out[1:] + out[:1]):
        if math.dist(a.end, b.start) > 1e-6:
            return None  # not tangent-continuous: fall back to the sampled offset
    return out
