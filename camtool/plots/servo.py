"""Figure of a feed drive (chapter 6): the step response, the following error of a ramp and
the Bode plot of the full model, each beside its closed form."""

from __future__ import annotations

import numpy as np

from ..servo import loop as lp
from ..servo.analysis import ServoAnalysis
from . import pyplot, render


def plot_servo(analysis: ServoAnalysis, fmt: str = "png") -> bytes:
    """`analysis` (servo.analysis.ServoAnalysis) as a figure file's bytes in format `fmt`."""
    plt = pyplot()
    A, B, C, _ = analysis.matrices()
    k_s, F = analysis.system_gain_1_s, analysis.feed_m_s
    t = np.linspace(0.0, 6.0 / k_s, 3000)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    ax = axes[0, 0]
    ax.plot(t * 1000.0, lp.step_response(A, B, C, t), label="full model")
    ax.plot(t * 1000.0, 1.0 - np.exp(-k_s * t), "--", label=f"1/(1 + s/k_s), k_s = {k_s:g} 1/s (Eq 6-30)")
    ax.set(xlabel="t [ms]", ylabel="x_0 / x_c", title="step response")
    ax.legend(fontsize=8)
    ax = axes[0, 1]
    ax.plot(t * 1000.0, lp.ramp_error(A, B, C, t, F) * 1000.0, label="full model")
    ax.axhline(analysis.following_error_m * 1000.0, ls="--", color="C1",
               label=f"F/k_s = {analysis.following_error_m * 1000:.4g} mm (Eq 6-38)")
    ax.set(xlabel="t [ms]", ylabel="x_c - x_0 [mm]", title=f"following error at F = {F * 60_000:g} mm/min")
    ax.legend(fontsize=8)
    w = np.geomspace(0.01 * k_s, 10.0 * max(analysis.omega_n_rad_s, k_s), 800)
    g = lp.frequency_response(A, B, C, w)
    for ax, y, label in ((axes[1, 0], 20.0 * np.log10(np.abs(g)), "|x_0/x_c| [dB]"),
                         (axes[1, 1], np.degrees(np.unwrap(np.angle(g))), "phase [deg]")):
        ax.semilogx(w, y, label="full model")
        first = 1.0 / (1.0 + 1j * w / k_s)
        ax.semilogx(w, 20.0 * np.log10(np.abs(first)) if "dB" in label else np.degrees(np.angle(first)), "--",
                    label="first order (Eq 6-30)")
        ax.axvline(analysis.omega_n_rad_s, color="0.6", lw=0.8)
        ax.set(xlabel="ω [rad/s]", ylabel=label)
        ax.grid(True, which="both", alpha=0.3)
    axes[1, 0].set_title(f"Bode; ω_n = {analysis.omega_n_rad_s:.4g} rad/s (Eq 6-18), bandwidth "
                         f"{analysis.bandwidth_rad_s:.4g} rad/s")
    axes[1, 0].legend(fontsize=8)
    fig.suptitle(f"feed drive, {'closed' if analysis.loop.closed else 'semi-closed'} loop: ξ = "
                 f"{analysis.damping_ratio:.3g}, T_E = {analysis.T_E_s * 1000:.3g} ms, "
                 f"servo stiffness {1e-6 / analysis.compliance_m_per_N:.4g} N/µm", fontsize=10)
    fig.tight_layout()
    return render(fig, fmt)
