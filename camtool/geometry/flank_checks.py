"""The checks a right-angle cam's flanks get, whatever the family (book 3.3.4, 3.3.6): for each
roller Gn that meets the cam, the largest exact pressure angle where its contact lies on the cam,
the flanks' smallest radius in the roller's section and undercut; and over all of them, the
design's figures. The barrel cam's grooves (geometry.barrel_design) and the roller-gear cam's
ribs (geometry.roller_gear_design) are reports of this one kind."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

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


@dataclass(frozen=True)
class FlankFigures:
    """What `flank_figures` finds over a (T, s) grid."""

    exact_max_rad: float
    exact_max_at: tuple[float, float] | None
    min_flank_radius_m: float
    book_min_flank_radius_m: float
    undercut: bool


def flank_figures(T: np.ndarray, s: np.ndarray, psi: np.ndarray, inside: dict[int, np.ndarray],
                  section: Callable[[int], FlankCurvature], book: Callable[[int], np.ndarray]) -> FlankFigures:
    """Over the grid T (n,) x s (m,): the largest |psi| where either flank's contact point is on
    the cam (`inside`, per flank), the smallest |radius| of each flank there (`section(flank)`)
    and by the book's formula (`book(flank)`), and whether it is undercut there."""
    contact = inside[FLANKS[0]] | inside[FLANKS[1]]
    exact, at = math.nan, None
    if np.any(contact):
        where = np.abs(np.where(contact, psi, np.nan))
        i, j = np.unravel_index(np.nanargmax(where), where.shape)
        exact, at = float(where[i, j]), (float(T[i]), float(s[j]))
    radii, printed, undercut = [math.inf], [math.inf], False
    for f in FLANKS:
        if not np.any(inside[f]):
            continue
        c = section(f)
        radii.append(float(np.nanmin(np.abs(c.radius_m[inside[f]]))))
        printed.append(float(np.nanmin(book(f)[inside[f]])))
        undercut = undercut or bool(np.any(c.undercut[inside[f]]))
    return FlankFigures(exact, at, min(radii), min(printed), undercut)


def largest(values: np.ndarray, where: np.ndarray) -> float:
    """The largest |value| where `where` holds; nan where it never does."""
    return float(np.max(np.abs(values), where=where, initial=-math.inf)) if np.any(where) else math.nan


class CheckedFlanks:
    """The design's figures over its reports (`reports`: every groove or rib that meets the cam)."""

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
