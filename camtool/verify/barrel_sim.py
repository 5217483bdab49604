"""A barrel cam's solid checked by simulation (verify.roller_sim), sharing no code with its
synthesis: the turret's rollers stand parallel to the turret axis at the pitch radius, and the
cam has flanks between the groove's bottom and its cylinder."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .roller_sim import AXIS_POINTS
from .roller_sim import Turret as _Turret

if TYPE_CHECKING:
    from ..geometry.barrel import BarrelGeometry


@dataclass(frozen=True, kw_only=True)
class Turret(_Turret):
    """A barrel cam's turret (SI), with the cam's cylinder and groove bottom."""

    roller_span_m: tuple[float, float]  # the roller's extent along its axis (from the turret's plane)
    groove_bottom_m: float  # the cam radius of the groove bottom
    outer_radius_m: float

    @classmethod
    def of(cls, g: BarrelGeometry) -> Turret:
        """The mechanism's numbers from a barrel cam's data (its fields only: none of the
        synthesis's functions)."""
        return cls(stops=g.stops, threads=g.threads, index_angle_rad=g.index_angle_rad,
                   center_distance_m=g.center_distance_m, pitch_radius_m=g.pitch_radius_m,
                   roller_radius_m=g.roller_radius_m,
                   roller_span_m=(g.effective_radius_m - g.roller_length_m / 2.0,
                                  g.effective_radius_m + g.roller_length_m / 2.0),
                   groove_bottom_m=g.outer_radius_m - g.groove_depth_m, outer_radius_m=g.outer_radius_m,
                   law=g.law, hand=g.hand)

    def axes(self, theta: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every roller's axis point in the turret's plane and the axis direction (the turret
        axis), cam frame, at cam angle theta, and its turret angle."""
        tau = self.roller_angles(theta)
        centre = np.stack([-self.pitch_radius_m * np.sin(tau), self.pitch_radius_m * np.cos(tau) - self.center_distance_m,
                           np.zeros_like(tau)], -1)
        c, s = math.cos(theta), math.sin(theta)
        turn = np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])  # the cam turned back by theta
        return centre @ turn.T, turn @ np.array([0.0, 0.0, 1.0]), tau

    def along(self, tolerance: float) -> np.ndarray:
        lo, hi = max(self.roller_span_m[0], self.groove_bottom_m) + tolerance, self.roller_span_m[1]
        return np.linspace(lo, hi, AXIS_POINTS)

    def away(self, origins: np.ndarray) -> bool:
        return bool(np.min(np.hypot(origins[:, 1], origins[:, 2])) > self.outer_radius_m + self.roller_radius_m)

    def flank_here(self, touch: np.ndarray, tolerance: float) -> bool:
        """Between the groove's bottom and the cylinder."""
        return self.groove_bottom_m + tolerance < math.hypot(touch[1], touch[2]) < self.outer_radius_m - tolerance
