"""Figure of a test rig's measurements (chapters 9-10): measured against theoretical output, the
error curve with the dwell rows and the outliers, and the histogram of the random part of the
dwell errors with the fitted normal."""

from __future__ import annotations

import math

import numpy as np

from ..accuracy.analysis import ARCSEC, AccuracyAnalysis
from . import pyplot, render


def plot_accuracy(a: AccuracyAnalysis, fmt: str = "png") -> bytes:
    """`a` as a figure file's bytes in format `fmt`."""
    from scipy import stats

    plt = pyplot()
    d = a.as_dict()
    x = np.degrees(a.rig.input_rad)
    fig, axes = plt.subplots(3, 1, figsize=(10, 10))
    ax = axes[0]
    ax.plot(x, np.degrees(a.rig.output_rad), lw=1.2, label="measured")
    ax.plot(x, np.degrees(a.theory_output_rad), "--", lw=0.9, label=f"theory: {d['law']}, {d['stops']} stops")
    ax.set(xlabel="input [deg]", ylabel="output [deg]", title="output against input")
    ax.legend(fontsize=8)
    ax = axes[1]
    e = a.error_rad / ARCSEC
    ax.plot(x, e, lw=0.6, color="0.5", label="measured - theory")
    ax.plot(x[a.kept], e[a.kept], ".", ms=1.5, color="C0", label="dwell rows kept")
    if len(a.outlier_rows):
        ax.plot(x[a.outlier_rows], e[a.outlier_rows], "x", color="C3", ms=7, label="rejected (Grubbs)")
    ax.set(xlabel="input [deg]", ylabel="error [arcsec]",
           title=f"error: indexing accuracy ±{d['indexing_accuracy_arcsec']:.3g}\", mean {d['mean_arcsec']:.3g}\", "
           f"σ {d['sigma_arcsec']:.3g}\"")
    ax.legend(fontsize=8, loc="upper right")
    ax = axes[2]
    random = a.random_arcsec
    ax.hist(random, bins=max(10, min(80, int(math.sqrt(len(random))))), density=True, alpha=0.6,
            label="dwell rows less their station's mean")
    s = float(np.std(random, ddof=1))
    grid = np.linspace(random.min(), random.max(), 300)
    ax.plot(grid, stats.norm.pdf(grid, random.mean(), s), color="C1", label=f"normal, σ = {s:.3g}\"")
    verdict = "not evaluated" if d["normal"] is None else ("normal" if d["normal"] else "not normal")
    p = "" if d["p_value"] is None else f", χ² p = {d['p_value']:.3g}"
    ax.set(xlabel="error [arcsec]", ylabel="density", title=f"random part: {verdict}{p}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return render(fig, fmt)
