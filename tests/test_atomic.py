"""Output files: checked first, written together, never a device or a link replaced, nothing left
behind (issue 12 section 1)."""

import multiprocessing
import os
import stat
import sys

import pytest

from camtool.atomic import TEMP_PREFIX, Outputs, remove_stale_temps, write_text
from camtool.errors import BadInput
from conftest import SPECS


def test_write_and_refuse_overwrite(tmp_path):
    out = tmp_path / "a.txt"
    write_text(out, "one")
    with pytest.raises(BadInput, match="--force"):
        write_text(out, "two")
    assert out.read_text() == "one"
    write_text(out, "two", force=True)
    assert out.read_text() == "two"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


def test_missing_folder(tmp_path):
    with pytest.raises(BadInput, match="does not exist"):
        write_text(tmp_path / "nope" / "c.txt", "x")


def test_permissions_follow_umask(tmp_path):
    out = write_text(tmp_path / "d.txt", "x")
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask


def test_symlink_is_written_through(tmp_path):
    target = tmp_path / "real.txt"
    target.write_text("old")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    with pytest.raises(BadInput, match="--force"):
        write_text(link, "new")
    write_text(link, "new", force=True)
    assert link.is_symlink() and target.read_text() == "new"


def test_dangling_symlink_needs_force(tmp_path):
    link = tmp_path / "link.txt"
    link.symlink_to(tmp_path / "missing.txt")
    with pytest.raises(BadInput, match="--force"):
        write_text(link, "x")
    write_text(link, "x", force=True)
    assert link.is_symlink() and (tmp_path / "missing.txt").read_text() == "x"


@pytest.mark.parametrize("kind", ["fifo", "folder", "device"])
def test_non_regular_files_are_refused(tmp_path, kind):
    if kind == "fifo":
        path = tmp_path / "pipe"
        os.mkfifo(path)
    elif kind == "folder":
        path = tmp_path / "dir"
        path.mkdir()
    else:
        path = "/dev/null"
    with pytest.raises(BadInput, match="not a regular file|is a folder"):
        write_text(path, "x", force=True)
    if kind == "device":
        assert stat.S_ISCHR(os.stat("/dev/null").st_mode)  # still the device
    else:
        assert not stat.S_ISREG(os.lstat(path).st_mode)


def test_stdout_names(tmp_path, capsysbinary):
    out = Outputs(False, **{"-o": "-"})
    assert out.uses_stdout
    out.write({"-o": "G00 X0\n"})
    assert capsysbinary.readouterr().out == b"G00 X0\n"
    assert Outputs(False, **{"-o": "/dev/stdout"}).uses_stdout


def test_two_options_one_file(tmp_path):
    a = tmp_path / "a.txt"
    (tmp_path / "l.txt").symlink_to(a)
    with pytest.raises(BadInput, match="already writes to"):
        Outputs(False, **{"--dxf": str(a), "--csv": str(tmp_path / "." / "a.txt")})
    with pytest.raises(BadInput, match="already writes to"):
        Outputs(True, **{"--dxf": str(a), "--csv": str(tmp_path / "l.txt")})
    with pytest.raises(BadInput, match="already writes to standard output"):
        Outputs(False, **{"-o": "-", "--table": "/dev/stdout"})


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write into any folder")
def test_unwritable_folder(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        with pytest.raises(BadInput, match="not writable"):
            write_text(ro / "x.txt", "x")
    finally:
        ro.chmod(0o700)


def test_a_failed_move_undoes_the_others(tmp_path, monkeypatch):
    """Two outputs, the second move fails: the first target is removed (created) or restored
    (replaced), and no temporary file is left."""
    old = tmp_path / "old.txt"
    old.write_text("before")
    new = tmp_path / "new.txt"
    out = Outputs(True, **{"--a": str(new), "--b": str(old)})
    real_replace = os.replace

    def failing_replace(src, dst):
        if str(dst) == str(old):
            raise OSError(28, "No space left on device")
        return real_replace(src, dst)

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(OSError):
        out.write({"--a": "A", "--b": "B"})
    monkeypatch.setattr(os, "replace", real_replace)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.txt"] and old.read_text() == "before"


def test_an_interrupt_while_writing_leaves_nothing(tmp_path, monkeypatch):
    from camtool.cli.main import Terminated

    target = tmp_path / "x.dxf"
    out = Outputs(False, **{"--dxf": str(target)})
    monkeypatch.setattr(os, "link", lambda *a: (_ for _ in ()).throw(Terminated()))
    with pytest.raises(Terminated):
        out.write({"--dxf": b"data"})
    assert list(tmp_path.iterdir()) == []


def test_stale_temporary_files_of_dead_runs_are_removed(tmp_path):
    dead = multiprocessing.Process(target=int)
    dead.start()
    dead.join()
    stale = tmp_path / f"{TEMP_PREFIX}{dead.pid}.abcd1234.x.dxf"
    live = tmp_path / f"{TEMP_PREFIX}{os.getppid()}.abcd1234.x.dxf"
    other = tmp_path / ".notours"
    for p in (stale, live, other):
        p.write_text("x")
    remove_stale_temps(tmp_path)
    assert not stale.exists() and live.exists() and other.exists()
    write_text(tmp_path / "y.txt", "y")  # every write does it first
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([live.name, other.name, "y.txt"])


def _race(path, barrier, results):
    barrier.wait()
    try:
        commit_one(path)
        results.put("ok")
    except BadInput:
        results.put("exists")


def commit_one(path):
    out = Outputs(False, **{"-o": path})
    out.write({"-o": f"{os.getpid()}\n"})


def test_concurrent_runs_do_not_overwrite(tmp_path):
    """Eight runs write one new file at once without --force: one wins, seven are told it exists."""
    path = str(tmp_path / "g.nc")
    ctx = multiprocessing.get_context("fork")
    barrier, results = ctx.Barrier(8), ctx.Queue()
    procs = [ctx.Process(target=_race, args=(path, barrier, results)) for _ in range(8)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(30)
    got = sorted(results.get(timeout=5) for _ in procs)
    assert got == ["exists"] * 7 + ["ok"]
    assert [p.name for p in tmp_path.iterdir()] == ["g.nc"]


# the commands -------------------------------------------------------------------------------

PARALLEL = SPECS / "parallel-4stop.yaml"


@pytest.mark.parametrize("args", [["--dxf", "a.out", "--csv", "a.out"], ["--dxf", "a.dxf", "--csv", "nofolder/a.csv"],
                                  ["--dxf", "a.dxf", "--plot", "a.bmp"]])
def test_profile_checks_every_output_before_work(runner, cli, tmp_path, monkeypatch, args):
    monkeypatch.chdir(tmp_path)
    r = runner.invoke(cli, ["profile", str(PARALLEL), *args])
    assert r.exit_code == 2, r.output
    assert list(tmp_path.iterdir()) == []


def test_profile_without_matplotlib_writes_nothing(runner, cli, tmp_path, monkeypatch, no_matplotlib):
    monkeypatch.chdir(tmp_path)
    r = runner.invoke(cli, ["profile", str(PARALLEL), "--dxf", "a.dxf", "--csv", "a.csv", "--plot", "a.png"])
    assert r.exit_code == 2 and "pip install 'camtool[plot]'" in r.output
    assert list(tmp_path.iterdir()) == []


def test_gcode_output_and_table_on_one_file(runner, cli, tmp_path):
    spec = SPECS / "book-11.1-barrel-cam.yaml"
    r = runner.invoke(cli, ["gcode", str(spec), "-o", str(tmp_path / "g.bk"), "--table", str(tmp_path / "g.bk")])
    assert r.exit_code == 2 and "already writes to" in r.output
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_gcode_to_stdout_with_dash(runner, cli, tmp_path):
    r = runner.invoke(cli, ["gcode", str(SPECS / "book-11.2-example1.yaml"), "-o", "-"])
    assert r.exit_code == 0 and r.stdout.startswith("%\nO1001")


def test_ctrl_c_exits_130_and_sigterm_143(runner, cli, monkeypatch):
    from camtool.cli import main as cli_main
    from camtool.sizing import selection

    def interrupted(*a, **kw):
        raise KeyboardInterrupt

    monkeypatch.setattr(selection, "size_indexer", interrupted)
    r = runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex1.yaml")])
    assert r.exit_code == 130 and "interrupted" in r.output

    def terminated(*a, **kw):
        raise cli_main.Terminated()

    monkeypatch.setattr(selection, "size_indexer", terminated)
    r = runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex1.yaml")])
    assert r.exit_code == 143 and "terminated" in r.output


@pytest.mark.slow
def test_sigterm_to_a_running_command_leaves_no_temporary_file(tmp_path):
    """A real SIGTERM to a real run, while it computes: no output and no temporary file."""
    import signal
    import subprocess
    import time

    p = subprocess.Popen([sys.executable, "-m", "camtool", "profile", str(PARALLEL), "--dxf", str(tmp_path / "c.dxf"),
                          "--csv", str(tmp_path / "c.csv")], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(1.5)
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=60)
    assert p.returncode in (143, 0, -signal.SIGTERM), err
    names = [q.name for q in tmp_path.iterdir()]
    assert not any(n.startswith(TEMP_PREFIX) for n in names)
    assert names in ([], ["c.csv", "c.dxf"], ["c.dxf", "c.csv"])  # all or nothing


@pytest.mark.slow
@pytest.mark.parametrize("stderr_too", [False, True])
def test_a_reader_that_goes_away_is_not_an_error(stderr_too):
    """`camtool ... | head -1`: the reader closes the pipe early. camtool stops quietly with 141
    (as shells report SIGPIPE), not 1 for a bug and not a Python complaint on the way out."""
    import subprocess

    err = subprocess.STDOUT if stderr_too else subprocess.PIPE
    p = subprocess.Popen([sys.executable, "-m", "camtool", "profile", str(PARALLEL), "--csv", "-"],
                         stdout=subprocess.PIPE, stderr=err)
    p.stdout.close()  # before camtool has written anything, so nothing fits in the pipe's buffer
    rc = p.wait(timeout=120)
    assert rc == 141
    if not stderr_too:
        assert p.stderr.read() == b""
