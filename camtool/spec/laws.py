"""The vocabulary of a spec's motion section (book 3.1, Table 3-1): each law's name and
aliases, its parameters with their defaults and admissible intervals, and where it is defined.
`camtool.motion.laws` gives each law its shape; the spec validates against this table alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

@dataclass(frozen=True)
class Param:
    """A numeric parameter of a law with its default and admissible interval."""

    name: str
    default: float
    low: float
    high: float
    low_inclusive: bool = False
    high_inclusive: bool = False
    doc: str = ""

    def check(self, value: Any) -> float:
        try:
            if isinstance(value, str):
                text = value.replace(" ", "")
                if len(text) > 40:
                    raise ValueError
                value = float(Fraction(text))
            else:
                value = float(value)
        except OverflowError:
            value = math.inf
        except (TypeError, ValueError, ZeroDivisionError):
            shown = repr(value) if len(repr(value)) <= 40 else repr(value)[:39] + "…"
            raise ValueError(f"{self.name} must be a number, got {shown}") from None
        lo_ok = value >= self.low if self.low_inclusive else value > self.low
        hi_ok = value <= self.high if self.high_inclusive else value < self.high
        if not (lo_ok and hi_ok and math.isfinite(value)):
            raise ValueError(f"{self.name} must be in {self.interval()}, got {value:g}")
        return value

    def interval(self) -> str:
        lo = "[" if self.low_inclusive else "("
        hi = "]" if self.high_inclusive else ")"
        return f"{lo}{self.low:g}, {self.high:g}{hi}"


@dataclass(frozen=True)
class LawTerms:
    """A law as a spec names it.

    continuity : highest derivative of S that is continuous over the whole motion, the dwells
        before T = 0 and after T = 1 included: 0 for S only (constant velocity), 1 for S and v,
        2 for S, v and a (the dwell-to-dwell laws), 3 when the jerk is continuous too.
    """

    name: str
    title: str
    source: str
    continuity: int
    params: tuple[Param, ...]
    aliases: tuple[str, ...] = ()


_T31 = "Table 3-1 row {}"

#: Every law, in the order of Table 3-1 and then the others.
TERMS: tuple[LawTerms, ...] = (
    LawTerms("constant_velocity", "constant velocity (等速)", _T31.format(1), 0, ()),
    LawTerms("constant_acceleration", "constant acceleration (等加速等减速)", _T31.format(2), 1, (), aliases=("parabolic",)),
    LawTerms("simple_harmonic", "simple harmonic / cosine acceleration (简谐)", _T31.format(3), 1, (), aliases=("cosine", "harmonic")),
    LawTerms("cycloid", "cycloid / sine acceleration (摆线)", _T31.format(4), 2, (), aliases=("cycloidal",)),
    LawTerms("composite_sine", "composite sine (合成正弦)", _T31.format(5), 2, ()),
    LawTerms("modified_trapezoid", "modified trapezoid (修正梯形)", _T31.format(6), 2, (Param("Ta", 1 / 8, 0.0, 0.25, high_inclusive=True, doc="duration of each sine ramp"),), aliases=("mt",)),
    LawTerms("modified_sine", "modified sine (修正正弦)", _T31.format(7), 2, (Param("Ta", 1 / 8, 0.0, 0.5, doc="duration of the steep quarter sine at each end"),), aliases=("ms",)),
    LawTerms("modified_constant_velocity", "modified constant velocity (修正等速)", _T31.format(8), 2, (
            Param("Ta", 1 / 16, 0.0, 0.5, doc="end of the steep quarter sine"),
            Param("Tb", 1 / 4, 0.0, 0.5, high_inclusive=True, doc="start of the constant velocity"),
        ), aliases=("mcv",)),
    LawTerms("asymmetric_modified_trapezoid", "asymmetric modified trapezoid (非对称修正梯形)", _T31.format(9), 2, (Param("m", 2 / 3, 0.0, 10.0, high_inclusive=True, doc="ratio |Am-|/Am+ of the peak accelerations"),), aliases=("amt",)),
    LawTerms("trapecloid", "trapecloid / modified cycloid (梯形摆线)", _T31.format(10) + ", Table 3-2", 2, (), aliases=("modified_cycloid",)),
    LawTerms("msc", "modified sine with constant velocity (msc, CAMCO)", "3.1 note; docs/motion-laws.md", 2, (Param("F", 0.0, 0.0, 1.0, low_inclusive=True, doc="constant-velocity fraction of the index"),)),
    LawTerms("poly345", "3-4-5 polynomial", "standard cam literature", 2, (), aliases=("3-4-5",)),
    LawTerms("poly4567", "4-5-6-7 polynomial", "standard cam literature", 3, (), aliases=("4-5-6-7",)),
)

#: Each law by its name and by each alias.
BY_NAME: dict[str, LawTerms] = {key: t for t in TERMS for key in (t.name, *t.aliases)}


def law_names() -> list[str]:
    """Canonical names of all laws, in Table 3-1 order first."""
    return [t.name for t in TERMS]


def bind(name: str, params: dict) -> tuple[LawTerms, dict[str, float]]:
    """The law `name` (or an alias) with its parameters checked and the unset ones at their
    defaults; ValueError naming the offending law or parameter."""
    terms = BY_NAME.get(name)
    if terms is None:
        raise ValueError(f"unknown motion law {name!r}; use one of: {', '.join(law_names())}")
    known = {p.name: p for p in terms.params}
    unknown = sorted(set(params) - set(known))
    if unknown:
        takes = ", ".join(known) if known else "no parameters"
        raise ValueError(f"law {terms.name!r} has no parameter {unknown[0]!r}; it takes {takes}")
    bound = {p.name: p.check(params.get(p.name, p.default)) for p in terms.params}
    if terms.name == "modified_constant_velocity" and not bound["Ta"] < bound["Tb"]:
        raise ValueError(f"Ta must be < Tb, got Ta={bound['Ta']:g}, Tb={bound['Tb']:g}")
    return terms, bound
