"""Milling programs for plate cams (book 11.2): the plan's walls fitted (fitting.contour_fit),
lead-in/out, depth passes, cutter compensation or tool-centre path, and the gouge check.

The contour is a closed curve in mm, sampled densely (fitting.contour.Contour). With
compensation (G41/G42) the program traces the fitted contour and the control offsets the tool;
without it, the contour is first offset by the cutter radius and the tool-centre path is fitted
(nc.plate_plan settles which, and everything else, before any fitting).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .blocks import ArcMove, CallSub, Comment, CompOff, CompOn, Coolant, Feed, Program, Rapid, Spindle
from .plate_plan import Material, PlatePlan, plan_plate_job
from .. import progress
from ..errors import CheckFailed
from ..fitting.contour import Contour, offset_both
from ..fitting.contour_fit import fit_contour
from ..fitting.path import Arc, Element, Line, Point, compensated_path, end_tangent, start_tangent

if TYPE_CHECKING:
    from ..spec.model import PlateMachining

CLEARANCE_Z_MM = 5.0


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
            target_curve = tool_true.starting_at(tool_true.lead_start(2.0 * R))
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
