"""Figures of a cam design: a parallel indexer's plates with their rollers and pressure angle, and a
barrel or roller-gear cam's pressure angles over the index and along the roller."""

from __future__ import annotations

import numpy as np

from ..geometry.barrel_design import BarrelDesign
from ..geometry.design import ParallelDesign
from ..geometry.flank_checks import Family
from ..geometry.roller_gear_design import RollerGearDesign
from . import pyplot, render


def plot_parallel(result: ParallelDesign, fmt: str = "png") -> bytes:
    """Both plates with their rollers and the governing pressure angle, as a figure file's bytes."""
    plt = pyplot()
    g = result.geometry
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5.5), gridspec_kw={"width_ratios": [1.2, 1]})
    colors = {1: "C0", 2: "C3"}
    for plate, pts in result.contours.items():
        P = result.drawn(np.vstack([pts, pts[:1]]))
        ax.plot(P[:, 0], P[:, 1], color=colors[plate], lw=1.2, label=f"CAM{plate}")
    r = g.roller_radius_m * 1000.0
    for plate, centres in result.rollers_at_start().items():
        for x, y in result.drawn(centres):
            ax.add_patch(plt.Circle((x, y), r, fill=False, color=colors[plate], lw=0.8, ls="--"))
    c = g.center_distance_m * 1000.0
    ax.plot([0, c], [0, 0], "k+", ms=10)
    ax.set_aspect("equal")
    ax.set_title("plates and rollers at the start of an index (mm)")
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, alpha=0.3)

    if result.report.governing is not None:
        T, pos, neg = result.report.governing
        bx.plot(T, np.degrees(pos), label="positive-torque flank")
        bx.plot(T, np.degrees(neg), label="negative-torque flank")
    else:
        bx.text(0.5, 0.5, "infeasible: no closed contour", ha="center", transform=bx.transAxes)
    bx.axhline(np.degrees(result.report.dwell_pressure_angle_rad), color="0.5", ls=":", label="dwell (Eq 3-7)")
    bx.set_xlabel("T")
    bx.set_ylabel("pressure angle (deg)")
    bx.set_title("governing pressure angle over the index")
    bx.set_xlim(0, 1)
    bx.grid(True, alpha=0.3)
    bx.legend(fontsize=8)
    fig.tight_layout()
    return render(fig, fmt)


def plot_barrel(result: BarrelDesign, fmt: str = "png") -> bytes:
    """The pressure angle of each groove over the index (Eq 3-10 at R_c, as Fig 3-20, with the
    exact Eq 3-23 at both ends of the roller), and the main groove's largest along the roller."""
    from ..geometry import barrel as b

    g = result.geometry
    T = np.linspace(0.0, 1.0, 401)
    lo, hi = g.contact_band_m
    curves = [(int(Gn), Gn in g.main_grooves, float(g.start_angle(Gn)), b.groove_approximation(g, Gn, T))
              for Gn in g.grooves]
    mains = [(int(Gn), float(g.start_angle(Gn))) for Gn in g.main_grooves]
    return _flank_figure(b, result, T, (lo, hi), curves, mains, ("groove", "Eq 3-10 at R_c", "l3"),
                         f"kp = {g.kp:.3f}", (g.effective_radius_m, "R_c"), "l3, along the roller (mm)",
                         "main groove along the roller (Eq 3-23)", fmt)


def plot_roller_gear(result: RollerGearDesign, fmt: str = "png") -> bytes:
    """The pressure angle of each rib over the index (Eq 3-29 at the pitch point, with the exact
    Eq 3-38 at both ends of the roller), and the main rib's largest along the roller."""
    from ..geometry import roller_gear as rg

    g = result.geometry
    T = np.linspace(0.0, 1.0, 401)
    curves = [(r.Gn, r.main, r.tau_0_rad, rg.approximate_pressure_angle(g, T, r.tau_0_rad)) for r in result.ribs]
    mains = [(r.Gn, r.tau_0_rad) for r in result.main]
    return _flank_figure(rg, result, T, g.roller_span_m, curves, mains, ("rib", "Eq 3-29 at l", "r2"),
                         f"l/c1 = {g.l_over_c:.3f}", (g.pitch_radius_m, "pitch point l"),
                         "r2, along the roller from the turret axis (mm)", "main rib along the roller (Eq 3-38)", fmt)


def _flank_figure(family: Family, result: BarrelDesign | RollerGearDesign, T: np.ndarray, span: tuple[float, float],
                  curves: list[tuple[int, bool, float, np.ndarray]], mains: list[tuple[int, float]],
                  names: tuple[str, str, str], ratio: str, mark: tuple[float, str], xlabel: str, title: str,
                  fmt: str) -> bytes:
    """A right-angle cam's figure: over the index, each groove's or rib's approximation
    (`curves`: Gn, main, tau_0 and the curve over T) with the exact pressure angle at both ends
    of the roller's `span`; along the roller, each main one's largest (`mains`: Gn, tau_0).
    `names`: what one is called, the approximation's name and the place along the roller's."""
    plt = pyplot()
    g = result.geometry
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    lo, hi = span
    label, approximation, along_name = names
    for k, (Gn, main, tau_0, approx) in enumerate(curves):
        ax.plot(T, np.degrees(approx), color=f"C{k}",
                label=f"{label} {Gn} ({'main' if main else 'secondary'}), {approximation}")
        for s, ls in ((lo, ":"), (hi, "--")):
            ax.plot(T, np.degrees(family.pressure_angle(g, T, s, tau_0)), color=f"C{k}", ls=ls, lw=0.8)
    _over_the_index(ax, result.pressure_angle_limit_rad,
                    f"{ratio}; dotted, dashed: exact at {along_name} = {lo * 1000:.1f}, {hi * 1000:.1f} mm")
    along = np.linspace(lo, hi, 41)
    for k, (Gn, tau_0) in enumerate(mains):
        psi = family.pressure_angle(g, T[:, None], along[None, :], tau_0)
        bx.plot(along * 1000.0, np.degrees(np.max(np.abs(psi), axis=0)), color=f"C{k + 1}", label=f"{label} {Gn}")
    _along_the_roller(bx, result.pressure_angle_limit_rad, mark, xlabel, title)
    fig.tight_layout()
    return render(fig, fmt)


def _over_the_index(ax, limit_rad: float, title: str) -> None:
    """The axes of the pressure angles over the index, with the limit both ways."""
    for sign in (1, -1):
        ax.axhline(sign * np.degrees(limit_rad), color="0.4", lw=0.8)
    ax.set_ylim(-95, 95)
    ax.set_xlim(0, 1)
    ax.set_xlabel("T")
    ax.set_ylabel("pressure angle (deg)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)


def _along_the_roller(bx, limit_rad: float, mark: tuple[float, str], xlabel: str, title: str) -> None:
    """The axes of the largest pressure angle along the roller, with the limit and a place marked
    (its place [m] and name)."""
    bx.axhline(np.degrees(limit_rad), color="0.4", lw=0.8, label="limit")
    bx.axvline(mark[0] * 1000.0, color="0.6", ls=":", label=mark[1])
    bx.set_xlabel(xlabel)
    bx.set_ylabel("largest pressure angle over the index (deg)")
    bx.set_title(title)
    bx.grid(True, alpha=0.3)
    bx.legend(fontsize=8)
