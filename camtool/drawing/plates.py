"""The plates' drawing from a designed parallel cam: each contour fitted with the G1 arc spline
the NC programs use, within the tolerance of the true profile and measured both ways, with the
dwell and outer radii, the hub and the data block (drawing.dxf writes it)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .dxf import HubDrawing, PlateSheet, PlatesDrawing

if TYPE_CHECKING:
    from ..geometry.design import ParallelDesign
    from ..spec.model import ParallelCam

#: The fit's tolerance when the cam section gives points instead of a chord tolerance [mm].
DEFAULT_TOLERANCE_MM = 0.001


@dataclass(frozen=True)
class FittedPlate:
    sheet: PlateSheet
    true_points: np.ndarray  # the true profile, densely sampled, as drawn [mm]
    deviation_mm: float  # the largest distance, both ways, between the fit and the true profile
    arcs: int
    lines: int


def fitted_plates(design: ParallelDesign, cam: ParallelCam, fit: bool = True) -> list[FittedPlate]:
    """Each plate's contour fitted within the cam's chord tolerance and measured both ways
    against the true profile, as a program is (verify.backplot.deviation). Without `fit`, the
    plates with their point contours only (the drawing's point form)."""
    from .. import progress

    tol = cam.chord_tolerance_mm or DEFAULT_TOLERANCE_MM
    rollers = design.rollers_at_start()
    out = []
    with progress.task("fitting the plates' arcs for the drawing", total=len(design.plates)) as bar:
        for plate in design.plates:
            out.append(_fitted(design, plate.number, tol, fit, rollers))
            bar.advance()
    return out


def _fitted(design: ParallelDesign, n: int, tol: float, fit: bool, rollers: dict) -> FittedPlate:
    """Plate `n` fitted (or with its points only) and measured: `fitted_plates`."""
    from ..fitting.contour import plate_contour
    from ..fitting.contour_fit import fit_contour
    from ..fitting.path import Arc
    from ..verify.backplot import deviation as two_way_deviation

    if fit:
        contour = plate_contour(design, n, tol)
        P = contour.points
        elements = fit_contour(contour, "arc_spline", tol)
        deviation = two_way_deviation(elements, P, tol / 4.0)
    else:
        P, elements, deviation = design.drawn(design.contours[n]), [], 0.0
    r = np.hypot(P[:, 0], P[:, 1])
    k = int(np.argmax(r))
    sheet = PlateSheet(
        number=n, elements=elements, points=design.drawn(design.contours[n]),
        pitch=[design.drawn(p) for p in design.pitch[n]], rollers=[tuple(p) for p in design.drawn(rollers[n])],
        dwell_radius_mm=dwell_radius(design, n) * 1000.0, outer_radius_mm=float(r[k]),
        outer_point=(float(P[k, 0]), float(P[k, 1])))
    arcs = sum(isinstance(e, Arc) for e in elements)
    return FittedPlate(sheet, P, deviation, arcs, len(elements) - arcs)


def dwell_radius(design: ParallelDesign, number: int) -> float:
    """The radius [m] of plate `number`'s dwell arc about the cam centre (the contour where a
    roller rests in the dwell), or its root radius when it has no dwell piece."""
    from ..geometry.parallel import offset_points

    for piece in design.plates[number - 1].pieces:
        if piece.path.kind == "dwell":
            P = offset_points(design.geometry, piece.path, np.array([0.5 * (piece.t0 + piece.t1)]))[0]
            return float(np.hypot(*P[0]))
    return float(np.min(np.hypot(*design.contours[number].T)))


def plates_drawing(design: ParallelDesign, cam: ParallelCam, name: str, version: str,
                   fitted: list[FittedPlate]) -> PlatesDrawing:
    """The drawing's content: the fitted plates, the hub, and the data block."""
    g, d = design.geometry, design.as_dict()
    tol = cam.chord_tolerance_mm or DEFAULT_TOLERANCE_MM
    pa = d["max_pressure_angle_deg"]
    data = [
        f"motion law: {g.law.label()}",
        f"stops n = {g.stops}, rollers per index Gm = {g.rollers_per_index}, theta_h = {math.degrees(g.index_angle_rad):g} deg",
        f"c = {g.center_distance_m * 1000:g} mm, l = {g.pitch_radius_m * 1000:g} mm, r = {g.roller_radius_m * 1000:g} mm",
        "largest pressure angle " + ("-" if pa is None else f"{pa:.2f} deg"),
        f"smallest radius of curvature: pitch curve {d['min_curvature_radius_mm']:.3f} mm, profile "
        f"{d['min_profile_curvature_radius_mm']:.3f} mm",
        *([f"contour: G1 arcs within {tol:g} mm of the true profile"]
          + [f"  plate {f.sheet.number}: {f.arcs} arcs, {f.lines} lines, {f.deviation_mm:.5f} mm" for f in fitted]
          if any(f.sheet.elements for f in fitted) else [f"contour: points, chords within {tol:g} mm"]),
        f"camtool {version}, spec: {name}",
    ]
    hub = None
    if cam.hub is not None:
        h = cam.hub
        hub = HubDrawing(h.bore_diameter_mm, h.keyway_width_mm, h.keyway_depth_mm, h.keyway_angle_deg)
    return PlatesDrawing(title=name, plates=[f.sheet for f in fitted], roller_radius_mm=g.roller_radius_m * 1000.0,
                         center_distance_mm=g.center_distance_m * 1000.0, pitch_radius_mm=g.pitch_radius_m * 1000.0,
                         phase_deg=0.0, hub=hub, data=data)
