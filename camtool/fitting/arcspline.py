"""The fewest-arc G1 circular-arc spline within a tolerance (book appendix 2, joints placed by
optimisation).

A chain of single arcs that touch each other and join at points of the curve is fixed by its
joints and its first tangent. Each arc leaves joint i along the tangent it inherits and reaches
joint i+1; an arc meets its chord at equal angles at both ends, so it leaves there along the
inherited tangent reflected in the chord. The chain needs no tangents of the curve at its joints
(the joints slide on the cubic Hermite curve through the samples, `Stretch.joints`, so that their
derivative does not turn at every sample). It uses the whole tolerance band on both sides of the
curve, where a biarc chain through the curve's points and tangents uses only part of it, so it
needs half to two thirds of the blocks of biarcs.

Where the joints go decides how many arcs are needed, and the problem has many local optima. The
chain starts from an arc welder's split of the stretch: greedy arcs through three points of the
curve each, every one as long as 0.8 of the tolerance allows, which shows where the curve is hard.
(The G1 chain needs more arcs than the welder, which need not meet tangentially: started from the
full tolerance's split it failed on every contour of the benchmarks, at the cost of the optimiser's
longest runs, before the finer split passed.) For a given count a band step first moves the
joints' arc lengths and, where it is free, the first tangent to bring every grid sample inside the
band (Levenberg-Marquardt on each sample's excess over it, cheap per iteration); where it stalls
in a local minimum of the excess, SLSQP goes on from there and minimises the largest deviation in
epigraph form (minimise e with |d_j| <= e at every grid sample j). The Jacobian is exact: it
carries the tangent through the chain of reflections. Where the stretch must meet its neighbour
tangentially, the end tangent is an equality constraint; a closed curve must return to its own
first tangent. The optimiser stops as soon as the chain is within 97 % of the tolerance. If no
chain passes, the weld is made finer. Then the count goes down: a joint between two well-fitting
arcs is dropped, or the joints are spread anew in the integral of |k'|^(1/3) ds, and the chain is
optimised again while it still passes. On a curve whose curvature changes at the rate k', the best
arc of length L in such a chain deviates by k'L^3/(36 sqrt 12), so arcs as long as |k'|^(-1/3)
share the deviation evenly.

No decision turns on the last bits of the input or of a sum (docs/performance.md): the band
step takes a step on a gain ratio with exactly rounded sums and stops where its progress stalls,
its damping is scaled by every sample's rows, and the joints to drop are compared in steps of a
fiftieth of the tolerance; a contour nudged by 1e-12 mm, or fitted under another BLAS, gives the
same count (tests/test_fit_stability.py).

Every chain is verified on the dense samples before it is taken, both ways: the curve's samples
against the arcs, and the arcs against the sampled polyline, in closed form for each arc from the
distances to its centre (`path.deviation_from_polyline`). The optimiser sees ten samples per arc at
first; where a chain fails the check, each arc's worst dense sample joins them and the chain is
optimised again (an exchange step, as in Remez's method). A stretch where no chain passes keeps its
biarcs, so the tolerance holds either way.
"""

from __future__ import annotations

import contextlib
import contextvars
import copy
import math
from collections.abc import Iterable

import numpy as np
from numpy.typing import ArrayLike

from .. import progress
from .biarc import SampledCurve, arc_from_tangent, corner_tangents, fit_biarcs, merge_lines, stretch_ends
from .path import Element, deviation_from_polyline
from .weld import weld_joints

#: the optimiser aims below this share of the tolerance, so the check on the dense samples passes
_AIM = 0.97
#: grid samples per arc the optimiser sees at first (more are added where a chain fails the check)
_GRID = 10


class Stretch:
    """A smooth stretch of the curve between samples a and b, with the grid the optimiser sees."""

    def __init__(self, curve: SampledCurve, S: np.ndarray, a: int, b: int):
        self.curve, self.S, self.a, self.b = curve, S, a, b
        self.grid(300)
        self._s = np.ascontiguousarray(S[a : b + 1])
        self._p = np.ascontiguousarray(curve.p[a : b + 1])
        # the tangents the joints' curve takes at the samples, from the samples themselves (the
        # chord over each sample's two neighbours; the end chords at the stretch's ends, where a
        # corner's sample has no one tangent), so that the curve keeps as near the polyline as
        # its samples allow whatever tangents a caller gave
        p = self._p
        t = np.concatenate([p[1:2] - p[:1], p[2:] - p[:-2], p[-1:] - p[-2:-1]])
        self._t = t / np.linalg.norm(t, axis=1)[:, None]

    def _use(self, idx: np.ndarray) -> None:
        self.idx = idx
        self.Q, self.SQ = self.curve.p[idx], self.S[idx]

    def grid(self, samples: int) -> None:
        """Let the optimiser see `samples` points of the stretch, evenly spread in arc length."""
        a, b = self.a, self.b
        idx = np.searchsorted(self.S[a : b + 1], np.linspace(self.S[a], self.S[b], samples)) + a
        self._use(np.unique(np.clip(idx, a, b)))

    def include(self, idx: np.ndarray) -> None:
        """Add the samples `idx` to the grid (where a chain was found to deviate most)."""
        self._use(np.union1d(self.idx, idx))

    def worst_samples(self, s: np.ndarray, theta0: float | None) -> np.ndarray:
        """For each arc of the chain, the dense sample that deviates most from it."""
        dense = copy.copy(self)
        dense._use(np.arange(self.a, self.b + 1))
        n = len(s) - 1
        v = ArcChain(dense, n, theta0, None).values(np.array([*s[1:-1], 0.0]))
        assert v is not None  # the chain's joints are apart: it was evaluated on the grid
        d = v[0]
        arc = np.clip(np.searchsorted(s, dense.SQ, side="right") - 1, 0, n - 1)
        order = np.lexsort((-np.abs(d), arc))
        return dense.idx[order[np.r_[True, arc[order][1:] != arc[order][:-1]]]]

    def joints(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Points of the curve at arc lengths s, and their derivatives in s there: the cubic
        Hermite curve through the samples with the directions of their neighbours' chords, which
        is smooth where the polyline has a vertex. On the polyline's kinks the joints' derivative
        would turn at every sample, and a joint would settle in whichever of the kinks' shallow
        wells its path met (the rounding of a run then moves a fit's joints by up to a sample
        spacing). Between samples h apart it leaves the chord by h u(1-u)^2 (T0 - c) -
        h u^2(1-u) (T1 - c) for the chord's direction c, at most 4/27 h (|T0 - c| + |T1 - c|):
        about k h^2 / 7 on a smooth curve (5e-6 mm for 0.05 mm samples on a 50 mm radius), the
        polyline's own chord sag."""
        k = np.clip(np.searchsorted(self._s, s, side="right") - 1, 0, len(self._s) - 2)
        h = (self._s[k + 1] - self._s[k])[:, None]
        u = (s - self._s[k])[:, None] / h
        P0, P1, T0, T1 = self._p[k], self._p[k + 1], self._t[k] * h, self._t[k + 1] * h
        u2, u3 = u * u, u * u * u
        J = (2 * u3 - 3 * u2 + 1) * P0 + (u3 - 2 * u2 + u) * T0 + (3 * u2 - 2 * u3) * P1 + (u3 - u2) * T1
        dJ = ((6 * u2 - 6 * u) * (P0 - P1) + (3 * u2 - 4 * u + 1) * T0 + (3 * u2 - 2 * u) * T1) / h
        return J, dJ

    def density(self) -> np.ndarray:
        """|k'|^(1/3) along the grid (the error model's measure of how short arcs must be)."""
        t = self.curve.t[self.idx]
        theta = np.unwrap(np.arctan2(t[:, 1], t[:, 0]))
        if len(theta) < 5:
            return np.ones(len(theta))
        k = np.gradient(theta, self.SQ)
        dk = np.abs(np.gradient(k, self.SQ))
        rho = np.cbrt(dk)
        return rho + 0.05 * max(float(rho.mean()), 1e-12)


def _measure(st: Stretch) -> np.ndarray:
    """The running integral of |k'|^(1/3) ds over the grid."""
    rho = st.density()
    return np.concatenate([[0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.diff(st.SQ))])


def equidistributed(st: Stretch, n: int) -> np.ndarray:
    """Joint arc lengths that split the integral of |k'|^(1/3) ds into n equal parts."""
    cum = _measure(st)
    return np.interp(np.linspace(0.0, cum[-1], n + 1), cum, st.SQ)


def _angle(t):
    return math.atan2(t[1], t[0])


class ArcChain:
    """n arcs over a stretch as an optimisation problem in z = [s_1 .. s_(n-1), theta_0, e]:
    the inner joints' arc lengths, the first tangent's angle (only when it is free) and the bound
    e on the deviation. Values and exact derivatives, the last z's kept."""

    def __init__(self, st: Stretch, n: int, theta_start: float | None, end: str | float | None):
        self.st, self.n = st, n
        self.free = theta_start is None
        self.theta_start = theta_start
        self.end = end  # None, "closure" or a fixed angle
        self.nv = n - 1 + self.free + 1
        self._key: bytes | None = None
        self._value: dict | None = None

    def unpack(self, z: np.ndarray) -> tuple[np.ndarray, float | None]:
        s = np.concatenate([[self.st.SQ[0]], z[: self.n - 1], [self.st.SQ[-1]]])
        return s, (z[self.n - 1] if self.free else self.theta_start)

    def values(self, z: np.ndarray) -> tuple | None:
        """(d, theta): the grid's signed deviations and the tangent angles at the joints; None
        where two joints meet."""
        parts = self._parts(z)
        return None if parts is None else (parts["d"], parts["th"])

    def evaluate(self, z: np.ndarray) -> tuple | None:
        """(d, D, theta, Theta): `values` and their Jacobians; None where two joints meet."""
        parts = self._parts(z)
        if parts is None:
            return None
        if "D" not in parts:
            parts["D"], parts["Th"] = self._jacobian(parts)
        return parts["d"], parts["D"], parts["th"], parts["Th"]

    def _parts(self, z: np.ndarray) -> dict | None:
        """The values at z and what their derivatives share, for the last z asked."""
        key = z.tobytes()
        if key != self._key:
            self._key, self._value = key, self._values(z)
        return self._value

    def _values(self, z):
        st, n = self.st, self.n
        s, th0 = self.unpack(z)
        J, T = st.joints(s)
        C = J[1:] - J[:-1]
        r2 = np.einsum("ij,ij->i", C, C)
        if np.any(r2 <= 0.0):
            return None
        # each arc leaves along the tangent reflected in its chord: theta_(i+1) = 2 gamma_i -
        # theta_i for the chord's angle gamma_i (mod 2 pi, which neither the arcs nor the
        # derivatives see), so (-1)^i theta_i runs as a sum; gamma_i moves with both joints
        sign = np.where(np.arange(n + 1) % 2 == 0, 1.0, -1.0)
        gamma = np.arctan2(C[:, 1], C[:, 0])
        th = sign * (th0 + np.concatenate([[0.0], np.cumsum(2.0 * sign[1:] * gamma)]))
        phi = 0.5 * (th[:-1] + th[1:])
        # each grid point against its arc: d = A / (1 + sqrt(1 + k A)), A = k |w|^2 - 2 w.n
        i = np.clip(np.searchsorted(s, st.SQ, side="right") - 1, 0, n - 1)
        rho = np.sqrt(r2)
        k_arc = 2.0 * np.sin(phi - th[:-1]) / rho
        cos_arc = np.cos(phi - th[:-1])
        # per arc what its samples share, then gathered: the same operations on the same numbers
        # as per sample, on n values instead of m
        cos_t, sin_t = np.cos(th[:-1]), np.sin(th[:-1])
        tx, ty, nx, ny = cos_t[i], sin_t[i], -sin_t[i], cos_t[i]
        wx, wy = st.Q[:, 0] - J[i, 0], st.Q[:, 1] - J[i, 1]
        W = wx * wx + wy * wy
        wn = wx * nx + wy * ny
        k = k_arc[i]
        A = k * W - 2.0 * wn
        R = np.sqrt(np.maximum(1.0 + k * A, 1e-300))
        d = A / (1.0 + R)
        return {"d": d, "th": th, "sign": sign, "T": T, "C": C, "r2": r2, "i": i, "rho": rho, "k_arc": k_arc,
                "cos_arc": cos_arc, "tx": tx, "ty": ty, "nx": nx, "ny": ny, "wx": wx, "wy": wy, "W": W,
                "k": k, "A": A, "R": R}

    def _jacobian(self, p: dict) -> tuple[np.ndarray, np.ndarray]:
        n, nv = self.n, self.nv
        T, C, r2, i, rho, sign = p["T"], p["C"], p["r2"], p["i"], p["rho"], p["sign"]
        cross_a = C[:, 0] * T[:-1, 1] - C[:, 1] * T[:-1, 0]  # c x T_i
        cross_b = C[:, 0] * T[1:, 1] - C[:, 1] * T[1:, 0]  # c x T_(i+1)
        Gamma = np.zeros((n, nv))
        rows = np.arange(n)
        Gamma[rows[1:], rows[1:] - 1] = -cross_a[1:] / r2[1:]
        Gamma[rows[:-1], rows[:-1]] += cross_b[:-1] / r2[:-1]
        Th = np.zeros((n + 1, nv))
        if self.free:
            Th[:, n - 1] = sign
        Th[1:] += sign[1:, None] * np.cumsum(2.0 * sign[1:, None] * Gamma, axis=0)
        k_arc, cos_arc, k, A, R, W = p["k_arc"], p["cos_arc"], p["k"], p["A"], p["R"], p["W"]
        wx, wy, nx, ny = p["wx"], p["wy"], p["nx"], p["ny"]
        wt = wx * p["tx"] + wy * p["ty"]
        r, cs = rho[i], cos_arc[i]
        dA = ((1.0 + R) - A * k / (2.0 * R)) / (1.0 + R) ** 2
        dk = -A * A / (2.0 * R * (1.0 + R) ** 2)
        Gk = dA * W + dk  # the derivative in k through A and directly
        # k = 2 sin(phi - theta) / rho; phi and rho move with both joints, w with the first
        dot_a = C[:, 0] * T[:-1, 0] + C[:, 1] * T[:-1, 1]  # c . T_i, per arc
        dot_b = C[:, 0] * T[1:, 0] + C[:, 1] * T[1:, 1]  # c . T_(i+1)
        twocs_r = 2.0 * cos_arc / rho
        k_r = k_arc / rho
        fa = (twocs_r * (-cross_a / rho**2) + k_r * (dot_a / rho))[i]
        fb = (twocs_r * (cross_b / rho**2) - k_r * (dot_b / rho))[i]
        Tix, Tiy = T[:-1, 0][i], T[:-1, 1][i]
        coef_th = Gk * (-2.0 * cs / r) + dA * 2.0 * wt
        coef_a = Gk * fa - dA * ((2.0 * k * wx - 2.0 * nx) * Tix + (2.0 * k * wy - 2.0 * ny) * Tiy)
        coef_b = Gk * fb
        D = coef_th[:, None] * Th[i]
        rows = np.arange(len(i))
        inner_a = i >= 1
        D[rows[inner_a], i[inner_a] - 1] += coef_a[inner_a]
        inner_b = i + 1 <= n - 1
        D[rows[inner_b], i[inner_b]] += coef_b[inner_b]
        return D, Th


def _equations(ch: ArcChain):
    """The chain's equations beside its deviations: (tangent, tangent_jac, order), the end
    tangent's error sin(theta_n - target) and its Jacobian, and the joints' gaps s_(j+1) - s_j
    less the least gap (a thousandth of the mean arc), which must stay positive."""
    st, n, end, nv = ch.st, ch.n, ch.end, ch.nv
    gap = 1e-3 * (st.SQ[-1] - st.SQ[0]) / n

    def tangent(z):
        v = ch.values(z)
        if v is None:
            return np.array([1.0])
        target = v[1][0] if end == "closure" else end
        return np.array([math.sin(v[1][-1] - target)])

    def tangent_jac(z):
        v = ch.evaluate(z)
        if v is None:
            return np.zeros((1, nv))
        th, Th = v[2], v[3]
        target, Tt = (th[0], Th[0]) if end == "closure" else (end, 0.0)
        return (math.cos(th[-1] - target) * (Th[-1] - Tt))[None, :]

    def order(z):
        s, _ = ch.unpack(z)
        return np.diff(s) - gap

    return tangent, tangent_jac, order


def _per_arc(ch: ArcChain, z: np.ndarray) -> np.ndarray:
    """The largest deviation of each arc of the chain at z over the grid."""
    s, _ = ch.unpack(z)
    v = ch.values(z)
    assert v is not None
    arc = np.clip(np.searchsorted(s, ch.st.SQ, side="right") - 1, 0, ch.n - 1)
    per_arc = np.zeros(ch.n)
    np.maximum.at(per_arc, arc, np.abs(v[0]))
    return per_arc


def _optimise(st: Stretch, s_init, theta_start, end, th_init, aim, hopeless=None):
    """Joints and first tangent angle of n = len(s_init) - 1 arcs within the aim.

    theta_start: the fixed first tangent angle, or None (free); end: None (free), "closure" (the
    first tangent again) or a fixed angle; th_init: where a free first angle starts. The band
    step (`_into_band`) first and, where it stalls, SLSQP's minimax from where it stopped, unless
    the band step stalled beyond `hopeless` times the aim. Returns (s, theta_0, e, largest
    deviation of each arc) or None."""
    progress.tick()
    n = len(s_init) - 1
    if end is not None and n - 1 + (theta_start is None) < 1:
        return None  # nothing left to move to meet the end tangent
    ch = ArcChain(st, n, theta_start, end)
    nv, e_col = ch.nv, ch.nv - 1
    tangent, tangent_jac, order = _equations(ch)
    th0 = theta_start if theta_start is not None else th_init if th_init is not None else _angle(st.curve.t[st.a])
    z0 = np.array([*s_init[1:-1], *([th0] if theta_start is None else []), 0.0])
    first = ch.values(z0)
    if first is None:
        return None
    z0[-1] = float(np.abs(first[0]).max())
    m = len(st.Q)

    def dev(z):
        v = ch.values(z)
        return np.full(2 * m, -1.0) if v is None else np.concatenate([z[-1] - v[0], z[-1] + v[0]])

    def dev_jac(z):
        v = ch.evaluate(z)
        G = np.zeros((2 * m, nv))
        if v is not None:
            G[:m], G[m:] = -v[1], v[1]
        G[:, e_col] = 1.0
        return G

    order_jac = np.zeros((n, nv))
    for j in range(n):  # s_(j+1) - s_j >= gap
        if j <= n - 2:
            order_jac[j, j] = 1.0
        if j >= 1:
            order_jac[j, j - 1] = -1.0

    cons = [{"type": "ineq", "fun": dev, "jac": dev_jac}]
    if n > 1:
        cons.append({"type": "ineq", "fun": order, "jac": lambda z: order_jac})
    if end is not None:
        cons.append({"type": "eq", "fun": tangent, "jac": tangent_jac})
    objective_grad = np.zeros(nv)
    objective_grad[e_col] = 1.0
    good, history = [], []

    def enough(z):
        """Stop as soon as the chain is inside the aim with its end tangent met, or once the
        deviation has not fallen by 1 % in 40 iterations."""
        v = ch.values(z)
        if v is None:
            return
        e = float(np.abs(v[0]).max())
        if e <= aim and (end is None or abs(tangent(z)[0]) <= 1e-7) and np.all(order(z) > 0):
            good.append(np.array(z))
            raise StopIteration
        history.append(e)
        if len(history) > 40 and min(history[-40:]) > 0.99 * min(history[:-40]):
            raise StopIteration

    quick, last = _into_band(ch, z0, aim, tangent, tangent_jac, order)
    if quick is not None:
        x = quick
    else:
        # SLSQP from where the band step stalled: nearer the band than the start, and in the
        # basin the band step found
        z0 = np.array(last)
        v = ch.values(z0)
        assert v is not None  # the band step moves only to chains it could evaluate
        z0[-1] = float(np.abs(v[0]).max())
        if hopeless is not None and z0[-1] > hopeless * aim:
            return None
        minimize = _minimize()
        r = minimize(lambda z: z[-1], z0, jac=lambda z: objective_grad, method="SLSQP", constraints=cons,
                     callback=enough, options={"maxiter": 200, "ftol": 1e-12})
        x = good[0] if good else r.x
    v = ch.values(x)
    s, th0 = ch.unpack(x)
    if v is None or np.any(np.diff(s) <= 0):
        return None
    if end is not None and abs(tangent(x)[0]) > 1e-6:
        return None
    per_arc = _per_arc(ch, x)
    return s, th0, float(per_arc.max()), per_arc


#: The band step (`_into_band`) aims at this share of the optimiser's aim, so that a chain it finds
#: is inside.
_BAND_SHARE = 0.98
#: Samples this far inside the band's edge have rows too, pushed in to this share of it: a step
#: that only pulls the samples outside in pushes those just inside out again.
_INSIDE = 0.95
#: Levenberg-Marquardt's damping grows tenfold a refused step, up to this before the band step
#: counts as stalled (a step so damped is lost in rounding anyway).
_DAMPING_MAX = 1e12
#: A step is taken where the merit falls by at least this share of what the linear model promises
#: (a margin: no decision between two sums equal to their last bits).
_GAIN_MIN = 1e-4
#: The band step has stalled where its merit has not fallen by _STALL_SHARE over the last
#: _STALL_WINDOW steps: the decision rests on the progress, not on a count of iterations.
_STALL_WINDOW, _STALL_SHARE = 10, 0.01
#: A guard against a run that never ends, far beyond the longest run of the calibration set
#: (docs/performance.md).
_BAND_GUARD = 2000
#: Where the band step stalls beyond this many aims on the way down, SLSQP is not tried
#: (calibrated on bench/fit_stability.py's contours, docs/performance.md).
_HOPELESS = 1.15


def _column_scale(D: np.ndarray) -> np.ndarray:
    """Each variable's damping scale: its column's norm over every grid sample (floored), so that
    a joint whose arcs have no rows (their samples well inside the band) is damped as the others,
    not left free in a nearly singular system whose step the rounding would choose."""
    scale2 = np.einsum("ij,ij->j", D, D)
    return np.sqrt(scale2 + 1e-12 * max(float(scale2.max()), 1e-300))


class _Damped:
    """The Levenberg-Marquardt steps of the least squares |J step + r|^2 + lam |diag(scale) step|^2
    for one J and r and any damping lam: J's QR factors once (not J'J, which would square its
    condition), then for each lam the QR factors of the small [R; sqrt(lam) diag(scale)]."""

    def __init__(self, J: np.ndarray, r: np.ndarray, scale: np.ndarray):
        if len(J):
            Q, self.R = np.linalg.qr(J)
            self.r = Q.T @ r  # r's part in J's range: no step changes the rest
        else:
            self.R, self.r = np.zeros((0, len(scale))), np.zeros(0)
        self.scale = scale
        self.f = math.fsum(self.r * self.r)

    def step(self, lam: float, c: np.ndarray | None, t: float) -> tuple[np.ndarray, float]:
        """(the step, the fall of |J step + r|^2 it promises); with c, the step moved onto the
        linearised equation c.step = -t (the least squares under it): step - (M'M)^-1 c
        (c.step + t) / c'(M'M)^-1 c for the stacked matrix M."""
        k = len(self.r)
        Q, R = np.linalg.qr(np.vstack([self.R, math.sqrt(lam) * np.diag(self.scale)]))
        step = np.linalg.solve(R, Q[:k].T @ -self.r)
        if c is not None:
            u = np.linalg.solve(R, np.linalg.solve(R.T, c))
            if float(c @ u) > 0.0:  # the equation moves with the variables
                step = step - u * ((c @ step + t) / float(c @ u))
        model = self.r + self.R @ step
        return step, self.f - math.fsum(model * model)


def _into_band(ch: ArcChain, z0: np.ndarray, aim: float, tangent, tangent_jac,
               order) -> tuple[np.ndarray | None, np.ndarray]:
    """A chain inside the aim by Levenberg-Marquardt on each grid sample's signed excess over an
    inner band, d_j - b sign(d_j) where |d_j| > b (b = _INSIDE x _BAND_SHARE of the aim: every
    sample outside the band and those within 5 % inside its edge, so that a step does not push
    those out again): a feasibility step whose iterations cost a small least-squares system
    each, where SLSQP's minimax carries every sample's two rows. Where the end tangent is held,
    every step meets its equation to first order (`_Damped.step`), and the merit that takes or
    refuses a step is |r|^2 + mu t^2, mu raised where needed so that the model's step lowers it by
    at least half of mu t^2 (the penalty of SQP's merit functions). Returns (z, z) once every
    sample is within the aim, the end tangent met to 1e-7 and the joints in order (z's e the
    largest deviation), else (None, where it stopped): where it stalls in a local minimum of the
    excess (no step lowers the merit with damping up to _DAMPING_MAX, or the merit has not fallen
    by _STALL_SHARE over _STALL_WINDOW steps), SLSQP's minimax goes on from there, unless the
    caller judges the stall hopeless.

    Each decision has a margin, so that neither the summation order of another BLAS nor a 1e-12
    change of the input turns it: a step is taken on a gain ratio, the sums that decide are
    exactly rounded (math.fsum), and the damping is scaled by every sample's rows
    (`_column_scale`)."""
    b = _INSIDE * _BAND_SHARE * aim
    nv = len(z0) - 1
    held = ch.end is not None

    def excess(zz):
        """(residuals, the samples with rows, largest deviation, end tangent's error) at zz, or
        None where the chain cannot be evaluated or its joints are out of order."""
        v = ch.values(zz)
        if v is None or np.any(order(zz) <= 0.0):
            return None
        d = v[0]
        on = np.abs(d) > b
        return d[on] - b * np.sign(d[on]), on, float(np.abs(d).max()), float(tangent(zz)[0]) if held else 0.0

    z = np.array(z0, dtype=float)
    cur = excess(z)
    if cur is None:
        return None, z
    lam, mu = 1e-3, 0.0
    history = [math.fsum(cur[0] * cur[0])]
    for _ in range(_BAND_GUARD):
        r, on, worst, t = cur
        if worst <= aim and abs(t) <= 1e-7:
            z[-1] = worst
            return z, z
        if len(history) > _STALL_WINDOW and history[-1] > (1.0 - _STALL_SHARE) * history[-1 - _STALL_WINDOW]:
            return None, z
        v = ch.evaluate(z)
        assert v is not None  # z is a point excess could evaluate
        D = v[1][:, :nv]
        system = _Damped(D[on], r, _column_scale(D))
        c = tangent_jac(z)[0, :nv] if held else np.zeros(nv)
        # the tangent's equation is met in each step while it is off by more than a hundredth of
        # what counts as met; nearer, the merit alone holds it
        meet = held and abs(t) > 1e-9
        merit = math.fsum(r * r) + mu * t * t
        while True:
            step, change = system.step(lam, c if meet else None, t)  # the model's fall of |r|^2
            if meet and change < -0.5 * mu * t * t:
                mu = -2.0 * change / (t * t)  # the merit's model then falls by -change = mu t^2 / 2
                merit = math.fsum(r * r) + mu * t * t
            predicted = change + mu * (t * t - (t + float(c @ step)) ** 2)
            trial = z.copy()
            trial[:nv] += step
            nxt = excess(trial) if predicted > 0.0 else None
            if nxt is not None and merit - (math.fsum(nxt[0] * nxt[0]) + mu * nxt[3] ** 2) >= _GAIN_MIN * predicted:
                break
            lam *= 10.0
            if lam > _DAMPING_MAX:
                return None, z
        z, cur, lam = trial, nxt, max(lam * 0.3, 1e-9)
        history.append(math.fsum(cur[0] * cur[0]) + mu * cur[3] ** 2)
    return None, z


def _elements(st: Stretch, s, theta0, tol, max_radius):
    """The chain's lines and arcs, verified two-sided against the dense samples; None if any
    leaves the tolerance. The joints lie on the Hermite curve through the samples
    (`Stretch.joints`), between samples. (The program made of them is measured again against the
    true tool-centre curve, verify.job.)"""
    curve, S = st.curve, st.S
    J, _ = st.joints(s)
    t = np.array([math.cos(theta0), math.sin(theta0)])
    out = []
    for i in range(len(s) - 1):
        e = arc_from_tangent(J[i], t, J[i + 1], max_radius)
        if e is None:
            return None
        lo = int(np.searchsorted(S, s[i], side="right"))  # first sample after the joint
        hi = int(np.searchsorted(S, s[i + 1], side="left")) - 1  # last sample before the next
        if deviation_from_polyline(e, np.vstack([J[i], curve.p[lo : hi + 1], J[i + 1]])) > tol:
            return None
        out.append(e)
        c = J[i + 1] - J[i]
        u = c / np.hypot(*c)
        t = 2.0 * float(t @ u) * u - t
    return out


def _joints_to_drop(per_arc: np.ndarray, tol: float, tries: int = 2) -> np.ndarray:
    """The inner joints between the best-fitting pairs of arcs (the larger of the two arcs'
    deviations smallest), the best first: deviations are compared in steps of a fiftieth of the
    tolerance centred on the band's edge, where the band step leaves many arcs, and ties go to
    the earlier joint, so that no choice turns on the last bits of two nearly equal deviations."""
    worst = np.maximum(per_arc[:-1], per_arc[1:])
    edge = _BAND_SHARE * _AIM * tol
    key = np.floor((worst - edge) / (0.02 * tol) + 0.5)
    return np.lexsort((np.arange(len(worst)), key))[:tries] + 1


def _fit_stretch(st: Stretch, tol, theta_start, end, max_radius):
    """The fewest arcs found for the stretch, or None if no chain passes."""
    n_min = 2 if end is not None else 1

    def solve(init, th_init=None, hopeless=None):
        """(elements, s, theta0, per-arc deviation) if the chain from `init` passes, else None;
        and the optimiser's result."""
        res = _optimise(st, init, theta_start, end, th_init, aim=_AIM * tol, hopeless=hopeless)
        for _ in range(3):
            if res is None or res[2] > _AIM * tol:
                return None, res
            els = _elements(st, *res[:2], tol, max_radius)
            if els is not None:
                return (els, *res[:2], res[3]), res
            # the grid missed where the chain leaves the band: show the optimiser those samples
            st.include(st.worst_samples(res[0], res[1]))
            res = _optimise(st, res[0], theta_start, end, res[1], aim=_AIM * tol)
        return None, res

    # start from an arc welder's split of the stretch, finer until the G1 chain passes
    found = None
    for share in (0.8, 0.6, 0.45):
        st.grid(min(st.b - st.a + 1, 4000))
        init = st.SQ[weld_joints(st.Q, share * tol)]
        if len(init) - 1 < n_min:
            init = np.linspace(init[0], init[-1], n_min + 1)
        st.grid(max(200, _GRID * (len(init) - 1)))
        found, _ = solve(init)
        if found is not None:
            break
    else:
        return None
    n = len(found[1]) - 1
    # downwards: drop the joint between the two best-fitting arcs (two tries), or spread the
    # joints anew by the error model, and start from there
    while n > n_min:
        _, s, th0, per_arc = found
        starts = [(np.delete(s, j), th0) for j in _joints_to_drop(per_arc, tol)]
        starts.append((equidistributed(st, n - 1), None))
        for init, th in starts:
            fewer, _ = solve(init, th, hopeless=_HOPELESS)
            if fewer is not None:
                break
        if fewer is None:
            break
        found, n = fewer, n - 1
    return found[0]


#: While a fit runs, the stack that holds its BLAS threads (`fit_arc_spline`).
_PINS: contextvars.ContextVar[contextlib.ExitStack | None] = contextvars.ContextVar("_PINS", default=None)


def _blas_on_one_thread():
    from threadpoolctl import threadpool_limits

    return threadpool_limits(limits=1, user_api="blas")


def _minimize():
    """scipy.optimize.minimize, imported when SLSQP is first needed (the import takes 0.07-0.3 s,
    and at loose tolerances the band step alone fits every chain), with the BLAS that SciPy
    brings held to one thread as well for the rest of the fit: the limit holds only libraries
    loaded when it is set."""
    from scipy.optimize import minimize

    pins = _PINS.get()
    if pins is not None:
        pins.enter_context(_blas_on_one_thread())
        _PINS.set(None)  # once a fit
    return minimize


def fit_arc_spline(points: ArrayLike, tangents: ArrayLike, tolerance: float, max_radius: float = 1e4,
                   breaks: Iterable[int] = (), closed: bool = False) -> list[Element]:
    """The G1 chain of fewest single arcs (lines where flat) within the tolerance of a densely
    sampled curve; parameters as `biarc.fit_biarcs`. Each smooth stretch between corners is
    fitted on its own; where it meets a neighbour without a corner (the start of a closed curve)
    its end tangent is held, so the whole chain stays G1 there; list 0 in `breaks` if a closed
    curve has a corner where it closes. A stretch where no optimised chain passes keeps its
    biarcs.

    BLAS runs on one thread here: SLSQP's steps are small dense products, which OpenBLAS's
    threads make about ten times slower (3.0 ms a step against 0.29 ms), and whose sums they
    order by the machine's core count, so that the chain found, even its arcs' count, would
    depend on the machine (22 arcs on two threads, 23 on one, for a curve at 0.002 mm). SciPy
    brings its own BLAS, held too from when SLSQP first runs (`_minimize`)."""
    with contextlib.ExitStack() as pins:
        pins.enter_context(_blas_on_one_thread())
        token = _PINS.set(pins)
        try:
            return _fit_arc_spline(points, tangents, tolerance, max_radius, breaks, closed)
        finally:
            _PINS.reset(token)


def _fit_arc_spline(points: ArrayLike, tangents: ArrayLike, tolerance: float, max_radius: float,
                    breaks: Iterable[int], closed: bool) -> list[Element]:
    curve = SampledCurve(points, tangents)
    N = len(curve.p)
    S = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(curve.p, axis=0), axis=1))])
    stops = stretch_ends(N, breaks)
    t_first, t_last = corner_tangents(curve, stops)
    out: list[Element] = []
    spans = list(zip(stops[:-1], stops[1:]))
    seam = closed and not {0, N - 1} & {int(b) for b in breaks}  # a closed curve, smooth where it closes
    for a, b in spans:
        smooth_start = seam and a == 0 and len(spans) > 1
        smooth_end = seam and b == N - 1 and len(spans) > 1
        theta_start = _angle(curve.t[a]) if smooth_start else None
        if seam and len(spans) == 1:
            end = "closure"
        elif smooth_end:
            end = _angle(curve.t[b])
        else:
            end = None
        fitted = _fit_stretch(Stretch(curve, S, a, b), tolerance, theta_start, end, max_radius) if b - a > 2 else None
        if fitted is None:
            tangents_ab = np.array([t_first(a), *curve.t[a + 1 : b], t_last(b)])
            fitted = fit_biarcs(curve.p[a : b + 1], tangents_ab, tolerance, max_radius)
        out.extend(fitted)
    return merge_lines(out)
