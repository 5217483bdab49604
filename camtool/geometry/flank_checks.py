"""The checks a right-angle cam's flanks get, whatever the family (book 3.3.4, 3.3.6): for each
roller Gn that meets the cam, the largest exact pressure angle where its contact lies on the cam,
the flanks' smallest radius in the roller's section and undercut; and over all of them, the
design's figures. The barrel cam's grooves (geometry.barrel_design) and the roller-gear cam's
ribs (geometry.roller_gear_design) are reports of this one kind."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol, TypeVar

import numpy as np

from ..arrays import Floats
from .indexing import FlankCurvature

#: The flanks: the one the roller presses during the index, and the other (Eq 3-21, 3-33).
FLANKS = (+1, -1)


@dataclass(kw_only=True)
class FlankReport:
    """One roller's groove or rib Gn over the index: what its flanks do where they are on the cam.
    A family names it (LABEL) and the place along the roller (ALONG, in mm)."""

    LABEL: ClassVar[str] = "groove"
    ALONG: ClassVar[str] = "l3_mm"

    Gn: int
    main: bool  # its roller crosses the line of centres during the index
    tau_0_rad: float
    approximate_max_rad: float  # largest |psi| of the approximation (Eq 3-10, 3-29)
    exact_max_rad: float  # largest |psi| along the roller, on the cam (nan: never on it)
    exact_max_at: tuple[float, float] | None  # (T, the place along the roller [m])
    min_flank_radius_m: float  # smallest |radius| of either flank in the roller's section
    book_min_flank_radius_m: float  # the same by the book's formula as printed (Eq 3-28, 3-42)
    undercut: bool

    def as_dict(self) -> dict:
        return {
            self.LABEL: self.Gn, "main": self.main, "tau_0_deg": math.degrees(self.tau_0_rad),
            "max_pressure_angle_deg": {"exact": math.degrees(self.exact_max_rad),
                                       "approximate": math.degrees(self.approximate_max_rad)},
            "max_pressure_angle_at": None if self.exact_max_at is None else
            {"T": self.exact_max_at[0], self.ALONG: self.exact_max_at[1] * 1000.0},
            "min_flank_curvature_radius_mm": self.min_flank_radius_m * 1000.0,
            "book_min_flank_curvature_radius_mm": self.book_min_flank_radius_m * 1000.0,
            "undercut": self.undercut,
        }


def largest(values: np.ndarray, where: np.ndarray) -> float:
    """The largest |value| where `where` holds; nan where it never does."""
    return float(np.max(np.abs(values), where=where, initial=-math.inf)) if np.any(where) else math.nan


R = TypeVar("R", bound=FlankReport)


def secondary_warnings(reports: list[R], limit_rad: float, cite: str = "") -> list[str]:
    """A warning for each secondary groove or rib (where a roller enters or leaves the cam) whose
    exact pressure angle passes the limit: it carries load only beside the main one (3.3.2)."""
    return [f"{r.LABEL} {r.Gn} (a secondary {r.LABEL}, where a roller enters or leaves the cam) reaches "
            f"{math.degrees(r.exact_max_rad):.1f} deg at T = {r.exact_max_at[0]:.3f}; it carries load only beside "
            f"the main {r.LABEL}{cite}"
            for r in reports if not r.main and r.exact_max_at is not None and r.exact_max_rad > limit_rad]


class Family(Protocol):
    """A right-angle cam family's equations over (T, s): s along the roller, tau_0 the roller's
    start angle (geometry.barrel, geometry.roller_gear)."""

    def pressure_angle(self, g: Any, T: Floats, s: Floats, tau_0: Floats) -> np.ndarray: ...

    def flank_section_radius(self, g: Any, T: Floats, s: Floats, tau_0: Floats, flank: int) -> FlankCurvature: ...

    def book_flank_radius(self, g: Any, T: Floats, s: Floats, tau_0: Floats, flank: int) -> np.ndarray: ...


def flank_report(report: type[R], family: Family, g: Any, Gn: int, main: bool, T: np.ndarray, s: np.ndarray,
                 contacts: Callable[[np.ndarray, np.ndarray | float, float], dict[int, np.ndarray]],
                 approximate: np.ndarray, approximate_at: float) -> R:
    """Roller Gn's report over the grid T (n,) x s (m,), s along the roller: the largest exact
    |psi| where either flank's contact point is on the cam (`contacts(T, s, tau_0)`, per flank),
    the smallest |radius| of each flank there (in the roller's section, and by the book's
    formula), whether it is undercut there, and the family's approximation over T
    (`approximate`, where the contact at s = `approximate_at` is on the cam)."""
    tau_0 = float(g.start_angle(Gn))
    TT, SS = T[:, None], s[None, :]
    inside = contacts(TT, SS, tau_0)
    contact = inside[FLANKS[0]] | inside[FLANKS[1]]
    exact, exact_at = math.nan, None
    if np.any(contact):
        where = np.abs(np.where(contact, family.pressure_angle(g, TT, SS, tau_0), np.nan))
        i, j = np.unravel_index(np.nanargmax(where), where.shape)
        exact, exact_at = float(where[i, j]), (float(T[i]), float(s[j]))
    radii, printed, undercut = [math.inf], [math.inf], False
    for f in FLANKS:
        if not np.any(inside[f]):
            continue
        c = family.flank_section_radius(g, TT, SS, tau_0, f)
        radii.append(float(np.nanmin(np.abs(c.radius_m[inside[f]]))))
        printed.append(float(np.nanmin(family.book_flank_radius(g, TT, SS, tau_0, f)[inside[f]])))
        undercut = undercut or bool(np.any(c.undercut[inside[f]]))
    at = contacts(T, approximate_at, tau_0)
    return report(Gn=Gn, main=main, tau_0_rad=tau_0,
                  approximate_max_rad=largest(approximate, at[FLANKS[0]] | at[FLANKS[1]]),
                  exact_max_rad=exact, exact_max_at=exact_at, min_flank_radius_m=min(radii),
                  book_min_flank_radius_m=min(printed), undercut=undercut)


@dataclass(kw_only=True)
class CheckedFlanks:
    """The design's figures over its reports (`reports`: every groove or rib that meets the cam),
    its verdict and the parts of its document every family has. A family's design names the type
    of its `geometry` (stops, threads, hand, index angle and law) and adds its reports."""

    geometry: Any  # the family's geometry (its own type)
    pressure_angle_limit_rad: float
    mesh_tolerance_m: float  # how far the solid may lie from the true surfaces
    warnings: list[str] = field(default_factory=list)

    @property
    def reports(self) -> list[FlankReport]:
        raise NotImplementedError

    @property
    def main(self) -> list[FlankReport]:
        return [r for r in self.reports if r.main]

    @property
    def max_pressure_angle_rad(self) -> float:
        """The largest exact pressure angle on the main grooves or ribs, where they are on the cam."""
        return max(r.exact_max_rad for r in self.main)

    @property
    def approximate_max_rad(self) -> float:
        """The approximation's largest on the main grooves or ribs."""
        return max(r.approximate_max_rad for r in self.main)

    @property
    def min_flank_radius_m(self) -> float:
        return min(r.min_flank_radius_m for r in self.reports)

    @property
    def undercut(self) -> bool:
        return any(r.undercut for r in self.reports)

    @property
    def failures(self) -> list[str]:
        raise NotImplementedError

    @property
    def feasible(self) -> bool:
        return not self.failures

    def undercut_failures(self, remedy: str) -> list[str]:
        """One failure for each groove or rib with an undercut flank, with the remedy."""
        return [f"{r.LABEL} {r.Gn}: a flank is undercut (the roller cannot pass); {remedy}"
                for r in self.reports if r.undercut]

    def flank_failures(self, pressure_remedy: str, undercut_remedy: str) -> list[str]:
        """The main groove's or rib's largest pressure angle above the limit (3.3.2), and each
        undercut flank, with their remedies."""
        out = []
        if not self.max_pressure_angle_rad <= self.pressure_angle_limit_rad:
            out.append(f"the largest pressure angle on the main {self.reports[0].LABEL} is "
                       f"{math.degrees(self.max_pressure_angle_rad):.1f} deg, above cam.pressure_angle_limit_deg = "
                       f"{math.degrees(self.pressure_angle_limit_rad):g}; {pressure_remedy}")
        return out + self.undercut_failures(undercut_remedy)

    def document(self, kind: str, ratio: dict[str, float], third_angle: tuple[str, float], figures: dict[str, Any],
                 checks: dict[str, Any]) -> dict[str, Any]:
        """The design's document: the cam's kind and index, the family's `ratio`, the largest
        pressure angles (exact, by the approximation, and the family's `third_angle`: its name
        and value [rad]) and their limit, the family's `figures`, the flanks' figures, the
        family's `checks` and every report."""
        g = self.geometry
        return {
            "kind": kind, "stops": g.stops, "threads": g.threads, "rollers": g.threads * g.stops, "hand": g.hand,
            "index_angle_deg": math.degrees(g.index_angle_rad), "motion_law": g.law.label(), **ratio,
            "max_pressure_angle_deg": {"exact": math.degrees(self.max_pressure_angle_rad),
                                       "approximate": math.degrees(self.approximate_max_rad),
                                       third_angle[0]: math.degrees(third_angle[1])},
            "pressure_angle_limit_deg": math.degrees(self.pressure_angle_limit_rad), **figures,
            "min_flank_curvature_radius_mm": self.min_flank_radius_m * 1000.0, "undercut": self.undercut, **checks,
            f"{self.reports[0].LABEL}s": [r.as_dict() for r in self.reports],
            "feasible": self.feasible, "failures": self.failures, "warnings": self.warnings,
        }
