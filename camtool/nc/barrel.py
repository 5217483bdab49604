"""The milling program of a barrel (cylindrical) cam groove on X plus an NC rotary table (book
11.1.7, Table 11-2): backlash take-up, the groove path of `barrel_nodes.groove_table`, and BK211's
"micro compensation".

Positions are absolute here (X in mm, the table in degrees on the program's Y, Z in mm); the
dialect writes them as increments of rounded absolute positions, so every axis closes exactly.

- **Backlash take-up** (items 1-2). The cut feeds X and the table in the negative sense. Before
  the cut, X goes past the approach point Q against the feed by `backlash_takeup_mm.x` (O -> P),
  then feeds to Q and on to the first node A1 (P -> Q -> A1). The table turns back by
  `rotary_deg` and returns to A1's angle in two steps. After the cut both axes return past the
  origin and come back to it in the feed direction.
- **Micro compensation** (item 4). With `cutter_radius_offset_mm` = delta > 0 the approach
  Q -> A1 carries G39 G41, and its word is the distance less the real cutter radius R_f. The
  control adds the offset R_b it holds, so the groove is milled delta = R_b - R_f off its
  programmed place. The return block is shortened the same way, so the words still add up to
  zero. The program is run twice: R_b = R_f + delta for flank M and R_b = R_f - delta for flank N.
  A shift along X widens the groove by delta |cos theta| on an arc and delta cos(alpha) on the
  cam curve (Eq 11-3, 11-4): `widths` gives the widths the two passes leave.
"""

from __future__ import annotations

from dataclasses import dataclass

import math
from typing import TYPE_CHECKING

from ..motion.laws import MotionLaw
from ..errors import BadInput, CheckFailed, checked
from ..spec.model import BarrelMachining
from .barrel_exact import exact_rows
from .barrel_nodes import Groove, NodeTable, groove_table
from .blocks import Block, Comment, CompOff, Coolant, Feed, Program, Rapid, RotaryMove, Spindle, StretchedFeed

if TYPE_CHECKING:
    from ..geometry.barrel import BarrelGeometry


@dataclass
class BarrelJob:
    program: Program
    table: NodeTable
    barrel: Groove  # the cam's groove with machining.barrel's settings
    law: MotionLaw  # its law
    passes: list[dict]
    gain_min_mm: float
    gain_max_mm: float
    width_min_mm: float
    width_max_mm: float
    axes: str = "xa"  # xa: X and the table (11.1); xya: X, Y and A on the roller's axis (nc.barrel_exact)
    exact: list[dict] | None = None  # the xya program's rows (X, Y, A), nc.barrel_exact.exact_rows


def _table(cyl: Groove, law: MotionLaw) -> NodeTable:
    """The groove's node table (Table 11-1); guide arcs that cannot join the groove are bad input."""
    try:
        return groove_table(cyl, law)
    except ValueError as exc:
        raise BadInput(f"machining.barrel.guide_arcs: {exc}") from None


def build_barrel_xya_job(name: str, m: BarrelMachining, cyl: Groove, law: MotionLaw, g: BarrelGeometry) -> BarrelJob:
    """The exact program of the groove (axes: xya): the book's path (entry arcs, dwell grooves)
    with its cam curve on roller Gn's axis in X, Y and A (nc.barrel_exact), absolute, each cutting
    block at an inverse-time feed that keeps the cutter's speed at the cam's radius."""
    if m.cutter_radius_offset_mm > 0:
        raise BadInput("machining.cutter_radius_offset_mm: the micro compensation widens the book's X-A groove "
                       "(11.1.7 item 4); the X-Y-A program cuts the roller's own flanks: give the cutter the groove's "
                       "width (within groove_tolerance_mm) and leave the offset 0, or use machining.barrel.axes: xa")
    table = _table(cyl, law)
    rows = exact_rows(table.rows, g, int(g.main_grooves[0]), m.tolerance_mm)
    take = m.backlash_takeup_mm
    tx = (take.x or 0.0) if take else 0.0
    tr = (take.rotary_deg or 0.0) if take else 0.0
    a1 = rows[0]
    Q = a1["x_mm"] + cyl.approach_mm
    P = Q + tx
    radius = g.outer_radius_m * 1000.0
    blocks: list[Block] = [Comment(f"{name}: barrel groove, X-Y-A"),
                           Spindle(m.spindle_rpm), Coolant(True),
                           Rapid(x=P, y=a1["y_axis_mm"]), Rapid(x=Q), Rapid(x=a1["x_mm"])]
    if tr > 0:
        blocks += [RotaryMove(a=a1["a_deg"] + tr), RotaryMove(a=a1["a_deg"] + tr / 2.0)]
    blocks += [RotaryMove(a=a1["a_deg"]), Feed(z=-cyl.groove_depth_mm, feed=m.feed_mm_min / 2.0)]
    for r0, r in zip(rows, rows[1:]):
        length = math.hypot(r["x_mm"] - r0["x_mm"], r["y_axis_mm"] - r0["y_axis_mm"],
                            math.radians(r["a_deg"] - r0["a_deg"]) * radius)
        if length > 0.0:  # a node where the path meets itself (a dwell groove of no length) writes no block
            blocks.append(RotaryMove(x=r["x_mm"], y=r["y_axis_mm"], a=r["a_deg"], minutes=length / m.feed_mm_min))
    blocks += [Rapid(z=0.0), Rapid(x=P), Rapid(x=0.0, y=0.0)]
    if tr > 0:
        blocks += [RotaryMove(a=tr), RotaryMove(a=tr / 2.0)]
    blocks += [RotaryMove(a=0.0), Coolant(False)]
    prog = Program(m.program_number, name)
    prog.blocks = blocks
    D = m.cutter_diameter_mm
    return BarrelJob(prog, table, cyl, law, [{"flank": "both", "offset_mm": D / 2.0}], 0.0, 0.0, D, D,
                     axes="xya", exact=rows)


def build_barrel_job(name: str, m: BarrelMachining, cyl: Groove, law: MotionLaw) -> BarrelJob:
    """The program for the groove `cyl` (the cam's, `barrel_nodes.groove_of`) with the machining
    section `m`."""
    table = _table(cyl, law)
    rows = table.rows
    R_f = m.cutter_diameter_mm / 2.0
    delta = m.cutter_radius_offset_mm
    gains = [r["gain"] for r in rows]
    gain_min, gain_max = delta * min(gains), delta * max(gains)
    width_min, width_max = m.cutter_diameter_mm + 2 * gain_min, m.cutter_diameter_mm + 2 * gain_max
    if delta > 0 and cyl.groove_tolerance_mm is not None:
        lo, hi = (checked(cyl.groove_width_mm + t, "the groove's tolerance band") for t in cyl.groove_tolerance_mm)
        if checked(width_min, "the groove width") < lo - 1e-9 or checked(width_max, "the groove width") > hi + 1e-9:
            worst = min(rows, key=lambda r: r["gain"]) if width_min < lo - 1e-9 else max(rows, key=lambda r: r["gain"])
            raise CheckFailed(
                f"machining.cutter_radius_offset_mm: delta {delta:g} mm leaves the groove {width_min:.3f} ... "
                f"{width_max:.3f} mm wide (at node {worst['node']}), outside its tolerance {lo:.3f} ... {hi:.3f} mm; "
                f"choose delta in {_delta_range(m, gains, lo, hi)}"
            )
    take = m.backlash_takeup_mm
    tx = (take.x or 0.0) if take else 0.0
    tr = (take.rotary_deg or 0.0) if take else 0.0
    a1 = rows[0]
    depth = cyl.groove_depth_mm
    Q = a1["x_mm"] + cyl.approach_mm
    P = Q + tx
    blocks: list[Block] = [Comment(f"{name}: barrel cam groove, {len(rows)} nodes")]
    if delta > 0:
        blocks.append(Comment(f"run twice: offset {R_f + delta:.3f} for flank M, {R_f - delta:.3f} for flank N"))
    blocks += [Spindle(m.spindle_rpm), Coolant(True)]
    # take-up in X: O -> P against the feed, P -> Q and Q -> A1 with it
    blocks += [Rapid(x=P), Rapid(x=Q)]
    blocks.append(StretchedFeed(x=a1["x_mm"], short_by=R_f, feed=m.feed_mm_min) if delta > 0 else Rapid(x=a1["x_mm"]))
    if delta > 0:
        blocks.append(CompOff())
    # take-up of the table: back by tr, then forward in two steps to A1's angle
    t0 = a1["table_deg"]
    if tr > 0:
        blocks += [Rapid(y=t0 + tr), Rapid(y=t0 + tr / 2.0), Rapid(y=t0)]
    blocks.append(Feed(z=-depth, feed=m.feed_mm_min / 2.0))
    for r in rows[1:]:
        blocks.append(Feed(x=r["x_mm"], y=r["table_deg"], feed=m.feed_mm_min))
    blocks.append(Rapid(z=0.0))
    # return: X past the origin against the feed direction, then back to it with the feed
    if delta > 0:
        blocks += [StretchedFeed(x=P, short_by=R_f, feed=m.feed_mm_min), CompOff()]
    else:
        blocks.append(Rapid(x=P))
    if tx > 0:
        blocks.append(Rapid(x=tx))
    blocks.append(Rapid(x=0.0))
    if tr > 0:
        blocks += [Rapid(y=tr), Rapid(y=tr / 2.0)]
    blocks += [Rapid(y=0.0), Coolant(False)]
    prog = Program(m.program_number, name)
    prog.blocks = blocks
    passes = ([{"flank": "M", "offset_mm": R_f + delta}, {"flank": "N", "offset_mm": R_f - delta}] if delta > 0
              else [{"flank": "both", "offset_mm": R_f}])
    return BarrelJob(prog, table, cyl, law, passes, gain_min, gain_max, width_min, width_max)


def _delta_range(m, gains, lo, hi) -> str:
    """The deltas that keep the groove within [lo, hi] (mm), as text."""
    d_lo = (lo - m.cutter_diameter_mm) / (2 * min(gains)) if min(gains) > 0 else float("inf")
    d_hi = (hi - m.cutter_diameter_mm) / (2 * max(gains))
    if d_lo > d_hi or d_hi <= 0:
        return "none: the cutter's width cannot reach the tolerance by a shift; use another cutter"
    return f"{max(d_lo, 0):.4f} ... {d_hi:.4f} mm"
