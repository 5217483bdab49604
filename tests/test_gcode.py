"""Plate-cam NC programs: book 11.2 example 1, biarc tolerance, dialect details, rs274, backplot."""

import json
import math
import re
import shutil

import numpy as np
import pytest

from camtool.dialects.base import get_dialect
from camtool.nc.blocks import ArcMove, Program
from camtool.fitting.biarc import fit_biarcs
from camtool.fitting.path import sample_path
from camtool.fitting.path import distance_to_polyline
from camtool.verify.backplot import parse, run_rs274
from conftest import SPECS, ran_rs274, run_job

EX1 = SPECS / "book-11.2-example1.yaml"
needs_rs274 = pytest.mark.skipif(shutil.which("rs274") is None, reason="rs274 (linuxcnc-uspace) not installed")

# Table 11-3 (line 4456): the contour's points, as the program words give them (0.001 mm)
TABLE_11_3 = [(149.997, 0.974), (122.564, -56.044), (54.839, -75.443), (-7.539, -68.589), (-37.601, 57.855),
              (7.955, 87.463), (102.740, 89.511), (148.525, 20.984)]


def gcode_doc(spec, **options):
    """The gcode job on a spec file or YAML text, through the library (shared per session): its
    document with the program, as `camtool gcode --json` prints them; the job must pass."""
    job = run_job("gcode", spec, **options)
    assert not job.failures, job.failures
    return {**job.to_dict(), "program": job.program}


def _subprogram_ends(program: str, number: int):
    """End points of the moves of subprogram O<number>, in order."""
    body = program.split(f"O{number}\n", 1)[1].split("M99", 1)[0]
    return [tuple(float(v) for v in re.search(r"X(-?[\d.]+) Y(-?[\d.]+)", ln).groups())
            for ln in body.splitlines() if ln.startswith(("G01", "G02", "G03"))]


@pytest.mark.slow
def test_example_1_reproduces_table_11_3():
    """Table 11-3 mills one clockwise path, the groove's centre line, twice: with G42 (the cutter
    inside the path, the inner wall, N008-N016) and then with G41 (outside, the outer wall,
    N019-N027). camtool writes that path once, as a subprogram that both passes call, and its
    blocks end at Table 11-3's points in the book's order."""
    d = gcode_doc(EX1)
    prog = d["program"]
    comp = re.findall(r"(G4[12]) (D\d)", prog)
    assert comp[:2] == [("G42", "D1"), ("G41", "D2")] and len(comp) == 2 * d["passes"]
    assert prog.count("M98 P1002") == 2 * d["passes"]
    ends = _subprogram_ends(prog, 1002)
    book = TABLE_11_3[1:] + TABLE_11_3[:1]  # N009 ... N016 end at these, the last back at the start
    assert len(ends) == len(book)
    # two of the book's points are off (docs/errata.md): the R93-R69 tangent point, printed
    # (-7.539, -68.589), lies 2.1 um off its circles; the R90-R95 tangent point, printed
    # (102.740, 89.511), lies on both circles but 6.6 um along them from the tangency
    # (the book's hand arithmetic is good to 0.002 mm elsewhere in 11.2 example 1)
    limits = {(-7.539, -68.589): 0.0025, (102.740, 89.511): 0.0070}
    for got, want in zip(ends, book):
        assert math.dist(got, want) <= limits.get(want, 0.002), (got, want)
    # clockwise: the signed area of the path is negative
    P = np.array(ends)
    assert np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1]) < 0
    assert all(ln.startswith(("G01", "G02")) for ln in prog.split("O1002\n", 1)[1].split("M99")[0].splitlines()[1:])
    assert d["arcs"] == 12 and d["lines"] == 4  # R72 R93 line R69 line R90 R95 R150, for each wall
    assert d["max_deviation_mm"] < 1e-4 and d["passes"] == 3
    assert d["registers"] == {"D1": 3.0, "D2": 3.0}  # 24/2 - 18/2
    for w in d["walls"]:  # the cutter's edge on the wall it cuts
        assert w["wall_distance_mm"][0] >= 9.0 - 1e-4 and w["wall_distance_mm"][1] <= 9.0 + 1e-4


@pytest.mark.slow
def test_json_keys():
    d = gcode_doc(EX1)
    assert {"dialect", "tolerance_mm", "max_deviation_mm", "blocks", "arcs", "lines", "path_length_mm",
            "machining_time_s"} <= set(d) and "output" not in set(d)
    # time at the programmed feed: path length over feed (the plunges at half feed)
    assert d["machining_time_s"] == pytest.approx(d["path_length_mm"] / 200 * 60, rel=0.05)


@pytest.mark.slow
def test_program_frame(runner, cli, tmp_path):
    out = tmp_path / "p.ngc"
    r = runner.invoke(cli, ["gcode", str(EX1), "-o", str(out)])
    assert r.exit_code == 0, r.output
    text = out.read_text().splitlines()
    assert text[0] == "%" and text[1] == "O1001" and text[-1] == "%"
    main = text[: text.index("O1002")]
    assert main[-1] == "M30" and text[-2] == "M99"
    assert "G54" in text and any(ln.startswith("G21 G90 G17") for ln in text)
    assert any(ln.startswith("G42 D1 G01") for ln in text) and any(ln.startswith("G40 G01") for ln in text)
    assert "S450 M03" in text and "M08" in text
    # the entry line is longer than the offset it starts (LinuxCNC refuses a shorter one)
    moves = parse(out.read_text()).moves
    entry = next(m for m in moves if m.comp == "right")
    assert math.dist(entry.start[:2], entry.end[:2]) > 3.0
    # refusing to overwrite
    r = runner.invoke(cli, ["gcode", str(EX1), "-o", str(out)])
    assert r.exit_code == 2 and "--force" in r.output


@pytest.mark.slow
@needs_rs274
@pytest.mark.parametrize("arc_format", ["ij", "r"])
def test_rs274_accepts_example_1(arc_format):
    d = gcode_doc(EX1, arc_format=arc_format)
    assert d["rs274"]["accepted"] is True
    assert d["rs274"]["tool_centre_deviation_mm"] < 1e-3  # LinuxCNC's compensated path vs the offset profile


CAM_SPEC = """
name: parallel cam plate {plate}
cam:
  kind: parallel
  stops: 4
  rollers_per_index: 2
  index_angle_deg: 180
  center_distance_mm: 100
  roller_pitch_radius_mm: 45
  roller_radius_mm: 8
  roller_width_mm: 10
  motion: {{law: modified_sine}}
machining:
  dialect: fanuc
  tolerance_mm: {tol}
  cutter_diameter_mm: 16
  compensation: {comp}
  feed_mm_min: 200
  depth_mm: 10
  depth_passes_mm: [6, 4]
  contour: {{source: cam{plate}}}
  program_number: 1002
"""


@pytest.mark.parametrize("plate,comp,tol,fit", [(1, "g41", 0.01, "biarc"), (2, "g42", 0.01, "biarc"),
                                                (1, "none", 0.01, "biarc"), (1, "g41", 0.001, "biarc"),
                                                (2, "none", 0.01, "arc_spline"), (1, "g41", 0.001, "arc_spline")])
@pytest.mark.slow
def test_parallel_cam_programs(plate, comp, tol, fit):
    d = gcode_doc(CAM_SPEC.format(plate=plate, comp=comp, tol=tol).replace("dialect: fanuc", f"dialect: fanuc\n  fit: {fit}"))
    assert d["max_deviation_mm"] <= tol
    if fit == "arc_spline":  # it spends its share of the tolerance (85 %) on fewer blocks, not on accuracy
        assert d["max_deviation_mm"] > 0.6 * tol
    rs = ran_rs274(d["rs274"])
    assert rs["accepted"] and rs["tool_centre_deviation_mm"] <= tol * 1.001


def test_fit_that_would_gouge_is_refused():
    """A fitted concave arc as tight as the cutter is caught before any control sees it."""
    from camtool.errors import CheckFailed
    from camtool.fitting.path import Arc
    from camtool.nc.plate import refuse_tight_concave_arcs

    convex, concave = Arc((10, 0), (0, 10), (0, 0), True), Arc((0, 10), (-7.9, 17.9), (-7.9, 10), False)
    refuse_tight_concave_arcs([convex, Arc((0, 10), (-8.1, 18.1), (-8.1, 10), False)], 8.0, "arc_spline")
    with pytest.raises(CheckFailed, match="concave arc of radius 7.900 mm at \\(0.000, 10.000\\).*offset 8 mm"):
        refuse_tight_concave_arcs([convex, concave], 8.0, "arc_spline")


def test_gouge_refused(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text(CAM_SPEC.format(plate=1, comp="g41", tol=0.01).replace("cutter_diameter_mm: 16", "cutter_diameter_mm: 60"))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 3
    assert "gouge" in r.output and "use a cutter of diameter <" in r.output


@pytest.mark.slow
def test_points_source_and_integer_round_trip(runner, cli, tmp_path):
    t = np.linspace(0, 2 * np.pi, 721)[:-1]
    pts = np.stack([60 * np.cos(t), 35 * np.sin(t)], -1).round(6).tolist()
    spec = tmp_path / "s.yaml"
    spec.write_text(
        "name: ellipse\nmachining:\n  tolerance_mm: 0.01\n  cutter_diameter_mm: 10\n  compensation: g41\n"
        f"  depth_mm: 5\n  contour:\n    points: {json.dumps(pts)}\n"
    )
    d = gcode_doc(spec.read_text())
    r2 = runner.invoke(cli, ["gcode", str(spec), "--integer-units", "0.001", "-o", str(tmp_path / "e.nc")])
    assert r2.exit_code == 0 and "rs274: not run: rs274 reads decimal words" in r2.output  # said, not left out
    program = (tmp_path / "e.nc").read_text()
    a = parse(d["program"]).moves
    b = parse(program, integer_unit=0.001).moves
    assert len(a) == len(b)
    for ma, mb in zip(a, b):
        assert math.dist(ma.end, mb.end) <= 0.0008  # one least increment
    assert "X" in program and "." not in program.split("G54", 1)[1].split("(")[0].replace("F100", "")


def test_r_format_rules():
    """R words: negative beyond 180 deg; I/J within 1 deg of a half circle, where R is ill-conditioned."""
    fan = get_dialect("fanuc", arc_format="r")
    prog = Program(1, "t")
    prog.blocks = [ArcMove(10, 0, 5, 0, True, 5.0, 90.0), ArcMove(10, 0, 5, 0, True, 5.0, 270.0),
                   ArcMove(10, 0, 5, 0, True, 5.0, 179.5)]
    lines = [ln for ln in fan.render(prog).splitlines() if ln.startswith("G02")]
    assert lines[0].endswith("R5.") and lines[1].endswith("R-5.") and "I5." in lines[2]


def test_r_words_parse_back():
    fan = get_dialect("fanuc", arc_format="r")
    for sweep, ccw in ((90.0, True), (270.0, True), (90.0, False), (270.0, False)):
        a = math.radians(sweep) * (1 if ccw else -1)
        end = (10 * math.cos(a), 10 * math.sin(a))
        prog = Program(1, "t")
        from camtool.nc.blocks import Feed

        prog.blocks = [Feed(10, 0), ArcMove(end[0], end[1], -10, 0, not ccw, 10.0, sweep)]
        moves = parse(fan.render(prog)).moves
        assert moves[-1].center == pytest.approx((0, 0), abs=1e-3), (sweep, ccw)


@pytest.mark.slow
@pytest.mark.parametrize("fitter", ["biarc", "arc_spline"])
@pytest.mark.parametrize("tol", [1e-3, 1e-2])
@pytest.mark.parametrize("shape", ["circle", "ellipse", "cam"])
def test_biarcs_meet_the_tolerance(shape, tol, fitter):
    t = np.linspace(0, 2 * np.pi, 40001)
    if shape == "circle":
        P = np.stack([40 * np.cos(t), 40 * np.sin(t)], -1)
    elif shape == "ellipse":
        P = np.stack([50 * np.cos(t), 30 * np.sin(t)], -1)
    else:  # a disc cam: base radius 40, 12 mm harmonic rise and return
        r = 40 + 6 * (1 - np.cos(t))
        P = np.stack([r * np.cos(t), r * np.sin(t)], -1)
    T = np.gradient(P, axis=0)
    T /= np.linalg.norm(T, axis=1)[:, None]
    from camtool.fitting.arcspline import fit_arc_spline

    els = (fit_biarcs if fitter == "biarc" else fit_arc_spline)(P, T, tol)
    # the true curve, four times denser
    tt = np.linspace(0, 2 * np.pi, 160001)
    if shape == "circle":
        Q = np.stack([40 * np.cos(tt), 40 * np.sin(tt)], -1)
    elif shape == "ellipse":
        Q = np.stack([50 * np.cos(tt), 30 * np.sin(tt)], -1)
    else:
        rr = 40 + 6 * (1 - np.cos(tt))
        Q = np.stack([rr * np.cos(tt), rr * np.sin(tt)], -1)
    d = distance_to_polyline(sample_path(els, tol / 10), Q)
    assert d.max() <= tol * 1.001
    # G1: each element starts where the last ended, in its direction
    from camtool.fitting.path import end_tangent, start_tangent

    for a, b in zip(els, els[1:]):
        assert math.dist(a.end, b.start) < 1e-9
        assert float(np.dot(end_tangent(a), start_tangent(b))) > 1 - 1e-9  # tangent-continuous


@needs_rs274
def test_rs274_runs_at_once_keep_their_own_tools():
    """LinuxCNC maps the tool table it reads to $HOME/.tool.mmap; runs at once (a batch's workers)
    had read each other's tables and rejected sound programs. Eight runs in four threads, each
    with tools the others lack (T1, or T2 and T3 of other diameters), each the tool radius it was
    given in its compensated path."""
    from concurrent.futures import ThreadPoolExecutor

    def program(tool):
        return (f"%\nG21 G90 G17\nT{tool} M06\nG00 X-20 Y-10 Z5\nG01 Z-1 F100\nG41 D{tool} G01 X0 Y-10\n"
                "G01 X30 Y-10\nG01 X30 Y10\nG01 X0 Y10\nG01 X0 Y-10\nG40 G01 X-20 Y-10\nM30\n%\n")

    def run(k):
        tool, table = (1, {1: 4.0}) if k % 2 == 0 else (3, {2: 5.0, 3: 6.0})
        ok, msg, moves = run_rs274(program(tool), table)
        assert ok, msg
        x = [m.end[0] for m in moves if m.kind == "line" and abs(m.end[2] + 1) < 1e-9]
        return max(x), 30.0 - table[tool] / 2.0  # G41 on a ccw square: the cutter inside it

    with ThreadPoolExecutor(4) as pool:
        for got, want in pool.map(run, range(8)):
            assert got == pytest.approx(want, abs=1e-6)


@needs_rs274
def test_rs274_rejects_a_broken_program():
    ok, msg, _ = run_rs274("%\nG21 G90 G17\nG00 X0 Y0 Z5\nG41 D1 G01 X1 Y0 F100\nM30\n%\n", 16.0)
    assert not ok and "radius" in msg.lower()


@pytest.mark.parametrize(
    "old,new,message",
    [
        ("depth_passes_mm: [8, 5, 1]", "depth_passes_mm: [8, 5]", "machining.depth_passes_mm: the passes add up to 13"),
        ("      - {to: [149.996840, 0.973620], center: [0, 0], dir: cw}                    # R150\n", "",
         "does not close"),
        ("center: [65, 17]", "center: [65, 18]", "is not centred on"),
    ],
)
def test_bad_input(runner, cli, tmp_path, old, new, message):
    text = EX1.read_text()
    assert old in text
    spec = tmp_path / "s.yaml"
    spec.write_text(text.replace(old, new))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 2, r.output
    assert message in r.output


@pytest.mark.slow
def test_backlash_takeup():
    """11.1.7 items 1-2: each axis approaches the start, and finally the origin, from its feed
    direction after an overshoot of backlash_takeup_mm."""
    d = gcode_doc(EX1.read_text().replace("  program_number: 1001", "  program_number: 1001\n  backlash_takeup_mm: {x: 2.0, y: 1.5}"))
    moves = parse(d["program"]).moves
    xy = [m for m in moves if m.start[:2] != m.end[:2]]
    # before cutting: an overshoot rapid, then a feed back onto the lead-in point, then the entry line
    over, back, entry = xy[0], xy[1], next(m for m in xy if m.comp != "off")
    assert over.kind == "rapid" and back.kind == "line"
    step = np.subtract(back.end[:2], back.start[:2])
    assert np.allclose(np.abs(step), (2.0, 1.5))
    feed_dir = np.subtract(entry.end[:2], entry.start[:2])
    assert np.all(np.sign(step) == np.sign(feed_dir))  # the last approach runs in the feed direction
    # at the end: the same approach onto the origin
    last_over, last_back = xy[-2], xy[-1]
    assert last_back.end[:2] == (0.0, 0.0) and np.allclose(np.subtract(last_back.end[:2], last_over.end[:2]), step)
    assert ran_rs274(d["rs274"])["accepted"]


def test_newton_densification():
    """Appendix 1: the densified list curve passes through the given points and follows the
    curve they sample (an ellipse from 72 points) to well within the chord tolerance asked for."""
    from camtool.fitting.newton import densify, interpolate

    t = np.linspace(0, 2 * np.pi, 73)[:-1]
    P = np.stack([60 * np.cos(t), 35 * np.sin(t)], -1)
    np.testing.assert_allclose(interpolate(P, np.arange(72.0)), P, atol=1e-12)
    D = densify(P, 0.001)
    tt = np.linspace(0, 2 * np.pi, 200001)
    E = np.stack([60 * np.cos(tt), 35 * np.sin(tt)], -1)
    assert distance_to_polyline(D, E).max() < 0.002
    # every chord of the result lies within the tolerance of the interpolant
    mids = 0.5 * (D + np.roll(D, -1, axis=0))
    fine = densify(P, 1e-5)
    assert distance_to_polyline(mids, fine).max() <= 0.001 + 1e-5


BK_SPEC_CHANGES = [("dialect: fanuc", "dialect: bk211"), ("fit: biarc", "fit: lines"),
                   ("compensation: g41", "compensation: none"), ("tolerance_mm: 0.01", "tolerance_mm: 0.02"),
                   ("  cut: groove\n  groove_width_mm: 24\n", "")]


def _bk_text(extra=""):
    text = EX1.read_text()
    for a, b in BK_SPEC_CHANGES:
        assert a in text
        text = text.replace(a, b)
    return text.replace("  program_number: 1001", "  program_number: 1001" + extra)


def _bk_spec(tmp_path, extra=""):
    spec = tmp_path / "bk.yaml"
    spec.write_text(_bk_text(extra))
    return spec


@pytest.mark.slow
@pytest.mark.parametrize("takeup", ["", "\n  backlash_takeup_mm: {x: 2.0, y: 2.0}"])
def test_bk211_program(takeup):
    """Table 11-2's format: N + 3 digits, signed increments in 0.01 mm, F codes, G18 around Z
    moves, CR; the increments of every axis add up to zero."""
    import re

    d = gcode_doc(_bk_text(takeup))
    lines = d["program"].strip().splitlines()
    assert all(re.fullmatch(r"N\d{3} .+ CR", ln) for ln in lines)
    assert [int(ln[1:4]) for ln in lines] == list(range(1, len(lines) + 1))
    assert lines[-1].endswith("M02 CR") and "BK211" in d["rs274"]["skipped"]
    sums = {"X": 0, "Y": 0, "Z": 0}
    for ln in lines:
        for letter, num in re.findall(r"([XYZ])([-+]\d+)", ln):
            sums[letter] += int(num)
        if re.search(r"Z[-+]\d+", ln):
            assert "G18" in ln or "G17" not in ln
    assert sums == {"X": 0, "Y": 0, "Z": 0}
    assert any(" F1 " in f" {ln} " for ln in lines) and any(" F6 " in f" {ln} " for ln in lines)
    assert d["max_deviation_mm"] <= 0.02


def test_bk211_needs_lines_and_tool_centre(runner, cli, tmp_path):
    spec = _bk_spec(tmp_path)
    spec.write_text(spec.read_text().replace("fit: lines", "fit: biarc"))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 2 and "use fit: lines and compensation: none" in r.output


def test_bk211_block_limit(runner, cli, tmp_path):
    spec = _bk_spec(tmp_path)
    spec.write_text(spec.read_text().replace("tolerance_mm: 0.02", "tolerance_mm: 0.01"))
    r = runner.invoke(cli, ["gcode", str(spec)])
    # a valid spec whose program outgrows the control: a failed requirement (exit 3), with the fix
    assert r.exit_code == 3 and "three digits" in r.output and "coarser machining.tolerance_mm" in r.output


@pytest.mark.slow
@pytest.mark.parametrize("tol", [0.08, 0.1, 0.2, 0.5])
@pytest.mark.parametrize("cut", ["outside", "groove"])
def test_coarse_tolerances_verify(tol, cut):
    """A chord program of the tool centre at a coarse tolerance verifies like a fine one: every
    threshold of the verification follows the tolerance (rs274's reading included), none is a
    fixed 0.05 mm."""
    text = EX1.read_text().replace("fit: biarc", "fit: lines").replace("tolerance_mm: 0.01", f"tolerance_mm: {tol}")
    text = re.sub(r"compensation: g41.*", "compensation: none", text)
    if cut == "outside":
        text = text.replace("  cut: groove\n  groove_width_mm: 24\n", "")
    d = gcode_doc(text)
    assert 0.5 * tol < d["max_deviation_mm"] <= tol  # the chords spend the tolerance
    if "skipped" not in d["rs274"]:
        assert d["rs274"]["accepted"]
        assert d["rs274"]["tool_centre_deviation_mm"] == pytest.approx(d["max_deviation_mm"], abs=2e-4)


def test_lines_with_compensation_refused(runner, cli, tmp_path):
    """A control's offset of a chord polygon cannot hold the tolerance: refused as bad input,
    by `gcode` and by `check`, with the fix."""
    spec = tmp_path / "s.yaml"
    spec.write_text(EX1.read_text().replace("fit: biarc", "fit: lines"))
    for args in (["gcode", str(spec)], ["check", str(spec)]):
        r = runner.invoke(cli, args)
        assert r.exit_code == 2, r.output
        assert "use fit: arc_spline or biarc, or compensation: none" in r.output


def test_plate_failures_name_the_reading():
    from camtool.verify.job import plate_failures

    wall = {"wall": "inner wall", "max_deviation_mm": 0.02}
    rs = {"accepted": True, "walls": [{"wall": "inner wall", "tool_centre_deviation_mm": 0.003}], "gouge_mm": 0.05}
    out = plate_failures({"walls": [wall], "gouge_mm": 0.0, "rs274": rs}, 0.01)
    assert out == ["inner wall: the tool centre deviates 0.0200 mm from its true curve, more than the tolerance 0.01 mm",
                   "rs274's reading: gouge: the cutter reaches 0.0500 mm into the material (leads included)"]
    assert plate_failures({"walls": [], "gouge_mm": 0.0, "rs274": {"accepted": False, "message": "bad"}}, 0.01) == [
        "rs274 rejects the program: bad"]


@pytest.mark.slow
@pytest.mark.parametrize("name", ['"cam)\\nG00 Z-50 X0 Y0\\n(x"', '"cam (rev 2)"', '"Nocken ÄÖÜ 凸轮 %; [x] \\t tab"'])
def test_free_text_never_reaches_the_program_live(name):
    """The spec's name goes into a comment: parentheses, line breaks, control characters, '%' and
    non-ASCII are removed, so no text can close the comment and leave live words."""
    d = gcode_doc(re.sub(r"^name: .*$", f"name: {name}", EX1.read_text(), count=1, flags=re.M))
    lines = d["program"].splitlines()
    title = lines[2]
    assert title.startswith("(") and title.endswith(")") and title.count("(") == 1 and title.count(")") == 1
    assert all(32 <= ord(ch) < 127 for ch in d["program"].replace("\n", ""))
    assert not any(ln.startswith("G00 Z-50") for ln in lines)
    assert lines[3].startswith("G21 G90")  # the set-up follows the title directly
    assert d["program"].count("%") == 2
    assert ran_rs274(d["rs274"])["accepted"], d["rs274"]


@pytest.mark.slow
def test_feed_and_speed_words(runner, cli, tmp_path):
    """F and S are written as plain numbers whatever their size (no exponent), within the spec's bounds."""
    spec = tmp_path / "s.yaml"
    d = gcode_doc(EX1.read_text().replace("spindle_rpm: 450 ", "spindle_rpm: 99999.4 ").replace("feed_mm_min: 200 ", "feed_mm_min: 12.5 "))
    assert "S99999 M03" in d["program"] and "F12.5" in d["program"] and "e+" not in d["program"]
    spec.write_text(EX1.read_text().replace("spindle_rpm: 450 ", "spindle_rpm: 1234567 "))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 2 and "machining.spindle_rpm: must be <= 100000" in r.output


@pytest.mark.parametrize("unit", ["-0.001", "0", "1e-9", "nan", "inf", "2"])
def test_integer_units_validated(runner, cli, unit):
    r = runner.invoke(cli, ["gcode", str(EX1), "--integer-units", unit])
    assert r.exit_code == 2 and "'--integer-units'" in r.output and "0.0001 to 1 mm" in r.output
    assert len(r.output.strip().splitlines()) == 1


def test_words_longer_than_the_control_holds_are_refused():
    from camtool.dialects.base import get_dialect
    from camtool.nc.blocks import Feed, Program

    prog = Program(1, "t", blocks=[Feed(123456.0, 0.0)])
    with pytest.raises(ValueError, match="more than 8 digits"):
        get_dialect("fanuc").render(prog)
    with pytest.raises(ValueError, match="more than 8 digits"):
        get_dialect("fanuc", integer_unit=0.0001).render(Program(1, "t", blocks=[Feed(12345.0, 0.0)]))
    assert "X99999999" in get_dialect("fanuc", integer_unit=0.001).render(Program(1, "t", blocks=[Feed(99999.999, 0.0)]))


@pytest.mark.slow
def test_dialect_bk211_on_the_command_line_writes_a_plate_program_in_chords(tmp_path):
    """--dialect overrides the spec's dialect where the program can be made (issue 'products'):
    a plate spec of biarcs under G41 becomes BK211's tool-centre path in chords, said in a
    warning, and measured within its tolerance; where it cannot (a roller-gear cam on BK211) the
    option is refused as before."""
    from click.testing import CliRunner

    from camtool import api
    from camtool.cli.main import cli

    path = tmp_path / "coarse.yaml"
    path.write_text((SPECS / "book-11.2-example1.yaml").read_text().replace("tolerance_mm: 0.01", "tolerance_mm: 0.1"))
    r = api.gcode(path, dialect="bk211")
    d = r.to_dict()
    assert r.passed and d["arcs"] == 0 and d["lines"] > 0 and d["dialect"] == "bk211"
    assert r.warnings[0].startswith("--dialect bk211: the tool-centre path in chords") and d["warnings"] == list(r.warnings)
    assert all(w["max_deviation_mm"] <= 0.1 for w in d["walls"])
    out = CliRunner().invoke(cli, ["gcode", str(path), "--dialect", "bk211", "-o", str(tmp_path / "p.bk")])
    assert out.exit_code == 0 and "warning: --dialect bk211" in out.output and (tmp_path / "p.bk").exists()
    refused = CliRunner().invoke(cli, ["gcode", str(SPECS / "roller-gear-8stop.yaml"), "--dialect", "bk211"])
    assert refused.exit_code == 2 and "--dialect bk211" in refused.output
