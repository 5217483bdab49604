"""CLI conventions: exit codes, one-line errors, --json, lazy imports, atomic output files."""

import json
import subprocess
import sys

import pytest

from conftest import ROOT, SPECS

EX1 = str(SPECS / "book-5.12-ex1.yaml")


def run(*args, **kw):
    """Run the real console entry point in a fresh interpreter."""
    return subprocess.run(
        [sys.executable, "-m", "camtool", *args], capture_output=True, text=True, cwd=ROOT, **kw
    )


def test_version_and_help():
    from camtool import __version__

    r = run("--version")
    assert r.returncode == 0 and __version__ in r.stdout
    r = run("--help")
    assert r.returncode == 0
    for cmd in ("check", "laws", "schema"):
        assert cmd in r.stdout
    assert "Exit codes" in r.stdout


@pytest.mark.parametrize("args", [["--help"], ["--version"], ["laws", "--help"], ["check", "--help"]])
def test_help_does_not_import_heavy_modules(args):
    code = (
        "import sys\n"
        "from camtool.cli.main import cli\n"
        f"try:\n    cli.main(args={args!r}, standalone_mode=False)\n"
        "except SystemExit:\n    pass\n"
        "heavy = [m for m in ('scipy', 'ezdxf', 'matplotlib', 'numpy', 'pydantic') if m in sys.modules]\n"
        "print('HEAVY=' + ','.join(heavy))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "HEAVY="


def test_every_command_has_an_example(runner, cli):
    from camtool.cli.main import COMMANDS

    for name in COMMANDS:
        r = runner.invoke(cli, [name, "--help"])
        assert r.exit_code == 0 and "Example:" in r.output, name


def test_check_ok(runner, cli):
    r = runner.invoke(cli, ["check", EX1])
    assert r.exit_code == 0
    assert r.output.startswith("ok  ")


@pytest.mark.slow
def test_check_json_and_folder(runner, cli):
    r = runner.invoke(cli, ["check", str(SPECS), "--json"])
    assert r.exit_code == 0
    doc = json.loads(r.output)
    assert doc["valid"] is True and len(doc["specs"]) == len(list(SPECS.glob("*.yaml")))


BAD_CASES = {
    "misspelt key": ("mass_kg: 31", "mas_kg: 31", "load.bodies[0].mas_kg: unknown key; did you mean 'mass_kg'?"),
    "negative mass": ("mass_kg: 1,", "mass_kg: -1,", "load.bodies[1].mass_kg: must be > 0 kg, got -1"),
    "word for number": ("stops: 6", "stops: six", "indexer.stops: must be a whole number, got 'six'"),
}


@pytest.mark.parametrize("case", BAD_CASES, ids=list(BAD_CASES))
def test_bad_spec_exit_2_without_traceback(tmp_path, case):
    old, new, expected = BAD_CASES[case]
    text = (SPECS / "book-5.12-ex1.yaml").read_text()
    assert old in text
    spec = tmp_path / "bad.yaml"
    spec.write_text(text.replace(old, new, 1))
    r = run("check", str(spec))
    assert r.returncode == 2
    assert expected in r.stderr
    assert "Traceback" not in r.stderr + r.stdout
    line = [ln for ln in r.stderr.splitlines() if expected in ln]
    assert len(line) == 1 and line[0].startswith(f"{spec}:")


def test_check_json_lists_problems(runner, cli, tmp_path):
    spec = tmp_path / "bad.yaml"
    spec.write_text("name: x\nlife_h: -1\nindexer: {stops: 0, input_angle_deg: 90}\n")
    r = runner.invoke(cli, ["check", "--json", str(spec)])
    assert r.exit_code == 2
    doc = json.loads(r.stdout)
    paths = [p["path"] for p in doc["specs"][0]["problems"]]
    assert paths == ["life_h", "indexer.stops"]
    assert doc["specs"][0]["problems"][0]["line"] == 2


@pytest.mark.slow
def test_malformed_yaml_and_missing_file(tmp_path):
    spec = tmp_path / "broken.yaml"
    spec.write_text("name: x\nload: {bodies: [\n")
    r = run("check", str(spec))
    assert r.returncode == 2 and "malformed YAML" in r.stderr and "Traceback" not in r.stderr
    r = run("check", str(tmp_path / "missing.yaml"))
    assert r.returncode == 2 and "no such spec file" in r.stderr


def test_usage_error_exit_2():
    r = run("laws", "--no-such-option")
    assert r.returncode == 2
    r = run("no-such-command")
    assert r.returncode == 2


def test_internal_error_exit_1(runner, cli, monkeypatch):
    import camtool.motion.characteristics as ch

    def boom(law):
        raise ZeroDivisionError("synthetic")

    monkeypatch.setattr(ch, "characteristics", boom)
    r = runner.invoke(cli, ["laws", "cycloid"])
    assert r.exit_code == 1
    assert "internal error: ZeroDivisionError: synthetic" in r.output
    assert "Traceback" not in r.output


def test_schema_is_json_schema(runner, cli):
    r = runner.invoke(cli, ["schema"])
    assert r.exit_code == 0
    doc = json.loads(r.output)
    assert doc["title"] == "Spec"
    assert set(doc["properties"]) == {"name", "indexer", "timing", "load", "life_h", "catalogue", "cam", "machining", "life", "reference", "servo", "run"}
    assert doc["additionalProperties"] is False


@pytest.mark.slow
def test_schema_validates_bundled_specs(runner, cli):
    jsonschema = pytest.importorskip("jsonschema")
    import yaml

    doc = json.loads(runner.invoke(cli, ["schema"]).output)
    for path in SPECS.glob("*.yaml"):
        jsonschema.validate(yaml.safe_load(path.read_text()), doc)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"name": "x", "life_h": 5, "typo": 1}, doc)


# `camtool check` checks what the commands check (issue 12 section 6) ---------------------------

EX1_TEXT = (SPECS / "book-5.12-ex1.yaml").read_text()
CYL_TEXT = (SPECS / "book-11.1-barrel-cam.yaml").read_text()
PLATE_TEXT = (SPECS / "book-11.2-example1.yaml").read_text()


@pytest.mark.parametrize(
    "text,message",
    [
        (EX1_TEXT.replace("catalogue: cf3 ", "catalogue: cf9 "), "catalogue: 'cf9' is neither a built-in"),
        (EX1_TEXT.replace("catalogue: cf3 ", "catalogue: vendor.yaml "), "no such catalogue file"),
        (EX1_TEXT.replace("dwell_time_s: 0.29 ", "dwell_time_s: 100 "), "timing"),
        (EX1_TEXT.replace("input_angle_deg: 150 ", "input_angle_deg: 170 "), "input_angle_deg: 170 not offered"),
        (EX1_TEXT.replace("mass_kg: 31,", "mass_kg: .inf,"), "must be a finite number"),
        (PLATE_TEXT.replace("dialect: fanuc", "dialect: bk211"), "BK211 programs move in straight increments"),
        (PLATE_TEXT.replace("machining:\n", "machining:\n  barrel: {step_deg: 1}\n"), "not both"),
        (PLATE_TEXT.replace("depth_passes_mm: [8, 5, 1]", "depth_passes_mm: [8, 5]"), "passes add up to 13"),
        (PLATE_TEXT.replace("groove_width_mm: 24", "groove_width_mm: 16"), "wider than the groove"),
    ],
    ids=["cf9", "no-file", "dwell-off", "angle-not-offered", "inf", "bk211-biarc", "contour-and-barrel",
         "passes", "groove-narrower-than-cutter"],
)
def test_check_reports_what_the_commands_refuse(runner, cli, tmp_path, text, message):
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    r = runner.invoke(cli, ["check", str(spec)])
    assert r.exit_code == 2, r.output
    assert message in r.output


def test_check_survives_a_symlink_loop(runner, cli, tmp_path):
    (tmp_path / "a.yaml").symlink_to(tmp_path / "b.yaml")
    (tmp_path / "b.yaml").symlink_to(tmp_path / "a.yaml")
    r = runner.invoke(cli, ["check", str(tmp_path / "a.yaml"), str(SPECS / "book-5.12-ex1.yaml")])
    assert r.exit_code == 2 and "symbolic link" in r.output and "ok  " in r.output


# no hang, no crash: bounds on sizes and on the work they imply (issue 12 sections 3-4) ---------

PAR_TEXT = (SPECS / "parallel-4stop.yaml").read_text()
PLATE1_TEXT = (SPECS / "parallel-4stop-plate1.yaml").read_text()
DEEP = "name: x\nload: " + "[" * 600 + "]" * 600 + "\n"


@pytest.mark.parametrize(
    "command,text,message",
    [
        ("profile", PAR_TEXT.replace("chord_tolerance_mm: 0.001", "points: 100000000"), "cam.points: must be <= 200000"),
        ("gcode", CYL_TEXT.replace("    step_deg: 1", "    step_deg: 0.00001"), "step_deg: must be >= 0.01 deg"),
        ("gcode", PLATE_TEXT.replace("tolerance_mm: 0.01", "tolerance_mm: 1e-15"), "tolerance_mm: must be >= 0.0001 mm"),
        ("profile", PAR_TEXT.replace("chord_tolerance_mm: 0.001", "chord_tolerance_mm: 1e-9"), "must be >= 1e-05 mm"),
        ("profile", PAR_TEXT.replace("center_distance_mm: 100 ", "center_distance_mm: 58251873 "), "must be <= 5000 mm"),
        ("gcode", "name: x\nmachining:\n  cutter_diameter_mm: 10\n  contour:\n    points: [[0, 0], [6.7e+6, 0], [0, 10]]\n",
         "must be <= 10000"),
        ("gcode", PLATE1_TEXT.replace("tolerance_mm: 0.01", "tolerance_mm: 0.0001"), "camtool fits at most 1e+06"),
        ("size", EX1_TEXT.replace("index_time_s: 0.21 ", "index_time_s: 1e-200 ").replace("  dwell_time_s: 0.29 ", "  #"),
         "index_time_s: must be > 0.001 s"),
        ("size", EX1_TEXT.replace("count: 6}", "count: " + "1" * 400 + "}", 1), "count: must be a finite number"),
        ("check", DEEP, "nested more than 40 levels deep"),
        ("check", "name: x\n? [a, b]\n: 1\n", "a key must be a plain name"),
        ("size", EX1_TEXT.replace("stops: 6  ", "stops: " + "9" * 5000 + " "), "indexer.stops"),
        ("life", (SPECS / "rotary-table-life.yaml").read_text().replace("viscosity_100C_cSt: 8.7", "viscosity_100C_cSt: 0.001"),
         "must be >= 2 cSt"),
    ],
    ids=["points", "step_deg", "tolerance", "chord", "centre-distance", "far-point", "length-per-tolerance",
         "index-time", "huge-count", "deep-nesting", "complex-key", "5000-digits", "viscosity"],
)
def test_absurd_sizes_refused_quickly(runner, cli, tmp_path, command, text, message):
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    r = runner.invoke(cli, [command, str(spec)])
    assert r.exit_code == 2, r.output
    assert message in r.output and "Traceback" not in r.output and len(r.output) < 600


def test_merge_keys_override(runner, cli, tmp_path):
    """YAML merge keys: the mapping's own keys win over the merged ones (no duplicate-key error)."""
    spec = tmp_path / "s.yaml"
    spec.write_text(EX1_TEXT.replace(
        "    - {name: table, shape: disc, mass_kg: 31, diameter_m: 0.5}",
        "    - &b {name: table, shape: disc, mass_kg: 31, diameter_m: 0.5}\n    - {<<: *b, name: spare, mass_kg: 5}"))
    r = runner.invoke(cli, ["size", str(spec), "--json"])
    assert r.exit_code == 0, r.output
    parts = {p["name"]: p["inertia_kgm2"] for p in json.loads(r.stdout)["inertia_parts"]}
    assert parts["spare"] == pytest.approx(5 * 0.5**2 / 8)


def test_laws_parameter_overflow(runner, cli):
    for value in ("1e400", "1" * 5000, "1/0"):
        r = runner.invoke(cli, ["laws", "msc", "-p", f"F={value}"])
        assert r.exit_code == 2 and "F must be" in r.output and len(r.output) < 200


def test_contour_points_bounded(monkeypatch):
    """A chord tolerance that would need more points than MAX_CONTOUR_POINTS says so before sampling."""
    import math

    from camtool.errors import BadInput
    from camtool.geometry import parallel
    from camtool.motion import get_law

    monkeypatch.setattr(parallel, "MAX_CONTOUR_POINTS", 500)
    g = parallel.ParallelGeometry(4, 2, math.radians(180), 0.1, 0.045, 0.008, get_law("modified_sine"))
    plate, _ = parallel.synthesise(g)
    with pytest.raises(BadInput, match="cam.chord_tolerance_mm: a piece of the contour would need"):
        parallel.contour_points(g, plate, 1e-8)


@pytest.mark.parametrize("told, threads", [(None, [1]), ("2", [2])])
def test_a_camtool_process_runs_blas_on_one_thread_unless_told(told, threads):
    """The entry point sets OPENBLAS_NUM_THREADS=1 before numpy loads, unless it is set."""
    import os

    script = ("from camtool.cli.main import main\n"
              "try:\n    main(['laws', 'cycloid', '--json'])\nexcept SystemExit:\n    pass\n"
              "from threadpoolctl import threadpool_info\n"
              "print(sorted({i['num_threads'] for i in threadpool_info() if i['user_api'] == 'blas'}))\n")
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")}
    if told is not None:
        env["OPENBLAS_NUM_THREADS"] = told
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().splitlines()[-1] == repr(threads)
