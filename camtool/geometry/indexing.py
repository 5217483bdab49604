"""What the right-angle indexers share, the barrel cam (book 3.3.4) and the roller-gear cam
(3.3.6): one index per cam turn, the turret's rollers numbered by Eq 3-9 (3-32), and the cam
frame.

The cam turns through theta = theta_h T while the turret turns through tau_p = tau_0 +
tau_h S(T) (Eq 3-13, 3-20, 3-31, 3-32); a point P of the frame turned with the cam by theta is
E^{i(-theta)} P in the cam frame at theta = 0 (Eq 3-21, 3-33). SI, vectorised over T.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..arrays import Floats
from ..motion.laws import MotionLaw


def index_step(stops: int, hand: str) -> float:
    """Signed turret angle of one index tau_h = +/- 2 pi / n [rad] (Eq 3-8, 3-32): + for a
    right-hand cam (LH = 0), - for a left-hand one."""
    return (2.0 * math.pi / stops) * (1.0 if hand == "right" else -1.0)


def start_angle(tau_h: float, threads: int, Gn: Floats) -> Floats:
    """tau_0 of roller Gn [rad]: tau_h / Gm (Gn - 2.5) (Eq 3-9, 3-32)."""
    return tau_h / threads * (np.asarray(Gn, dtype=float) - 2.5)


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
