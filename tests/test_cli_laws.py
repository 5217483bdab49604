"""`camtool laws`: JSON contents, the plot, and atomic output."""

import json

import pytest

from conftest import printed, needs_matplotlib

KEYS = {"name", "params", "Cv", "Am_pos", "Am_neg", "AVmax", "Jm_pos", "Jm_neg"}


def test_laws_json_lists_table_3_1(runner, cli):
    r = runner.invoke(cli, ["laws", "--json"])
    assert r.exit_code == 0
    doc = json.loads(r.stdout)
    assert isinstance(doc, dict) and set(doc) == {"laws"}  # one JSON object, as --help says
    rows = {row["name"]: row for row in doc["laws"]}
    assert KEYS <= set(next(iter(rows.values())))
    ms = rows["modified_sine"]
    assert printed(ms["Cv"], "1.76") and printed(ms["Am_pos"], "5.53") and printed(ms["AVmax"], "5.46")
    assert printed(ms["Jm_pos"], "69.5") and printed(ms["Jm_neg"], "-23.2")
    table_3_1 = {
        "constant_velocity", "constant_acceleration", "simple_harmonic", "cycloid", "composite_sine",
        "modified_trapezoid", "modified_sine", "modified_constant_velocity", "asymmetric_modified_trapezoid",
        "trapecloid",
    }
    assert table_3_1 <= set(rows)
    cv = rows["constant_velocity"]
    assert cv["Am_pos"] is None and "Am_pos" in cv["unbounded"]


def test_laws_single_with_param(runner, cli):
    r = runner.invoke(cli, ["laws", "msc", "-p", "F=0.5", "--json"])
    assert r.exit_code == 0
    (row,) = json.loads(r.stdout)["laws"]
    assert row["params"] == {"F": 0.5} and printed(row["Cv"], "1.28")


@pytest.mark.parametrize(
    "args,fragment",
    [
        (["laws", "nolaw"], "unknown motion law 'nolaw'"),
        (["laws", "msc", "-p", "F"], "write NAME=VALUE"),
        (["laws", "msc", "-p", "F=2"], "F must be in [0, 1)"),
        (["laws", "--plot", "x.png"], "--plot needs a LAW"),
    ],
)
def test_laws_bad_input(runner, cli, args, fragment):
    r = runner.invoke(cli, args)
    assert r.exit_code == 2
    assert fragment in r.output


@needs_matplotlib
@pytest.mark.slow
def test_plot_written_and_not_overwritten(runner, cli, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "ms.png"
    r = runner.invoke(cli, ["laws", "modified_sine", "--plot", str(out)])
    assert r.exit_code == 0, r.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    before = out.stat().st_mtime_ns
    r = runner.invoke(cli, ["laws", "modified_sine", "--plot", str(out)])
    assert r.exit_code == 2 and "--force" in r.output
    assert out.stat().st_mtime_ns == before
    r = runner.invoke(cli, ["laws", "modified_sine", "--plot", str(out), "--force"])
    assert r.exit_code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ms.png"]


def test_plot_without_matplotlib(runner, cli, tmp_path, no_matplotlib):
    out = tmp_path / "x.png"
    r = runner.invoke(cli, ["laws", "cycloid", "--plot", str(out)])
    assert r.exit_code == 2
    assert "pip install 'camtool[plot]'" in r.output
    assert not out.exists() and list(tmp_path.iterdir()) == []


@needs_matplotlib
@pytest.mark.parametrize("suffix,magic", [(".jpg", b"\xff\xd8\xff"), (".jpeg", b"\xff\xd8\xff"), (".svg", b"<?xml"),
                                          (".pdf", b"%PDF")])
def test_plot_format_follows_the_suffix(runner, cli, tmp_path, suffix, magic):
    pytest.importorskip("matplotlib")
    out = tmp_path / f"ms{suffix}"
    r = runner.invoke(cli, ["laws", "modified_sine", "--plot", str(out)])
    assert r.exit_code == 0, r.output
    assert out.read_bytes()[: len(magic)] == magic


def test_plot_unknown_suffix_refused(runner, cli, tmp_path):
    out = tmp_path / "ms.bmp"
    r = runner.invoke(cli, ["laws", "modified_sine", "--plot", str(out)])
    assert r.exit_code == 2 and "write a figure as .png, .jpg, .jpeg, .svg, .pdf" in r.output
    assert list(tmp_path.iterdir()) == []


@needs_matplotlib
def test_plot_title_keeps_the_sign_of_infinity(tmp_path, monkeypatch):
    """The constant-velocity law's Am- and Jm- are -inf: the title shows −∞, not ∞."""
    pytest.importorskip("matplotlib")
    from camtool.motion import get_law
    from camtool.motion.characteristics import characteristics
    from camtool.plots import motion

    titles = []
    real = motion.pyplot

    def spy():
        plt = real()
        orig = plt.Figure.suptitle
        monkeypatch.setattr(plt.Figure, "suptitle", lambda self, t, **kw: (titles.append(t), orig(self, t, **kw))[1])
        return plt

    monkeypatch.setattr(motion, "pyplot", spy)
    law = get_law("constant_velocity")
    motion.plot_law(law, characteristics(law), "png")
    (title,) = titles
    assert "Am +∞/−∞" in title and "Jm +∞/−∞" in title
