"""Characteristic values of a motion law, computed numerically from its definition.

Table 3-1 columns: Cv = max v, Am = max |a| (signed where asymmetric), max(v*a) (the power
factor), Jm = max |j|. Table 3-2: the time T and velocity v where S = 0.25, 0.5, 0.75.

Extremes are found per segment by dense sampling, refined by sampling the bracket about the
best sample again until it is narrower than 1e-13 (numpy alone: no optimiser to import). A jump of v or a at a segment boundary or against the dwells makes the next derivative
unbounded; that is reported as +/-inf, as the book prints "∞".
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


#: The bracket about an extreme is refined until it is this narrow (in T), sampled so often.
_X_TOL = 1e-13
_REFINE_SAMPLES = 65
#: The extremes sought in each segment: (name, quantity, sign).
_EXTREMES = (("v", "v", 1.0), ("a+", "a", 1.0), ("a-", "a", -1.0), ("va+", "va", 1.0), ("va-", "va", -1.0),
             ("j+", "j", 1.0), ("j-", "j", -1.0))


def _segment_extremes(curve: MotionCurve, lo: float, hi: float) -> dict[str, float]:
    """The extremes of v, a, v*a and j on [lo, hi] (each max of sign * quantity, multiplied back
    by sign): a grid, then the bracket of each one's best sample sampled again (_REFINE_SAMPLES)
    while it is wider than _X_TOL, all the brackets in one evaluation of the curve."""
    k = len(_EXTREMES)
    lo_k, hi_k = np.full(k, lo), np.full(k, hi)
    signs = np.array([sign for _, _, sign in _EXTREMES])
    best = np.full(k, -np.inf)
    u = np.linspace(0.0, 1.0, _SAMPLES_PER_SEGMENT)
    while True:
        t = lo_k[:, None] + (hi_k - lo_k)[:, None] * u[None, :]
        kin = curve(t.ravel())
        quantity = {"v": kin.v, "a": kin.a, "va": kin.v * kin.a, "j": kin.j}
        y = np.stack([quantity[q].reshape(t.shape)[row] for row, (_, q, _) in enumerate(_EXTREMES)]) * signs[:, None]
        i = np.argmax(y, axis=1)
        rows = np.arange(k)
        best = np.maximum(best, y[rows, i])
        if np.all(hi_k - lo_k <= _X_TOL):
            return {name: float(sign * b) for (name, _, sign), b in zip(_EXTREMES, best)}
        lo_k, hi_k = t[rows, np.maximum(i - 1, 0)], t[rows, np.minimum(i + 1, len(u) - 1)]
        u = np.linspace(0.0, 1.0, _REFINE_SAMPLES)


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
    ext: dict[str, list[float]] = {name: [] for name, _, _ in _EXTREMES}
    for seg in curve.segments:
        # sample strictly inside the segment so that every value belongs to this piece
        span = seg.t1 - seg.t0
        for name, value in _segment_extremes(curve, seg.t0 + 1e-12 * span, seg.t1 - 1e-12 * span).items():
            ext[name].append(value)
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

    T = times_at_displacements(curve, np.array([0.25, 0.5, 0.75]))
    v = curve(T).v
    (T25, T50, T75), (v25, v50, v75) = (float(x) for x in T), (float(x) for x in v)
    return Characteristics(
        law.name, dict(law.params), Cv, Am_pos, Am_neg, AVmax, AVmin, Jm_pos, Jm_neg,
        T25, v25, T50, v50, T75, v75,
    )


def times_at_displacements(law: MotionCurve, s: np.ndarray) -> np.ndarray:
    """T in [0, 1] where the law (or its curve: anything called on a T array that returns
    Kinematics) reaches each displacement S = s, the inverse S^-1 (Table 3-2's T25, T50, T75),
    all at once: Newton's steps on S with v = dS/dT, inside the brackets the values keep
    (`search.monotone_roots`), to 1e-15."""
    from ..search import monotone_roots

    def f(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        k = law(t)
        return k.S - s, k.v

    return monotone_roots(f, np.zeros_like(s), np.ones_like(s), tol=1e-15)


def time_at_displacement(law: MotionCurve, s: float) -> float:
    """T in [0, 1] where the law reaches the displacement S = s (`times_at_displacements`)."""
    return float(times_at_displacements(law, np.array([float(s)]))[0])
