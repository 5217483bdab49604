"""Figure of a parallel indexer: both plates with their rollers, and the pressure angle over T."""

from __future__ import annotations

import numpy as np

from ..geometry.design import ParallelDesign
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
