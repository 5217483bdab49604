"""Barrel grooves cut exactly, and every barrel program measured against the exact flanks (issue
"barrel grooves cut exactly"). The measurement here is the test's own: the program read back
(rs274's canonical moves where LinuxCNC is installed, else the program's words), the cutter's
axis carried through it, and for points of both exact flanks (Eq 3-21) the least distance to it
less the cutter's radius, by brute force over every pose. The exact program must lie within
0.015 mm of the flanks on cams it was not tuned on; the book's X-A program is measured as it is
(its flank error beside the value at R_c the issue quotes)."""

from __future__ import annotations

import json
import math
import shutil

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from camtool import api
from camtool.cli.main import cli
from camtool.geometry import barrel as b
from camtool.geometry.barrel_design import barrel_geometry
from camtool.geometry.indexing import to_cam_frame
from camtool.spec import load_spec
from conftest import SPECS

#: The issue's unseen cam: 6 stops, theta_h 120, b2 100, c 96.593, roller 10 x 18, R_c 60.
UNSEEN = {
    "name": "unseen 6-stop barrel",
    "cam": {"kind": "barrel", "stops": 6, "index_angle_deg": 120, "motion": {"law": "modified_sine"},
            "roller_pitch_radius_mm": 100, "center_distance_mm": 96.593, "roller_radius_mm": 10,
            "roller_length_mm": 18, "effective_radius_mm": 60},
    "machining": {"dialect": "fanuc", "cutter_diameter_mm": 20, "barrel": {"dwell_deg": 240}},
}


def _variant(**cam):
    spec = json.loads(json.dumps(UNSEEN))
    spec["cam"].update(cam)
    return spec


def _program_path(text: str, dialect_rotary: bool) -> np.ndarray:
    """(X, Y, A) at depth of a program, as rs274 reads it when installed, else from its words."""
    from camtool.verify.backplot import axis_positions, rs274_positions

    if shutil.which("rs274") and not dialect_rotary:
        ok, message, ends = rs274_positions(text, 20.0)
        assert ok, message
        pts = [(e[0], e[1], e[3]) for e in ends if e[2] < 0]
    else:
        pts = [(p["X"], p["Y"], p["A"]) for _, p in axis_positions(text) if p["Z"] < 0]
    return np.array(pts)


def _brute_flank_error(g, path: np.ndarray, frame, cutter_radius_mm: float, l3_points: int = 5) -> float:
    """The largest |least distance - R_f| [mm] from points of both exact flanks of the main groove
    (every fifth instant over the index, `l3_points` along the contact band, where on the cam and
    not inside another roller's sweep) to the cutter's axes at poses 0.05 mm apart."""
    from camtool.verify.barrel_cut import flank_targets

    P, _ = flank_targets(g, int(g.main_grooves[0]))
    P = P[::5]
    poses = []
    for p, q in zip(path[:-1], path[1:]):
        n = max(1, int(math.ceil(max(abs(q[0] - p[0]), abs(q[1] - p[1]), abs(math.radians(q[2] - p[2])) * 80.0) / 0.05)))
        poses.append(p + np.outer(np.arange(n) / n, q - p))
    poses = np.vstack(poses + [path[-1:]])
    x = frame.x_start_m + frame.x_sense * (poses[:, 0] - frame.X_start_mm) / 1000.0
    theta = np.radians(frame.angle_sense * (poses[:, 2] - frame.A_start_deg)) + frame.angle_offset_rad
    worst = 0.0
    for chunk in np.array_split(P, max(1, len(P) // 64)):
        Q = to_cam_frame(theta, np.stack([x, poses[:, 1] / 1000.0, 0.0 * x], -1))
        d = to_cam_frame(theta, np.stack([0.0 * x, 0.0 * x, 1.0 + 0.0 * x], -1))
        w = chunk[:, None, :] - Q[None]
        dist = np.linalg.norm(np.cross(w, d[None]), axis=-1).min(axis=1)
        worst = max(worst, float(np.max(np.abs(dist * 1000.0 - cutter_radius_mm))))
    return worst


def _frame(g, job, exact: bool):
    from camtool.verify.barrel_cut import program_frame

    rows = job.exact if exact else job.table.rows
    return program_frame(g, int(g.main_grooves[0]), [r for r in rows if r["section"] == "cam"],
                         "a_deg" if exact else "table_deg", radial=not exact)


@pytest.mark.slow
@pytest.mark.parametrize("cam", [{}, {"hand": "left"}, {"stops": 8, "center_distance_mm": 92.388, "index_angle_deg": 100},
                                 {"motion": {"law": "cycloid"}, "effective_radius_mm": 62}],
                         ids=["unseen", "left-hand", "8-stop", "cycloid"])
def test_the_exact_program_cuts_the_exact_flanks(cam):
    spec = _variant(**cam)
    r = api.gcode(spec)
    d = r.to_dict()
    assert r.passed, r.failures
    assert d["axes"] == "xya" and d["flank_error_mm"] <= 0.01
    g = barrel_geometry(load_spec_of(spec).cam)
    mine = _brute_flank_error(g, _program_path(r.program, False), _frame(g, r.job, True), 10.0)
    assert mine <= 0.015, mine
    assert mine == pytest.approx(d["flank_error_mm"], abs=0.002)


def load_spec_of(data):
    from camtool.spec.load import validate

    return validate(data, "spec")


@pytest.mark.slow
def test_the_x_a_program_s_flank_error_is_measured_not_its_developed_path():
    """The book's cam (11.1): the developed path is within 0.02 mm, the flanks are not. At the
    effective radius (mid-length) the error is the issue's 0.195 mm within 15 %; over the roller's
    length it is twice that at the groove bottom, where the radial cutter is farthest from the
    roller's axis (2.4 mm beside the cam axis at mid-index)."""
    r = api.gcode(SPECS / "book-11.1-barrel-cam.yaml")
    d = r.to_dict()
    assert r.passed and d["axes"] == "xa" and d["max_deviation_mm"] < 0.03
    assert 0.3 < d["flank_error_mm"] < 0.45 and d["flank_error_at"]["l3_mm"] == pytest.approx(59.0)
    assert len(r.warnings) == 1 and "0.379 mm off the exact flanks" in r.warnings[0] and "axes: xya" in r.warnings[0]
    spec = load_spec(SPECS / "book-11.1-barrel-cam.yaml")
    g = barrel_geometry(spec.cam)
    path = np.array([(x["x_mm"], 0.0, x["table_deg"]) for x in r.job.table.rows])
    mine = _brute_flank_error(g, path, _frame(g, r.job, False), 11.0, l3_points=9)
    assert mine == pytest.approx(d["flank_error_mm"], rel=0.02)
    # at R_c alone, as the issue measured it (0.195 mm)
    assert d["flank_error_at_effective_radius_mm"] == pytest.approx(0.195, rel=0.15)


@pytest.mark.slow
def test_the_unseen_cam_s_x_a_program_fails_with_its_flank_error_and_the_fix(tmp_path):
    spec = _variant()
    spec["machining"]["barrel"]["axes"] = None
    spec["machining"]["dialect"] = "bk211"
    spec["machining"]["barrel"].pop("axes")
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(spec))
    r = CliRunner().invoke(cli, ["gcode", str(path), "-o", str(tmp_path / "p.bk")])
    assert r.exit_code == 3, r.output
    assert "mm off the exact flanks" in r.output and "axes: xya" in r.output and not (tmp_path / "p.bk").exists()
    # the 1.29 mm at mid-length, within 15 %; the whole length's worst is larger
    d = api.gcode(spec).to_dict()
    assert d["flank_error_at_effective_radius_mm"] == pytest.approx(1.29, rel=0.15)
    assert d["flank_error_mm"] > d["flank_error_at_effective_radius_mm"]


def test_x_y_a_on_bk211_is_bad_input_in_one_line(tmp_path):
    spec = _variant()
    spec["machining"]["dialect"] = "bk211"
    spec["machining"]["barrel"]["axes"] = "xya"
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(spec))
    r = CliRunner().invoke(cli, ["gcode", str(path)])
    assert r.exit_code == 2 and "axes: xya" in r.output and "BK211" in r.output and len(r.output.strip().splitlines()) == 1
    r = CliRunner().invoke(cli, ["gcode", str(SPECS / "barrel-6stop-groove.yaml"), "--dialect", "bk211"])
    assert r.exit_code == 2 and "--dialect bk211" in r.output and "axes: xya" in r.output


@pytest.mark.parametrize("change, field", [
    ({"cutter_radius_offset_mm": 0.02}, "machining.cutter_radius_offset_mm"),
])
def test_the_exact_program_refuses_the_micro_compensation(change, field):
    spec = _variant()
    spec["machining"].update(change)
    from camtool.errors import BadInput

    with pytest.raises(BadInput, match=field):
        api.gcode(spec)
    with pytest.raises(BadInput, match="--integer-units"):
        api.gcode(_variant(), integer_units=0.001)


@pytest.mark.slow
def test_a_cutter_smaller_than_the_roller_says_what_it_leaves():
    spec = _variant()
    spec["machining"]["cutter_diameter_mm"] = 19.9
    r = api.gcode(spec)
    d = r.to_dict()
    assert not r.passed and d["flank_stock_mm"] == pytest.approx(0.05, abs=0.01)
    assert any("use the roller's diameter" in f for f in r.failures)


@pytest.mark.slow
def test_the_bundled_exact_spec_and_its_node_table(tmp_path):
    r = CliRunner().invoke(cli, ["gcode", str(SPECS / "barrel-6stop-groove.yaml"), "-o", str(tmp_path / "g.ngc"),
                                 "--table", str(tmp_path / "nodes.csv")])
    assert r.exit_code == 0, r.output
    rows = (tmp_path / "nodes.csv").read_text().splitlines()
    assert rows[0] == "node,section,theta_deg,x_mm,y_axis_mm,a_deg"
    cam = [ln.split(",") for ln in rows[1:] if ",cam," in ln]
    g = barrel_geometry(load_spec(SPECS / "barrel-6stop-groove.yaml").cam)
    # every node on the roller's axis (Eq 3-15): y4 = b2 cos tau_p - c at its cam angle
    for node in cam:
        T = math.radians(float(node[2])) / g.index_angle_rad
        y4 = float(b.roller_centre(g, T, 0.0, float(g.start_angle(2)))[1]) * 1000.0
        assert float(node[4]) == pytest.approx(y4, abs=1e-6)
    assert float(cam[0][4]) == pytest.approx(80 * math.cos(math.radians(30)) - 80, abs=1e-6)
    text = (tmp_path / "g.ngc").read_text()
    assert "G93" in text and " Y" in text and " A" in text
