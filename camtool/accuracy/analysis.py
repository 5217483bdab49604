"""`camtool analyze`: a test rig's measurements of an indexer (chapter 9) against the theory of
its motion law, index angle and stops, and the error analysis of chapter 10 on its dwell
positions.

The theory: the cam turns once per index; over the cam angle phi from the index's start the
output moves tau_h S(phi / theta_h) for phi <= theta_h (tau_h = 2 pi / stops) and dwells for the
rest of the turn. Where the rig's input zero lies against the index's start (the phase) is
fitted by least squares unless given; the output is taken as the rig measured it, its zero on a
station (a whole number of indexes is taken off when the rig's zero is another station).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..motion.laws import MotionLaw
from . import statistics as st
from .rig import RigData

ARCSEC = math.pi / (180.0 * 3600.0)  # rad per arc-second
#: A spread of the dwell errors below this [arcsec] is the rounding of the readings: no statistics.
FLAT_ARCSEC = 1e-6


@dataclass(frozen=True)
class IndexTheory:
    """The indexer's motion: stops, the cam angle theta_h of one index [rad] and its law."""

    stops: int
    index_angle_rad: float
    law: MotionLaw

    @property
    def output_step_rad(self) -> float:
        """tau_h = 2 pi / stops, the output's angle of one index."""
        return 2.0 * math.pi / self.stops

    def _place(self, input_rad: np.ndarray, phase_rad: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(k, phi, T): the indexes begun before each input angle, the cam angle since the last
        began, and the law's time T = phi / theta_h within [0, 1]."""
        u = np.asarray(input_rad, dtype=float) - phase_rad
        k = np.floor(u / (2.0 * math.pi))
        phi = u - 2.0 * math.pi * k
        return k, phi, np.clip(phi / self.index_angle_rad, 0.0, 1.0)

    def output_angle(self, input_rad: np.ndarray, phase_rad: float) -> np.ndarray:
        """The output angle [rad] at the input angles, the index starting where input - phase is
        a whole turn (the law's S alone: what the phase fit evaluates on its grid)."""
        k, _, T = self._place(input_rad, phase_rad)
        return self.output_step_rad * (k + self.law.curve.displacement(T))

    def output(self, input_rad: np.ndarray, phase_rad: float) -> tuple[np.ndarray, ...]:
        """The output angle [rad] and its first three derivatives by the input angle [rad/rad^k]
        at the input angles."""
        k, phi, T = self._place(input_rad, phase_rad)
        th = self.index_angle_rad
        S, v, a, j = self.law(T)
        moving = phi < th
        tau = self.output_step_rad
        out = tau * (k + S)
        return (out, np.where(moving, tau * v / th, 0.0), np.where(moving, tau * a / th**2, 0.0),
                np.where(moving, tau * j / th**3, 0.0))

    def cam_angle(self, input_rad: np.ndarray, phase_rad: float) -> np.ndarray:
        """phi, the cam angle from the last index's start [rad], in [0, 2 pi)."""
        u = np.asarray(input_rad, dtype=float) - phase_rad
        return np.mod(u, 2.0 * math.pi)


#: The most rows the phase fit looks at (spread evenly over the file), so that a long file's fit
#: stays well under a second.
PHASE_FIT_ROWS = 20_000


def fit_phase(theory: IndexTheory, rig: RigData) -> float:
    """The phase [rad] that brings the theory nearest the measurements in least squares (an
    output offset fitted with it): a 0.25 degree grid, then golden-section search about the best,
    over at most PHASE_FIT_ROWS rows."""
    rows = np.unique(np.linspace(0, len(rig.input_rad) - 1, min(len(rig.input_rad), PHASE_FIT_ROWS)).astype(int))
    x, y = rig.input_rad[rows], rig.output_rad[rows]

    def cost(phase: float) -> float:
        r = y - theory.output_angle(x, phase)
        return float(np.sum((r - r.mean()) ** 2))

    grid = np.radians(np.arange(0.0, 360.0, 0.25))
    best = float(grid[int(np.argmin([cost(g) for g in grid]))])
    lo, hi = best - math.radians(0.25), best + math.radians(0.25)
    g = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = hi - g * (hi - lo), lo + g * (hi - lo)
    fc, fd = cost(c), cost(d)
    for _ in range(60):
        if fc < fd:
            hi, d, fd = d, c, fc
            c = hi - g * (hi - lo)
            fc = cost(c)
        else:
            lo, c, fc = c, d, fd
            d = lo + g * (hi - lo)
            fd = cost(d)
    return float(np.mod(0.5 * (lo + hi), 2.0 * math.pi))


def savgol_window(step_rad: float, window_rad: float, polyorder: int) -> int:
    """An odd sample count spanning about window_rad, at least polyorder + 2."""
    n = max(int(round(window_rad / step_rad)), polyorder + 2)
    return n + 1 if n % 2 == 0 else n


@dataclass(kw_only=True)
class AccuracyAnalysis:
    rig: RigData
    theory: IndexTheory
    theory_output_rad: np.ndarray  # the theory's output at every row
    phase_rad: float
    phase_fitted: bool
    alpha: float
    dwell_margin: float
    error_rad: np.ndarray  # measured - theory, every row
    dwell: np.ndarray  # the rows in a dwell (mask)
    station: np.ndarray  # the station of each row
    occurrence: np.ndarray  # which dwell each row belongs to (-1 while indexing)
    outlier_rows: np.ndarray  # indices of the dwell rows Grubbs rejected
    kept: np.ndarray  # mask of the dwell rows kept
    random_arcsec: np.ndarray  # the kept dwell rows less their station's mean, in order
    derivatives: dict[str, Any]
    document: dict[str, Any] = field(default_factory=dict)
    failures: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def as_dict(self) -> dict[str, Any]:
        return self.document


def analyse(rig: RigData, theory: IndexTheory, phase_rad: float | None = None, alpha: float = 0.05,
            dwell_margin: float = 0.1, window_rad: float | None = None, polyorder: int = 5,
            max_outlier_share: float = 0.05) -> AccuracyAnalysis:
    """Compare the rig's measurements with `theory` and analyse the dwell positions (10.1-10.3).

    phase_rad: the input angle where an index starts (None: fitted); alpha: Grubbs' risk and the
    chi-square test's level; dwell_margin: the share of each dwell left out at both ends (the
    settling after an index); window_rad: the Savitzky-Golay window for the derivatives (default
    a tenth of the index angle); max_outlier_share: more outliers than this share are warned of
    (10.3.1 (3): 1-5 %)."""
    from scipy.signal import savgol_filter

    fitted = phase_rad is None
    phase = fit_phase(theory, rig) if phase_rad is None else phase_rad % (2.0 * math.pi)
    out = theory.output_angle(rig.input_rad, phase)
    tau = theory.output_step_rad
    shift = round(float(np.mean(rig.output_rad - out)) / tau)  # the rig's zero on another station
    out = out + shift * tau
    err = rig.output_rad - out
    phi = theory.cam_angle(rig.input_rad, phase)
    th = theory.index_angle_rad
    margin = dwell_margin * (2.0 * math.pi - th)
    dwell = (phi >= th + margin) & (phi <= 2.0 * math.pi - margin)
    station = np.mod(np.rint(out / tau).astype(int), theory.stops)
    turn = theory._place(rig.input_rad, phase)[0].astype(int)  # the indexes begun before each row
    occurrence = np.where(dwell, turn - turn.min(), -1)
    dwell_idx = np.nonzero(dwell)[0]
    if len(dwell_idx) < st.MIN_EXPECTED * 4:
        from ..errors import BadInput

        raise BadInput(f"{rig.source}: {len(dwell_idx)} rows lie in a dwell; the analysis needs at least "
                       f"{int(st.MIN_EXPECTED * 4)} (measure longer, or sample the dwell more densely)")
    # gross errors first (10.3), each row against its own station: a station's systematic error
    # is not an outlier (its median is taken off, which the outlier itself cannot move)
    e_arcsec = err[dwell_idx] / ARCSEC
    st_of = station[dwell_idx]
    centre = np.zeros(theory.stops)
    for k in np.unique(st_of):
        centre[k] = np.median(e_arcsec[st_of == k])
    g = st.grubbs(e_arcsec - centre[st_of], alpha)
    kept_idx = dwell_idx[g.kept]
    kept = np.zeros(len(err), dtype=bool)
    kept[kept_idx] = True
    x = err[kept_idx] / ARCSEC
    m, s = st.mean(x), st.bessel_sigma(x)
    # below the rounding of the readings nothing varies, and the criteria divide by the spread
    varies = s > FLAT_ARCSEC
    abbe = st.abbe(x - m, alpha) if varies else None
    malikov = st.malikov(x - m, alpha) if varies else None
    # each station's dwell error, and the random part: each row less its station's mean
    st_kept = station[kept_idx]
    station_mean = np.zeros(theory.stops)
    stations = []
    for k in range(theory.stops):
        v = x[st_kept == k]
        if len(v):
            station_mean[k] = np.mean(v)
            stations.append({"station": k, "rows": int(len(v)), "mean_arcsec": float(station_mean[k]),
                             "sigma_arcsec": float(np.std(v, ddof=1)) if len(v) > 1 else None})
    random = x - station_mean[st_kept]
    chi: st.ChiSquare | None = None
    shape: dict[str, float | None] = dict.fromkeys(("skewness", "excess_kurtosis", "skewness_z", "kurtosis_z"))
    if st.bessel_sigma(random) <= FLAT_ARCSEC:
        chi_problem = f"the dwell readings do not vary about their stations' means (σ below {FLAT_ARCSEC:g}\")"
    else:
        shape = dict(st.skewness_kurtosis(random))
        try:
            chi = st.chi_square_normality(random, alpha)
        except ValueError as exc:
            chi_problem = str(exc)
    # each dwell's position, each station's
    occ = occurrence[kept_idx]
    dwells = []
    for o in np.unique(occ):
        rows = kept_idx[occ == o]
        dwells.append({"dwell": int(o) + 1, "station": int(station[rows[0]]), "first_line": int(rig.lines[rows[0]]),
                       "rows": int(len(rows)), "error_arcsec": float(np.mean(err[rows])) / ARCSEC})
    positions = np.array([d["error_arcsec"] for d in dwells])
    for row in stations:
        row["dwells"] = sum(1 for d in dwells if d["station"] == row["station"])
    accuracy = float(np.max(np.abs(positions - positions.mean())))
    step_error = float(np.max(np.abs(np.diff(positions)))) if len(positions) > 1 else None
    moving = ~dwell & (phi < th)
    derivs = _derivatives(rig, theory, phase, moving, window_rad, polyorder, savgol_filter)
    analysis = AccuracyAnalysis(rig=rig, theory=theory, theory_output_rad=out, phase_rad=phase, phase_fitted=fitted,
                                alpha=alpha, dwell_margin=dwell_margin, error_rad=err, dwell=dwell, station=station,
                                occurrence=occurrence, outlier_rows=dwell_idx[g.rejected], kept=kept,
                                random_arcsec=random,
                                derivatives=derivs)
    share = len(g.rejected) / len(dwell_idx)
    if share > max_outlier_share:
        analysis.warnings.append(f"Grubbs rejected {len(g.rejected)} of {len(dwell_idx)} dwell rows ({share:.1%}), "
                                 f"more than {max_outlier_share:.0%}: look at the rig before the statistics (10.3.1)")
    if abbe is not None and abbe.present:
        analysis.warnings.append(f"Abbe's criterion finds a periodic systematic error ({abbe.value:.3g} > "
                                 f"{abbe.bound:.3g}, Eq 10-9)")
    if malikov is not None and malikov.present:
        analysis.warnings.append(f"Malikov's criterion finds a progressive systematic error (|D| = "
                                 f"{abs(malikov.value):.4g}\" > {malikov.bound:.4g}\", Eq 10-10)")
    if chi is None:
        analysis.warnings.append(f"no chi-square test: {chi_problem}")
    elif not chi.normal:
        analysis.warnings.append(f"the dwell errors are not normal by the chi-square test (p = {chi.p_value:.3g} < "
                                 f"{alpha:g})")
    motion = err[moving] / ARCSEC
    analysis.document = {
        "rows": int(len(err)), "dwell_rows": int(len(dwell_idx)), "stops": theory.stops,
        "index_angle_deg": math.degrees(th), "law": theory.law.label(),
        "phase_deg": math.degrees(phase), "phase_fitted": fitted, "output_zero_station_shift": int(shift),
        "dwell_margin": dwell_margin, "alpha": alpha,
        "displacement_error": {
            "max_abs_arcsec": float(np.max(np.abs(err))) / ARCSEC,
            "rms_arcsec": float(np.sqrt(np.mean(err**2))) / ARCSEC,
            "max_abs_while_indexing_arcsec": float(np.max(np.abs(motion))) if len(motion) else None},
        "derivatives": derivs,
        "mean_arcsec": m, "sigma_arcsec": s, "sigma_of_mean_arcsec": s / math.sqrt(len(x)),
        "outliers": [int(rig.lines[i]) for i in dwell_idx[g.rejected]],
        "outlier_values_arcsec": [float(err[i]) / ARCSEC for i in dwell_idx[g.rejected]],
        "grubbs_critical": g.criticals,
        "periodic_error": None if abbe is None else abbe.present, "abbe": _criterion(abbe),
        "progressive_error": None if malikov is None else malikov.present, "malikov": _criterion(malikov),
        "random_sigma_arcsec": st.bessel_sigma(random),
        "normal": None if chi is None else bool(chi.normal),
        "normality_of": "each dwell row less its station's mean",
        "chi2": None if chi is None else chi.chi2, "p_value": None if chi is None else chi.p_value,
        "chi2_dof": None if chi is None else chi.dof, "chi2_critical": None if chi is None else chi.critical,
        "chi2_bins": None if chi is None else int(len(chi.observed)),
        "bins_rule": st.bin_count(len(random)),
        **shape,
        "confidence_intervals_arcsec": st.confidence_intervals(x),
        "stations": stations, "dwells": dwells,
        "indexing_accuracy_arcsec": accuracy, "index_step_error_arcsec": step_error,
        "warnings": analysis.warnings, "failures": analysis.failures,
    }
    return analysis


def _criterion(c: st.Criterion | None) -> dict[str, Any] | None:
    if c is None:
        return None
    return {"value": c.value, "bound": c.bound, "present": c.present, "book_bound": c.book_bound,
            "book_present": c.book_present}


def _derivatives(rig: RigData, theory: IndexTheory, phase: float, moving: np.ndarray, window_rad: float | None,
                 polyorder: int, savgol_filter) -> dict[str, Any]:
    """Velocity, acceleration and jerk of the output by the input angle, measured by
    Savitzky-Golay derivatives on a uniform grid of the input (the rows resampled there when the
    rig's steps vary), against the theory's, over the rows of the index."""
    x, y = rig.input_rad, rig.output_rad
    step = float(np.median(np.diff(x)))
    uniform = bool(np.allclose(np.diff(x), step, rtol=1e-6, atol=0.0))
    grid = x if uniform else np.arange(x[0], x[-1], step)
    yg = y if uniform else np.interp(grid, x, y)
    window = theory.index_angle_rad / 10.0 if window_rad is None else window_rad
    n = savgol_window(step, window, polyorder)
    if n > len(grid):
        return {"window_deg": math.degrees(window), "skipped": f"the window ({n} samples) is longer than the data"}
    names = ("velocity", "acceleration", "jerk")
    _, *theory_g = theory.output(grid, phase)
    moving_g = moving if uniform else (theory.cam_angle(grid, phase) < theory.index_angle_rad)
    d: dict[str, Any] = {"window_deg": math.degrees(n * step), "window_samples": n, "polyorder": polyorder,
                         "resampled": not uniform, "unit": "output rad per input rad^k"}
    for k, name in enumerate(names, start=1):
        measured = savgol_filter(yg, n, polyorder, deriv=k, delta=step)
        want = theory_g[k - 1]
        diff = (measured - want)[moving_g]
        d[name] = {"peak_measured": float(np.max(np.abs(measured[moving_g]))) if moving_g.any() else None,
                   "peak_theory": float(np.max(np.abs(want))),
                   "rms_difference": float(np.sqrt(np.mean(diff**2))) if len(diff) else None}
    return d
