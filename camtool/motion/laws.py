"""The dimensionless motion laws of book 3.1 (Table 3-1) and a registry that selects them by name.

Every law is defined by the shape of its acceleration a(T) over T in [0, 1]
(see `camtool.motion.piecewise`); its amplitude follows from S(1) = 1. Characteristic values
(Cv, Am, ...) are computed from these definitions in `camtool.motion.characteristics`, never
typed in.

Nomenclature (docs/nomenclature.md): T dimensionless time, S displacement, v = dS/dT,
a = d2S/dT2, j = d3S/dT3.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Mapping

import numpy as np

from ..arrays import Floats

from ..spec.laws import LawTerms, bind
if TYPE_CHECKING:
    from ..spec.model import MotionSpec
from .piecewise import (
    Kinematics,
    PiecewiseCurve,
    Segment,
    Sine,
    constant,
    cosine_fall,
    cosine_swing,
    mt_pulse,
    sine_rise,
)


@dataclass(frozen=True)
class MotionLaw:
    """A law with its parameters bound. Calling it evaluates S, v, a, j at T (vectorised)."""

    definition: LawTerms  # the law as the spec's vocabulary names it
    params: Mapping[str, float]
    curve: PiecewiseCurve

    @property
    def name(self) -> str:
        return self.definition.name

    def label(self) -> str:
        if not self.params:
            return self.name
        args = ", ".join(f"{k}={v:.4g}" for k, v in self.params.items())
        return f"{self.name}({args})"

    def __call__(self, T: Floats) -> Kinematics:
        return self.curve(T)


# Law shapes --------------------------------------------------------------------------------


def _curve(segments, v_start: float = 0.0) -> PiecewiseCurve:
    return PiecewiseCurve(tuple(s for s in segments if s.t1 - s.t0 > 1e-15), v_start)


def constant_velocity() -> PiecewiseCurve:
    """S = T: velocity jumps from the dwells to 1, so the acceleration is impulsive."""
    return _curve([Segment(0.0, 1.0, poly=(0.0,))], v_start=1.0)


def constant_acceleration() -> PiecewiseCurve:
    """Parabolic motion: a = +4 for T < 1/2, -4 after."""
    return _curve([constant(0.0, 0.5, 1.0), constant(0.5, 0.5, -1.0)])


def simple_harmonic() -> PiecewiseCurve:
    """Cosine acceleration: S = (1 - cos pi T)/2."""
    return _curve([Segment(0.0, 1.0, sines=(Sine(1.0, np.pi, np.pi / 2),))])


def cycloid() -> PiecewiseCurve:
    """Sine acceleration: S = T - sin(2 pi T)/(2 pi)."""
    return _curve([Segment(0.0, 1.0, sines=(Sine(1.0, 2 * np.pi),))])


def composite_sine() -> PiecewiseCurve:
    """a = (15 pi/8) sin 2 pi T + (3 pi/8) sin 6 pi T, amplitudes 5 : 1."""
    return _curve([Segment(0.0, 1.0, sines=(Sine(5.0, 2 * np.pi), Sine(1.0, 6 * np.pi)))])


def modified_trapezoid(Ta: float) -> PiecewiseCurve:
    """Sine ramps of duration Ta joined by constant acceleration; Ta = 1/4 is the cycloid."""
    flat = 0.5 - 2 * Ta
    return _curve(
        [
            sine_rise(0.0, Ta),
            constant(Ta, flat, 1.0),
            cosine_swing(Ta + flat, 2 * Ta),
            constant(0.5 + Ta, flat, -1.0),
            cosine_fall(1.0 - Ta, Ta, -1.0),
        ]
    )


def modified_constant_velocity(Ta: float, Tb: float) -> PiecewiseCurve:
    """Quarter-sine rise over [0, Ta], quarter-cosine fall to zero at Tb, constant velocity
    from Tb to 1 - Tb, and the mirror image. Tb = 1/2 is the modified sine."""
    cv = 1.0 - 2 * Tb
    return _curve(
        [
            sine_rise(0.0, Ta),
            cosine_fall(Ta, Tb - Ta),
            constant(Tb, cv, 0.0),
            sine_rise(1.0 - Tb, Tb - Ta, -1.0),
            cosine_fall(1.0 - Ta, Ta, -1.0),
        ]
    )


def modified_sine(Ta: float) -> PiecewiseCurve:
    """Quarter sine of period 4 Ta at both ends joined by a half cosine; Ta = 1/4 is the cycloid."""
    return modified_constant_velocity(Ta, 0.5)


def msc(F: float) -> PiecewiseCurve:
    """Modified sine with a constant-velocity fraction F (CAMCO's "msc", 3.1 and
    docs/motion-laws.md): the modified sine compressed into (1 - F), i.e. the
    modified constant velocity with Ta = (1 - F)/8 and Tb = (1 - F)/2. F = 0 is the
    modified sine."""
    return modified_constant_velocity((1.0 - F) / 8, (1.0 - F) / 2)


def asymmetric_modified_trapezoid(m: float) -> PiecewiseCurve:
    """Two modified-trapezoid pulses whose peaks have the ratio m = |Am-|/Am+; equal pulse
    areas make the durations m/(1+m) and 1/(1+m) (0.4 and 0.6 for m = 2/3)."""
    d1 = m / (1.0 + m)
    return _curve(mt_pulse(0.0, d1, 1.0) + mt_pulse(d1, 1.0 - d1, -m))


def trapecloid() -> PiecewiseCurve:
    """Trapecloid (梯形摆线, Table 3-1 row 10, m = 1; Table 3-2's "modified cycloid"): a
    modified-trapezoid start and a cycloidal finish, with equal peaks +A and -A.

    a = A sin 4 pi T on [0, 1/8]; A on [1/8, 1/8 + c]; A cos 4 pi (T - 1/8 - c) over the next
    1/4 (from +A to -A); -A cos(pi/2 u/e) over the last e = 5/8 - c (back to zero). v(1) = 0
    requires 1/(4 pi) + c - 2 e/pi = 0, so c = 1/(pi + 2). The ramps of 1/8 follow from
    Jm/Am = 77.5/6.17 = 4 pi.
    """
    c = 1.0 / (np.pi + 2.0)
    e = 5.0 / 8.0 - c
    return _curve(
        [
            sine_rise(0.0, 1 / 8),
            constant(1 / 8, c, 1.0),
            cosine_swing(1 / 8 + c, 1 / 4),
            cosine_fall(3 / 8 + c, e, -1.0),
        ]
    )


def poly345() -> PiecewiseCurve:
    """S = 10T^3 - 15T^4 + 6T^5."""
    return _curve([Segment(0.0, 1.0, poly=(0.0, 60.0, -180.0, 120.0))])


def poly4567() -> PiecewiseCurve:
    """S = 35T^4 - 84T^5 + 70T^6 - 20T^7."""
    return _curve([Segment(0.0, 1.0, poly=(0.0, 0.0, 420.0, -1680.0, 2100.0, -840.0))])


# Registry ----------------------------------------------------------------------------------

#: The shape of every law of the spec's vocabulary, by its name.
SHAPES: dict[str, Callable[..., PiecewiseCurve]] = {
    "constant_velocity": constant_velocity,
    "constant_acceleration": constant_acceleration,
    "simple_harmonic": simple_harmonic,
    "cycloid": cycloid,
    "composite_sine": composite_sine,
    "modified_trapezoid": modified_trapezoid,
    "modified_sine": modified_sine,
    "modified_constant_velocity": modified_constant_velocity,
    "asymmetric_modified_trapezoid": asymmetric_modified_trapezoid,
    "trapecloid": trapecloid,
    "msc": msc,
    "poly345": poly345,
    "poly4567": poly4567,
}

def get_law(name: str, /, **params: float | str) -> MotionLaw:
    """Look a law up by name (or alias) and bind its parameters; unset ones take defaults.

    Raises ValueError with a message that names the offending law or parameter.
    """
    terms, bound = bind(name, params)
    return MotionLaw(terms, bound, SHAPES[terms.name](**bound))


def law_of(motion: MotionSpec) -> MotionLaw:
    """The law a spec's motion section names (`spec.model.MotionSpec`), bound."""
    return get_law(motion.law, **motion.parameters())
