"""A plate cam's machining plan (book 11.2), settled before any fitting: every input rule of
the machining section (exit 2), the walls to cut and where the material is, the start on the
contour, the leads in and out and the room for them, the depth passes, and the fit's tolerance."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..errors import BadInput, CheckFailed, checked
from ..fitting.contour import Contour, concave_radii, offset_both
from ..fitting.path import Element, distance_to_polylines, reversed_element

if TYPE_CHECKING:
    from ..spec.model import PlateMachining

#: Longest contour, in tolerances, that a job fits: the fit and its verification grow with the
#: contour's length over the tolerance (plate 1 of specs/parallel-4stop.yaml, 450 mm: 3 s at
#: 0.01 mm, 11 s at 0.001 mm; a 8400 mm contour at 0.006 mm, 1.4e6 tolerances, 49 s and 1 GB), so
#: this keeps a job well inside a minute.
MAX_LENGTH_PER_TOLERANCE = 1.0e6

#: Share of the tolerance the fit may use; the rest covers word rounding and the control's offset.
FIT_SHARE = 0.85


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
        contour = contour.starting_at(contour.lead_start(2.0 * R))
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
