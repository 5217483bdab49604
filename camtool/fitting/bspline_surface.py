"""Tensor-product B-spline surfaces through a grid of points: the form a CAD kernel takes a
free-form face in (STEP's B_SPLINE_SURFACE_WITH_KNOTS).

Cubic interpolation in each parameter with not-a-knot ends (scipy.interpolate): the surface
passes through every grid point at its own (u, v), so two surfaces fitted on grids that share a
boundary row, with the same parameters along it, share that boundary curve exactly (a clamped
spline's end is the interpolant of its end row). Faces fitted this way meet without gaps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import BSpline, make_interp_spline

#: The degree in both parameters.
DEGREE = 3


@dataclass(frozen=True)
class BSplineSurface:
    """Poles (nu, nv, 3) over clamped knot vectors `u_knots`, `v_knots` (each with the end knots
    repeated DEGREE + 1 times), degree DEGREE in both parameters."""

    poles: np.ndarray
    u_knots: np.ndarray
    v_knots: np.ndarray

    def __call__(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Points at the parameters u, v (broadcast together): (..., 3)."""
        u, v = np.broadcast_arrays(np.asarray(u, dtype=float), np.asarray(v, dtype=float))
        Nu = BSpline.design_matrix(np.clip(u.ravel(), self.u_knots[0], self.u_knots[-1]), self.u_knots, DEGREE)
        Nv = BSpline.design_matrix(np.clip(v.ravel(), self.v_knots[0], self.v_knots[-1]), self.v_knots, DEGREE)
        # S = sum_ij Nu_i Nv_j P_ij, row by row
        tmp = np.einsum("ij,jkc->ikc", Nu.toarray(), self.poles)
        out = np.einsum("ik,ikc->ic", Nv.toarray(), tmp)
        return out.reshape(*u.shape, 3)


def knots_and_multiplicities(knots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A knot vector as its distinct knots and how often each is repeated (the form of
    Geom_BSplineSurface and STEP)."""
    distinct, counts = np.unique(np.asarray(knots, dtype=float), return_counts=True)
    return distinct, counts


def interpolate_surface(points: np.ndarray, u: np.ndarray, v: np.ndarray) -> BSplineSurface:
    """The cubic B-spline surface through points (nu, nv, 3) at the parameters u (nu,), v (nv,),
    each strictly increasing with at least 4 values."""
    points = np.asarray(points, dtype=float)
    if points.shape != (len(u), len(v), 3) or len(u) <= DEGREE or len(v) <= DEGREE:
        raise ValueError(f"a {len(u)} x {len(v)} grid of 3-D points (at least 4 x 4) is needed, got {points.shape}")
    along_u = make_interp_spline(u, points, k=DEGREE, axis=0)  # (nu, nv, 3) of curves in u
    both = make_interp_spline(v, along_u.c, k=DEGREE, axis=1)  # their coefficients interpolated in v
    # scipy puts the interpolated axis first: (nv, nu, 3) back to (nu, nv, 3)
    return BSplineSurface(poles=np.swapaxes(np.asarray(both.c), 0, 1), u_knots=np.asarray(along_u.t), v_knots=np.asarray(both.t))
