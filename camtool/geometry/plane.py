"""Closed plane polylines: orientation, turning angles and corners, the primitives with which the
synthesis, the NC jobs and the verification read a contour (last point not repeated)."""

from __future__ import annotations

import numpy as np

from ..arrays import Floats

#: A vertex is a corner when it turns this many times more than both neighbours (a tip where
#: two rollers' paths meet, or a corner of a drawn contour), whatever the sampling.
SPIKE_RATIO = 3.0


def is_ccw(points: np.ndarray) -> bool:
    """Whether the closed polyline runs counter-clockwise (its signed area is positive; shapely)."""
    import shapely

    P = np.asarray(points, float)
    return bool(shapely.is_ccw(shapely.linearrings(np.vstack([P, P[:1]]))))


def rotations(alpha: Floats) -> np.ndarray:
    """The 2x2 matrices that turn by the angles alpha [rad] counter-clockwise: shape (..., 2, 2)."""
    c, s = np.cos(alpha), np.sin(alpha)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def turn_angles_deg(points: np.ndarray) -> np.ndarray:
    """Turning angle [deg] of the closed polyline at each vertex, in [0, 180]."""
    P = np.asarray(points, float)
    d_in = P - np.roll(P, 1, axis=0)
    d_out = np.roll(P, -1, axis=0) - P
    cross = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
    return np.degrees(np.abs(np.arctan2(cross, np.sum(d_in * d_out, axis=1))))


def spikes(turn_deg: np.ndarray, min_turn_deg: float = 0.5) -> np.ndarray:
    """The vertices that turn by more than `min_turn_deg` and SPIKE_RATIO times as much as both
    neighbours: the corners of a finely sampled curve, which turns evenly elsewhere."""
    t = np.asarray(turn_deg, float)
    return (t > SPIKE_RATIO * np.maximum(np.roll(t, 1), np.roll(t, -1))) & (t > min_turn_deg)


def three_point_curvature(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Signed curvature of the circles through the points a, b, c (arrays of shape (N, 2)):
    positive where a -> b -> c turns left; 0 for collinear points."""
    a, b, c = (np.asarray(p, float) for p in (a, b, c))
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    den = np.linalg.norm(b - a, axis=1) * np.linalg.norm(c - b, axis=1) * np.linalg.norm(c - a, axis=1)
    return 2.0 * cross / np.maximum(den, 1e-300)


def closed_curvature(points: np.ndarray) -> np.ndarray:
    """Signed curvature at each vertex of a closed polyline, from the circle through it and its
    two neighbours (positive where it turns left)."""
    P = np.asarray(points, float)
    return three_point_curvature(np.roll(P, 1, axis=0), P, np.roll(P, -1, axis=0))
