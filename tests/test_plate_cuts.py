"""Which side of a wall the cutter runs on (book 11.2, Table 11-3; 11.2.3 (4) item 1).

`machining.cut` says where the material is: outside a disc cam, inside a pocket, or on both
sides of a groove whose centre line is the contour. `compensation` chooses climb (g41) or
conventional (g42) milling, or a tool-centre program (none). For every combination the tool path
is checked here without the job builder: the true walls are offsets of an analytic ellipse, the
tool centre is LinuxCNC's compensated path (rs274's canonical moves) or, without compensation,
the program itself read back.
"""

import json
import math
import re
import shutil

import numpy as np
import pytest

from camtool.fitting.path import distance_to_polyline
from camtool.verify.backplot import elements, parse, run_rs274
from conftest import run_job

A, B = 60.0, 35.0  # the ellipse
R = 5.0  # cutter radius
HALF = 7.0  # half the groove width
TOL = 0.01


def ellipse(offset: float = 0.0, n: int = 20000) -> np.ndarray:
    """The ellipse offset by `offset` along its outward normal (negative: inwards), ccw."""
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    P = np.stack([A * np.cos(t), B * np.sin(t)], -1)
    N = np.stack([B * np.cos(t), A * np.sin(t)], -1)
    return P + offset * N / np.linalg.norm(N, axis=1)[:, None]


def spec_text(cut: str, comp: str) -> str:
    pts = ellipse(n=720).round(6).tolist()
    extra = f"  groove_width_mm: {2 * HALF}\n" if cut == "groove" else ""
    return (
        "name: ellipse\nmachining:\n  tolerance_mm: 0.01\n  cutter_diameter_mm: 10\n"
        f"  compensation: {comp}\n  cut: {cut}\n{extra}  depth_mm: 4\n  depth_passes_mm: [3, 1]\n"
        f"  contour:\n    points: {json.dumps(pts)}\n"
    )


def inside_ellipse(P, offset=0.0) -> np.ndarray:
    a, b = A + offset, B + offset  # close enough to decide the side of points near R from a wall
    return (P[:, 0] / a) ** 2 + (P[:, 1] / b) ** 2 < 1.0


# cut -> the walls the cutter must follow, (offset of the wall, the tool's side of it: +1 outside)
WALLS = {"outside": [(0.0, +1)], "inside": [(0.0, -1)], "groove": [(-HALF, +1), (+HALF, -1)]}
WORDS = {("outside", "g41"): ["G41"], ("outside", "g42"): ["G42"], ("inside", "g41"): ["G41"],
         ("inside", "g42"): ["G42"], ("groove", "g41"): ["G42", "G41"], ("groove", "g42"): ["G41", "G42"]}


def tool_points(program: str, comp: str, registers: dict) -> np.ndarray:
    """The tool centre at the final depth, in order: rs274's compensated moves, or the program."""
    if comp == "none":
        moves = parse(program).moves
    else:
        tools = {int(k[1:]): 2.0 * v for k, v in registers.items()}
        ok, msg, moves = run_rs274(program, tools)
        assert ok, msg
    z = min(m.end[2] for m in moves)
    at = [m for m in moves if m.kind != "rapid" and abs(m.start[2] - z) < 1e-9 and abs(m.end[2] - z) < 1e-9]
    return np.concatenate([e.sample(max(2, int(e.length / 0.05))) for e in elements(at)])


CASES = [(cut, comp) for cut in ("outside", "inside", "groove") for comp in ("g41", "g42", "none")]


@pytest.mark.slow
@pytest.mark.parametrize("cut,comp", CASES, ids=[f"{a}-{b}" for a, b in CASES])
def test_cutter_on_the_named_side(cut, comp):
    if comp != "none" and shutil.which("rs274") is None:
        pytest.skip("rs274 (linuxcnc-uspace) not installed")
    job = run_job("gcode", spec_text(cut, comp))
    assert not job.failures, job.failures
    d, prog = job.to_dict(), job.program
    words = re.findall(r"G4[12]", prog)
    if comp == "none":
        assert words == []
    else:
        per_depth = WORDS[(cut, comp)]
        assert words == per_depth * d["passes"]
    P = tool_points(prog, comp, d["registers"])
    walls = [(ellipse(off), off, side) for off, side in WALLS[cut]]
    dist = np.stack([distance_to_polyline(P, w) for w, _, _ in walls])
    # no gouge anywhere at the final depth, leads and ramps included, and the right side of each wall
    assert dist.min() >= R - TOL
    for (w, off, side), dw in zip(walls, dist):
        assert np.all(inside_ellipse(P, off) == (side < 0))
        # every point of the wall is cut: a tool centre at the cutter radius from it
        cover = distance_to_polyline(w[::10], P, closed=False)
        assert cover.max() <= R + TOL
    # climb (g41, none) keeps the wall on the cutter's right with M03; conventional on its left.
    # In a groove that holds for the inner wall; the outer wall, cut along the same path, is the opposite.
    step = np.diff(P, axis=0)
    near = np.argmin(dist, axis=0)[:-1]
    cutting = (np.min(dist, axis=0)[:-1] < R + 2 * TOL) & (np.linalg.norm(step, axis=1) < 1.0)
    for k, (w, off, side) in enumerate(walls):
        m = cutting & (near == k)
        to_wall = np.array([w[np.argmin(np.linalg.norm(w - p, axis=1))] for p in P[:-1][m][::25]]) - P[:-1][m][::25]
        cross = step[m][::25, 0] * to_wall[:, 1] - step[m][::25, 1] * to_wall[:, 0]
        right = np.mean(cross < 0)
        climb = comp != "g42"
        wants_right = climb if k == 0 else not climb
        assert (right > 0.99) if wants_right else (right < 0.01), (k, right)
    for w in d["walls"]:
        assert w["max_deviation_mm"] <= TOL and R - TOL <= w["wall_distance_mm"][0] <= w["wall_distance_mm"][1] <= R + TOL
    assert d["gouge_mm"] <= TOL


@pytest.mark.slow
def test_groove_one_subprogram_two_registers():
    """11.2.3 (4) item 1: one program for both walls of a groove, called with two offset
    registers (M98/M99); the registers hold half the groove less the cutter radius."""
    job = run_job("gcode", spec_text("groove", "g41"))  # one of the cases above
    d = {**job.to_dict(), "program": job.program}
    assert d["registers"] == {"D1": pytest.approx(HALF - R), "D2": pytest.approx(HALF - R)}
    calls = re.findall(r"M98 P(\d+)", d["program"])
    assert len(calls) == 2 * d["passes"] and set(calls) == {"0002"}  # program_number 1: the contour is O0002
    assert d["program"].count("\nO0002\n") == 1
    assert re.findall(r"G4[12] (D\d)", d["program"])[:2] == ["D1", "D2"]


@pytest.mark.parametrize(
    "cut,extra,message",
    [
        ("groove", "  groove_width_mm: 8\n", "wider than the groove"),
        ("groove", "  groove_width_mm: 80\n", "less than half the width"),
        ("outside", "  groove_width_mm: 14\n", "give groove_width_mm with cut: groove"),
        ("groove", "", "give groove_width_mm with cut: groove"),
    ],
)
def test_groove_bad_input(runner, cli, tmp_path, cut, extra, message):
    spec = tmp_path / "s.yaml"
    text = spec_text(cut, "g41").replace(f"  groove_width_mm: {2 * HALF}\n", "")
    spec.write_text(text.replace("  depth_mm: 4\n", extra + "  depth_mm: 4\n"))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 2, r.output
    assert message in r.output


def test_pocket_too_small_is_a_gouge(runner, cli, tmp_path):
    """A pocket tighter than the cutter cannot be cut: refused with the largest cutter that fits."""
    spec = tmp_path / "s.yaml"
    spec.write_text(spec_text("inside", "g41").replace("cutter_diameter_mm: 10", "cutter_diameter_mm: 50"))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 3 and "use a cutter of diameter <" in r.output
    assert math.isclose(float(re.search(r"diameter < ([\d.]+)", r.output).group(1)), 2 * B * B / A, rel_tol=2e-3)


@pytest.mark.slow
def test_contour_that_crosses_itself_is_bad_input(runner, cli, tmp_path):
    """A figure-eight point list is named as bad input, with the fix, not a geometry library's
    error. The book's groove with its R93 arc left out has a corner in its centre line: the offset
    of the wall on its inside crosses itself there until the loop is cut off, and the program that
    results follows both walls (camtool's reading and rs274's) and leaves nothing uncut."""
    spec = tmp_path / "s.yaml"
    eight = [[0, 0], [20, 20], [40, 0], [20, -20], [0, 0.001], [-20, 20], [-40, 0], [-20, -20]]
    spec.write_text(spec_text("outside", "g41").replace(json.dumps(ellipse(n=720).round(6).tolist()), json.dumps(eight)))
    r = runner.invoke(cli, ["gcode", str(spec)])
    assert r.exit_code == 2 and "machining.contour: the contour crosses itself" in r.output
    from conftest import SPECS

    text = (SPECS / "book-11.2-example1.yaml").read_text()
    spec.write_text(text.replace("      - {to: [54.839003, -75.443248], center: [65, 17], dir: cw}                 # R93\n", ""))
    r = runner.invoke(cli, ["gcode", str(spec), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    for w in d["walls"]:
        assert w["max_deviation_mm"] <= 0.01 and w["uncut_mm"] <= 0.01
    if "skipped" not in d["rs274"]:
        assert d["rs274"]["accepted"] and d["rs274"]["tool_centre_deviation_mm"] <= 0.01


def test_sharp_inside_corners_cannot_be_reached(runner, cli, tmp_path):
    """A square pocket: a round cutter leaves R (1/sin 45 - 1) in each corner. The program is
    refused (exit 3), naming the stock left and where, instead of passing a wall it did not cut."""
    spec = tmp_path / "s.yaml"
    spec.write_text(
        "name: square pocket\nmachining:\n  cutter_diameter_mm: 10\n  cut: inside\n  depth_mm: 2\n"
        "  contour:\n    start: [0, 0]\n    elements: [{to: [40, 0]}, {to: [40, 40]}, {to: [0, 40]}, {to: [0, 0]}]\n"
    )
    r = runner.invoke(cli, ["gcode", str(spec), "--json"])
    assert r.exit_code == 3, r.output
    d = json.loads(r.stdout)
    left = 5.0 * (math.sqrt(2) - 1)  # from the corner to the cutter's edge, along the diagonal
    assert d["walls"][0]["uncut_mm"] == pytest.approx(left, abs=0.01)
    assert any("cannot reach all of it" in f for f in d["failures"])
    # the outside of the same square: the cutter rounds its corners and touches every point
    spec.write_text(spec.read_text().replace("cut: inside", "cut: outside"))
    d = json.loads(runner.invoke(cli, ["gcode", str(spec), "--json"]).stdout)
    assert d["failures"] == [] and d["walls"][0]["uncut_mm"] < 0.01
