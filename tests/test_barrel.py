"""The cylindrical-cam groove program of book 11.1 (Table 11-1 rows, Table 11-2 words, closure,
backlash take-up, micro compensation, node table CSV)."""

import csv
import json
import math
import re
import shutil

import pytest

from camtool.motion import get_law
from camtool.nc.barrel_nodes import COLUMNS, groove_of, groove_table, guide_nodes
from camtool.spec.load import load_spec
from conftest import SPECS, printed, ran_rs274

BOOK = SPECS / "book-11.1-barrel-cam.yaml"
needs_rs274 = pytest.mark.skipif(shutil.which("rs274") is None, reason="rs274 (linuxcnc-uspace) not installed")


@pytest.fixture(scope="module")
def rows():
    spec = load_spec(BOOK)
    return {r["node"]: r for r in groove_table(groove_of(spec.cam, spec.machining.barrel), get_law("simple_harmonic")).rows}


def run(runner, cli, spec, *args):
    r = runner.invoke(cli, ["gcode", str(spec), *map(str, args), "--json"])
    return r, (json.loads(r.stdout) if r.stdout.strip().startswith("{") else None)


# Table 11-1 (line 4093), guide arcs and dwell grooves: X mm, table deg, X pulses, table pulses.
# The book works from arc centres rounded to 0.01 mm, so its guide nodes can differ from the exact
# S curve by a count; those rows are compared to 0.02 mm and 0.025 deg.
EXACT = {
    "A1": (14.63, 0.0, 1463, 0), "A2": (14.40, -2.55, 1440, -204), "A20": (-8.77, -44.28, -877, -3542),
    "C": (-21.50, -68.0, -2150, -5440), "D1": (-21.50, -360.0, -2150, -28800),
    "G1": (-76.50, -732.0, -7650, -58560), "I": (-112.63, -800.0, -11263, -64000),
}
CLOSE = {"A19": (-6.62, -42.33), "B1": (-10.10, -45.44), "B2": (-11.60, -46.76), "B13": (-21.24, -64.38),
         "B14": (-21.43, -66.13), "G2": (-76.57, -733.88), "H1": (-87.90, -754.58), "H2": (-89.23, -755.74),
         "H20": (-112.40, -797.45)}


@pytest.mark.parametrize("node", list(EXACT))
def test_table_11_1_guide_and_dwell_rows(rows, node):
    x, t, xp, tp = EXACT[node]
    r = rows[node]
    assert printed(r["x_mm"], f"{x:.2f}") and printed(r["table_deg"], f"{t:.2f}")
    assert (r["x_pulses"], r["table_pulses"]) == (xp, tp)


@pytest.mark.parametrize("node", list(CLOSE))
def test_table_11_1_guide_rows_near_the_book(rows, node):
    x, t = CLOSE[node]
    assert rows[node]["x_mm"] == pytest.approx(x, abs=0.02) and rows[node]["table_deg"] == pytest.approx(t, abs=0.025)


def test_table_11_1_increments_and_developed_y(rows):
    assert (rows["A2"]["dx_pulses"], rows["A2"]["dtable_pulses"]) == (-23, -204)
    assert (rows["A20"]["dx_pulses"], rows["A20"]["dtable_pulses"]) == (-215, -156)
    assert (rows["D1"]["dx_pulses"], rows["D1"]["dtable_pulses"]) == (0, -23360)  # the straight dwell groove
    assert (rows["G1"]["dx_pulses"], rows["G1"]["dtable_pulses"]) == (0, -23360)
    assert (rows["I"]["dx_pulses"], rows["I"]["dtable_pulses"]) == (-23, -204)
    # y is developed within the current turn: G1 at -732 deg is -12 deg, -15.71 mm
    assert printed(rows["G1"]["y_mm"], "-15.71") and printed(rows["I"]["y_mm"], "-104.72")
    assert rows["D1"]["y_mm"] == pytest.approx(0.0, abs=1e-4)


def test_guide_arcs_by_chord_approximation():
    """2 deg steps on R96 and 3 deg on R44 (the whole degrees of 2.34 and 3.46), the remainder a
    step of its own on R96 (1.2 deg) and joined to the last step on R44 (3.18 deg, still within
    0.02 mm); the junction B1 is where the book evaluates the arc width gain, at 137.809 deg."""
    ga = load_spec(BOOK).machining.barrel.guide_arcs
    nodes, (t1, t2) = guide_nodes(ga, 150.0, 0.02)
    names = [n.name for n in nodes]
    assert names.count("C") == 1 and sum(n.startswith("A") for n in names) == 20 and sum(n.startswith("B") for n in names) == 14
    th = {n.name: n.theta_deg for n in nodes}
    assert th["A1"] - th["A2"] == pytest.approx(2.0) and th["A20"] - th["B1"] != pytest.approx(2.0)
    assert th["B2"] - th["B1"] == pytest.approx(3.0) and 180.0 - th["B14"] == pytest.approx(t2 - 39.0)
    assert th["B1"] == pytest.approx(137.809, abs=0.01)
    sag = 44.0 * (1 - math.cos(math.radians(180.0 - th["B14"]) / 2))
    assert sag <= 0.02


def _words(program):
    lines = [ln for ln in program.splitlines() if ln.strip()]
    return lines, {a: sum(int(v) for ln in lines for a2, v in re.findall(r"([XYZ])([-+]\d+)", ln) if a2 == a) for a in "XYZ"}


def test_book_program_words(runner, cli):
    """Table 11-2: N001 X+4000 (O -> P), N003 G39 G41 X-900 (2000 pulses less R_f = 1100), the
    plunge under G18, the guide-arc and cam-curve increments, the two dwell grooves, M02."""
    r, d = run(runner, cli, BOOK)
    assert r.exit_code == 0, r.output
    lines, sums = _words(d["program"])
    assert lines[0] == "N001 G01 G17 X+4000 F7 CR" and lines[1] == "N002 X-537 CR"
    assert lines[2] == "N003 G39 G41 X-900 CR" and lines[3].startswith("N004 G40 Y+")
    assert any(re.fullmatch(r"N\d{3} G18 Z-1600 F6 CR", ln) for ln in lines)
    body = [ln.split(" ", 1)[1] for ln in lines]
    assert "G17 X-23 Y-204 F1 CR" in body and "X-215 Y-156 CR" in body  # A1 -> A2, A19 -> A20
    assert body.count("Y-23360 CR") == 2  # C -> D1 and F -> G1
    assert "X-108 Y-80 CR" in body  # D40 -> E1 (N082)
    assert lines[-1].endswith("M02 CR") and all(re.fullmatch(r"N\d{3} .+ CR", ln) for ln in lines)
    assert sums == {"X": 0, "Y": 0, "Z": 0} and d["closure"] == {"X": 0, "Y": 0, "Z": 0}
    assert (d["x_pulses_total"], d["table_pulses_total"]) == (-5500, -6400)


def test_micro_compensation_widths(runner, cli):
    """Eq 11-4: 0.014 mm at phi = 40 deg, the full 0.02 mm along the dwell grooves, so the groove
    is 22.028 ... 22.04 mm (the book's check of delta = 0.02 against 22F8); the two passes."""
    _, d = run(runner, cli, BOOK)
    assert printed(d["width_gain_min_mm"], "0.014") and d["width_gain_max_mm"] == pytest.approx(0.02)
    assert printed(d["groove_width_min_mm"], "22.028") and d["groove_width_max_mm"] == pytest.approx(22.04)
    assert d["passes"] == [{"flank": "M", "offset_mm": pytest.approx(11.02)}, {"flank": "N", "offset_mm": pytest.approx(10.98)}]


@pytest.mark.parametrize("delta,side", [(0.03, "22.060"), (0.01, "22.014")])
def test_delta_out_of_groove_tolerance_is_refused(runner, cli, tmp_path, delta, side):
    spec = tmp_path / "c.yaml"
    spec.write_text(BOOK.read_text().replace("cutter_radius_offset_mm: 0.02", f"cutter_radius_offset_mm: {delta}"))
    out, table = tmp_path / "g.bk", tmp_path / "t.csv"
    r = runner.invoke(cli, ["gcode", str(spec), "-o", str(out), "--table", str(table)])
    assert r.exit_code == 3
    assert "cutter_radius_offset_mm" in r.output and side in r.output and "choose delta in 0.0145 ... 0.0265 mm" in r.output
    assert not out.exists() and not table.exists()


@pytest.mark.slow
@pytest.mark.parametrize("dialect", ["bk211", "fanuc"])
@pytest.mark.parametrize("change", ["", "no_delta", "no_takeup", "chord", "no_guides", "no_dwell"])
def test_every_program_closes(runner, cli, tmp_path, dialect, change):
    text = BOOK.read_text()
    if change == "no_delta":
        text = text.replace("cutter_radius_offset_mm: 0.02", "cutter_radius_offset_mm: 0")
    elif change == "no_takeup":
        text = text.replace("  backlash_takeup_mm: {x: 5.37, rotary_deg: 2.0}\n", "")
    elif change == "chord":
        text = text.replace("    step_deg: 1\n", "    node_step: chord\n")
    elif change == "no_guides":
        text = text.split("    guide_arcs:")[0]
    elif change == "no_dwell":
        text = re.sub(r"dwell_deg: 292.*", "dwell_deg: 0", text)
    spec = tmp_path / "c.yaml"
    spec.write_text(text)
    r, d = run(runner, cli, spec, "--dialect", dialect)
    assert r.exit_code == 0, r.output
    assert d["closure"] == {"X": 0, "Y": 0, "Z": 0} and not d["failures"]
    assert (d["x_pulses_total"], d["table_pulses_total"]) == (-5500, -6400)
    if dialect == "bk211":
        assert _words(d["program"])[1] == {"X": 0, "Y": 0, "Z": 0}
    else:
        sums = {a: round(sum(float(v) for v in re.findall(rf"{a}(-?\d+\.?\d*)", d["program"])) / 1e-4) for a in "XAZ"}
        assert sums == {"X": 0, "A": 0, "Z": 0}
    if change == "chord":
        assert d["nodes"] < 151
    if dialect != "bk211":  # LinuxCNC reads the cut through every node, A in degrees, and returns home
        assert ran_rs274(d["rs274"]) == {"accepted": True, "message": "", "nodes_reached": True, "returns_home": True}


def test_chord_steps_hold_the_chord_tolerance():
    """node_step: chord: every chord of the cam curve within chord_tolerance_mm of the corrected
    curve, sampled ten times finer than the nodes."""
    import numpy as np

    from camtool.nc.barrel_nodes import developed_curve, cam_angles_deg

    import dataclasses

    spec = load_spec(BOOK)
    groove = groove_of(spec.cam, spec.machining.barrel)
    cyl = dataclasses.replace(groove, settings=groove.settings.model_copy(update={"node_step": "chord"}))
    law = get_law("simple_harmonic")
    phi = cam_angles_deg(cyl, law)
    assert 20 < len(phi) < 81 and phi[0] == 0 and phi[-1] == pytest.approx(80.0)
    for a, b in zip(phi[:-1], phi[1:]):
        S, y = developed_curve(cyl, law, np.linspace(a, b, 41))
        d = np.array([S[-1] - S[0], y[-1] - y[0]])
        sag = np.abs(d[0] * (y - y[0]) - d[1] * (S - S[0])) / np.hypot(*d)
        assert sag.max() <= 0.02 + 1e-9


def test_node_table_csv(runner, cli, tmp_path):
    out, table = tmp_path / "g.bk", tmp_path / "nodes.csv"
    r = runner.invoke(cli, ["gcode", str(BOOK), "-o", str(out), "--table", str(table)])
    assert r.exit_code == 0, r.output
    with table.open() as f:
        data = list(csv.DictReader(f))
    assert tuple(data[0]) == COLUMNS and len(data) == 151
    d40 = next(row for row in data if row["node"] == "D40")
    # Table 11-1 D40: -39 deg, S 26.42, dy 2.40, y_lin 51.05, y_corr 53.45 (magnitudes), X -47.92, -4792, -32067
    assert printed(float(d40["phi_deg"]), "-39") and printed(float(d40["lift_mm"]), "26.42")
    assert printed(float(d40["dy_mm"]), "2.40") and printed(float(d40["y_lin_mm"]), "51.05")
    assert printed(float(d40["y_corr_mm"]), "53.45") and printed(float(d40["x_mm"]), "-47.92")
    assert (int(d40["x_pulses"]), int(d40["table_pulses"]), int(d40["dx_pulses"]), int(d40["dtable_pulses"])) == \
        (-4792, -32067, -108, -81)
    a1 = data[0]
    assert a1["node"] == "A1" and a1["lift_mm"] == "" and a1["phi_deg"] == ""
    assert sum(int(row["dx_pulses"]) for row in data) == -12726 and sum(int(row["dtable_pulses"]) for row in data) == -64000


@pytest.mark.parametrize("old,new,message", [
    ("  groove_depth_mm: 16\n", "  groove_depth_mm: 75\n", "cam.groove_depth_mm: 75 mm reaches the cam axis"),
    # the groove's geometry is the cam's: the old keys of machining.barrel name their new place
    ("    step_deg: 1\n", "    step_deg: 1\n    lift_mm: 55\n", "machining.barrel.lift_mm: now cam.roller_pitch_radius_mm"),
    ("    step_deg: 1\n", "    step_deg: 1\n    rollers: 18\n", "machining.barrel.rollers: now cam.stops"),

    ("axial_mm: 36.13", "axial_mm: 300", "guide_arcs"),
    ("radii_mm: [96, 44]", "radii_mm: [96, -44]", "radii_mm"),
])
def test_bad_cylinder_input(runner, cli, tmp_path, old, new, message):
    spec = tmp_path / "c.yaml"
    assert old in BOOK.read_text()
    spec.write_text(BOOK.read_text().replace(old, new))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 2 and message in r.output and "Traceback" not in r.output
    assert len(r.output.strip().splitlines()) == 1


def test_the_groove_needs_its_cam(runner, cli, tmp_path):
    import yaml

    data = yaml.safe_load(BOOK.read_text())
    del data["cam"]
    spec = tmp_path / "c.yaml"
    spec.write_text(yaml.safe_dump(data))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 2 and "machining.barrel: the groove milled is the cam's; add a cam section of kind barrel" \
        in r.output, r.output


def test_table_option_is_for_barrel_cams(runner, cli, tmp_path):
    r = runner.invoke(cli, ["gcode", str(SPECS / "book-11.2-example1.yaml"), "--table", str(tmp_path / "t.csv")])
    assert r.exit_code == 2 and "barrel cams" in r.output


@pytest.mark.slow
def test_cut_is_backplotted_against_the_groove_path(runner, cli, tmp_path):
    """The cut's chords stay within the chord tolerance plus half a diagonal of the least
    increments of the true groove path; 5 deg steps on the cam curve do not, and are refused."""
    _, d = run(runner, cli, BOOK)
    assert 0.01 < d["max_deviation_mm"] <= d["deviation_bound_mm"]
    assert d["deviation_bound_mm"] == pytest.approx(0.02 + 0.5 * math.hypot(0.01, math.pi * 150 / 360 / 80))
    spec, out = tmp_path / "c.yaml", tmp_path / "g.bk"
    spec.write_text(BOOK.read_text().replace("    step_deg: 1\n", "    step_deg: 5\n"))
    r = runner.invoke(cli, ["gcode", str(spec), "-o", str(out)])
    assert r.exit_code == 3 and "deviates" in r.output and "use a smaller step_deg" in r.output
    assert not out.exists()


def test_no_block_is_more_than_one_count_off(rows):
    """11.1.7 item 1: the rounding residue is spread, at most one count of correction per block."""
    table = list(rows.values())
    for a, b in zip(table[:-1], table[1:]):
        assert abs(b["dx_pulses"] - (b["x_mm"] - a["x_mm"]) / 0.01) < 1.0
        assert abs(b["dtable_pulses"] - (b["table_deg"] - a["table_deg"]) * 80) < 1.0


@pytest.mark.slow
def test_fanuc_integer_words_close(runner, cli, tmp_path):
    """--integer-units 0.001: words in least increments (no decimal point), still closing."""
    r, d = run(runner, cli, BOOK, "--dialect", "fanuc", "--integer-units", "0.001")
    assert r.exit_code == 0, r.output
    assert d["closure"] == {"X": 0, "Y": 0, "Z": 0} and "decimal words" in d["rs274"]["skipped"]
    r = runner.invoke(cli, ["gcode", str(BOOK), "--dialect", "fanuc", "--integer-units", "0.001", "-o", str(tmp_path / "g.nc")])
    assert r.exit_code == 0 and "rs274: not run: rs274 reads decimal words" in r.output
    assert "G01 X-233 A-2554" in d["program"]
