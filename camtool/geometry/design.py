"""From a spec's cam section to a checked and verified pair of parallel-indexer plates."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import ArrayLike

from .. import progress
from ..errors import BadInput
from ..life.load import PressureAngle
from ..motion.laws import law_of
from . import checks
from .parallel import ParallelGeometry, contour_points, path_points, roller_centre, synthesise

if TYPE_CHECKING:
    from ..spec.model import ParallelCam


class Simulated(Protocol):
    """What the simulation of the mechanism (verify.conjugacy, a higher layer, after the design)
    says of a design: its document adds it, its verdict its problems."""

    conjugacy_error_deg: float
    min_clearance: float | None

    @property
    def problems(self) -> list[str]: ...


#: Points of each drawn pitch-curve (roller-centre) piece.
PITCH_CURVE_POINTS = 200


@dataclass(kw_only=True)
class ParallelDesign:
    geometry: ParallelGeometry
    mirror: bool  # cam_rotation ccw: the drawing is the mirror image of the internal (cw) one
    contours: dict  # plate -> (N, 2) points [m], internal frame
    pitch: dict  # plate -> list of (M, 2) roller-centre polylines [m]
    report: checks.Report
    plates: tuple = ()  # the synthesised plates (parallel.Plate), for callers that need the pieces
    warnings: list[str] = field(default_factory=list)

    @property
    def failures(self) -> list[str]:
        """Why the design fails its geometric checks (`checks.problems`); the simulation of the
        mechanism adds its own (`as_dict`)."""
        return list(self.report.problems)

    @property
    def feasible(self) -> bool:
        return not self.failures

    def drawn(self, pts: ArrayLike) -> np.ndarray:
        """Points in mm as drawn (mirrored for a counter-clockwise cam)."""
        out = np.asarray(pts, dtype=float) * 1000.0
        return out * np.array([1.0, -1.0]) if self.mirror else out

    def rollers_at_start(self) -> dict:
        g = self.geometry
        z = g.stops * g.rollers_per_index
        pitch = 2.0 * math.pi / g.stops / g.rollers_per_index
        tau = pitch * (0.5 - np.arange(z))
        B = roller_centre(tau, g.center_distance_m, g.pitch_radius_m)
        return {1: B[0::2], 2: B[1::2]}

    def as_dict(self, conj: Simulated | None = None) -> dict:
        """The design's document, with what the simulation `conj` found where it has run: its
        conjugacy error and clearance, and its problems among the failures."""
        rep, deg, mm = self.report, math.degrees, 1000.0
        failures = self.failures + (conj.problems if conj else [])
        return {
            "kind": "parallel",
            "l_over_c": rep.l_over_c,
            "recommended_l_over_c": rep.recommended_l_over_c,
            "max_pressure_angle_deg": deg(rep.max_pressure_angle_rad) if math.isfinite(rep.max_pressure_angle_rad) else None,
            "max_pressure_angle_at_T": rep.max_pressure_angle_T,
            "dwell_pressure_angle_deg": deg(rep.dwell_pressure_angle_rad),
            "flanks": rep.flank_pressure_angles,
            "min_curvature_radius_mm": rep.min_pitch_curvature_radius_m * mm,
            "min_curvature_at": rep.min_pitch_curvature_at,
            "min_profile_curvature_radius_mm": rep.min_profile_curvature_radius_m * mm,
            "undercut": rep.undercut,
            "continuous_transmission": rep.continuous,
            "theta_h_min_outer_deg": deg(rep.theta_h_min_outer_rad),
            "theta_h_min_undercut_deg": deg(rep.theta_h_min_undercut_rad),
            "outer_radius_mm": rep.outer_radius_m * mm,
            "root_radius_mm": rep.root_radius_m * mm,
            "cam_body": {(k[:-2] + "_mm" if k.endswith("_m") else k): (v * mm if k.endswith("_m") else v)
                         for k, v in rep.body.items()},
            "conjugacy_error_deg": conj.conjugacy_error_deg if conj else None,
            "min_clearance_mm": conj.min_clearance if conj else None,
            "points": {str(k): len(v) for k, v in self.contours.items()},
            "feasible": not failures,
            "problems": rep.problems,
            "failures": failures,
            "nearest_feasible": rep.nearest_feasible,
            "warnings": self.warnings + rep.warnings,
        }


def geometry_from_spec(cam: ParallelCam) -> ParallelGeometry:
    """The parallel geometry of a cam section (its fit is checked by the spec model)."""
    return ParallelGeometry(
        cam.stops, cam.rollers_per_index, math.radians(cam.index_angle_deg), cam.center_distance_mm / 1000.0,
        cam.roller_pitch_radius_mm / 1000.0, cam.roller_radius_mm / 1000.0, law_of(cam.motion),
    )


def design_parallel(cam: ParallelCam) -> ParallelDesign:
    """Synthesise and check the plates of a parallel cam section; the simulation that verifies
    them (verify.conjugacy.simulate_design) is the caller's next step."""
    g = geometry_from_spec(cam)
    with progress.task("synthesising the plates", total=2) as bar:
        plates = synthesise(g)
        bar.advance(description="checking the design")
        tol = cam.chord_tolerance_mm / 1000.0 if cam.chord_tolerance_mm else 0.001e-3
        contours, pitch = {}, {}
        for plate in plates:
            contours[plate.number] = contour_points(g, plate, tol, cam.points)[0] if plate.pieces else np.zeros((1, 2))
            lines = []
            for piece in plate.pieces:
                t = np.linspace(piece.t0, piece.t1, PITCH_CURVE_POINTS)
                lines.append(path_points(g, piece.path, t)[0])
            pitch[plate.number] = lines
        report = checks.check(g, plates, list(contours.values()))
        bar.advance()
    return ParallelDesign(geometry=g, mirror=cam.cam_rotation == "ccw", contours=contours, pitch=pitch, report=report,
                          plates=plates)


def check_hub(design: ParallelDesign, cam: ParallelCam) -> None:
    """BadInput when the cam section's bore and keyway reach the plates' root circle: the hub
    must leave material between them and the contour."""
    h = cam.hub
    if h is None or not all(p.closed for p in design.plates):
        return
    reach = 0.5 * h.bore_diameter_mm + (h.keyway_depth_mm or 0.0)
    root = design.report.root_radius_m * 1000.0
    if reach >= root:
        what = "bore and keyway reach" if h.keyway_depth_mm else "bore reaches"
        raise BadInput(f"cam.hub: the {what} {reach:.4g} mm from the centre, beyond the plates' root radius "
                       f"{root:.4g} mm; make the bore smaller or the keyway shallower")


def pressure_history(cam: ParallelCam) -> PressureAngle | None:
    """The follower's pressure angle phi(T, torque, indexing) [rad] of a parallel cam section
    over the cycle: during the index that of the governing flank of the torque's sense (3.3.1
    (3)), in the dwell Eq 3-7; None when the plates do not close (no cam to run)."""
    from .contact import contacts, dwell_pressure_angle, governing_pressure_angle

    g = geometry_from_spec(cam)
    plates = synthesise(g)
    if not all(p.closed for p in plates):
        return None
    Tg, pos, neg = governing_pressure_angle(contacts(g, plates))
    dwell = dwell_pressure_angle(cam.stops, cam.rollers_per_index, g.center_distance_m, g.pitch_radius_m)

    def phi(T: np.ndarray, torque: np.ndarray, indexing: np.ndarray) -> np.ndarray:
        during = np.where(torque >= 0, np.interp(T, Tg, pos), np.interp(T, Tg, neg))
        return np.where(indexing, during, dwell)

    return phi


def profile_table(result: ParallelDesign) -> list[tuple[int, float, float]]:
    """Rows (plate, x_mm, y_mm) of the drawn contours, for CSV."""
    rows = []
    for plate, pts in result.contours.items():
        for x, y in result.drawn(pts):
            rows.append((plate, x, y))
    return rows
