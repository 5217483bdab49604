"""The library API under the CLI: for every bundled spec and every job it has the sections for,
the API's document is the command's --json and the command's exit code follows the result's
failures; specs given as a path, a mapping or a Spec give the same result."""

import json
from pathlib import Path

import pytest
import yaml

from camtool import api
from camtool.errors import BadInput
from camtool.spec import load_spec
from conftest import SPECS, run_job

JOBS = {"size": ("indexer", "timing", "load"), "life": ("life",), "profile": ("cam",), "gcode": ("machining",)}


def _cases():
    for path in sorted(SPECS.glob("*.yaml")):
        data = yaml.safe_load(path.read_text())
        for job, sections in JOBS.items():
            if all(data.get(s) is not None for s in sections):
                slow = job in ("gcode", "profile")  # fitting, rs274 and the conjugacy simulation
                yield pytest.param(job, path, id=f"{job}-{path.stem}", marks=[pytest.mark.slow] if slow else [])


CASES = list(_cases())


def test_every_job_has_a_bundled_spec():
    assert {c.values[0] for c in CASES} == set(JOBS)


@pytest.mark.parametrize("job,path", CASES)
def test_document_is_the_json_and_exit_follows_failures(runner, cli, tmp_path, job, path):
    result = run_job(job, path)  # the library's result, shared with the tests that read it
    args = [job, str(path), "--json"] + (["-o", str(tmp_path / "p.nc")] if job == "gcode" else [])
    r = runner.invoke(cli, args)
    assert r.exit_code == (3 if result.failures else 0), r.output
    assert json.loads(r.stdout) == json.loads(json.dumps(result.to_dict(), allow_nan=False))
    assert list(result.failures) == result.to_dict()["failures"]
    assert result.passed == (not result.failures)
    if job == "gcode":
        assert (tmp_path / "p.nc").read_text() == result.program or result.failures


def test_a_mapping_and_a_spec_give_the_same_result():
    path = SPECS / "book-5.12-ex1.yaml"
    from_path = api.size(path).to_dict()
    data = yaml.safe_load(path.read_text())
    assert api.size(data, base_dir=SPECS).to_dict() == from_path
    assert api.size(load_spec(path), base_dir=SPECS).to_dict() == from_path


def test_results_are_frozen_and_documents_copies():
    r = api.size(SPECS / "book-5.12-ex1.yaml")
    with pytest.raises(AttributeError):
        r.failures = ("x",)
    d = r.to_dict()
    d["torque_Nm"]["design"] = -1.0
    assert r.to_dict()["torque_Nm"]["design"] == pytest.approx(r.sizing.torques.design)


def test_bad_input_raises_with_the_field():
    data = yaml.safe_load((SPECS / "book-5.12-ex1.yaml").read_text())
    data["load"]["bodies"][0]["mass_kg"] = -3
    with pytest.raises(BadInput, match=r"load\.bodies\[0\]\.mass_kg"):
        api.size(data)
    with pytest.raises(BadInput, match="a path, a mapping or a Spec"):
        api.size(42)
    with pytest.raises(BadInput, match="least increment"):
        api.gcode(SPECS / "book-11.2-example1.yaml", integer_units=0.0)
    with pytest.raises(BadInput, match="not a dialect camtool writes; use one of bk211, fanuc"):
        api.gcode(SPECS / "book-11.2-example1.yaml", dialect="heidenhain")


@pytest.mark.slow
def test_artefacts_are_attributes_written_by_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    p = api.profile(SPECS / "parallel-4stop.yaml")
    assert p.passed
    import ezdxf

    doc = ezdxf.read(__import__("io").StringIO(p.dxf.decode()))
    auditor = doc.audit()
    assert not auditor.has_errors and not auditor.has_fixes
    # the assembly's two plates and one sheet per plate (block references beside it), in mm
    assert doc.header["$INSUNITS"] == 4 and len(doc.modelspace().query("INSERT")) == 2
    assert len(doc.modelspace().query("LWPOLYLINE")) >= 2
    rows = p.csv.splitlines()
    assert rows[0] == "plate,x_mm,y_mm" and len(rows) - 1 == sum(p.to_dict()["points"].values())
    g = api.gcode(SPECS / "book-11.1-barrel-cam.yaml", node_table=True)
    assert g.program.startswith("N001 ") and g.program.endswith("M02 CR\n") and g.passed  # BK211 tape
    assert g.node_table_csv.splitlines()[0].startswith("node,phi_deg")
    assert list(Path(tmp_path).iterdir()) == []


def test_profile_verdict_includes_conjugacy(monkeypatch):
    """A library caller and the CLI agree on the verdict: a mechanism that the simulation finds
    not held from both sides fails, even where every geometric check passes."""
    from camtool.verify import conjugacy

    real = conjugacy.simulate_design

    def unlocked(d):
        report = real(d)
        report.locked = False
        return report

    monkeypatch.setattr(conjugacy, "simulate_design", unlocked)
    p = api.profile(SPECS / "parallel-4stop.yaml")
    assert not p.passed and "not conjugate" in p.failures[-1] and not p.to_dict()["feasible"]


def _public_functions():
    import inspect

    return [(name, obj) for name, obj in vars(api).items() if name in api.__all__ and inspect.isfunction(obj)]


def test_every_type_the_api_returns_is_exported_and_no_function_returns_any():
    """Each public function of camtool.api names a concrete return type (no Any), and every class
    of camtool.api among its return types is in camtool.api.__all__."""
    import types
    import typing

    def classes(t):
        if t is typing.Any:
            raise AssertionError("returns Any")
        args = typing.get_args(t)
        if isinstance(t, types.UnionType) or typing.get_origin(t) in (typing.Union, list, tuple, dict):
            return [c for a in args for c in classes(a)]
        return [t] if isinstance(t, type) else []

    names = []
    for name, fn in _public_functions():
        hints = typing.get_type_hints(fn)
        assert "return" in hints, name
        for c in classes(hints["return"]):
            if c.__module__.startswith(("camtool.api", "camtool.kinds")):
                names.append((name, c.__name__))
                assert c.__name__ in api.__all__ and getattr(api, c.__name__) is c, (name, c)
    assert ("profile", "ProfileResult") in names and ("gcode", "GcodeResult") in names
    assert ("batch", "BatchResult") in names


def test_base_dir_is_keyword_only_everywhere():
    import inspect

    taking = [name for name, fn in _public_functions() if "base_dir" in inspect.signature(fn).parameters]
    assert {"size", "life", "profile", "gcode", "servo", "analyze", "open_spec"} - {"open_spec"} <= set(taking)
    for name in taking:
        kind = inspect.signature(getattr(api, name)).parameters["base_dir"].kind
        assert kind is inspect.Parameter.KEYWORD_ONLY or name == "open_spec", name


def test_the_package_says_it_is_typed():
    from importlib.resources import files

    assert (files("camtool") / "py.typed").is_file()


def test_batch_and_sweep_through_the_api(tmp_path):
    """api.batch runs the specs found under a folder as `camtool batch` does; api.sweep takes the
    command's KEY=... texts."""
    folder = tmp_path / "specs"
    folder.mkdir()
    for name in ("book-5.12-ex1.yaml", "book-5.12-ex2.yaml"):
        (folder / name).write_text((SPECS / name).read_text())
    b = api.batch([folder], tmp_path / "out", workers=1)
    assert isinstance(b, api.BatchResult) and b.exit_code == 0
    assert [(r.folder, r.job, r.status) for r in b.records] == [("book-5.12-ex1", "size", "passed"),
                                                                 ("book-5.12-ex2", "size", "passed")]
    assert (tmp_path / "out" / "book-5.12-ex1" / "size.json").is_file()
    s = api.sweep(folder / "book-5.12-ex1.yaml", ["load.friction.mu=0.02,0.04"], where=["power_W<=1e9"],
                  objective="power_W", workers=1)
    assert isinstance(s, api.SweepResult) and [p.feasible for p in s.points] == [True, True]
    low, high = (p.objective for p in s.points)
    assert low is not None and high is not None and low < high  # more friction, more power
