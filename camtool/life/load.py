"""The load a cam follower carries over one indexing cycle (book 4.4.1, Eq 4-12..4-15).

During the index the output torque is the inertia torque of the law, scaled by the clearance
factor a4, plus friction and the external torque; during the dwell it is the dwell torque.
The roller carries it at its pitch radius l under the pressure angle phi: Q = |T| / (l cos phi).
The equivalent load weights Q^p by cam angle, as Eq 4-13 does.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..arrays import Floats

from ..motion.piecewise import MotionCurve

#: phi(T, torque, indexing) [rad]: the follower's pressure angle over the cycle, from the cam
#: that carries the torque (the flank of its sense while indexing).
PressureAngle = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class LoadHistory:
    """Torque on the output and normal load on the follower over one cycle of the cam."""

    cam_angle_rad: np.ndarray  # 0 .. cycle, uniformly sampled
    torque_Nm: np.ndarray
    roller_load_N: np.ndarray
    index_fraction: float  # share of the cycle spent indexing (beta / 360)

    @property
    def peak_index_load_N(self) -> float:
        n = int(round(self.index_fraction * (len(self.cam_angle_rad) - 1)))
        return float(np.max(self.roller_load_N[: n + 1]))


def output_torque(law: MotionCurve, T: Floats, output_angle_rad: float, index_time_s: float, inertia_kgm2: float,
                  M_F: float, M_L: float, a4: float = 1.0) -> np.ndarray:
    """Output torque during the index at dimensionless times T [N*m]:
    a4 J tau_h a(T)/t1^2 + M_F sign(v) + M_L (Eq 5-8..5-11 along the index, Eq 4-16's a4)."""
    k = law(T)
    alpha = output_angle_rad * k.a / index_time_s**2
    return a4 * inertia_kgm2 * alpha + M_F * np.sign(k.v) + M_L


def cycle_history(
    law: MotionCurve, index_fraction: float, output_angle_rad: float, index_time_s: float, inertia_kgm2: float,
    M_F: float, M_L: float, M_P: float, pitch_radius_m: float, pressure_angle_rad: float | PressureAngle,
    rollers_in_contact: int = 1, a4: float = 1.0, cycle_angle_rad: float = 2.0 * np.pi, samples: int = 4001,
) -> LoadHistory:
    """Sample one cycle (`cycle_angle_rad` of cam, half a turn for 6- and 8-stop cams):
    the index over the first `index_fraction` of it, then the dwell. `pressure_angle_rad` is
    one angle, or a function phi(T, torque, indexing) of the flank that carries the torque."""
    u = np.linspace(0.0, 1.0, samples)
    T = u / index_fraction
    indexing = T <= 1.0
    torque = np.where(
        indexing,
        output_torque(law, np.minimum(T, 1.0), output_angle_rad, index_time_s, inertia_kgm2, M_F, M_L, a4),
        M_P,
    )
    if callable(pressure_angle_rad):  # a history: phi(T, torque, indexing)
        phi = pressure_angle_rad(np.minimum(T, 1.0), torque, indexing)
    else:
        phi = np.full_like(torque, pressure_angle_rad)
    Q = np.abs(torque) / (pitch_radius_m * np.cos(phi) * rollers_in_contact)
    return LoadHistory(cycle_angle_rad * u, torque, Q, index_fraction)


def equivalent_load(history: LoadHistory, p: float) -> float:
    """P_m = (1/N integral P^p dN)^(1/p) with dN proportional to cam angle (Eq 4-12)."""
    q = history.roller_load_N ** p
    mean = np.trapezoid(q, history.cam_angle_rad) / (history.cam_angle_rad[-1] - history.cam_angle_rad[0])
    return float(mean ** (1.0 / p))


def book_two_level(P1: float, index_fraction: float, p: float) -> tuple[float, float]:
    """The book's simplifications with the peak index load P1 (Eq 4-13 and 4-15):
    P1 over the index and P1^p/20 over the dwell; and P1 over the index only."""
    eq_4_13 = (index_fraction + (1.0 - index_fraction) / 20.0) ** (1.0 / p) * P1
    eq_4_15 = index_fraction ** (1.0 / p) * P1
    return eq_4_13, eq_4_15
