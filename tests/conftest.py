import functools
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "specs"


def _importable(name: str) -> bool:
    import importlib.util

    try:
        return importlib.util.find_spec(name) is not None
    except ImportError:
        return False


#: A test that draws (--plot, --pdf, the DXF's rendering) needs the plot extra; without it the
#: test is skipped, visibly, and the command's refusal is tested by `no_matplotlib` below.
needs_matplotlib = pytest.mark.skipif(not _importable("matplotlib"),
                                      reason="matplotlib not installed (the plot extra: pip install -e '.[plot]')")


def printed(value: float, text: str) -> bool:
    """True when `value` agrees with the book's printed number `text` to its printed digits."""
    digits = len(text.split(".")[1]) if "." in text else 0
    return abs(value - float(text)) <= 0.5 * 10.0**-digits + 1e-12


def ran_rs274(rs: dict) -> dict:
    """rs274's part of a report, for a program rs274 must read. Without rs274 installed the test
    is skipped, visibly, at this point (its other checks have passed by then)."""
    import shutil

    if shutil.which("rs274") is None:
        pytest.skip("rs274 (linuxcnc-uspace) not installed")
    assert "skipped" not in rs, rs
    return rs


def librecad_renders(dxf: Path) -> None:
    """LibreCAD (Debian librecad) opens the drawing and prints it to a PDF headless, as a user's
    CAD would; without LibreCAD installed the test is skipped, visibly, at this point."""
    import shutil
    import subprocess

    exe = shutil.which("librecad")
    if exe is None:
        pytest.skip("LibreCAD (Debian librecad) not installed")
    pdf = dxf.with_suffix(".pdf")
    r = subprocess.run([exe, "dxf2pdf", "-a", dxf.name], cwd=dxf.parent, capture_output=True, text=True, timeout=120,
                       env={**__import__("os").environ, "QT_QPA_PLATFORM": "offscreen"})
    assert r.returncode == 0 and pdf.is_file() and pdf.read_bytes()[:5] == b"%PDF-", r.stdout + r.stderr
    assert pdf.stat().st_size > 2000  # a page with the drawing on it, not an empty one


def _freecad(path: Path, body: str) -> dict:
    """Run a FreeCAD script (Debian freecad, freecadcmd) whose `body` prints FCRESULT + JSON of
    the file at `path`; skipped, visibly, here when FreeCAD is not installed."""
    import json
    import shutil
    import subprocess

    exe = shutil.which("freecadcmd")
    if exe is None:
        pytest.skip("FreeCAD (Debian freecad) not installed")
    script = path.with_suffix(".fcmacro.py")
    script.write_text(f"import json\npath = {str(path)!r}\n{body}")
    r = subprocess.run([exe, str(script)], capture_output=True, text=True, timeout=300)
    found = [part for part in r.stdout.replace("\t", "\n").splitlines() if part.startswith("FCRESULT")]
    assert found, r.stdout[-2000:] + r.stderr[-2000:]
    return json.loads(found[-1][len("FCRESULT"):])


def freecad_reads_mesh(stl: Path) -> dict:
    """FreeCAD reads the STL as a mesh: its facets, whether it is a closed solid, has
    non-manifold edges or self-intersections, and its volume [mm^3]."""
    return _freecad(stl, "import Mesh\nm = Mesh.Mesh(path)\n"
                    "print('FCRESULT' + json.dumps({'facets': m.CountFacets, 'solid': m.isSolid(), "
                    "'non_manifold': m.hasNonManifolds(), 'self_intersections': len(m.getSelfIntersections()), "
                    "'volume_mm3': m.Volume}))\n")


def freecad_reads_step(step: Path) -> dict:
    """FreeCAD reads the STEP file as a shape: its solids, whether the shape is valid (FreeCAD's
    check of the B-rep), its volume [mm^3] and its vertices [mm]."""
    return _freecad(step, "import Part\ns = Part.read(path)\n"
                    "print('FCRESULT' + json.dumps({'solids': len(s.Solids), 'valid': s.isValid(), "
                    "'volume_mm3': s.Volume, 'vertices_mm': [[p.x, p.y, p.z] for p in (v.Point for v in s.Vertexes)]}))\n")


@functools.cache
def _job(job: str, spec: str, is_path: bool, options: tuple):
    from camtool import api

    if is_path:
        return getattr(api, job)(spec, **dict(options))
    import yaml

    return getattr(api, job)(yaml.safe_load(spec), base_dir=SPECS, **dict(options))


def run_job(job: str, spec, **options):
    """The library's result of `job` ("size", "gcode"...) on a spec file's path or on YAML text
    (its relative names resolved in specs/), computed once per session: results are frozen and
    their documents copies, so the tests that read one job share it."""
    if isinstance(spec, Path):
        return _job(job, str(spec), True, tuple(sorted(options.items())))
    return _job(job, spec, False, tuple(sorted(options.items())))


@pytest.fixture
def runner():
    """A CliRunner that holds `camtool check` to its promise: whenever a command refuses a spec as
    bad input (exit 2, with the spec named in the message), `check` must refuse it too. A section
    one command needs and the spec does not have is no fault of the spec ("missing section")."""
    from click.testing import CliRunner

    class CheckingRunner(CliRunner):
        def invoke(self, cli, args=None, **kw):
            result = super().invoke(cli, args, **kw)
            args = [str(a) for a in (args or [])]
            if result.exit_code == 2 and args and args[0] != "check":
                for spec in (a for a in args[1:] if a.endswith((".yaml", ".yml")) and Path(a).is_file()):
                    if spec in result.output and "missing section" not in result.output:
                        checked = super().invoke(cli, ["check", spec])
                        assert checked.exit_code == 2, (
                            f"`camtool {args[0]}` refused {spec} as bad input but `camtool check` passed it:\n"
                            f"{result.output}"
                        )
            return result

    return CheckingRunner()


@pytest.fixture
def cli():
    from camtool.cli.main import cli as group

    return group


@pytest.fixture(autouse=True)
def _no_debug(monkeypatch):
    monkeypatch.delenv("CAMTOOL_DEBUG", raising=False)


@pytest.fixture
def no_matplotlib(monkeypatch):
    """Imports of matplotlib fail, as on a machine without the plot extra."""
    import builtins

    real_import = builtins.__import__

    def no_mpl(name, *a, **kw):
        if name.startswith("matplotlib"):
            raise ImportError("no matplotlib")
        return real_import(name, *a, **kw)

    monkeypatch.setattr(builtins, "__import__", no_mpl)
