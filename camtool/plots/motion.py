"""Figure of a motion law: S, v, a and j over T (book Fig 3-1 style)."""

from __future__ import annotations

import numpy as np

from ..motion.characteristics import Characteristics
from ..motion.laws import MotionLaw
from . import pyplot, render


def plot_law(law: MotionLaw, chars: Characteristics, fmt: str = "png") -> bytes:
    """S, v, a, j of `law` as a figure file's bytes in format `fmt` (png, jpeg, svg, pdf)."""
    plt = pyplot()
    breaks = law.curve.breakpoints
    # sample every segment separately so that jumps are drawn as jumps, not slopes
    pieces = [np.linspace(t0, t1, 200) for t0, t1 in zip(breaks[:-1], breaks[1:])]
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(7, 9))
    labels = ("S", "v = dS/dT", "a = d²S/dT²", "j = d³S/dT³")
    for t in pieces:
        k = law(t)
        for ax, y in zip(axes, k):
            ax.plot(t, y, color="C0")
    for ax, label in zip(axes, labels):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        for b in breaks[1:-1]:
            ax.axvline(b, color="0.8", lw=0.6, zorder=0)
    axes[-1].set_xlabel("T")
    axes[-1].set_xlim(0, 1)

    def f(x):
        """Signed, with a true minus sign, and the book's ∞ for an unbounded value."""
        text = "∞" if np.isinf(x) else f"{abs(x):.4g}"
        return ("−" if x < 0 else "+") + text

    fig.suptitle(
        f"{law.label()} — Cv {f(chars.Cv)[1:]}, Am {f(chars.Am_pos)}/{f(chars.Am_neg)}, "
        f"(v·a)max {f(chars.AVmax)}, Jm {f(chars.Jm_pos)}/{f(chars.Jm_neg)}",
        fontsize=9,
    )
    fig.tight_layout()
    return render(fig, fmt)
