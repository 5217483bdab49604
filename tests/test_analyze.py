"""`camtool analyze` (book chapters 9-10): the statistics against published values and known
injected errors, the rig file's formats and refusals, and the command."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from camtool import api
from camtool.accuracy import statistics as st
from camtool.accuracy.analysis import IndexTheory, analyse
from camtool.accuracy.rig import parse_angle, parse_rig
from camtool.cli.main import cli
from camtool.motion.laws import get_law
from conftest import needs_matplotlib

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = ROOT / "specs" / "rig" / "parallel-4stop-rig.csv"
SPEC = ROOT / "specs" / "parallel-4stop.yaml"


# the statistics of chapter 10 ---------------------------------------------------------------


@pytest.mark.parametrize("n, alpha, printed", [(10, 0.05, 2.176), (20, 0.05, 2.557), (30, 0.05, 2.745),
                                                (10, 0.01, 2.410), (20, 0.01, 2.884)])
def test_grubbs_critical_values_match_grubbs_table(n, alpha, printed):
    """One-sided critical values of Grubbs' test as tabulated (Grubbs 1969, ASTM E178 Table 1),
    to the table's three decimals."""
    assert st.grubbs_critical(n, alpha) == pytest.approx(printed, abs=6e-4)


def test_grubbs_removes_a_planted_outlier_and_nothing_else():
    rng = np.random.default_rng(7)
    x = rng.normal(10.0, 2.0, 300)
    x[57] += 9 * 2.0
    x[201] -= 8 * 2.0
    g = st.grubbs(x, 0.05)
    assert sorted(g.rejected) == [57, 201]
    assert len(g.kept) == 298
    clean = rng.normal(0.0, 1.0, 300)
    assert st.grubbs(clean, 0.01).rejected == []


def test_abbe_flags_a_periodic_error_and_not_noise():
    rng = np.random.default_rng(3)
    i = np.arange(400)
    noise = rng.normal(0.0, 1.0, 400)
    periodic = 1.5 * np.sin(2 * math.pi * i / 40) + noise
    assert st.abbe(periodic - periodic.mean()).present
    assert not st.abbe(noise - noise.mean()).present


def test_the_books_abbe_bound_is_one_sigma():
    """Eq 10-9's bound 1/sqrt n flags about 32 % of pure noise (the statistic's own standard
    deviation); camtool's bound at alpha = 0.05 about 5 % (docs/errata.md)."""
    rng = np.random.default_rng(11)
    book = ours = 0
    trials = 600
    for _ in range(trials):
        u = rng.normal(0.0, 1.0, 100)
        c = st.abbe(u - u.mean(), 0.05)
        book += c.book_present
        ours += c.present
    assert book / trials == pytest.approx(0.317, abs=0.06)
    assert ours / trials == pytest.approx(0.05, abs=0.03)


def test_malikov_flags_a_linear_drift_and_not_noise():
    rng = np.random.default_rng(5)
    n = 500
    noise = rng.normal(0.0, 1.0, n)
    drift = noise + np.linspace(0.0, 1.0, n)
    assert st.malikov(drift - drift.mean()).present
    c = st.malikov(noise - noise.mean())
    assert not c.present
    # the rule |D| >= max |u| finds a drift in most samples of pure noise
    rng = np.random.default_rng(9)
    found = [st.malikov((u := rng.normal(0.0, 1.0, 10)) - u.mean()).book_present for _ in range(1000)]
    assert np.mean(found) == pytest.approx(0.62, abs=0.05)


def test_malikov_odd_count_keeps_the_middle_in_both_halves():
    u = np.array([1.0, 2.0, 3.0, 4.0, 5.0]) - 3.0
    assert st.malikov(u).value == pytest.approx((-2 - 1 + 0) - (0 + 1 + 2))


def test_chi_square_passes_a_normal_sample_and_fails_a_uniform_one():
    rng = np.random.default_rng(2026)
    normal = st.chi_square_normality(rng.normal(5.0, 3.0, 1000))
    assert normal.normal and normal.p_value > 0.05
    assert normal.dof == len(normal.observed) - 3
    assert np.all(normal.expected >= st.MIN_EXPECTED)
    assert normal.observed.sum() == 1000 and normal.expected.sum() == pytest.approx(1000)
    assert not st.chi_square_normality(rng.uniform(0.0, 1.0, 1000)).normal


def test_chi_square_statistic_by_hand():
    """Pearson's sum over the merged bins, and its p-value from the chi-square distribution."""
    from scipy import stats

    x = np.random.default_rng(1).normal(0.0, 1.0, 240)
    c = st.chi_square_normality(x)
    assert c.chi2 == pytest.approx(float(np.sum((c.observed - c.expected) ** 2 / c.expected)), rel=1e-12)
    assert c.p_value == pytest.approx(stats.chi2.sf(c.chi2, c.dof), rel=1e-12)


def test_bin_rule_of_10_2_3():
    """K = n/5 + 1 to 50, n/8 + 1 to 100, n/12 above (10.3.3; 10.2.3 prints n/2)."""
    assert [st.bin_count(n) for n in (30, 50, 80, 100, 240, 1200)] == [7, 11, 11, 13, 20, 100]


def test_confidence_coefficients_as_the_book_prints_them():
    """10.2.3 (4): 1, 2, 2.58, 3 at 68, 95, 99, 99.73 % (rounded); Table 10-1: 1.95996 at 95 %
    and 2.57583 at 99 %. Its 2.24822 at 97.5 % is a misprint for 2.24140 (docs/errata.md)."""
    k = [st.confidence_coefficient(p) for p in st.CONFIDENCE_LEVELS]
    assert [round(k[0]), round(k[1]), round(k[2], 2), round(k[3])] == [1, 2, 2.58, 3]
    assert round(k[1], 5) == 1.95996 and round(k[2], 5) == 2.57583
    assert round(st.confidence_coefficient(97.5), 5) == 2.24140 != 2.24822


def test_skewness_and_kurtosis_of_known_samples():
    x = np.random.default_rng(4).normal(0.0, 1.0, 5000)
    s = st.skewness_kurtosis(x)
    assert abs(s["skewness_z"]) < 2.5 and abs(s["kurtosis_z"]) < 2.5
    e = np.random.default_rng(4).exponential(1.0, 5000)  # skewness 2, excess kurtosis 6
    s = st.skewness_kurtosis(e)
    assert s["skewness"] == pytest.approx(2.0, rel=0.15) and s["skewness_z"] > 10


# the rig file -------------------------------------------------------------------------------


@pytest.mark.parametrize("text, deg", [("90.0034", 90.0034), ("-1.5e-3", -0.0015), ("90°00'12.3\"", 90 + 12.3 / 3600),
                                       ("90°00′12.3″", 90 + 12.3 / 3600), ("90d00m12.3s", 90 + 12.3 / 3600),
                                       ("90:00:12.3", 90 + 12.3 / 3600), ("-0:30:00", -0.5), ("90°30'", 90.5),
                                       ('"90°00\'12.3"""', 90 + 12.3 / 3600), ("12°", 12.0)])
def test_angle_formats(text, deg):
    assert parse_angle(text) == pytest.approx(deg, abs=1e-12)


def _rig_text(rows, header="input_deg,output_deg"):
    return "\n".join([header] + [f"{a},{b}" for a, b in rows]) + "\n"


GOOD = [(i * 1.0, 0.0) for i in range(30)]


@pytest.mark.parametrize("text, where", [
    (_rig_text(GOOD, "input,output"), "line 1: the header"),
    (_rig_text(GOOD[:5] + [(5.0, "abc")] + GOOD[6:]), "line 7: output_deg"),
    (_rig_text(GOOD[:3] + [("3°70'", 0.0)] + GOOD[4:]), "line 5: input_deg"),
    (_rig_text(GOOD[:8]) + "8.0,1.0,2.0\n", "line 10: 3 fields"),
    (_rig_text(GOOD[:4] + [(2.0, 0.0)] + GOOD[5:]), "line 6: input_deg does not increase"),
    (_rig_text(GOOD[:10]), "10 rows"),
    ("", "empty"),
    (_rig_text(GOOD[:5] + [(5.0, "nan")] + GOOD[6:]), "line 7: output_deg"),
])
def test_bad_rig_files_name_the_line(text, where):
    from camtool.errors import BadInput

    with pytest.raises(BadInput, match=where):
        parse_rig(text, "rig.csv")


def test_comments_blank_lines_and_wrapped_columns():
    """Comment and blank lines are skipped (their lines still counted); both columns may start
    again at 0 each turn."""
    rows = [(i * 10.0 % 360.0, (i * 3.0) % 360.0) for i in range(80)]
    text = "# rig 7\n\n" + _rig_text(rows)
    rig = parse_rig(text)
    assert rig.lines[0] == 4
    assert np.allclose(np.degrees(rig.input_rad), np.arange(80) * 10.0)
    assert np.allclose(np.degrees(rig.output_rad), np.arange(80) * 3.0)


# the analysis on synthetic rig data with known errors ----------------------------------------


def synthetic(phase_deg=47.0, station_arcsec=(0, 0, 0, 0, 0, 0), drift_arcsec=0.0, noise_arcsec=1.0, turns=18,
              step_deg=0.5, outlier=None, seed=1, law="cycloid", index_deg=120.0, zero_station=0):
    """Rig rows of a 6-stop indexer whose index takes 120 deg of the input, built here from the
    law alone (not from camtool.accuracy), with the errors given [arcsec]."""
    stops = len(station_arcsec)
    L = get_law(law)
    inp = np.arange(0.0, 360.0 * turns, step_deg)
    u = inp - phase_deg
    k = np.floor(u / 360.0)
    phi = u - 360.0 * k
    tau = 360.0 / stops
    out = tau * (k + L(np.clip(phi / index_deg, 0, 1)).S) + zero_station * tau
    station = np.mod(np.rint(out / tau).astype(int), stops)
    err = (np.array(station_arcsec, dtype=float)[station] + drift_arcsec * (k + 1)
           + np.random.default_rng(seed).normal(0.0, noise_arcsec, len(inp)))
    if outlier is not None:
        err[outlier[0]] += outlier[1]
    return parse_rig(_rig_text(zip(inp, out + err / 3600.0))), IndexTheory(stops, math.radians(index_deg), L)


def indexes_before(d, station):
    """The mean count of indexes made before the rows of a station's dwells, each dwell weighted
    by its rows (dwell 1 comes before the first index)."""
    dwells = [w for w in d["dwells"] if w["station"] == station]
    return sum(w["rows"] * (w["dwell"] - 1) for w in dwells) / sum(w["rows"] for w in dwells)


def test_clean_rig_data_passes_every_criterion():
    rig, theory = synthetic()
    a = analyse(rig, theory)
    d = a.as_dict()
    assert d["phase_deg"] == pytest.approx(47.0, abs=0.01)
    assert d["outliers"] == []
    assert not d["periodic_error"] and not d["progressive_error"]
    assert d["normal"] is True
    assert d["mean_arcsec"] == pytest.approx(0.0, abs=0.1)
    assert d["sigma_arcsec"] == pytest.approx(1.0, rel=0.05)
    assert d["indexing_accuracy_arcsec"] < 0.5


def test_injected_errors_are_found():
    """Station errors (periodic: Abbe), a drift (Malikov), one gross error (Grubbs: its line),
    each station's mean, the indexing accuracy and the largest error of one index."""
    stations = (8.0, -3.0, 0.0, 5.0, -6.0, 2.0)
    rig0, _ = synthetic(station_arcsec=stations)
    # a dwell row: 300 deg of input after the phase lies in the dwell after the first index
    row = int(np.searchsorted(np.degrees(rig0.input_rad), 47.0 + 300.0))
    rig, theory = synthetic(station_arcsec=stations, drift_arcsec=0.3, outlier=(row, 40.0))
    d = analyse(rig, theory).as_dict()
    assert d["outliers"] == [int(rig.lines[row])]
    assert d["periodic_error"] and d["progressive_error"]
    for k, e in enumerate(stations):
        assert d["stations"][k]["mean_arcsec"] == pytest.approx(e + 0.3 * indexes_before(d, k), abs=0.1), k
    steps = [stations[(k + 1) % 6] - stations[k] + 0.3 for k in range(6)]
    assert d["index_step_error_arcsec"] == pytest.approx(max(abs(x) for x in steps), abs=0.3)
    positions = np.array([w["error_arcsec"] for w in d["dwells"]])
    assert d["indexing_accuracy_arcsec"] == pytest.approx(float(np.max(np.abs(positions - positions.mean()))))


@pytest.mark.slow
def test_phase_given_and_zero_on_another_station():
    rig, theory = synthetic(phase_deg=200.0, zero_station=2)
    fitted = analyse(rig, theory).as_dict()
    given = analyse(rig, theory, phase_rad=math.radians(200.0)).as_dict()
    assert fitted["phase_deg"] == pytest.approx(200.0, abs=0.01)
    assert given["phase_fitted"] is False and given["output_zero_station_shift"] == 2
    assert given["sigma_arcsec"] == pytest.approx(fitted["sigma_arcsec"], rel=1e-3)


@pytest.mark.slow
def test_derivatives_by_savitzky_golay_match_the_law():
    """Noise-free rows: the smoothed velocity and acceleration by the input angle peak where
    the law's do, tau_h Cv / theta_h and tau_h Am / theta_h^2."""
    rig, theory = synthetic(noise_arcsec=1e-6, step_deg=0.25)
    d = analyse(rig, theory).as_dict()["derivatives"]
    assert d["velocity"]["peak_measured"] == pytest.approx(d["velocity"]["peak_theory"], rel=2e-3)
    assert d["acceleration"]["peak_measured"] == pytest.approx(d["acceleration"]["peak_theory"], rel=0.01)
    tau, th = 2 * math.pi / 6, math.radians(120.0)
    assert d["velocity"]["peak_theory"] == pytest.approx(tau * 2.0 / th, rel=1e-3)  # cycloid: Cv = 2
    assert d["acceleration"]["peak_theory"] == pytest.approx(tau * 2 * math.pi / th**2, rel=1e-3)  # Am = 2 pi


def test_uneven_input_steps_are_resampled():
    rig, theory = synthetic(noise_arcsec=1e-6)
    keep = np.ones(len(rig.input_rad), dtype=bool)
    keep[::7] = False
    text = _rig_text(zip(np.degrees(rig.input_rad[keep]), np.degrees(rig.output_rad[keep])))
    d = analyse(parse_rig(text), theory).as_dict()["derivatives"]
    assert d["resampled"]
    assert d["velocity"]["peak_measured"] == pytest.approx(d["velocity"]["peak_theory"], rel=5e-3)


# the bundled file and the command ------------------------------------------------------------


@pytest.mark.slow
def test_bundled_rig_file_is_the_scripts_and_its_errors_are_found(tmp_path):
    out = tmp_path / "rig.csv"
    subprocess.run([sys.executable, str(ROOT / "tools" / "rig_data.py"), str(out)], check=True, cwd=ROOT)
    assert out.read_bytes() == BUNDLED.read_bytes()
    d = api.analyze(BUNDLED, SPEC).to_dict()
    assert d["outliers"] == [1212]
    assert d["periodic_error"] and d["progressive_error"]
    assert d["phase_deg"] == pytest.approx(30.0, abs=0.01)
    # the injected +6, -4, +2, -5 plus the drift of 0.5 per index over each station's rows
    for k, e in enumerate((6.0, -4.0, 2.0, -5.0)):
        assert d["stations"][k]["mean_arcsec"] == pytest.approx(e + 0.5 * indexes_before(d, k), abs=0.15), k


@pytest.mark.slow
@needs_matplotlib
def test_command_json_and_plot(tmp_path):
    png = tmp_path / "rig.png"
    r = CliRunner().invoke(cli, ["analyze", str(BUNDLED), "--spec", str(SPEC), "--json", "--plot", str(png)])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    for key in ("mean_arcsec", "sigma_arcsec", "outliers", "periodic_error", "progressive_error", "normal", "chi2",
                "p_value", "indexing_accuracy_arcsec"):
        assert key in d
    assert png.read_bytes()[:4] == b"\x89PNG"


@needs_matplotlib
def test_command_failures_and_bad_input(tmp_path):
    png = tmp_path / "rig.png"
    r = CliRunner().invoke(cli, ["analyze", str(BUNDLED), "--spec", str(SPEC), "--tolerance-arcsec", "2",
                                 "--plot", str(png)])
    assert r.exit_code == 3 and "exceeds the tolerance" in r.output and not png.exists()
    bad = tmp_path / "bad.csv"
    bad.write_text("input_deg,output_deg\n" + "".join(f"{i},0\n" for i in range(30)) + "31,9°75'\n")
    r = CliRunner().invoke(cli, ["analyze", str(bad), "--spec", str(SPEC)])
    assert r.exit_code == 2 and "line 32: output_deg" in r.output and len(r.output.strip().splitlines()) == 1
    osc = tmp_path / "osc.yaml"
    osc.write_text("name: o\nindexer: {kind: oscillator, stroke_deg: 30, rise_angle_deg: 120}\n")
    r = CliRunner().invoke(cli, ["analyze", str(BUNDLED), "--spec", str(osc)])
    assert r.exit_code == 2 and "oscillator" in r.output
    none = tmp_path / "none.yaml"
    none.write_text("name: n\n")
    r = CliRunner().invoke(cli, ["analyze", str(BUNDLED), "--spec", str(none)])
    assert r.exit_code == 2 and "cam: missing section" in r.output
    for args in (["--alpha", "0.1"], ["--dwell-margin", "0.6"], ["--window-deg", "nan"], ["--phase-deg", "inf"]):
        r = CliRunner().invoke(cli, ["analyze", str(BUNDLED), "--spec", str(SPEC), *args])
        assert r.exit_code == 2 and "Traceback" not in r.output, args
    r = CliRunner().invoke(cli, ["analyze", str(tmp_path / "missing.csv"), "--spec", str(SPEC)])
    assert r.exit_code == 2 and "no such file" in r.output


@pytest.mark.slow
def test_theory_from_the_indexer_section():
    """Without a cam section the indexer section gives the stops, its input angle the index angle
    and its motion (or the catalogue's law for the configuration) the law."""
    from camtool.motion.laws import law_of
    from camtool.spec.model import Indexer
    from camtool.sizing.catalogue import load_catalogue

    indexer = {"kind": "parallel", "stops": 4, "input_angle_deg": 180, "motion": {"law": "modified_sine"}}
    by_indexer = api.analyze(BUNDLED, {"name": "rig", "indexer": indexer}).to_dict()
    by_cam = api.analyze(BUNDLED, SPEC).to_dict()
    assert by_indexer["outliers"] == by_cam["outliers"]
    assert by_indexer["sigma_arcsec"] == pytest.approx(by_cam["sigma_arcsec"], rel=1e-9)
    del indexer["motion"]
    d = api.analyze(BUNDLED, {"name": "rig", "indexer": indexer}).to_dict()
    expected = law_of(load_catalogue(None).configuration(Indexer.model_validate(indexer)).motion).label()
    assert d["law"] == expected


def test_readings_that_match_the_theory_exactly(tmp_path):
    """A perfect indexer read by a rig that rounds to whole degrees in the dwells: nothing
    varies, the criteria are not evaluated, the command still reports (exit 0)."""
    rig, theory = synthetic(noise_arcsec=0.0, turns=6)
    inp, out = np.degrees(rig.input_rad), np.degrees(rig.output_rad)
    dwell = np.abs(out - np.rint(out / 60.0) * 60.0) < 1e-6
    out = np.where(dwell, np.rint(out / 60.0) * 60.0, out)
    path = tmp_path / "flat.csv"
    path.write_text(_rig_text(zip(inp, out)))
    spec = tmp_path / "s.yaml"
    spec.write_text("name: six\ncam: {kind: parallel, stops: 6, index_angle_deg: 120, center_distance_mm: 100,\n"
                    "      roller_pitch_radius_mm: 45, roller_radius_mm: 8, roller_width_mm: 10, motion: {law: cycloid}}\n")
    r = CliRunner().invoke(cli, ["analyze", str(path), "--spec", str(spec), "--phase-deg", "47", "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert d["sigma_arcsec"] < 1e-6 and d["periodic_error"] is None and d["normal"] is None
    r = CliRunner().invoke(cli, ["analyze", str(path), "--spec", str(spec), "--phase-deg", "47"])
    assert r.exit_code == 0 and "not evaluated" in r.output
