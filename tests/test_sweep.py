"""`camtool sweep` (camtool/api/sweep.py, camtool/cli/sweep.py): a grid of spec keys through one
job, locally or on Dask, the same as single runs."""

import csv
import io
import json

import pytest

from camtool import api
from camtool.api.sweep import parse_vary, parse_where, run_sweep, set_key
from camtool.spec.load import parse_yaml, read_text_file
from conftest import SPECS, needs_matplotlib

SIZE_SPEC = SPECS / "book-5.12-ex1.yaml"
SIZE_AXES = ["load.bodies[0].mass_kg=20:60:3", "load.friction.mu=0.02:0.06:3"]


def _single_runs(path, job, axes, **kw):
    """Each point of the grid as one library call on the spec with its values set."""
    import copy
    import itertools

    data, _ = parse_yaml(read_text_file(path, "spec"), str(path))
    out = []
    for combo in itertools.product(*(a.values for a in axes)):
        d = copy.deepcopy(data)
        for a, v in zip(axes, combo):
            set_key(d, a.key, v)
        out.append(getattr(api, job)(d, base_dir=path.parent, **kw).to_dict())
    return out


def _same(points, singles):
    from camtool.jsondoc import flatten

    assert len(points) == len(singles)
    for p, doc in zip(points, singles):
        assert p.figures == flatten(doc)


def test_a_3x3_size_sweep_equals_nine_single_runs_locally():
    axes = [parse_vary(v) for v in SIZE_AXES]
    result = run_sweep(SIZE_SPEC, axes, objective="power_W", where=[parse_where("feasible==true")], workers=2)
    assert result.job == "size" and len(result.points) == 9
    assert [p.values for p in result.points][:2] == [{"load.bodies[0].mass_kg": 20, "load.friction.mu": 0.02},
                                                    {"load.bodies[0].mass_kg": 20, "load.friction.mu": 0.04}]
    _same(result.points, _single_runs(SIZE_SPEC, "size", axes))
    ranked = [p.objective for p in result.ranked() if p.feasible]
    assert ranked == sorted(ranked) and len(ranked) == 9
    # heavier tables and more friction need more power
    assert result.ranked()[0].values == {"load.bodies[0].mass_kg": 20, "load.friction.mu": 0.02}
    assert run_sweep(SIZE_SPEC, axes, objective="power_W", maximize=True, workers=1).ranked()[0].values == \
        {"load.bodies[0].mass_kg": 60, "load.friction.mu": 0.06}


@pytest.mark.slow
def test_the_same_sweep_on_a_dask_local_cluster_of_two_workers():
    pytest.importorskip("distributed")
    axes = [parse_vary(v) for v in SIZE_AXES]
    local = run_sweep(SIZE_SPEC, axes, objective="power_W", workers=2)
    dask = run_sweep(SIZE_SPEC, axes, objective="power_W", scheduler="local:2")
    assert dask.ran_on == "Dask LocalCluster (2 workers)"
    assert [(p.values, p.feasible, p.reason, p.objective, p.figures) for p in dask.points] == \
        [(p.values, p.feasible, p.reason, p.objective, p.figures) for p in local.points]


@needs_matplotlib
@pytest.mark.slow
def test_a_parallel_cam_sweep_equals_single_profiles_and_keeps_the_infeasible(runner, cli, tmp_path):
    """roller pitch radius against index angle of the bundled parallel cam, under a pressure-angle
    limit: the feasible points ranked by the outer radius, the others with their reasons, the
    CSV and the map written; each point as a single `profile`."""
    spec = SPECS / "parallel-4stop.yaml"
    vary = ["cam.roller_pitch_radius_mm=40:50:3", "cam.index_angle_deg=150:210:3"]
    out_csv, out_png = tmp_path / "s.csv", tmp_path / "m.png"
    r = runner.invoke(cli, ["sweep", str(spec), "--vary", vary[0], "--vary", vary[1], "--objective", "outer_radius_mm",
                            "--where", "max_pressure_angle_deg<=52", "--csv", str(out_csv), "--plot", str(out_png),
                            "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.output)
    assert doc["points"] == 9 and 0 < doc["feasible"] < 9
    feasible = [p for p in doc["ranked"] if p["feasible"]]
    assert [p["objective"] for p in feasible] == sorted(p["objective"] for p in feasible)
    assert all(p["figures"]["max_pressure_angle_deg"] <= 52 for p in feasible)
    assert all("fails max_pressure_angle_deg <= 52" in p["reason"] for p in doc["ranked"] if not p["feasible"])
    rows = list(csv.DictReader(io.StringIO(out_csv.read_text())))
    header = out_csv.read_text().splitlines()[0].split(",")
    assert header[:2] == ["cam.roller_pitch_radius_mm", "cam.index_angle_deg"]
    assert header[-3:] == ["objective", "feasible", "reason"] and "max_pressure_angle_deg" in header
    assert len(rows) == 9 and {r["feasible"] for r in rows} == {"true", "false"}
    assert out_png.read_bytes()[:4] == b"\x89PNG"
    axes = [parse_vary(v) for v in vary]
    singles = _single_runs(spec, "profile", axes, solid=False)
    by_values = {tuple(p["values"].values()): p for p in doc["ranked"]}
    for combo, single in zip([(l, t) for l in axes[0].values for t in axes[1].values], singles):
        assert by_values[combo]["figures"]["outer_radius_mm"] == single["outer_radius_mm"]
        assert by_values[combo]["figures"]["max_pressure_angle_deg"] == single["max_pressure_angle_deg"]


def test_lists_and_infeasible_points_with_reasons(runner, cli):
    """A list of laws, and values that make the spec invalid: recorded with the reason, never
    dropped; with no feasible point the exit is 3."""
    r = runner.invoke(cli, ["sweep", str(SIZE_SPEC), "--vary", "load.bodies[0].mass_kg=-5,31",
                            "--vary", "indexer.motion.law=cycloid,modified_sine", "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.output)
    bad = [p for p in doc["ranked"] if not p["feasible"]]
    assert len(bad) == 2 and all("mass_kg" in p["reason"] for p in bad)
    assert {p["values"]["indexer.motion.law"] for p in doc["ranked"] if p["feasible"]} == {"cycloid", "modified_sine"}
    r = runner.invoke(cli, ["sweep", str(SIZE_SPEC), "--vary", "load.bodies[0].mass_kg=-5,-1"])
    assert r.exit_code == 3 and "no point is feasible" in r.output


@pytest.mark.parametrize("args, message", [
    (["--vary", "cam.stops"], "write KEY=START:STOP:N"),
    (["--vary", "load.friction.mu=0.1:0.2:0"], "whole count N >= 1"),
    (["--vary", "load.friction.mu=0.1:inf:3"], "two finite numbers"),
    (["--vary", "load.fricton.mu=0.1,0.2"], "fricton"),
    (["--vary", "load.bodies[7].mass_kg=1,2"], "no item 7"),
    (["--vary", "load.friction.mu=0:1:200", "--vary", "load.ratio=1:2:100"], "at most 10000"),
    (["--vary", "load.friction.mu=0.1,0.2", "--where", "power_W is big"], "KEY OP VALUE"),
    pytest.param(["--vary", "load.friction.mu=0.1,0.2", "--plot", "x.png"], "two varied keys", marks=needs_matplotlib),
    (["--vary", "load.friction.mu=0.1,0.2", "--vary", "load.friction.mu=0.3,0.4"], "given twice"),
    (["--vary", "load.friction.mu=0.1,0.2", "--job", "profile"], "cam: missing section"),
    (["--vary", "load.friction.mu=0.1,0.2", "--scheduler", "local:0"], "local:N"),
])
def test_bad_sweeps_are_bad_input(runner, cli, tmp_path, args, message):
    r = runner.invoke(cli, ["sweep", str(SIZE_SPEC), *args])
    assert r.exit_code == 2, r.output
    assert message in r.output and "Traceback" not in r.output
    assert len(r.output.strip().splitlines()) == 1


@pytest.mark.slow
def test_the_help_s_example_finds_feasible_points_and_its_csv_has_one_feasible_column(tmp_path, monkeypatch):
    """The example `camtool sweep --help` prints, run as printed (from the repository root, the
    CSV in a temporary folder): some point is feasible, and the CSV has one `feasible` column."""
    import csv
    import shlex

    from click.testing import CliRunner

    from camtool.cli.main import cli
    from conftest import ROOT

    text = CliRunner().invoke(cli, ["sweep", "--help"]).output
    example = text[text.index("camtool sweep specs/"):text.index("Options:")].replace("\\\n", " ")
    args = shlex.split(example)[2:]
    args[args.index("--csv") + 1] = str(tmp_path / "sweep.csv")
    monkeypatch.chdir(ROOT)
    r = CliRunner().invoke(cli, ["sweep", *args])
    assert r.exit_code == 0, r.output
    rows = list(csv.reader((tmp_path / "sweep.csv").open()))
    assert rows[0].count("feasible") == 1
    at = rows[0].index("feasible")
    assert any(row[at] == "true" for row in rows[1:]) and any(row[at] == "false" for row in rows[1:])
