"""The 4-axis generating program of a roller-gear cam (nc.roller_gear, verify.roller_gear_cut):
A = theta, B = tau(theta), the cutter playing the roller."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest
import yaml

from conftest import SPECS
from camtool.motion.laws import get_law
from camtool.verify.backplot import axis_positions

SPEC = SPECS / "roller-gear-8stop.yaml"
needs_rs274 = pytest.mark.skipif(__import__("shutil").which("rs274") is None, reason="rs274 (linuxcnc-uspace) absent")


def spec_with(tmp_path, cam=None, machining=None, generating=None):
    data = yaml.safe_load(SPEC.read_text())
    data["cam"].update(cam or {})
    data["machining"].update(machining or {})
    data["machining"]["roller_gear"].update(generating or {})
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def run(runner, cli, path, *options):
    r = runner.invoke(cli, ["gcode", str(path), "--json", *options])
    return r, (json.loads(r.stdout) if r.stdout.startswith("{") else None)


def independent_deviation_mm(program: str, cam: dict, chain_start_deg: float) -> float:
    """l |B_lin(A) - B(A)| [mm] on the pitch circle, from the program's own A and B words and
    the law alone (B = tau_0 + k tau_h + tau_h S(T), T = (A - 360 k) / theta_h)."""
    law = get_law(cam["motion"]["law"])
    theta_h, tau_h = cam["index_angle_deg"], 360.0 / cam["stops"] * (1 if cam.get("hand", "right") == "right" else -1)
    cut = np.array([(p["A"], p["B"]) for _, p in axis_positions(program) if p["Z"] == 0.0])
    worst = 0.0
    for (a0, b0), (a1, b1) in zip(cut[:-1], cut[1:]):
        A = np.linspace(a0, a1, 50)
        k = np.floor(A / 360.0 + 1e-12)
        T = np.clip((A - 360.0 * k) / theta_h, 0.0, 1.0)
        B = chain_start_deg + k * tau_h + tau_h * law(T).S
        worst = max(worst, float(np.max(np.abs(b0 + (A - a0) / (a1 - a0) * (b1 - b0) - B))))
    return math.radians(worst) * cam["roller_pitch_radius_mm"]


@needs_rs274
def test_the_bundled_program_generates_the_cam(runner, cli, tmp_path):
    """specs/roller-gear-8stop.yaml: rs274 accepts the program and passes through every node; on
    the pitch surface the linear A-B interpolation stays within the tolerance (measured again
    here from the program's words and the law alone); the flanks the cutter leaves are within it;
    every index closes on its exact pulses (120 deg and 45 deg at 1000 per degree); the axes
    return home."""
    out = tmp_path / "cam.ngc"
    r, d = run(runner, cli, SPEC, "-o", str(out))
    assert r.exit_code == 0, r.output
    assert d["rs274"]["accepted"] and d["rs274"]["nodes_reached"] and d["nodes_reached"]
    assert d["index_pulses"] == {"A": 120000, "B": 45000} and d["closes"] and d["returns_home"]
    assert d["passes"] == [{"flank": "both"}] and d["threads"] == [{"rollers": [0, 1, 2, 3, 4]}]
    tol = d["tolerance_mm"]
    assert 0.5 * tol < d["pitch_deviation_mm"] <= tol  # chord nodes spend most of the band
    assert d["flanks"]["points"] > 300 and max(d["flanks"]["max_stock_mm"], d["flanks"]["max_gouge_mm"]) <= tol
    text = out.read_text()
    cam = yaml.safe_load(SPEC.read_text())["cam"]
    again = independent_deviation_mm(text, cam, -112.5)  # roller 0: tau_0 = 45 (0 - 2.5)
    assert again == pytest.approx(d["pitch_deviation_mm"], abs=2e-4)
    g93 = [ln for ln in text.splitlines() if re.match(r"(G93 )?G01 A", ln)]
    assert text.count("G93") == 1 and "G94" in text and all(" F" in ln for ln in g93)
    assert len(g93) == 5 * d["nodes_per_index"]  # five rollers' indexes (the first node is reached by G00) and dwells


def test_backlash_is_taken_up_on_both_axes(runner, cli, tmp_path):
    """Before the cut A and B come onto the first node in the cut's sense: from 0.5 deg below it
    on A, and 0.5 deg behind it on B (a right-hand cam's B rises)."""
    r, d = run(runner, cli, SPEC)
    assert r.exit_code == 0, r.output
    moves = axis_positions(d["program"])
    first = next(i for i, (_, p) in enumerate(moves) if p["Z"] == 0.0)
    before, node = moves[first - 2][1], moves[first][1]
    assert (before["A"], before["B"]) == pytest.approx((node["A"] - 0.5, node["B"] - 0.5))


def test_a_left_hand_cam_turns_b_the_other_way(runner, cli, tmp_path):
    path = spec_with(tmp_path, cam={"hand": "left"})
    r, d = run(runner, cli, path)
    assert r.exit_code == 0, r.output
    assert d["index_pulses"]["B"] == -45000 and d["pitch_deviation_mm"] <= 0.01
    cam = yaml.safe_load(path.read_text())["cam"]
    assert independent_deviation_mm(d["program"], cam, 112.5) == pytest.approx(d["pitch_deviation_mm"], abs=2e-4)


def test_coarse_nodes_are_out_of_tolerance(runner, cli, tmp_path):
    """node_step: angle at 6 deg leaves the law by more than 0.01 mm on the pitch surface: exit 3
    naming the deviation, and no file."""
    out = tmp_path / "cam.ngc"
    path = spec_with(tmp_path, generating={"node_step": "angle", "step_deg": 6})
    r = runner.invoke(cli, ["gcode", str(path), "-o", str(out)])
    assert r.exit_code == 3 and "on the pitch surface" in r.output and not out.exists(), r.output


@pytest.mark.parametrize("diameter, passes", [(23.9, True), (20.0, False)])
def test_a_smaller_cutter_cuts_each_flank_in_a_pass_of_its_own(runner, cli, tmp_path, diameter, passes):
    """A cutter 0.1 mm under the rollers' 24 mm: two passes, B offset either way, the flanks within
    the tolerance. One of 20 mm cannot play the roller along its length on an A-B machine (the
    dwell's walls come out tilted by the offset): exit 3, saying so."""
    path = spec_with(tmp_path, machining={"cutter_diameter_mm": diameter})
    r, d = run(runner, cli, path)
    assert d["passes"] == [{"flank": "pressing"}, {"flank": "releasing"}]
    if passes:
        assert r.exit_code == 0, r.output
        assert max(d["flanks"]["max_stock_mm"], d["flanks"]["max_gouge_mm"]) <= 0.01
    else:
        assert r.exit_code == 3 and "cannot play the roller" in " ".join(d["failures"])
        assert d["flanks"]["max_stock_mm"] > 0.1  # (b6 - r_f) (r2 / l - 1) on the dwell's walls: about 0.2 mm


@pytest.mark.parametrize("change, option, message", [
    (dict(machining={"cutter_diameter_mm": 25}), (), "machining.cutter_diameter_mm"),
    (dict(machining={"dialect": "bk211"}), (), "use fanuc"),
    (dict(generating={"a_pulses_per_deg": 1, "b_pulses_per_deg": 1}), (), "pulses"),
    (dict(generating={"step_deg": 0}), (), "machining.roller_gear.step_deg"),
    ({}, ("--integer-units", "0.001"), "--integer-units"),
    ({}, ("--table", "t.csv"), "--table"),
])
def test_bad_generating_input_is_one_line_exit_2(runner, cli, tmp_path, change, option, message):
    path = spec_with(tmp_path, **change)
    r = runner.invoke(cli, ["gcode", str(path), "-o", str(tmp_path / "cam.ngc"), *option])
    assert r.exit_code == 2 and message in r.output and len(r.output.strip().splitlines()) == 1, r.output
    assert not (tmp_path / "cam.ngc").exists()


def test_a_generating_section_needs_a_roller_gear_cam(runner, cli, tmp_path):
    """machining.roller_gear beside a barrel cam: one line naming the section and the fix."""
    data = yaml.safe_load((SPECS / "barrel-6stop.yaml").read_text())
    data["machining"] = yaml.safe_load(SPEC.read_text())["machining"]
    path = tmp_path / "mixed.yaml"
    path.write_text(yaml.safe_dump(data))
    r = runner.invoke(cli, ["gcode", str(path), "-o", str(tmp_path / "cam.ngc")])
    assert r.exit_code == 2 and "machining.roller_gear" in r.output and "kind roller_gear" in r.output, r.output
    assert len(r.output.strip().splitlines()) == 1 and not (tmp_path / "cam.ngc").exists()


@needs_rs274
@pytest.mark.parametrize("a, b, tol", [(3000, 7000, 0.002), (10000, 10000, 0.0005)])
def test_words_carry_every_pulse(runner, cli, tmp_path, a, b, tol):
    """Pulses that are no power of ten (3000 and 7000 per degree: a word is within half a pulse)
    and IS-C's 10000 (the words' own step): the program reads back on every node, in camtool's
    reading and rs274's, each index on its exact pulses, within the tolerance."""
    path = spec_with(tmp_path, machining={"tolerance_mm": tol}, generating={"a_pulses_per_deg": a, "b_pulses_per_deg": b})
    r, d = run(runner, cli, path)
    assert r.exit_code == 0, r.output
    assert d["nodes_reached"] and d["rs274"]["nodes_reached"] and d["index_pulses"] == {"A": 120 * a, "B": 45 * b}
    assert d["pitch_deviation_mm"] <= tol and max(d["flanks"]["max_stock_mm"], d["flanks"]["max_gouge_mm"]) <= tol
