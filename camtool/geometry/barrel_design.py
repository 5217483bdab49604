"""From a spec's barrel cam section to a checked groove (book 3.3.2-3.3.4): pressure angles by
the planar approximation and exactly along the roller, the flanks' curvature and undercut, the
outer edge, the machining coordinates and the developed groove."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..arrays import Floats
from ..motion.characteristics import characteristics
from ..motion.laws import law_of
from . import barrel as b
from .flank_checks import CheckedFlanks, FlankReport, flank_report, secondary_warnings

if TYPE_CHECKING:
    from ..spec.model import BarrelCam

#: Samples of T over the index, and of l3 over the stretch of the roller inside the groove.
INDEX_SAMPLES = 721
BAND_SAMPLES = 9
#: Samples of T over the dwell, for the drawing and the machining table's dwell rows.
DWELL_SAMPLES = 181
#: A contact point counts as on the cam when it lies this close [m] to the groove's band.
ON_CAM_M = 1e-9


def barrel_geometry(cam: BarrelCam) -> b.BarrelGeometry:
    """The barrel geometry of a cam section, in SI (its fit is checked by the spec model)."""
    return b.BarrelGeometry(
        stops=cam.stops, threads=cam.threads, index_angle_rad=math.radians(cam.index_angle_deg),
        center_distance_m=cam.center_distance_mm / 1000.0, pitch_radius_m=cam.roller_pitch_radius_mm / 1000.0,
        roller_radius_m=cam.roller_radius_mm / 1000.0, roller_length_m=cam.roller_length_mm / 1000.0,
        effective_radius_m=cam.effective_radius_mm / 1000.0, outer_radius_m=cam.outer_radius / 1000.0,
        groove_depth_m=cam.groove_depth / 1000.0, law=law_of(cam.motion), hand=cam.hand,
    )


def on_cam(g: b.BarrelGeometry, P: np.ndarray) -> np.ndarray:
    """Whether points (moving or cam frame: the distance from the cam axis is the same) lie in
    the groove's band, between its bottom and the cam's cylinder."""
    r = np.hypot(P[..., 1], P[..., 2])
    return (r <= g.outer_radius_m + ON_CAM_M) & (r >= g.outer_radius_m - g.groove_depth_m - ON_CAM_M)


def contacts_on_cam(g: b.BarrelGeometry, T: Floats, l3: Floats, tau_0: float) -> dict[int, np.ndarray]:
    """For each flank (PRESSING, RELEASING): whether its contact point R4 +/- B6 lies on the cam."""
    centre, B6 = b.roller_centre(g, T, l3, tau_0), b.contact_offset(g, T, l3, tau_0, b.PRESSING)
    return {b.PRESSING: on_cam(g, centre + B6), b.RELEASING: on_cam(g, centre - B6)}


class GrooveReport(FlankReport):
    """One roller's groove Gn over the index (Eq 3-10 approximate at R_c, Eq 3-23 exact, Eq 3-28
    as printed)."""

    LABEL, ALONG = "groove", "l3_mm"


def _groove(g: b.BarrelGeometry, Gn: int, T: np.ndarray, l3: np.ndarray) -> GrooveReport:
    """Groove Gn along the roller l3, with Eq 3-10 where the roller meets the cam at R_c."""
    return flank_report(GrooveReport, b, g, Gn, bool(Gn in g.main_grooves), T, l3,
                        lambda T, s, tau_0: contacts_on_cam(g, T, s, tau_0), b.groove_approximation(g, Gn, T),
                        g.effective_radius_m)


@dataclass(kw_only=True)
class BarrelDesign(CheckedFlanks):
    """A barrel cam's groove, checked (book 3.3.2-3.3.4)."""

    geometry: b.BarrelGeometry
    grooves: list[GrooveReport]
    nominal_rad: float  # psi_sm of Eq 3-12
    # R_c whose psi_m (Eq 3-10) is the limit (Fig 3-21), and the R_c at which the roller's inner end
    # in the groove meets it exactly (Eq 3-23 equals Eq 3-10 with l3 for R_c)
    effective_radius_for_limit_m: tuple[float, float] | None

    @property
    def reports(self) -> list[FlankReport]:
        return list(self.grooves)

    @property
    def failures(self) -> list[str]:
        at_least = (f" (at least {self.effective_radius_for_limit_m[1] * 1000:.1f} mm, where the roller's inner end "
                    "meets the limit)" if self.effective_radius_for_limit_m else "")
        return self.flank_failures(f"use a larger effective_radius_mm{at_least} or a larger index_angle_deg",
                                   "use a larger effective radius or index angle, or a smaller roller")

    def as_dict(self) -> dict:
        g = self.geometry
        return self.document("barrel", {"kp": g.kp}, ("straight_follower", self.nominal_rad), {
            "effective_radius_mm": g.effective_radius_m * 1000.0,
            "effective_radius_for_limit_mm": None if self.effective_radius_for_limit_m is None else dict(
                zip(("approximate", "exact"), (v * 1000.0 for v in self.effective_radius_for_limit_m))),
            "outer_radius_mm": g.outer_radius_m * 1000.0,
            "groove_depth_mm": g.groove_depth_m * 1000.0,
            "contact_band_mm": [v * 1000.0 for v in g.contact_band_m],
        }, {})


def design_barrel(cam: BarrelCam) -> BarrelDesign:
    """Check the groove of a barrel cam section: every roller that touches a flank on the cam
    (Gn = 1 .. Gm + 2 of Eq 3-9, and beyond them on a turret of many stops) over the index, along
    the stretch of the roller inside the groove."""
    g = barrel_geometry(cam)
    T = np.linspace(0.0, 1.0, INDEX_SAMPLES)
    l3 = np.linspace(*g.contact_band_m, BAND_SAMPLES)
    # Eq 3-9's grooves, and those beyond them whose flanks touch the roller on the cam
    eq_3_9 = range(1, g.threads + 3)
    grooves = [r for r in (_groove(g, int(Gn), T, l3) for Gn in g.grooves)
               if r.Gn in eq_3_9 or math.isfinite(r.exact_max_rad)]
    limit = math.radians(cam.pressure_angle_limit_deg)
    warnings = []
    R_for: tuple[float, float] | None
    try:
        R_m = b.effective_radius_for(g.law, limit, g.stops, g.threads, g.index_angle_rad, g.pitch_radius_m)
        R_for = (R_m, g.effective_radius_m + R_m - g.contact_band_m[0])
    except ValueError as exc:
        R_for = None
        warnings.append(f"cam.pressure_angle_limit_deg: {exc}")
    warnings += secondary_warnings(grooves, limit, " (3.3.2)")
    return BarrelDesign(geometry=g, pressure_angle_limit_rad=limit, grooves=grooves,
                        nominal_rad=b.nominal_pressure_angle(g.kp, characteristics(g.law).Cv),
                        effective_radius_for_limit_m=R_for, mesh_tolerance_m=cam.mesh_tolerance_mm / 1000.0,
                        warnings=warnings)


def machining_table(g: b.BarrelGeometry, step_deg: float = 1.0) -> list[dict]:
    """Rows of the theta-tau and theta-x-y coordinates (Eq 3-13, 3-14) of each main groove over
    one cam turn, every `step_deg` of cam: index, then dwell (mm and degrees: a table to print)."""
    theta = np.radians(np.arange(0.0, 360.0 + 1e-9, step_deg))
    T = theta / g.index_angle_rad
    rows = []
    for Gn in g.main_grooves:
        m = b.machining_coordinates(g, T, int(Gn))
        for k in range(len(T)):
            rows.append({"groove": int(Gn), "theta_deg": math.degrees(m["theta"][k]), "tau_deg": math.degrees(m["tau"][k]),
                         "tau_p_deg": math.degrees(m["tau_p"][k]), "x_mm": m["x"][k] * 1000.0,
                         "y_mm": m["y"][k] * 1000.0})
    return rows


def developed_groove(g: b.BarrelGeometry) -> dict[str, list[np.ndarray]]:
    """The groove unrolled at the effective radius, in mm: u = R_c times the angle about the cam
    axis from the top (+z) of the cam frame, against x along the axis. For each roller's groove
    over one turn (index, then the dwell at its new station): the roller centre line and the
    contact lines of both flanks at l3 = R_c, broken where they leave the cam."""
    T = np.concatenate([np.linspace(0.0, 1.0, INDEX_SAMPLES), np.linspace(1.0, g.turn_T, DWELL_SAMPLES)[1:]])
    theta = g.index_angle_rad * T
    R_c = g.effective_radius_m
    out: dict[str, list[np.ndarray]] = {"centre": [], "pressing": [], "releasing": []}
    for Gn in g.grooves:
        tau_0 = float(g.start_angle(Gn))
        R4 = b.roller_centre(g, T, R_c, tau_0)
        B6 = b.contact_offset(g, T, R_c, tau_0, b.PRESSING)
        curves = {"centre": (R4, b.to_cam_frame(theta, R4))}
        for name, f in (("pressing", b.PRESSING), ("releasing", b.RELEASING)):
            R7 = R4 + f * B6
            curves[name] = (R7, b.to_cam_frame(theta, R7))
        for name, (moving, cam) in curves.items():
            u = R_c * np.unwrap(0.5 * math.pi - np.arctan2(cam[:, 2], cam[:, 1]))
            keep = on_cam(g, moving)
            pts = np.stack([u, cam[:, 0]], -1) * 1000.0
            for run in _runs(keep):
                if len(run) > 1:
                    out[name].append(pts[run])
    return out


def _runs(mask: np.ndarray) -> list[np.ndarray]:
    """Index arrays of the consecutive stretches where `mask` holds."""
    idx = np.flatnonzero(mask)
    if len(idx) == 0:
        return []
    return np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)
