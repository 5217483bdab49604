"""The kind registry (camtool/kinds/): a kind from another package, registered through the
entry-point group `camtool.kinds`, works through `check`, `profile --json --csv`, `schema` and
`batch` like the built-in kinds; the kind is the module of docs/extending.md, run as it is
printed there. The registry refuses a second kind of a taken name."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

DOC = ROOT / "docs" / "extending.md"
MARK = "<!-- the toy kind: tests/test_kinds.py runs this block -->"

TOY = """name: eccentric lift
cam:
  kind: eccentric
  radius_mm: 40
  eccentricity_mm: 7.5
"""

#: Runs the commands in one fresh interpreter (the plugin is found by its entry point there) and
#: prints what each gave as one JSON line.
DRIVER = r"""
import json, sys
from click.testing import CliRunner
from camtool.cli.main import cli

out = {}
for name, args in json.loads(sys.argv[1]).items():
    r = CliRunner().invoke(cli, args)
    out[name] = {"code": r.exit_code, "output": r.output}
print(json.dumps(out))
"""


def _toy_module() -> str:
    """The python block after MARK in docs/extending.md."""
    text = DOC.read_text(encoding="utf-8")
    assert MARK in text, "docs/extending.md has lost its toy kind"
    block = re.search(r"```python\n(.*?)```", text[text.index(MARK):], re.S)
    assert block is not None
    return block.group(1)


def _plugin(root: Path) -> Path:
    """A distribution `camtool-eccentric` on a folder of its own: the module and its metadata with
    the entry point, as pip would install it."""
    site = root / "site"
    info = site / "camtool_eccentric-0.1.dist-info"
    info.mkdir(parents=True)
    (site / "camtool_eccentric.py").write_text(_toy_module(), encoding="utf-8")
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: camtool-eccentric\nVersion: 0.1\n", encoding="utf-8")
    (info / "entry_points.txt").write_text("[camtool.kinds]\neccentric = camtool_eccentric\n", encoding="utf-8")
    return site


def _run(commands: dict[str, list[str]], site: Path | None, cwd: Path) -> dict[str, dict]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(site) if site else "", os.environ.get("PYTHONPATH", "")) if p)
    p = subprocess.run([sys.executable, "-c", DRIVER, json.dumps(commands)], cwd=cwd, env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout.strip().splitlines()[-1])


def test_a_kind_of_another_package_runs_through_check_profile_schema_and_batch(tmp_path):
    site = _plugin(tmp_path)
    specs = tmp_path / "specs"
    specs.mkdir()
    (specs / "toy.yaml").write_text(TOY, encoding="utf-8")
    (specs / "bad.yaml").write_text(TOY.replace("eccentricity_mm: 7.5", "eccentricity_mm: 45"), encoding="utf-8")
    (specs / "typo.yaml").write_text(TOY.replace("radius_mm: 40", "radius_m: 40"), encoding="utf-8")
    got = _run({
        "check": ["check", str(specs / "toy.yaml")],
        "check_bad": ["check", str(specs / "bad.yaml")],
        "check_typo": ["check", str(specs / "typo.yaml")],
        "profile": ["profile", str(specs / "toy.yaml"), "--json", "--csv", str(tmp_path / "lift.csv")],
        "profile_stl": ["profile", str(specs / "toy.yaml"), "--stl", str(tmp_path / "cam.stl")],
        "text": ["profile", str(specs / "toy.yaml")],
        "schema": ["schema"],
        "batch": ["batch", str(specs / "toy.yaml"), "--out", str(tmp_path / "out"), "--json",
                  str(tmp_path / "summary.json")],
    }, site, tmp_path)

    assert got["check"]["code"] == 0, got["check"]["output"]
    # the kind's own rule, and the model's unknown key, each named by its field
    assert got["check_bad"]["code"] == 2 and "cam.eccentricity_mm: the shaft lies outside" in got["check_bad"]["output"]
    assert got["check_typo"]["code"] == 2 and "cam.radius_m" in got["check_typo"]["output"]

    assert got["profile"]["code"] == 0, got["profile"]["output"]
    doc = json.loads(got["profile"]["output"])
    assert doc["kind"] == "eccentric" and doc["stroke_mm"] == pytest.approx(15.0, abs=1e-9)  # 2 e
    rows = (tmp_path / "lift.csv").read_text().splitlines()
    assert rows[0] == "theta_deg,lift_mm" and len(rows) == 362
    theta, lift = map(float, rows[91].split(","))  # 90 degrees: s = e
    assert theta == pytest.approx(90.0) and lift == pytest.approx(7.5 * (1 - math.cos(math.radians(theta))), abs=1e-6)
    # an artefact the kind does not make is refused before the work, and leaves no file
    assert got["profile_stl"]["code"] == 2 and "--stl: not made for this cam kind, which makes --csv" in got["profile_stl"]["output"]
    assert not (tmp_path / "cam.stl").exists()
    assert "eccentric cam: R = 40 mm, e = 7.5 mm" in got["text"]["output"] and "15.000 mm" in got["text"]["output"]

    schema = json.loads(got["schema"]["output"])
    assert "EccentricCam" in schema["$defs"] and "eccentricity_mm" in schema["$defs"]["EccentricCam"]["properties"]

    assert got["batch"]["code"] == 0, got["batch"]["output"]
    records = json.loads((tmp_path / "summary.json").read_text())["records"]
    assert [(r["job"], r["status"]) for r in records] == [("profile", "passed")]
    assert (tmp_path / "out" / "toy" / "lift.csv").read_text().splitlines()[91] == rows[91]
    assert json.loads((tmp_path / "out" / "toy" / "profile.json").read_text())["stroke_mm"] == doc["stroke_mm"]


def test_without_the_plugin_the_kind_is_unknown(tmp_path):
    (tmp_path / "toy.yaml").write_text(TOY, encoding="utf-8")
    got = _run({"check": ["check", str(tmp_path / "toy.yaml")]}, None, tmp_path)
    assert got["check"]["code"] == 2 and "unknown kind 'eccentric'" in got["check"]["output"]
    assert "'parallel', 'barrel', 'roller_gear'" in got["check"]["output"]


def test_the_registry_refuses_a_taken_name_and_an_object_that_is_no_kind():
    from camtool.kinds import registry
    from camtool.kinds.parallel import KIND, Parallel

    assert registry.register(KIND) is KIND  # the same kind again: nothing
    with pytest.raises(ValueError, match="registered already"):
        registry.register(Parallel())
    with pytest.raises(TypeError, match="does not implement"):
        registry.register(object())  # type: ignore[arg-type]
    assert [k.name for k in registry.cam_kinds()][:3] == ["parallel", "barrel", "roller_gear"]


def test_the_parallel_report_shows_the_simulated_mechanism():
    """The kind's report for people has the simulation's figures (they were '-' when the CLI
    read the design's document without the simulation) and its verdict among the failures."""
    import re

    from click.testing import CliRunner

    from camtool.cli.main import cli
    from conftest import SPECS

    r = CliRunner().invoke(cli, ["profile", str(SPECS / "parallel-4stop.yaml")], env={"COLUMNS": "160"})
    assert r.exit_code == 0, r.output
    error = re.search(r"conjugacy error \(simulated\)\s*│\s*([0-9.e+-]+)°", r.output)
    clearance = re.search(r"smallest clearance of free rollers\s*│\s*([0-9.]+) mm", r.output)
    assert error and clearance, r.output
    assert 0 <= float(error.group(1)) < 1e-3 and float(clearance.group(1)) > 0


def test_a_plugin_that_cannot_load_is_one_line_exit_2(tmp_path):
    site = _plugin(tmp_path)
    (site / "camtool_eccentric-0.1.dist-info" / "entry_points.txt").write_text(
        "[camtool.kinds]\neccentric = camtool_no_such_module\n", encoding="utf-8")
    (tmp_path / "toy.yaml").write_text(TOY, encoding="utf-8")
    got = _run({"check": ["check", str(tmp_path / "toy.yaml")]}, site, tmp_path)
    out = got["check"]["output"]
    assert got["check"]["code"] == 2 and "the cam kind plugin eccentric (camtool_no_such_module) cannot be loaded" in out
    assert "Traceback" not in out and len(out.strip().splitlines()) == 1
