"""Characteristic values of a motion law, computed numerically from its definition.

Table 3-1 columns: Cv = max v, Am = max |a| (signed where asymmetric), max(v*a) (the power
factor), Jm = max |j|. Table 3-2: the time T and velocity v where S = 0.25, 0.5, 0.75.

Extremes are found per segment by dense sampling and a bounded scalar refinement. A jump of v
or a at a segment boundary or against the dwells makes the next derivative unbounded; that is
reported as +/-inf, as the book prints "∞".
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from .laws import MotionLaw
from .piecewise import MotionCurve

_SAMPLES_PER_SEGMENT = 2049
_JUMP_TOL = 1e-9


@dataclass(frozen=True)
class Characteristics:
    """Dimensionless characteristic values of one law (Tables 3-1 and 3-2)."""

    name: str
    params: dict
    Cv: float
    Am_pos: float
    Am_neg: float
    AVmax: float
    AVmin: float
    Jm_pos: float
    Jm_neg: float
    T25: float
    v25: float
    T50: float
    v50: float
    T75: float
    v75: float

    @property
    def Ca(self) -> float:
        """Acceleration coefficient: the largest |a| (the book's C_a, Table 3-1 "a_max")."""
        return max(self.Am_pos, -self.Am_neg)

    @property
    def power_factor(self) -> float:
        """Largest |v*a| over the index, on the accelerating or the braking side (Table 3-1
        column 3). The input torque of an inertia load follows v*a, so an asymmetric law whose
        braking side dominates sizes on |min(v*a)|, not on max(v*a)."""
        return max(self.AVmax, -self.AVmin)

    def as_dict(self) -> dict:
        return asdict(self)


def _refined_extreme(f, lo: float, hi: float, sign: float) -> float:
    """max of sign*f on [lo, hi] (then multiplied back by sign): grid, then Brent refinement."""
    from scipy.optimize import minimize_scalar

    t = np.linspace(lo, hi, _SAMPLES_PER_SEGMENT)
    y = sign * f(t)
    i = int(np.argmax(y))
    best = y[i]
    if 0 < i < len(t) - 1:
        res = minimize_scalar(
            lambda x: -sign * float(f(np.array([x]))[0]),
            bounds=(t[i - 1], t[i + 1]),
            method="bounded",
            options={"xatol": 1e-13},
        )
        best = max(best, -res.fun)
    return sign * best


def _boundary_jumps(law: MotionLaw) -> list[tuple[float, float, float]]:
    """(v_before, dv, da) at every boundary: T = 0, each inner breakpoint and T = 1."""
    curve = law.curve
    n = len(curve.segments)
    limits = [curve.limits(k) for k in range(n)]
    left = [(0.0, 0.0)] + [(lim[1].v, lim[1].a) for lim in limits]  # state before each boundary
    right = [(lim[0].v, lim[0].a) for lim in limits] + [(0.0, 0.0)]  # dwell after T = 1
    return [(lv, rv - lv, ra - la) for (lv, la), (rv, ra) in zip(left, right)]


def characteristics(law: MotionLaw) -> Characteristics:
    """Compute Cv, Am+/-, max/min(v*a), Jm+/- and the Table 3-2 values of `law`."""

    curve = law.curve
    ext: dict[str, list[float]] = {"v": [], "a+": [], "a-": [], "va+": [], "va-": [], "j+": [], "j-": []}
    funcs = {
        "v": (lambda t: curve(t).v, 1.0),
        "a+": (lambda t: curve(t).a, 1.0),
        "a-": (lambda t: curve(t).a, -1.0),
        "va+": (lambda t: curve(t).v * curve(t).a, 1.0),
        "va-": (lambda t: curve(t).v * curve(t).a, -1.0),
        "j+": (lambda t: curve(t).j, 1.0),
        "j-": (lambda t: curve(t).j, -1.0),
    }
    for seg in curve.segments:
        # sample strictly inside the segment so that every value belongs to this piece
        span = seg.t1 - seg.t0
        lo, hi = seg.t0 + 1e-12 * span, seg.t1 - 1e-12 * span
        for key, (f, sign) in funcs.items():
            ext[key].append(_refined_extreme(f, lo, hi, sign))
    Cv = max(ext["v"])
    Am_pos, Am_neg = max(ext["a+"] + [0.0]), min(ext["a-"] + [0.0])
    AVmax, AVmin = max(ext["va+"] + [0.0]), min(ext["va-"] + [0.0])
    Jm_pos, Jm_neg = max(ext["j+"] + [0.0]), min(ext["j-"] + [0.0])

    for v_before, dv, da in _boundary_jumps(law):
        if abs(dv) > _JUMP_TOL:  # velocity step: impulsive acceleration, unbounded jerk
            moving = max(v_before, v_before + dv) > 0
            if dv > 0:
                Am_pos = np.inf
                AVmax = np.inf if moving else AVmax
            else:
                Am_neg = -np.inf
                AVmin = -np.inf if moving else AVmin
            Jm_pos, Jm_neg = np.inf, -np.inf
        if da > _JUMP_TOL:
            Jm_pos = np.inf
        elif da < -_JUMP_TOL:
            Jm_neg = -np.inf

    def at_S(s: float) -> tuple[float, float]:
        T = time_at_displacement(curve, s)
        return T, float(curve(np.array([T])).v[0])

    (T25, v25), (T50, v50), (T75, v75) = (at_S(s) for s in (0.25, 0.5, 0.75))
    return Characteristics(
        law.name, dict(law.params), Cv, Am_pos, Am_neg, AVmax, AVmin, Jm_pos, Jm_neg,
        T25, v25, T50, v50, T75, v75,
    )


def time_at_displacement(law: MotionCurve, s: float) -> float:
    """T in [0, 1] where the law (or its curve: anything called on a T array that returns
    Kinematics) reaches the displacement S = s, the inverse S^-1 (Table 3-2's T25, T50, T75)."""
    from scipy.optimize import brentq

    return float(brentq(lambda t: float(law(np.array([t])).S[0]) - s, 0.0, 1.0, xtol=1e-15))
