"""The barrel (cylindrical) cam of a right-angle indexer (book 3.3.2-3.3.4).

A cam turning about its axis drives a turret of rollers through a groove (or rib) on its
cylinder; the turret's axis is perpendicular to the cam's. One index per cam turn: while the cam
turns through theta_h the turret turns through tau_h = 2 pi / n; in the rest of the turn it dwells.

Frames (Fig 3-23, Eq 3-15; docs/barrel.md). The cam axis is x (i); the turret axis is parallel
to z (k) through (0, -c, 0). Roller Gn's centre, at a point l3 along its axis (which is parallel
to z), is

    R4 = (-b2 sin tau_p, b2 cos tau_p - c, l3),   tau_p = tau_0 + tau_h S(T),   theta = theta_h T,

with tau_0 of Eq 3-9. The groove is given in the cam frame at theta = 0: a point P of the
moving frame is E^{i(-theta)} P there (Eq 3-21). Derivatives are taken in T: theta' = theta_h,
tau' = tau_h v, tau'' = tau_h a (Eq 3-20). A right-hand cam has tau_h > 0, a left-hand one
tau_h < 0 (3.3.4 (1)); theta_h > 0, the cam turning towards the viewer.

SI inside: lengths in m, angles in rad; every function is vectorised over T and l3 (broadcast).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..arrays import Floats
from ..motion.laws import MotionLaw
from ..search import bisect_roots
from . import indexing
from .indexing import (FlankCurvature, Follower, index_step, main_rollers, section_curvature,
                       start_angle, to_cam_frame, vec, wrap_angle)

#: The flanks, as this module's callers name them (indexing.PRESSING: IW = 2 at +B6, and IW = 1).
PRESSING, RELEASING = indexing.PRESSING, indexing.RELEASING


@dataclass(frozen=True)
class BarrelGeometry:
    """The data of one barrel indexer, SI units (book 3.3.2, 3.3.4)."""

    stops: int  # n
    threads: int  # Gm: rollers = Gm n
    index_angle_rad: float  # theta_h, cam angle of one index
    center_distance_m: float  # c, cam axis to turret axis
    pitch_radius_m: float  # b2 = R_r, turret axis to roller axes
    roller_radius_m: float  # b6
    roller_length_m: float  # along the roller axis
    effective_radius_m: float  # R_c = l3 at the roller's mid-length
    outer_radius_m: float  # r_c, the cam's cylinder
    groove_depth_m: float  # the groove bottom is at r_c - depth
    law: MotionLaw
    hand: str = "right"  # right: tau_h > 0; left: tau_h < 0

    @property
    def tau_h(self) -> float:
        """Signed turret angle of one index, 2 pi / n (Eq 3-8; + right hand, - left hand)."""
        return index_step(self.stops, self.hand)

    @property
    def rollers(self) -> int:
        return self.threads * self.stops

    @property
    def kp(self) -> float:
        """Aspect ratio of the developed cam curve (Eq 3-10), tau_h R_r / (theta_h R_c) > 0."""
        return aspect_ratio(abs(self.tau_h), self.index_angle_rad, self.pitch_radius_m, self.effective_radius_m)

    @property
    def grooves(self) -> np.ndarray:
        """The rollers that meet the cam in one index, numbered as Eq 3-9 numbers them: Gn = 1 ..
        Gm + 2, and beyond on either side while a roller still reaches the cam (on a turret of
        many stops, such as 11.1's 18, more rollers than Gm + 2 are in the groove)."""
        lo, hi = 1, self.threads + 2
        while self.meets_cam(lo - 1):
            lo -= 1
        while self.meets_cam(hi + 1):
            hi += 1
        return np.arange(lo, hi + 1)

    def meets_cam(self, Gn: int) -> bool:
        """Whether roller Gn's side comes within the cam's cylinder at the groove bottom's l3 during
        its index, on the turret's half towards the cam."""
        tau_p = self.start_angle(Gn) + self.tau_h * np.linspace(0.0, 1.0, 91)
        y4 = self.pitch_radius_m * np.cos(tau_p) - self.center_distance_m
        reach = np.hypot(np.maximum(np.abs(y4) - self.roller_radius_m, 0.0), self.outer_radius_m - self.groove_depth_m)
        return bool(np.any((reach < self.outer_radius_m) & (np.cos(tau_p) > 0.0)))

    @property
    def main_grooves(self) -> np.ndarray:
        return main_grooves(self.threads)

    def start_angle(self, Gn: Floats) -> Floats:
        """tau_0 of roller Gn [rad] (Eq 3-9, Eq 3-13): tau_h / Gm (Gn - 2.5)."""
        return start_angle(self.tau_h, self.threads, Gn)

    @property
    def contact_band_m(self) -> tuple[float, float]:
        """The stretch of l3 where the roller meets a flank: the part of its length inside the
        groove, between the groove bottom and the cam's cylinder."""
        half = self.roller_length_m / 2.0
        return (max(self.effective_radius_m - half, self.outer_radius_m - self.groove_depth_m),
                min(self.effective_radius_m + half, self.outer_radius_m))

    @property
    def turn_T(self) -> float:
        """T at the end of the cam's turn, 2 pi / theta_h (the dwell is 1 < T <= turn_T)."""
        return 2.0 * math.pi / self.index_angle_rad


def main_grooves(threads: int) -> np.ndarray:
    """The grooves whose roller crosses the middle (tau_p = 0, the line of centres) during the
    index (`indexing.main_rollers`): Gn = 2 of a single groove (3.3.2)."""
    return main_rollers(threads)


# The planar approximation (3.3.2) ---------------------------------------------------------------


def aspect_ratio(tau_h: float, theta_h: float, pitch_radius: float, effective_radius: float) -> float:
    """kp = tau_h R_r / (theta_h R_c) (Eq 3-10): the arc a roller runs in one index over the arc
    of the groove at the effective radius."""
    return tau_h * pitch_radius / (theta_h * effective_radius)


def approximate_pressure_angle(law: MotionLaw, kp: float, tau_h: float, tau_0: Floats, T: Floats) -> np.ndarray:
    """psi = phi - tau_p with tan phi = kp v cos tau_p / (1 - kp v sin tau_p) [rad] (Eq 3-10), for
    a roller starting at tau_0 on a right-hand cam (tau_h, kp > 0; a left-hand cam is its mirror)."""
    k = law(np.asarray(T, dtype=float))
    tau_p = tau_0 + tau_h * k.S
    phi = np.arctan2(kp * k.v * np.cos(tau_p), 1.0 - kp * k.v * np.sin(tau_p))
    return wrap_angle(phi - tau_p)


def groove_approximation(g: BarrelGeometry, Gn: Floats, T: Floats) -> np.ndarray:
    """Eq 3-10 for groove Gn of the cam at its effective radius, on the right-hand cam (a
    left-hand cam is its mirror, so its angles compare with these)."""
    tau_h = abs(g.tau_h)
    return approximate_pressure_angle(g.law, g.kp, tau_h, tau_h / g.threads * (np.asarray(Gn, dtype=float) - 2.5), T)


def straight_follower_pressure_angle(law: MotionLaw, kp: float, T: Floats) -> np.ndarray:
    """tan phi = kp v [rad] (Eq 3-11): the barrel cam with a straight-line follower."""
    return np.arctan(kp * law(np.asarray(T, dtype=float)).v)


def nominal_pressure_angle(kp: float, Cv: float) -> float:
    """psi_sm = atan(kp v_m) [rad] (Eq 3-12), v_m = Cv the law's largest velocity."""
    return math.atan(kp * Cv)


def largest_main_groove_pressure_angle(law: MotionLaw, kp: float, stops: int, threads: int,
                                       samples: int = 4001) -> float:
    """The largest |psi| of Eq 3-10 on the main grooves (`main_grooves`) over the index [rad]:
    psi_m of Fig 3-20 and Fig 3-21."""
    tau_h = 2.0 * math.pi / stops
    T = np.linspace(0.0, 1.0, samples)
    Gn = main_grooves(threads)[:, None]
    psi = approximate_pressure_angle(law, kp, tau_h, tau_h / threads * (Gn - 2.5), T[None, :])
    return float(np.max(np.abs(psi)))


def aspect_ratio_for(law: MotionLaw, pressure_angle_rad: float, stops: int, threads: int) -> float:
    """The kp whose main-groove pressure angle psi_m (Eq 3-10) is `pressure_angle_rad`: Fig 3-21
    read backwards. psi_m grows with kp from the dwell's tau_h / (2 Gm) towards 90 deg."""
    from scipy.optimize import brentq

    dwell = math.pi / (stops * threads)  # |tau_0| of the main groove's end, its psi at v = 0

    def excess(kp: float) -> float:
        return largest_main_groove_pressure_angle(law, kp, stops, threads) - pressure_angle_rad

    if pressure_angle_rad <= dwell + 1e-9:
        raise ValueError(f"a largest pressure angle of {math.degrees(pressure_angle_rad):.1f} deg is at or below "
                         f"the dwell's {math.degrees(dwell):.1f} deg (180/(n Gm)), which no kp reaches")
    hi = 1.0
    while excess(hi) < 0:
        hi *= 2.0
        if hi > 1e3:
            raise ValueError("no aspect ratio reaches that pressure angle")
    return float(brentq(excess, 1e-9, hi, xtol=1e-12))


def effective_radius_for(law: MotionLaw, pressure_angle_rad: float, stops: int, threads: int,
                         index_angle_rad: float, pitch_radius: float) -> float:
    """R_c = tau_h R_r / (theta_h kp) for the kp of `aspect_ratio_for` (Fig 3-21)."""
    kp = aspect_ratio_for(law, pressure_angle_rad, stops, threads)
    return (2.0 * math.pi / stops) * pitch_radius / (index_angle_rad * kp)


# The exact solution (3.3.4) ---------------------------------------------------------------------


def follower(g: BarrelGeometry, T: Floats, tau_0: Floats) -> Follower:
    """The turret angle of the roller starting at tau_0, over the cam turn (dwell for T > 1)."""
    return indexing.follower(g.law, g.tau_h, T, tau_0)


def roller_centre(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats) -> np.ndarray:
    """R4 = L3 + B2 + C1 = (-b2 sin tau_p, b2 cos tau_p - c, l3), moving frame (Eq 3-15)."""
    f = follower(g, T, tau_0)
    b2, c = g.pitch_radius_m, g.center_distance_m
    return vec(-b2 * np.sin(f.tau_p), b2 * np.cos(f.tau_p) - c, np.asarray(l3, dtype=float))


def path_velocity(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats) -> np.ndarray:
    """E^{i theta} dR5/dT = -theta' J3^i R4 + dR4/dT = (-tau' y2, theta' z4 + tau' x2,
    -theta' y4) (Eq 3-16, 3-17): the roller centre's velocity against the cam."""
    f = follower(g, T, tau_0)
    R4 = roller_centre(g, T, l3, tau_0)
    b2 = g.pitch_radius_m
    x2, y2 = -b2 * np.sin(f.tau_p), b2 * np.cos(f.tau_p)
    th = g.index_angle_rad
    return vec(-f.rate * y2, th * R4[..., 2] + f.rate * x2, -th * R4[..., 1])


def path_acceleration(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats) -> np.ndarray:
    """E^{i theta} d2R5/dT2 = -theta'^2 J2^i R4 - 2 theta' J3^i dR4/dT + tau'' J3^k B2
    - tau'^2 J2^k B2 (Eq 3-25, theta'' = 0)."""
    f = follower(g, T, tau_0)
    R4 = roller_centre(g, T, l3, tau_0)
    b2, th = g.pitch_radius_m, g.index_angle_rad
    x2, y2 = -b2 * np.sin(f.tau_p), b2 * np.cos(f.tau_p)
    dR4 = vec(-f.rate * y2, f.rate * x2, 0.0)  # J3^k B2 tau'
    J2i_R4 = vec(0.0, R4[..., 1], R4[..., 2])  # the part of R4 across the cam axis
    J3i_dR4 = vec(0.0, -dR4[..., 2], dR4[..., 1])  # i x dR4
    J3k_B2 = vec(-y2, x2, 0.0)
    J2k_B2 = vec(x2, y2, 0.0)
    return (-th**2 * J2i_R4 - 2.0 * th * J3i_dR4 + f.accel[..., None] * J3k_B2
            - (f.rate**2)[..., None] * J2k_B2)


def contact_angle(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats) -> np.ndarray:
    """phi [rad], the direction of B6 from the roller centre to the pressing flank, measured from
    i in the roller's section (Eq 3-18, 3-19): B6 is normal to the path's velocity,
    tan phi = tau' b2 cos tau_p / (theta' l3 - tau' b2 sin tau_p); 0 <= phi <= pi/2 on a
    right-hand cam, pi/2 <= phi <= pi on a left-hand one (the quadrant rule by hand)."""
    v = path_velocity(g, T, l3, tau_0)
    sense = 1.0 if g.hand == "right" else -1.0  # which of the two normals presses
    return np.arctan2(sense * -v[..., 0], sense * v[..., 1])


def contact_offset(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """+B6 on the pressing flank, -B6 on the releasing one (Eq 3-18, 3-21), moving frame."""
    phi = contact_angle(g, T, l3, tau_0)
    b6 = g.roller_radius_m * flank
    return vec(b6 * np.cos(phi), b6 * np.sin(phi), 0.0)


def flank_points(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """R8 = E^{i(-theta)} (R4 +/- B6): the flank in the cam frame at theta = 0 (Eq 3-21)."""
    R7 = roller_centre(g, T, l3, tau_0) + contact_offset(g, T, l3, tau_0, flank)
    return to_cam_frame(g.index_angle_rad * np.asarray(T, dtype=float), R7)


def pressure_angle(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats) -> np.ndarray:
    """psi = phi - tau_p [rad] (Eq 3-23): the angle between the contact normal (-B6) and the
    roller's direction of travel (k x B2, times the sense of tau_h). A left-hand cam mirrors a
    right-hand one; its psi is given with the right-hand sign, so that both compare to Eq 3-10."""
    phi = contact_angle(g, T, l3, tau_0)
    tau_p = follower(g, T, tau_0).tau_p
    # the mirror image of Eq 3-23 through the roller's section for a left-hand cam
    return wrap_angle(phi - tau_p if g.hand == "right" else (math.pi - phi) + tau_p)


def path_curvature(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats) -> tuple[np.ndarray, np.ndarray]:
    """(rho, n): the radius of curvature of the roller-centre path against the cam and the unit
    normal towards its centre, C_v = 1/rho = |J2^v E^{i theta} R5''| / |E^{i theta} R5'|^2
    (Eq 3-26, 3-27), moving frame."""
    return indexing.path_curvature(path_velocity(g, T, l3, tau_0), path_acceleration(g, T, l3, tau_0))


def book_flank_radius(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """rho_p = |J2^k(-rho n -/+ B6)| (Eq 3-28 as printed): the path's centre of curvature
    projected into the roller's section. The path bends mostly round the cam axis, along the
    roller, so the projected centre lies near the roller and this is not the flank's radius
    (docs/errata.md); `flank_section_radius` is."""
    rho, n = path_curvature(g, T, l3, tau_0)
    v = rho[..., None] * n - contact_offset(g, T, l3, tau_0, flank)
    return np.hypot(v[..., 0], v[..., 1])


def flank_section_radius(g: BarrelGeometry, T: Floats, l3: Floats, tau_0: Floats, flank: int) -> FlankCurvature:
    """The flank's radius of curvature in the roller's section (the plane normal to the roller
    axis k through the contact point), and undercut (`indexing.section_curvature`), of the exact
    flank R8(T, l3) (Eq 3-21)."""
    return section_curvature(g.index_angle_rad, lambda t, s: roller_centre(g, t, s, tau_0),
                             lambda t, s: contact_offset(g, t, s, tau_0, flank),
                             lambda t, s: vec(0.0, 0.0, np.ones_like(t + s)), np.asarray(T), np.asarray(l3))


def outer_edge_l3(g: BarrelGeometry, T: Floats, tau_0: Floats, flank: int) -> np.ndarray:
    """l3 of the flank's outer edge: the root of f(l3) = sqrt(y7^2 + z7^2) - r_c (Eq 3-22), where
    the contact line leaves the cam's cylinder; nan where the roller does not reach the cam."""
    T = np.asarray(T, dtype=float)
    r_c = g.outer_radius_m

    def f(l3: np.ndarray) -> np.ndarray:
        R7 = roller_centre(g, T, l3, tau_0) + contact_offset(g, T, l3, tau_0, flank)
        return np.hypot(R7[..., 1], R7[..., 2]) - r_c

    # the contact point's distance from the cam axis grows with l3 (z7 = l3): bracket from the
    # cam axis's plane to beyond the cylinder, and bisect everywhere at once
    return bisect_roots(f, np.zeros_like(T), np.full_like(T, r_c + g.roller_radius_m), tol=1e-13)


def machining_coordinates(g: BarrelGeometry, T: Floats, Gn: int) -> dict[str, np.ndarray]:
    """theta, tau and the x, y of Eq 3-13, 3-14: the cutter follows roller Gn's axis, at
    x = R_r sin tau_p along the cam axis and y = c - R_r cos tau_p across it (the arc correction:
    on a theta-x machine y follows x). Eq 3-14's x and y are -x4 and -y4 of Eq 3-15."""
    f = follower(g, T, g.start_angle(Gn))
    b2, c = g.pitch_radius_m, g.center_distance_m
    return {"theta": g.index_angle_rad * np.asarray(T, dtype=float), "tau": f.tau_p - g.start_angle(Gn),
            "tau_p": f.tau_p, "x": b2 * np.sin(f.tau_p), "y": c - b2 * np.cos(f.tau_p)}
