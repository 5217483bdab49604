"""Exact integration of piecewise acceleration curves.

A dimensionless motion law is described by its acceleration a(T) on T in [0, 1], split into
segments. On segment k, with local time u = T - T_k,

    a(u) = p(u) + sum_i A_i sin(w_i u + phi_i)

where p is a polynomial. Velocity and displacement follow by exact integration, with the state
(S, v) carried from one segment to the next. The amplitude of a law is fixed afterwards by the
closure condition S(1) = 1, so a law is defined by the *shape* of its acceleration only, and
every characteristic value (Cv, Am, ...) is a consequence of that shape.

All evaluation is vectorised over arrays of T.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, NamedTuple

import numpy as np
from numpy.polynomial import polynomial as P

from ..arrays import Floats


class Kinematics(NamedTuple):
    """Dimensionless displacement S, velocity v = dS/dT, acceleration a and jerk j: arrays over
    T, or floats at one end of a segment."""

    S: Any
    v: Any
    a: Any
    j: Any


#: Anything that evaluates S, v, a, j at dimensionless times T: a bound law or its curve.
MotionCurve = Callable[[Floats], Kinematics]


@dataclass(frozen=True)
class Sine:
    """One term A*sin(w*u + phi) of a segment's acceleration."""

    amplitude: float
    omega: float
    phase: float = 0.0


@dataclass(frozen=True)
class Segment:
    """Acceleration on [t0, t1]: polynomial in local time u = T - t0 plus sine terms."""

    t0: float
    t1: float
    poly: tuple[float, ...] = ()
    sines: tuple[Sine, ...] = ()

    @cached_property
    def _coefficients(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The polynomial part's coefficients: acceleration, jerk, and the first and second
        integrals (from u = 0), made once: the synthesis evaluates a law thousands of times."""
        c = np.asarray(self.poly or (0.0,), dtype=float)
        return c, P.polyder(c), P.polyint(c), P.polyint(c, 2)

    def _sin(self, u: Floats) -> list[np.ndarray]:
        """sin(omega u + phase) of each sine."""
        return [np.sin(s.omega * u + s.phase) for s in self.sines]

    def _cos(self, u: Floats) -> list[np.ndarray]:
        """cos(omega u + phase) of each sine."""
        return [np.cos(s.omega * u + s.phase) for s in self.sines]

    def accel(self, u: Floats, sin: list[np.ndarray] | None = None) -> np.ndarray:
        a = P.polyval(u, self._coefficients[0])
        for s, sn in zip(self.sines, self._sin(u) if sin is None else sin):
            a = a + s.amplitude * sn
        return a

    def jerk(self, u: Floats, cos: list[np.ndarray] | None = None) -> np.ndarray:
        j = P.polyval(u, self._coefficients[1])
        for s, cs in zip(self.sines, self._cos(u) if cos is None else cos):
            j = j + s.amplitude * s.omega * cs
        return j

    def velocity(self, u: Floats, v0: float, cos: list[np.ndarray] | None = None) -> np.ndarray:
        v = v0 + P.polyval(u, self._coefficients[2])
        for s, cs in zip(self.sines, self._cos(u) if cos is None else cos):
            c = s.amplitude / s.omega
            v = v + c * (np.cos(s.phase) - cs)
        return v

    def displacement(self, u: Floats, S0: float, v0: float, sin: list[np.ndarray] | None = None) -> np.ndarray:
        S = S0 + v0 * u + P.polyval(u, self._coefficients[3])
        for s, sn in zip(self.sines, self._sin(u) if sin is None else sin):
            c = s.amplitude / s.omega
            S = S + c * (u * np.cos(s.phase) - (sn - np.sin(s.phase)) / s.omega)
        return S

    def kinematics(self, u: Floats, S0: float, v0: float) -> tuple[np.ndarray, ...]:
        """(S, v, a, j) at u, each sine's sin and cos computed once for the four."""
        sin, cos = self._sin(u), self._cos(u)
        return self.displacement(u, S0, v0, sin), self.velocity(u, v0, cos), self.accel(u, sin), self.jerk(u, cos)


@dataclass(frozen=True)
class PiecewiseCurve:
    """A motion law assembled from acceleration segments that tile [0, 1].

    Parameters
    ----------
    segments : consecutive segments, the first starting at T = 0 and the last ending at 1.
    v_start : dimensionless velocity at T = 0+ (non-zero only for the constant-velocity law,
        whose velocity jumps at the ends).

    The whole curve is scaled so that S(1) = 1. Outside [0, 1] the follower dwells:
    S = 0 before and S = 1 after, with v = a = j = 0.
    """

    segments: tuple[Segment, ...]
    v_start: float = 0.0
    _state: tuple[np.ndarray, np.ndarray, float] = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        segs = self.segments
        if not segs or abs(segs[0].t0) > 1e-12 or abs(segs[-1].t1 - 1.0) > 1e-12:
            raise ValueError("segments must tile [0, 1]")
        for left, right in zip(segs, segs[1:]):
            if abs(left.t1 - right.t0) > 1e-12 or right.t1 <= right.t0:
                raise ValueError("segments must be consecutive and non-empty")
        S0 = np.empty(len(segs))
        v0 = np.empty(len(segs))
        S, v = 0.0, float(self.v_start)
        for k, seg in enumerate(segs):
            S0[k], v0[k] = S, v
            h = seg.t1 - seg.t0
            S, v = float(seg.displacement(h, S, v)), float(seg.velocity(h, v))
        if S <= 0:
            raise ValueError("acceleration shape gives no forward displacement")
        object.__setattr__(self, "_state", (S0, v0, 1.0 / S))

    @property
    def breakpoints(self) -> np.ndarray:
        """Segment boundaries, including T = 0 and T = 1."""
        return np.array([s.t0 for s in self.segments] + [self.segments[-1].t1])

    def _pieces(self, T: np.ndarray):
        """(k, segment k, the mask of the T it holds, their time u from its start) for every
        segment that holds some of T."""
        last = len(self.segments) - 1
        for k, seg in enumerate(self.segments):
            upper = (T <= 1.0) if k == last else (T < seg.t1)  # t1 of the last may round below 1
            m = (T >= seg.t0) & upper
            if np.any(m):
                yield k, seg, m, T[m] - seg.t0

    def __call__(self, T: Floats) -> Kinematics:
        T = np.asanyarray(T, dtype=float)
        S0, v0, scale = self._state
        S = np.zeros_like(T)
        v = np.zeros_like(T)
        a = np.zeros_like(T)
        j = np.zeros_like(T)
        for k, seg, m, u in self._pieces(T):
            S[m], v[m], a[m], j[m] = seg.kinematics(u, S0[k], v0[k])
        S[T > 1.0] = 1.0 / scale
        return Kinematics(S * scale, v * scale, a * scale, j * scale)

    def displacement(self, T: Floats) -> np.ndarray:
        """S alone at T, as `__call__` gives it, for callers that need no derivative."""
        T = np.asanyarray(T, dtype=float)
        S0, v0, scale = self._state
        S = np.zeros_like(T)
        for k, seg, m, u in self._pieces(T):
            S[m] = seg.displacement(u, S0[k], v0[k])
        S[T > 1.0] = 1.0 / scale
        return S * scale

    def limits(self, k: int) -> tuple[Kinematics, Kinematics]:
        """(v, a, j...) at the start and at the end of segment k, evaluated on that segment.

        Used to measure jumps across breakpoints without the ambiguity of evaluating a
        discontinuous curve exactly at the jump.
        """
        S0, v0, scale = self._state
        seg = self.segments[k]
        out = []
        for u in (0.0, seg.t1 - seg.t0):
            out.append(
                Kinematics(
                    float(seg.displacement(u, S0[k], v0[k])) * scale,
                    float(seg.velocity(u, v0[k])) * scale,
                    float(seg.accel(u)) * scale,
                    float(seg.jerk(u)) * scale,
                )
            )
        return out[0], out[1]


# Building blocks ---------------------------------------------------------------------------
# Each returns segments of an acceleration shape with unit peak; PiecewiseCurve scales them.


def sine_rise(t0: float, duration: float, sign: float = 1.0) -> Segment:
    """Quarter sine from 0 to `sign` over `duration` (the cycloidal start of an MT/MS pulse)."""
    return Segment(t0, t0 + duration, sines=(Sine(sign, np.pi / (2 * duration)),))


def cosine_fall(t0: float, duration: float, sign: float = 1.0) -> Segment:
    """Quarter cosine from `sign` to 0 over `duration`."""
    return Segment(t0, t0 + duration, sines=(Sine(sign, np.pi / (2 * duration), np.pi / 2),))


def cosine_swing(t0: float, duration: float, sign: float = 1.0) -> Segment:
    """Half cosine from `sign` to -`sign` over `duration`."""
    return Segment(t0, t0 + duration, sines=(Sine(sign, np.pi / duration, np.pi / 2),))


def constant(t0: float, duration: float, value: float) -> Segment:
    return Segment(t0, t0 + duration, poly=(value,))


def mt_pulse(t0: float, duration: float, sign: float = 1.0) -> list[Segment]:
    """Modified-trapezoid pulse: sine rise over D/4, flat D/2, cosine fall over D/4."""
    q = duration / 4
    return [sine_rise(t0, q, sign), constant(t0 + q, 2 * q, sign), cosine_fall(t0 + 3 * q, q, sign)]

