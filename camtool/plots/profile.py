"""Figures of a cam design: a parallel indexer's plates with their rollers and pressure angle, and a
barrel or roller-gear cam's pressure angles over the index and along the roller."""

from __future__ import annotations

import numpy as np

from ..geometry.barrel_design import BarrelDesign
from ..geometry.design import ParallelDesign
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

    plt = pyplot()
    g = result.geometry
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    T = np.linspace(0.0, 1.0, 401)
    lo, hi = g.contact_band_m
    for k, Gn in enumerate(g.grooves):
        tau_0 = float(g.start_angle(Gn))
        kind = "main" if Gn in g.main_grooves else "secondary"
        approx = b.groove_approximation(g, Gn, T)
        ax.plot(T, np.degrees(approx), color=f"C{k}", label=f"groove {Gn} ({kind}), Eq 3-10 at R_c")
        for l3, ls in ((lo, ":"), (hi, "--")):
            ax.plot(T, np.degrees(b.pressure_angle(g, T, l3, tau_0)), color=f"C{k}", ls=ls, lw=0.8)
    _over_the_index(ax, result.pressure_angle_limit_rad,
                    f"kp = {g.kp:.3f}; dotted, dashed: exact at l3 = {lo * 1000:.1f}, {hi * 1000:.1f} mm")
    along = np.linspace(lo, hi, 41)
    for k, Gn in enumerate(g.main_grooves):
        psi = b.pressure_angle(g, T[:, None], along[None, :], float(g.start_angle(Gn)))
        bx.plot(along * 1000.0, np.degrees(np.max(np.abs(psi), axis=0)), color=f"C{k + 1}", label=f"groove {Gn}")
    _along_the_roller(bx, result.pressure_angle_limit_rad, (g.effective_radius_m, "R_c"), "l3, along the roller (mm)",
                      "main groove along the roller (Eq 3-23)")
    fig.tight_layout()
    return render(fig, fmt)


def plot_roller_gear(result: RollerGearDesign, fmt: str = "png") -> bytes:
    """The pressure angle of each rib over the index (Eq 3-29 at the pitch point, with the exact
    Eq 3-38 at both ends of the roller), and the main rib's largest along the roller."""
    from ..geometry import roller_gear as rg

    plt = pyplot()
    g = result.geometry
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    T = np.linspace(0.0, 1.0, 401)
    lo, hi = g.roller_span_m
    for k, rib in enumerate(result.ribs):
        kind = "main" if rib.main else "secondary"
        ax.plot(T, np.degrees(rg.approximate_pressure_angle(g, T, rib.tau_0_rad)), color=f"C{k}",
                label=f"rib {rib.Gn} ({kind}), Eq 3-29 at l")
        for r2, ls in ((lo, ":"), (hi, "--")):
            ax.plot(T, np.degrees(rg.pressure_angle(g, T, r2, rib.tau_0_rad)), color=f"C{k}", ls=ls, lw=0.8)
    _over_the_index(ax, result.pressure_angle_limit_rad,
                    f"l/c1 = {g.l_over_c:.3f}; dotted, dashed: exact at r2 = {lo * 1000:.1f}, {hi * 1000:.1f} mm")
    along = np.linspace(lo, hi, 41)
    for k, main in enumerate(result.main):
        psi = rg.pressure_angle(g, T[:, None], along[None, :], main.tau_0_rad)
        bx.plot(along * 1000.0, np.degrees(np.max(np.abs(psi), axis=0)), color=f"C{k + 1}", label=f"rib {main.Gn}")
    _along_the_roller(bx, result.pressure_angle_limit_rad, (g.pitch_radius_m, "pitch point l"),
                      "r2, along the roller from the turret axis (mm)", "main rib along the roller (Eq 3-38)")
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
