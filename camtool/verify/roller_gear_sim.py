"""A roller-gear cam's solid checked by simulation (verify.roller_sim), sharing no code with its
synthesis: the turret's rollers stand radially on it (Fig 3-27), and the cam has flanks inside its
globoidal blank, between the roller's outer end (the groove's bottom) and the blank's surface."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .roller_sim import AXIS_POINTS
from .roller_sim import Turret as _Turret

if TYPE_CHECKING:
    from ..geometry.roller_gear import RollerGearGeometry


@dataclass(frozen=True, kw_only=True)
class GloboidTurret(_Turret):
    """A roller-gear cam's turret (SI), with the cam's globoidal blank: between its end faces,
    outside the torus that the waist circle (radius c1 - r_c about the turret axis) sweeps about
    the cam axis."""

    roller_span_m: tuple[float, float]  # r2 at the roller's ends, from the turret axis
    waist_radius_m: float  # c1 - r_c
    length_m: float  # of the cam, along its axis

    @classmethod
    def of(cls, g: RollerGearGeometry) -> GloboidTurret:
        """The mechanism's numbers from a roller-gear cam's data (its fields only)."""
        half = g.roller_length_m / 2.0
        return cls(stops=g.stops, threads=g.threads, index_angle_rad=g.index_angle_rad,
                   center_distance_m=g.center_distance_m, pitch_radius_m=g.pitch_radius_m,
                   roller_radius_m=g.roller_radius_m, law=g.law, hand=g.hand,
                   roller_span_m=(g.pitch_radius_m - half, g.pitch_radius_m + half),
                   waist_radius_m=g.center_distance_m - g.outer_radius_m, length_m=g.length_m)

    def axes(self, theta: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The turret's centre and every roller's radial direction, cam frame, at cam angle theta,
        and their turret angles: the point s along a roller's axis is s from the turret axis."""
        tau = self.roller_angles(theta)
        radial = np.stack([-np.sin(tau), np.cos(tau), np.zeros_like(tau)], -1)
        c, s = math.cos(theta), math.sin(theta)
        turn = np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])  # the cam turned back by theta
        centre = turn @ np.array([0.0, -self.center_distance_m, 0.0])
        return np.broadcast_to(centre, radial.shape), radial @ turn.T, tau

    def along(self, tolerance: float) -> np.ndarray:
        """From the roller's inner end to a tolerance short of its outer end, the groove's bottom."""
        lo, hi = self.roller_span_m
        return np.linspace(lo, hi - tolerance, AXIS_POINTS)

    def _globoid(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(|x|, the distance from the waist circle's centre line) of points: in the blank where
        |x| <= length / 2 and the distance >= the waist radius, on the cam's side (R < c1)."""
        x, R = points[..., 0], np.hypot(points[..., 1], points[..., 2])
        return np.abs(x), np.where(R < self.center_distance_m, np.hypot(x, self.center_distance_m - R), 0.0)

    def away(self, origins: np.ndarray) -> bool:
        x, d = self._globoid(origins)
        b6 = self.roller_radius_m
        return not bool(np.any((x <= self.length_m / 2.0 + b6) & (d >= self.waist_radius_m - b6)))

    def flank_here(self, touch: np.ndarray, tolerance: float) -> bool:
        """In the blank, a tolerance clear of its surface and its end faces."""
        x, d = self._globoid(touch)
        return bool(x < self.length_m / 2.0 - tolerance and d > self.waist_radius_m + tolerance)
