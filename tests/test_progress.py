"""Progress on stderr for long work: only on a terminal, never with --json or in CI."""

import time

from camtool import progress


def test_progress_wanted_only_on_a_terminal(monkeypatch):
    import os

    monkeypatch.delenv("CI", raising=False)
    monkeypatch.setattr(os, "isatty", lambda fd: fd == 2)
    assert progress.wanted(as_json=False)
    assert not progress.wanted(as_json=True)
    monkeypatch.setenv("CI", "true")
    assert not progress.wanted(as_json=False)
    monkeypatch.delenv("CI")
    monkeypatch.setattr(os, "isatty", lambda fd: False)
    assert not progress.wanted(as_json=False)


def test_bar_appears_after_a_second_and_is_silent_when_off(monkeypatch, capsys):
    clock = [0.0]
    monkeypatch.setattr(time, "monotonic", lambda: clock[0])
    progress.enable(True)
    try:
        with progress.task("fitting", total=3) as t:
            t.advance()  # quick work: no bar yet
            assert t.bar is None
            clock[0] = 1.5
            t.advance(description="fitting the outer wall")
            assert t.bar is not None
        progress.enable(False)
        with progress.task("fitting", total=3) as t:
            clock[0] = 10.0
            t.advance()
            assert t.bar is None
    finally:
        progress.enable(False)


def test_json_runs_show_no_progress(runner, cli, monkeypatch):
    """A --json run leaves progress off even where stderr is a terminal."""
    import os

    from conftest import SPECS

    monkeypatch.delenv("CI", raising=False)
    monkeypatch.setattr(os, "isatty", lambda fd: fd == 2)
    seen = []
    monkeypatch.setattr(progress, "enable", lambda on: seen.append(on))
    runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex1.yaml"), "--json"])
    runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex1.yaml")])
    assert seen == [False, True]
