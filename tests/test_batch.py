"""`camtool batch` (camtool/api/batch.py, camtool/cli/batch.py): specs in worker processes, fixed
output names, the summary and a JUnit report that the JUnit schema accepts."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from conftest import ROOT, SPECS

SCHEMA = Path(__file__).parent / "data" / "junit.xsd"


def _slow_spec(folder: Path) -> Path:
    """A spec whose job runs for many seconds: plate 1's tool-centre path fitted at 0.0005 mm."""
    text = (SPECS / "parallel-4stop-plate1.yaml").read_text()
    text = text.replace("tolerance_mm: 0.01", "tolerance_mm: 0.0005").replace("compensation: g41 ", "compensation: none ")
    path = folder / "slow.yaml"
    path.write_text(text)
    return path


def _mixed_folder(tmp_path: Path, broken: bool = True) -> Path:
    """Specs of every outcome: sizes and a life that pass, a plate program, an infeasible cam
    (undercut: exit 3), a spec that cannot be read (exit 2), a slow one, and two specs of one
    name in different folders."""
    src = tmp_path / "specs"
    (src / "a").mkdir(parents=True)
    (src / "b").mkdir()
    shutil.copy(SPECS / "book-5.12-ex1.yaml", src / "a" / "same.yaml")
    shutil.copy(SPECS / "book-5.12-ex2.yaml", src / "b" / "same.yaml")
    shutil.copy(SPECS / "rotary-table-life.yaml", src / "life.yaml")
    shutil.copy(SPECS / "book-11.2-example1.yaml", src / "plate.yaml")
    (src / "infeasible.yaml").write_text(
        (SPECS / "parallel-4stop.yaml").read_text().replace("index_angle_deg: 180 ", "index_angle_deg: 100 "))
    if broken:
        (src / "broken.yaml").write_text("name: [unclosed\ncam: {kind: parallel\n")
    _slow_spec(src)
    return src


def _junit(path: Path):
    import xmlschema

    xmlschema.XMLSchema(str(SCHEMA)).validate(str(path))
    root = ET.parse(path).getroot()
    return {(c.get("classname"), c.get("name")): c for c in root.iter("testcase")}, root


def _hanging(monkeypatch, stem):
    """Make the worker of the spec `stem` hang (it is forked, so it runs the patched function)."""
    batch = __import__("importlib").import_module("camtool.api.batch")  # the module: api.batch is the function

    if "fork" not in __import__("multiprocessing").get_all_start_methods():
        pytest.skip("the test replaces the worker's job in a forked process")
    real = batch.iter_spec

    def iter_spec(path, *args):
        if Path(path).stem == stem:
            time.sleep(600)
        yield from real(path, *args)

    monkeypatch.setattr(batch, "iter_spec", iter_spec)


@pytest.mark.slow
def test_batch_of_every_outcome(runner, cli, tmp_path, monkeypatch):
    """Each spec's jobs in its own folder under fixed names, only for jobs that pass; failures and
    errors kept apart in the summary and the JUnit report; the timeout stops a spec that hangs; a
    spec that cannot be read makes the exit 2, and without it the exit is 3."""
    src = _mixed_folder(tmp_path)
    _hanging(monkeypatch, "slow")
    out, summary, junit = tmp_path / "out", tmp_path / "s.json", tmp_path / "r.xml"
    r = runner.invoke(cli, ["batch", str(src), "--out", str(out), "--jobs", "2", "--timeout", "20",
                            "--json", str(summary), "--junit", str(junit)])
    assert r.exit_code == 2, r.output
    doc = json.loads(summary.read_text())
    by = {(x["folder"], x["job"]): x for x in doc["records"]}
    assert set(by) == {("a__same", "size"), ("b__same", "size"), ("life", "size"), ("life", "life"),
                       ("plate", "gcode"), ("infeasible", "profile"), ("broken", "spec"), ("slow", "spec")}
    assert sorted(p.name for p in (out / "a__same").iterdir()) == ["size.json"]
    assert sorted(p.name for p in (out / "life").iterdir()) == ["life.json", "size.json"]
    assert sorted(p.name for p in (out / "plate").iterdir()) == ["gcode.json", "program.ngc"]
    assert (out / "plate" / "program.ngc").read_text().startswith("%")
    written, figures = json.loads((out / "a__same" / "size.json").read_text()), by[("a__same", "size")]["figures"]
    assert all(figures[k] == v for k, v in written.items() if not isinstance(v, (dict, list)))
    assert figures["torque_Nm.design"] == written["torque_Nm"]["design"] and "inertia_parts" not in figures
    # the two specs named alike are the two examples, each in its own folder
    assert by[("a__same", "size")]["spec"].endswith(os.path.join("a", "same.yaml"))
    assert by[("a__same", "size")]["figures"] != by[("b__same", "size")]["figures"]
    inf = by[("infeasible", "profile")]
    assert inf["status"] == "failed" and inf["exit_code"] == 3 and any("undercut" in f for f in inf["failures"])
    assert not (out / "infeasible").exists()
    assert by[("broken", "spec")]["status"] == "error" and by[("broken", "spec")]["exit_code"] == 2
    assert "broken.yaml" in by[("broken", "spec")]["message"]
    slow = by[("slow", "spec")]
    assert slow["status"] == "error" and "timed out after 20 s" in slow["message"]
    assert not any(p.name.startswith(".camtool-") for p in out.rglob("*"))
    assert (doc["passed"], doc["failed"], doc["errors"], doc["exit_code"]) == (5, 1, 2, 2)

    cases, root = _junit(junit)
    assert root.get("tests") == "8" and root.get("failures") == "1" and root.get("errors") == "2"
    assert cases[("infeasible", "profile")].find("failure") is not None
    assert "undercut" in cases[("infeasible", "profile")].find("failure").get("message")
    assert cases[("slow", "spec")].find("error").get("message").endswith("(--timeout)")
    assert cases[("broken", "spec")].find("error").get("type") == "exit 2"
    assert cases[("plate", "gcode")].find("failure") is None and cases[("plate", "gcode")].find("error") is None

    # the same specs without the unreadable one: exit 3; the outputs exist, so --force is needed
    (src / "broken.yaml").unlink()
    (src / "slow.yaml").unlink()
    r = runner.invoke(cli, ["batch", str(src), "--out", str(out), "--json", str(summary)])
    assert r.exit_code == 2 and "file exists" in r.output
    r = runner.invoke(cli, ["batch", str(src), "--out", str(out), "--json", str(summary), "--force"])
    assert r.exit_code == 3, r.output
    assert json.loads(summary.read_text())["exit_code"] == 3


def test_batch_passes_and_names_its_outputs(runner, cli, tmp_path):
    """Every job passing: exit 0, the table on stdout names each spec's files."""
    src = tmp_path / "specs"
    src.mkdir()
    shutil.copy(SPECS / "book-5.12-ex3.yaml", src / "ex3.yaml")
    shutil.copy(SPECS / "rotary-table-life.yaml", src / "life.yaml")
    r = runner.invoke(cli, ["batch", str(src), "--out", str(tmp_path / "out"), "--jobs", "1"])
    assert r.exit_code == 0, r.output
    assert "size.json" in r.output and "life.json" in r.output
    assert (tmp_path / "out" / "ex3" / "size.json").is_file()


def test_run_list_chooses_the_jobs_and_names_its_sections(runner, cli, tmp_path):
    """A spec's `run:` list is what batch runs; a job whose sections are missing is bad input."""
    from camtool.spec.load import load_spec

    spec = tmp_path / "life-only.yaml"
    spec.write_text((SPECS / "rotary-table-life.yaml").read_text() + "run: [life]\n")
    assert load_spec(spec).jobs() == ["life"]
    r = runner.invoke(cli, ["batch", str(spec), "--out", str(tmp_path / "out")])
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in (tmp_path / "out" / "life-only").iterdir()) == ["life.json"]
    bad = tmp_path / "bad.yaml"
    bad.write_text((SPECS / "book-5.12-ex1.yaml").read_text() + "run: [size, gcode]\n")
    r = runner.invoke(cli, ["check", str(bad)])
    assert r.exit_code == 2 and "run: gcode needs the section machining" in r.output


def test_a_worker_that_dies_is_that_specs_error(tmp_path, monkeypatch):
    """A worker process that dies without a word (here it exits at once) is its spec's error;
    the other specs run on."""
    batch = __import__("importlib").import_module("camtool.api.batch")  # the module: api.batch is the function

    if "fork" not in __import__("multiprocessing").get_all_start_methods():
        pytest.skip("the test replaces the worker's job in a forked process")
    for name in ("ex1", "ex2"):
        shutil.copy(SPECS / f"book-5.12-{name}.yaml", tmp_path / f"{name}.yaml")
    real = batch.iter_spec

    def dies_on_ex2(path, *args):
        if Path(path).stem == "ex2":
            os._exit(9)
        yield from real(path, *args)

    monkeypatch.setattr(batch, "iter_spec", dies_on_ex2)
    result = batch.run_batch(batch.find_specs([tmp_path]), tmp_path / "out", workers=2)
    by = {r.folder: r for r in result.records}
    assert by["ex1"].status == "passed" and by["ex2"].status == "error"
    assert "the worker died (exit 9)" in by["ex2"].message
    assert result.exit_code == 3


def test_folder_names_are_distinct():
    from camtool.api.batch import folder_names

    specs = [Path("/s/a/x.yaml"), Path("/s/b/x.yaml"), Path("/s/y.yaml"), Path("/s/a__x.yaml")]
    names = folder_names(specs)
    assert names[:3] == ["a__x", "b__x", "y"] and len(set(names)) == 4


def test_bad_paths_are_bad_input(runner, cli, tmp_path):
    r = runner.invoke(cli, ["batch", str(tmp_path / "nowhere")])
    assert r.exit_code == 2 and "no such file or folder" in r.output
    r = runner.invoke(cli, ["batch", str(tmp_path)])
    assert r.exit_code == 2 and "no *.yaml spec files found" in r.output
    shutil.copy(SPECS / "book-5.12-ex1.yaml", tmp_path / "a.yaml")
    r = runner.invoke(cli, ["batch", str(tmp_path), "--json", "-"])
    assert r.exit_code == 2 and "need files" in r.output
    assert not (tmp_path / "camtool-out").exists()


@pytest.mark.slow
def test_ctrl_c_stops_the_workers_and_writes_what_finished(tmp_path):
    """SIGINT to a batch while the slow spec's program is being fitted: exit 130, the workers
    gone, and the reports hold the jobs that ended (the fast spec's size, the slow spec's
    profile), not the program."""
    src = tmp_path / "specs"
    src.mkdir()
    shutil.copy(SPECS / "book-5.12-ex1.yaml", src / "fast.yaml")
    _slow_spec(src)
    out, summary, junit = tmp_path / "out", tmp_path / "s.json", tmp_path / "r.xml"
    p = subprocess.Popen([sys.executable, "-m", "camtool", "batch", str(src), "--out", str(out), "--jobs", "2",
                          "--json", str(summary), "--junit", str(junit)], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not (out / "slow" / "profile.json").exists() and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(0.3)  # into the program's fit, which takes about a second on a fast machine (1.1 s here)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "interrupted" in err
    doc = json.loads(summary.read_text())
    assert doc["interrupted"]
    assert [(r["folder"], r["job"], r["status"]) for r in doc["records"]] == [("fast", "size", "passed"),
                                                                               ("slow", "profile", "passed")]
    cases, _ = _junit(junit)
    assert list(cases) == [("fast", "size"), ("slow", "profile")]
    assert sorted(p.name for p in (out / "slow").iterdir()) == ["profile.dxf", "profile.json"]


@pytest.mark.slow
def test_a_job_s_files_are_made_only_when_it_passes(tmp_path, monkeypatch):
    """A failed design's drawing is never made (a drawing that cannot be made for it would crash
    the record, issue 'products'); a passed design whose file cannot be made keeps its verdict's
    figures and says so, exit 1, and writes nothing."""
    from camtool.api.batch import run_job
    from camtool.api.source import open_spec
    from camtool.kinds.parallel import ParallelProfileResult

    def broken(self):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(ParallelProfileResult, "batch_files", broken)
    infeasible = tmp_path / "infeasible.yaml"
    infeasible.write_text((SPECS / "parallel-4stop.yaml").read_text().replace("index_angle_deg: 180 ", "index_angle_deg: 60 "))
    bad = run_job("profile", open_spec(infeasible), tmp_path / "out", "infeasible")
    assert bad.status == "failed" and bad.exit_code == 3 and bad.failures, bad
    good = run_job("profile", open_spec(SPECS / "parallel-4stop.yaml"), tmp_path / "out", "good")
    assert good.status == "error" and good.exit_code == 1 and "files cannot be made" in good.message
    assert good.figures and not (tmp_path / "out" / "good").exists()
