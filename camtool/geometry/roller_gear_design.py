"""From a roller-gear cam section to its checked ribs (book 3.3.5-3.3.6): the pressure angle of
every roller that meets the cam, by the approximation (Eq 3-29, 3-30) and exactly along the
roller (Eq 3-38), the flanks' curvature in the roller's section and undercut."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..motion.characteristics import characteristics
from ..motion.laws import law_of
from . import roller_gear as rg
from .flank_checks import CheckedFlanks, FlankReport, flank_report, secondary_warnings
from .indexing import main_rollers

if TYPE_CHECKING:
    from ..spec.model import RollerGearCam

#: Samples of T over the index, and of r2 along the roller.
INDEX_SAMPLES = 721
ROLLER_SAMPLES = 9


def roller_gear_geometry(cam: RollerGearCam) -> rg.RollerGearGeometry:
    """The roller-gear geometry of a cam section, in SI (its fit is checked by the spec model)."""
    return rg.RollerGearGeometry(
        stops=cam.stops, threads=cam.threads, index_angle_rad=math.radians(cam.index_angle_deg),
        center_distance_m=cam.center_distance_mm / 1000.0, pitch_radius_m=cam.roller_pitch_radius_mm / 1000.0,
        roller_radius_m=cam.roller_radius_mm / 1000.0, roller_length_m=cam.roller_length_mm / 1000.0,
        outer_radius_m=cam.outer_radius / 1000.0, length_m=cam.length / 1000.0, law=law_of(cam.motion), hand=cam.hand)


def meets_cam(g: rg.RollerGearGeometry, Gn: int) -> bool:
    """Whether roller Gn's side comes between the cam's end faces during its index, on the cam's
    side of the turret: its outer end (r2 beyond the waist circle, so inside the globoid) is
    r2 |sin tau_p| - b6 cos tau_p from the turret's plane at the nearest."""
    tau_p = g.start_angle(Gn) + g.tau_h * np.linspace(0.0, 1.0, 91)
    nearest = g.roller_span_m[1] * np.abs(np.sin(tau_p)) - g.roller_radius_m * np.cos(tau_p)
    return bool(np.any((nearest < g.length_m / 2.0) & (np.cos(tau_p) > 0.0)))


def ribs(g: rg.RollerGearGeometry) -> list[int]:
    """The rollers that meet the cam in one index: Gn = 1 .. Gm + 2 of Eq 3-32, and beyond on
    either side while a roller still reaches the cam."""
    lo, hi = 1, g.threads + 2
    while meets_cam(g, lo - 1):
        lo -= 1
    while meets_cam(g, hi + 1):
        hi += 1
    return list(range(lo, hi + 1))


class RibReport(FlankReport):
    """One roller's rib Gn over the index (Eq 3-29 at the pitch point, Eq 3-38 exact, Eq 3-42 as
    printed)."""

    LABEL, ALONG = "rib", "r2_mm"


def _contacts(g: rg.RollerGearGeometry, T: np.ndarray, r2: np.ndarray | float, tau_0: float) -> dict[int, np.ndarray]:
    """For each flank: whether its contact point R4 +/- B6 lies on the cam (in its blank)."""
    centre, B6 = rg.roller_point(g, T, r2, tau_0), rg.contact_offset(g, T, r2, tau_0, rg.PRESSING)
    return {rg.PRESSING: g.inside_blank(centre + B6), rg.RELEASING: g.inside_blank(centre - B6)}


def _rib(g: rg.RollerGearGeometry, Gn: int, T: np.ndarray, r2: np.ndarray) -> RibReport:
    """Rib Gn along the roller r2, with Eq 3-29 at the pitch point, where it meets the cam."""
    return flank_report(RibReport, rg, g, Gn, bool(Gn in main_rollers(g.threads)), T, r2,
                        lambda T, s, tau_0: _contacts(g, T, s, tau_0),
                        rg.approximate_pressure_angle(g, T, float(g.start_angle(Gn))), g.pitch_radius_m)


@dataclass(kw_only=True)
class RollerGearDesign(CheckedFlanks):
    """A roller-gear cam's ribs, checked (book 3.3.5-3.3.6)."""

    geometry: rg.RollerGearGeometry
    ribs: list[RibReport]
    eq_3_30_rad: float  # psi_m of Eq 3-30 for this l / c and law
    l_over_c_for_limit: float | None  # Eq 3-30 read the other way

    @property
    def reports(self) -> list[FlankReport]:
        return list(self.ribs)

    @property
    def failures(self) -> list[str]:
        hint = ""
        if self.l_over_c_for_limit is not None:
            hint = (f" (Eq 3-30: l / c1 = {self.l_over_c_for_limit:.4f}, l = "
                    f"{self.l_over_c_for_limit * self.geometry.center_distance_m * 1000:.1f} mm at this c1, at the "
                    "pitch point)")
        return self.flank_failures(f"use a smaller roller_pitch_radius_mm against center_distance_mm{hint}, or a "
                                   "larger index_angle_deg",
                                   "use a larger index angle or centre distance, or a smaller roller")

    def as_dict(self) -> dict:
        g = self.geometry
        return self.document("roller_gear", {"l_over_c": g.l_over_c}, ("eq_3_30", self.eq_3_30_rad), {
            "l_over_c_for_limit": self.l_over_c_for_limit,
            "outer_radius_mm": g.outer_radius_m * 1000.0,
            "length_mm": g.length_m * 1000.0,
            "end_radius_mm": float(g.blank_radius(g.length_m / 2.0)) * 1000.0,
            "roller_span_mm": [v * 1000.0 for v in g.roller_span_m],
        }, {"mesh_tolerance_mm": self.mesh_tolerance_m * 1000.0})


def design_roller_gear(cam: RollerGearCam) -> RollerGearDesign:
    """Check the ribs of a roller-gear cam section: every roller that meets the cam over the index
    (Gn = 1 .. Gm + 2 of Eq 3-32, and beyond on a turret of many stops), along its length."""
    g = roller_gear_geometry(cam)
    T = np.linspace(0.0, 1.0, INDEX_SAMPLES)
    r2 = np.linspace(*g.roller_span_m, ROLLER_SAMPLES)
    eq_3_9 = range(1, g.threads + 3)
    reports = [r for r in (_rib(g, Gn, T, r2) for Gn in ribs(g)) if r.Gn in eq_3_9 or math.isfinite(r.exact_max_rad)]
    limit = math.radians(cam.pressure_angle_limit_deg)
    v_m = characteristics(g.law).Cv
    tau_h = abs(g.tau_h)
    l_c = g.l_over_c
    eq_3_30 = math.atan(l_c / (1.0 - l_c) * tau_h / g.index_angle_rad * v_m)
    warnings = []
    try:
        for_limit: float | None = rg.l_over_c_for(limit, tau_h, g.index_angle_rad, v_m)
    except ValueError as exc:
        for_limit = None
        warnings.append(f"cam.pressure_angle_limit_deg: {exc}")
    warnings += secondary_warnings(reports, limit)
    return RollerGearDesign(geometry=g, pressure_angle_limit_rad=limit, ribs=reports, eq_3_30_rad=eq_3_30,
                            l_over_c_for_limit=for_limit, mesh_tolerance_m=cam.mesh_tolerance_mm / 1000.0,
                            warnings=warnings)
