"""What the right-angle indexers share, the barrel cam (book 3.3.4) and the roller-gear cam
(3.3.6): one index per cam turn, the turret's rollers numbered by Eq 3-9 (3-32), and the cam
frame.

The cam turns through theta = theta_h T while the turret turns through tau_p = tau_0 +
tau_h S(T) (Eq 3-13, 3-20, 3-31, 3-32); a point P of the frame turned with the cam by theta is
E^{i(-theta)} P in the cam frame at theta = 0 (Eq 3-21, 3-33). SI, vectorised over T.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..arrays import Floats
from ..motion.laws import MotionLaw


#: The flanks (Eq 3-21, 3-33): the one the roller presses during the index (IW = 2), at +B6, and
#: the releasing one (IW = 1).
PRESSING, RELEASING = +1, -1


def index_step(stops: int, hand: str) -> float:
    """Signed turret angle of one index tau_h = +/- 2 pi / n [rad] (Eq 3-8, 3-32): + for a
    right-hand cam (LH = 0), - for a left-hand one."""
    return (2.0 * math.pi / stops) * (1.0 if hand == "right" else -1.0)


def start_angle(tau_h: float, threads: int, Gn: Floats) -> Floats:
    """tau_0 of roller Gn [rad]: tau_h / Gm (Gn - 2.5) (Eq 3-9, 3-32)."""
    return tau_h / threads * (np.asarray(Gn, dtype=float) - 2.5)


def main_rollers(threads: int) -> np.ndarray:
    """The rollers Gn (of Eq 3-9's 1 .. Gm + 2) that cross the line of centres (tau_p = 0) during
    the index: tau_0 <= 0 <= tau_0 + tau_h. Gn = 2 of a single thread (3.3.2: roller II's groove,
    or rib, is the main one, the others secondary)."""
    Gn = np.arange(1, threads + 3)
    share = (Gn - 2.5) / threads  # tau_0 / tau_h
    return Gn[(share <= 0.0) & (share >= -1.0)]


@dataclass(frozen=True)
class Follower:
    """tau_p and its T-derivatives tau' = tau_h v, tau'' = tau_h a (Eq 3-13, 3-20, 3-32)."""

    tau_p: np.ndarray
    rate: np.ndarray
    accel: np.ndarray


def follower(law: MotionLaw, tau_h: float, T: Floats, tau_0: Floats) -> Follower:
    """The turret angle of the roller starting at tau_0, over the cam turn (dwell for T > 1)."""
    k = law(np.asarray(T, dtype=float))
    return Follower(tau_0 + tau_h * k.S, tau_h * k.v, tau_h * k.a)


def vec(x: Floats, y: Floats, z: Floats) -> np.ndarray:
    """Components broadcast together into vectors (..., 3)."""
    x, y, z = np.broadcast_arrays(x, y, z)
    return np.stack([x, y, z], -1)


def to_cam_frame(theta: Floats, P: np.ndarray) -> np.ndarray:
    """E^{i(-theta)} P: points of the frame turned by theta, in the cam frame at theta = 0."""
    c, s = np.cos(theta), np.sin(theta)
    return vec(P[..., 0], c * P[..., 1] + s * P[..., 2], -s * P[..., 1] + c * P[..., 2])


def wrap_angle(angle: Floats) -> np.ndarray:
    """An angle between two directions, in [-pi, pi)."""
    return np.remainder(np.asarray(angle, dtype=float) + math.pi, 2.0 * math.pi) - math.pi


#: Steps of the central differences of a flank surface: in T, and along the roller [m].
_DT, _DL = 1e-4, 1e-5

#: A flank, or a unit vector field over it, as a function of (T, the place along the roller).
Surface = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class FlankCurvature:
    """A flank's curvature in the roller's section, for Hertz and for undercut."""

    radius_m: np.ndarray  # signed: + convex towards the roller, - concave (hugging it)
    undercut: np.ndarray  # the envelope folds over itself here: the roller cannot pass


def _derivatives(R: Surface, T: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, ...]:
    """R_T, R_s, R_TT, R_Ts, R_ss by central differences."""
    R0 = R(T, s)
    R_T = (R(T + _DT, s) - R(T - _DT, s)) / (2 * _DT)
    R_s = (R(T, s + _DL) - R(T, s - _DL)) / (2 * _DL)
    R_TT = (R(T + _DT, s) - 2 * R0 + R(T - _DT, s)) / _DT**2
    R_ss = (R(T, s + _DL) - 2 * R0 + R(T, s - _DL)) / _DL**2
    R_Ts = (R(T + _DT, s + _DL) - R(T + _DT, s - _DL) - R(T - _DT, s + _DL) + R(T - _DT, s - _DL)) / (4 * _DT * _DL)
    return R_T, R_s, R_TT, R_Ts, R_ss


def section_curvature(theta_h: float, axis_point: Surface, offset: Surface, axis: Surface, T: np.ndarray,
                      s: np.ndarray) -> FlankCurvature:
    """The radius of curvature in the roller's section of the flank R8 = E^{i(-theta)} (R4 + B6)
    over (T, s), s the place along the roller, given in the turned frame by its roller axis point
    R4(T, s), the contact offset +/-B6(T, s) and the roller axis direction (Eq 3-21, 3-33). The
    section, the plane normal to the roller axis through the contact point, holds the contact
    normal (B6 is normal to the axis), so it cuts a normal section, whose curvature is the normal
    curvature II(w, w) / I(w, w) of the flank surface in the direction w = B6 x axis (Euler,
    Meusnier); the surface's derivatives are central differences of the exact flank. Undercut is
    where the parametrisation's orientation (R_T x R_s) . B6 turns against that in the middle of
    the dwell, where the flank is a plain surface of revolution about the cam axis: the envelope
    has a cusp there."""
    T, s = np.broadcast_arrays(np.asarray(T, dtype=float), np.asarray(s, dtype=float))

    def flank(t: np.ndarray, x: np.ndarray) -> np.ndarray:
        return to_cam_frame(theta_h * t, axis_point(t, x) + offset(t, x))

    def normal(t: np.ndarray, x: np.ndarray) -> np.ndarray:
        B6 = offset(t, x)
        return to_cam_frame(theta_h * t, B6 / np.linalg.norm(B6, axis=-1, keepdims=True))

    R_T, R_s, R_TT, R_Ts, R_ss = _derivatives(flank, T, s)
    d_hat = normal(T, s)
    w = np.cross(d_hat, to_cam_frame(theta_h * T, axis(T, s)))
    # w = alpha R_T + beta R_s (w lies in the tangent plane), from the 2x2 normal equations
    E, F, G = (np.sum(a * b, -1) for a, b in ((R_T, R_T), (R_T, R_s), (R_s, R_s)))
    p, q = np.sum(w * R_T, -1), np.sum(w * R_s, -1)
    det = E * G - F * F
    alpha, beta = ((G * p - F * q) / det)[..., None], ((E * q - F * p) / det)[..., None]
    second = alpha**2 * R_TT + 2 * alpha * beta * R_Ts + beta**2 * R_ss
    kappa = np.sum(second * d_hat, -1) / np.sum(w * w, -1)
    with np.errstate(divide="ignore"):
        radius = 1.0 / kappa
    orientation = np.sign(np.sum(np.cross(R_T, R_s) * d_hat, -1))
    T_dwell = np.full_like(T, 0.5 * (1.0 + 2.0 * math.pi / theta_h))
    D_T, D_s, *_ = _derivatives(flank, T_dwell, s)
    regular = np.sign(np.sum(np.cross(D_T, D_s) * normal(T_dwell, s), -1))
    return FlankCurvature(radius, orientation != regular)


def path_curvature(v: np.ndarray, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(rho, n) of a path with velocity v and acceleration a: the radius of curvature
    |v|^2 / |a across v| and the unit normal towards its centre (Eq 3-26/3-27, 3-40/3-41)."""
    speed2 = np.sum(v * v, -1)
    a_across = a - (np.sum(a * v, -1) / speed2)[..., None] * v
    size = np.linalg.norm(a_across, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return speed2 / size, a_across / size[..., None]
