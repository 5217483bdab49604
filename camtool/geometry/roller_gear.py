"""The roller-gear (globoidal) cam of a right-angle indexer (book 3.3.5-3.3.6).

The cam's ribs drive a turret whose rollers stand radially on it, their axes in the turret's
plane; the turret's axis is perpendicular to the cam's. One index per cam turn, as for the
barrel cam (geometry.indexing).

Frames (Fig 3-27, Eq 3-33). The cam axis is x (i); the turret axis is z (k) through (0, -c1, 0);
roller Gn's axis is u2 = (lambda2, mu2, 0) = (-sin tau_p, cos tau_p, 0), and the point r2 along
it (from the turret's centre) is

    R4 = R2 + C1 = (-r2 sin tau_p, r2 cos tau_p - c1, 0),

r2 over the roller's length, centred on the pitch point at r2 = l. The ribs are given in the cam
frame at theta = 0, R8 = E^{i(-theta)} R7. SI inside; vectorised over T and r2 (broadcast).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..arrays import Floats
from ..motion.laws import MotionLaw
from ..search import bisect_roots
from . import indexing
from .indexing import (FlankCurvature, Follower, index_step, section_curvature,
                       start_angle, to_cam_frame, vec, wrap_angle)

#: The flanks, as this module's callers name them (indexing.PRESSING: IW = 2 at +B6, and IW = 1).
PRESSING, RELEASING = indexing.PRESSING, indexing.RELEASING


@dataclass(frozen=True)
class RollerGearGeometry:
    """The data of one roller-gear indexer, SI units (book 3.3.5, 3.3.6)."""

    stops: int  # n
    threads: int  # Gm
    index_angle_rad: float  # theta_h
    center_distance_m: float  # c1, cam axis to turret axis
    pitch_radius_m: float  # l, turret axis to the roller's pitch point (mid-length)
    roller_radius_m: float  # b6
    roller_length_m: float  # along the roller axis, centred on the pitch point
    outer_radius_m: float  # r_c, the globoid's radius at its waist, on the line of centres
    length_m: float  # the cam's length along its axis, centred on the turret's plane
    law: MotionLaw
    hand: str = "right"  # right: LH = 0, tau_h > 0; left: LH = 1, tau_h < 0

    @property
    def tau_h(self) -> float:
        """Signed turret angle of one index, +/- 2 pi / n (Eq 3-32)."""
        return index_step(self.stops, self.hand)

    def start_angle(self, Gn: Floats) -> Floats:
        """tau_0 of roller Gn [rad] (Eq 3-32)."""
        return start_angle(self.tau_h, self.threads, Gn)

    @property
    def roller_span_m(self) -> tuple[float, float]:
        """r2 at the roller's inner and outer ends: l -/+ half its length."""
        half = self.roller_length_m / 2.0
        return self.pitch_radius_m - half, self.pitch_radius_m + half

    @property
    def l_over_c(self) -> float:
        return self.pitch_radius_m / self.center_distance_m

    @property
    def turn_T(self) -> float:
        """T at the end of the cam's turn, 2 pi / theta_h (the dwell is 1 < T <= turn_T)."""
        return 2.0 * math.pi / self.index_angle_rad

    @property
    def waist_radius_m(self) -> float:
        """r2c = c1 - r_c: the blank's concave surface is the circle of this radius about the turret
        axis (in the turret's plane) turned about the cam axis, a globoid."""
        return self.center_distance_m - self.outer_radius_m

    def blank_radius(self, x: Floats) -> np.ndarray:
        """r_c(x) = c1 - sqrt(r2c^2 - x^2): the cam's outer radius as a function of x, the form Eq
        3-37 takes it in, the globoid through r_c on the line of centres (beyond the waist circle's
        reach, |x| > r2c, c1). The cam's end faces are not in it (`inside_blank`)."""
        x = np.asarray(x, dtype=float)
        return self.center_distance_m - np.sqrt(np.clip(self.waist_radius_m**2 - x**2, 0.0, None))

    def inside_blank(self, P: np.ndarray) -> np.ndarray:
        """Whether points (either frame: x and the distance from the cam axis are the same) lie in
        the cam's blank: between its end faces and within its globoidal surface."""
        x = P[..., 0]
        return (np.abs(x) <= self.length_m / 2.0) & (np.hypot(P[..., 1], P[..., 2]) <= self.blank_radius(x))


# The approximation (3.3.5) ----------------------------------------------------------------------


def approximate_pressure_angle(g: RollerGearGeometry, T: Floats, tau_0: Floats) -> np.ndarray:
    """psi [rad] of the pitch point: tan psi = (l / r) (tau_h / theta_h) v, r = c1 - l cos tau_p
    (Eq 3-29), r the pitch point's distance from the cam axis. Signed with tau_h (negative on a
    left-hand cam)."""
    f = follower(g, T, tau_0)
    r = g.center_distance_m - g.pitch_radius_m * np.cos(f.tau_p)
    return np.arctan(g.pitch_radius_m / r * f.rate / g.index_angle_rad)


def l_over_c_for(pressure_angle_rad: float, tau_h: float, theta_h: float, v_m: float) -> float:
    """l / c1 of a single-thread cam whose main rib reaches psi_m (Eq 3-30):
    tan psi_m = l / (c - l) (tau_h / theta_h) v_m, so l / c = k / (1 + k) with
    k = tan psi_m theta_h / (tau_h v_m). The largest psi is where v / r is: at T = 0.5 on a
    symmetric law, where the main rib's pitch point crosses the line of centres (r = c - l)."""
    if not (0.0 < pressure_angle_rad < math.pi / 2 and tau_h > 0 and theta_h > 0 and v_m > 0):
        raise ValueError("Eq 3-30 needs 0 < psi_m < 90 deg and positive tau_h, theta_h and v_m")
    k = math.tan(pressure_angle_rad) * theta_h / (tau_h * v_m)
    return k / (1.0 + k)


def size_for(pressure_angle_rad: float, stops: int, theta_h: float, v_m: float, *,
             center_distance_m: float | None = None, pitch_radius_m: float | None = None) -> tuple[float, float]:
    """(l, c1) [m] for a largest pressure angle (Eq 3-30), from whichever of the centre distance
    c1 and the pitch radius l is given."""
    ratio = l_over_c_for(pressure_angle_rad, 2.0 * math.pi / stops, theta_h, v_m)
    if (center_distance_m is None) == (pitch_radius_m is None):
        raise ValueError("give the centre distance or the pitch radius, one of them")
    if center_distance_m is not None:
        return ratio * center_distance_m, center_distance_m
    assert pitch_radius_m is not None
    return pitch_radius_m, pitch_radius_m / ratio


# The exact solution (3.3.6) ---------------------------------------------------------------------


def follower(g: RollerGearGeometry, T: Floats, tau_0: Floats) -> Follower:
    """tau_p, tau', tau'' of the roller starting at tau_0 (Eq 3-31, 3-32)."""
    return indexing.follower(g.law, g.tau_h, T, tau_0)


def roller_point(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats) -> np.ndarray:
    """R4 = R2 + C1 = (-r2 sin tau_p, r2 cos tau_p - c1, 0), moving frame (Eq 3-33)."""
    f = follower(g, T, tau_0)
    r2 = np.asarray(r2, dtype=float)
    return vec(-r2 * np.sin(f.tau_p), r2 * np.cos(f.tau_p) - g.center_distance_m, 0.0)


def path_velocity(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats) -> np.ndarray:
    """E^{i theta} dR5/dT = -theta' J3^i R4 + tau' J3^k R2 = (-tau' y2, tau' x2, -theta' y4)
    (Eq 3-34, 3-35): the roller axis point's velocity against the cam, moving frame."""
    f = follower(g, T, tau_0)
    r2 = np.asarray(r2, dtype=float)
    x2, y2 = -r2 * np.sin(f.tau_p), r2 * np.cos(f.tau_p)
    return vec(-f.rate * y2, f.rate * x2, -g.index_angle_rad * (y2 - g.center_distance_m))


def contact_angle(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats) -> np.ndarray:
    """phi [rad], the direction of B6 = E^{u2 phi}(b6 k) about the roller axis, from k (Eq 3-36):
    B6 is normal to the path's velocity, tan phi = theta' y4 / (-tau' r2); 0 <= phi <= pi/2 on a
    right-hand cam (LH = 0), -pi/2 <= phi <= 0 on a left-hand one (the quadrant rule by hand)."""
    f = follower(g, T, tau_0)
    r2 = np.asarray(r2, dtype=float)
    y4 = r2 * np.cos(f.tau_p) - g.center_distance_m
    s = 1.0 if g.hand == "right" else -1.0
    return np.arctan2(-s * g.index_angle_rad * y4, s * f.rate * r2)


def contact_offset(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """+B6 towards the pressing flank (IW = 2), -B6 towards the releasing one (IW = 1):
    B6 = b6 (mu2 sin phi, -lambda2 sin phi, cos phi) (Eq 3-33), moving frame."""
    phi = contact_angle(g, T, r2, tau_0)
    tau_p = follower(g, T, tau_0).tau_p
    lam, mu = -np.sin(tau_p), np.cos(tau_p)
    b6 = g.roller_radius_m * flank
    return vec(mu * b6 * np.sin(phi), -lam * b6 * np.sin(phi), b6 * np.cos(phi))


def flank_points(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """R8 = E^{i(-theta)} (R4 +/- B6): the rib's flank in the cam frame at theta = 0 (Eq 3-33)."""
    R7 = roller_point(g, T, r2, tau_0) + contact_offset(g, T, r2, tau_0, flank)
    return to_cam_frame(g.index_angle_rad * np.asarray(T, dtype=float), R7)


def pressure_angle(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats) -> np.ndarray:
    """psi [rad] at r2 along the roller: the angle between the contact normal (-B6) and the
    roller's direction of travel (k x u2, in the turret's plane), s pi/2 - phi with s the sign of
    tau_h; Eq 3-38 gives it as phi - pi/2 on the releasing flank, the same line the other way.
    tan psi = (r2 / r) (tau_h / theta_h) v with r = c1 - r2 cos tau_p: Eq 3-29 with r2 for l
    (the book's remark after Eq 3-38), signed as Eq 3-29 is."""
    s = 1.0 if g.hand == "right" else -1.0
    return wrap_angle(s * math.pi / 2.0 - contact_angle(g, T, r2, tau_0))


def outer_edge_r2(g: RollerGearGeometry, T: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """r2 of the flank's outer edge: the root of f(r2) = sqrt(y7^2 + z7^2) - r_c(x7) (Eq 3-37), where
    the contact line leaves the cam's globoidal surface (`blank_radius`); nan where it does not
    cross it over the roller's length. The cam's end faces may cut the flank before it (where
    |x7| > length / 2 the contact point is off the cam, `inside_blank`)."""
    T = np.asarray(T, dtype=float)

    def f(r2: np.ndarray) -> np.ndarray:
        R7 = roller_point(g, T, r2, tau_0) + contact_offset(g, T, r2, tau_0, flank)
        return np.hypot(R7[..., 1], R7[..., 2]) - g.blank_radius(R7[..., 0])

    # the contact point nears the cam axis as r2 grows (y4 = r2 cos tau_p - c1 rises towards 0):
    # f falls over the roller's length, from outside the cam at the inner end to inside it
    lo, hi = g.roller_span_m
    return bisect_roots(f, np.full_like(T, lo), np.full_like(T, hi), tol=1e-13)


def path_acceleration(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats) -> np.ndarray:
    """E^{i theta} d2R5/dT2 = -theta'^2 J2^i R4 - 2 theta' tau' J3^i J3^k R2 + tau'' J3^k R2
    - tau'^2 J2^k R2 (Eq 3-39, theta'' = 0), moving frame."""
    f = follower(g, T, tau_0)
    r2 = np.asarray(r2, dtype=float)
    th = g.index_angle_rad
    x2, y2 = -r2 * np.sin(f.tau_p), r2 * np.cos(f.tau_p)
    y4 = y2 - g.center_distance_m
    J2i_R4 = vec(0.0, y4, 0.0)  # the part of R4 across the cam axis (z4 = 0)
    JiJk_R2 = vec(0.0, 0.0, x2)  # i x (k x R2)
    Jk_R2, J2k_R2 = vec(-y2, x2, 0.0), vec(x2, y2, 0.0)
    return (-th**2 * J2i_R4 - 2.0 * th * f.rate[..., None] * JiJk_R2 + f.accel[..., None] * Jk_R2
            - (f.rate**2)[..., None] * J2k_R2)


def path_curvature(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats) -> tuple[np.ndarray, np.ndarray]:
    """(rho, n): the radius of curvature of the roller axis point's path against the cam and the
    unit normal towards its centre, C_v = 1/rho = a / |S|^2 with a n = J2^v E^{i theta} R5''
    (Eq 3-40, 3-41), moving frame."""
    return indexing.path_curvature(path_velocity(g, T, r2, tau_0), path_acceleration(g, T, r2, tau_0))


def book_flank_radius(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """rho_p = |J2^{u2}(-rho n) -/+ B6| (Eq 3-42 as printed, as Eq 3-28 of the barrel cam): the
    path's centre of curvature seen from the contact point, projected into the roller's section.
    Shown beside `flank_section_radius`, the flank's own radius there (docs/errata.md, Eq 3-28)."""
    rho, n = path_curvature(g, T, r2, tau_0)
    w = rho[..., None] * n - contact_offset(g, T, r2, tau_0, flank)
    tau_p = follower(g, T, tau_0).tau_p
    u2 = vec(-np.sin(tau_p), np.cos(tau_p), 0.0)
    w = w - np.sum(w * u2, -1)[..., None] * u2
    return np.linalg.norm(w, axis=-1)


def flank_section_radius(g: RollerGearGeometry, T: Floats, r2: Floats, tau_0: Floats, flank: int) -> FlankCurvature:
    """The flank's radius of curvature in the roller's section (the plane normal to the roller
    axis u2 through the contact point), and undercut (`indexing.section_curvature`), of the exact
    flank R8(T, r2) (Eq 3-33)."""

    def u2(t: np.ndarray, s: np.ndarray) -> np.ndarray:
        tau_p = follower(g, t, tau_0).tau_p + 0.0 * s
        return vec(-np.sin(tau_p), np.cos(tau_p), 0.0)

    return section_curvature(g.index_angle_rad, lambda t, s: roller_point(g, t, s, tau_0),
                             lambda t, s: contact_offset(g, t, s, tau_0, flank), u2, np.asarray(T), np.asarray(r2))

