"""The feasibility map of a design sweep over two keys: feasible points coloured by the objective,
infeasible ones marked."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from . import pyplot, render


def feasibility_map(x: Sequence[float], y: Sequence[float], objective: Sequence[float | None],
                    feasible: Sequence[bool], x_label: str, y_label: str, objective_label: str | None,
                    fmt: str = "png") -> bytes:
    """Points (x, y) of a sweep: feasible ones filled in the objective's colour (or plain without
    an objective), infeasible ones as crosses."""
    plt = pyplot()
    X, Y = np.asarray(x, float), np.asarray(y, float)
    ok = np.asarray(feasible, bool)
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    if ok.any():
        if objective_label is not None:
            values = np.array([v for v, f in zip(objective, ok) if f], float)
            dots = ax.scatter(X[ok], Y[ok], c=values, cmap="viridis", s=60, edgecolors="k", linewidths=0.4)
            fig.colorbar(dots, ax=ax, label=objective_label)
        else:
            ax.scatter(X[ok], Y[ok], color="C2", s=60, edgecolors="k", linewidths=0.4, label="feasible")
    if (~ok).any():
        ax.scatter(X[~ok], Y[~ok], marker="x", color="0.45", s=40, label="infeasible")
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(f"{ok.sum()} of {len(ok)} points feasible")
    ax.grid(True, alpha=0.3)
    if (~ok).any() or objective_label is None:
        ax.legend(loc="best", fontsize=8)
    return render(fig, fmt)
