"""Options and output helpers shared by every command.

Commands import only click at module level; numpy, scipy, ezdxf and matplotlib are imported
inside the command body, so that `camtool --help` and `--version` stay fast.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import click

if TYPE_CHECKING:
    from rich.console import Console

    from ..api.results import GcodeResult, JobResult
    from ..atomic import Outputs

json_option = click.option(
    "--json", "as_json", is_flag=True, help="Print one JSON object on stdout (units in the key names)."
)
force_option = click.option("--force", is_flag=True, help="Overwrite existing output files.")
spec_argument = click.argument("spec", type=click.Path(dir_okay=False, path_type=str))


def finish(result: JobResult, report: Callable[[Any, Console], None], as_json: bool, err: bool = False) -> None:
    """The end of a command over one job's result: its JSON document or `report(result, console)`
    for people (on stderr when an output took stdout), then exit 3 naming each failure."""
    from ..errors import EXIT_CHECK_FAILED

    if as_json:
        emit_json(result.to_dict())
    else:
        report(result, console(stderr=err))
    if result.failures:
        if not as_json:
            for f in result.failures:
                click.echo(f"camtool: {f}", err=True)
        raise click.exceptions.Exit(EXIT_CHECK_FAILED)


def plot_target(plot_path: str | None, force: bool, as_json: bool) -> tuple[Outputs, str | None]:
    """The --plot output, checked before any work, and the figure's format (None without
    --plot); a figure on standard output beside --json is refused."""
    from ..atomic import Outputs
    from ..errors import BadInput

    outputs = Outputs(force, **{"--plot": plot_path})
    if not plot_path:
        return outputs, None
    from ..plots import figure_format

    figure_fmt = figure_format(plot_path)
    if as_json and outputs.uses_stdout:
        raise BadInput("--plot -: --json writes to standard output too; give the figure a file name")
    return outputs, figure_fmt


def finish_with_figure(result: Any, outputs: Outputs, figure_fmt: str | None, report: Callable[[Any, Console], None],
                       as_json: bool) -> None:
    """`finish`, the result's figure written first when --plot asked for it and every required
    check passed (a failing command leaves no file)."""
    if figure_fmt is not None and not result.failures:
        outputs.write({"--plot": result.figure(figure_fmt)})
    finish(result, report, as_json, err=outputs.uses_stdout)


def emit_json(obj: Any) -> None:
    """Print `obj` as JSON on stdout."""
    from ..jsondoc import dumps

    sys.stdout.write(dumps(obj))


def rs274_line(rs: dict) -> str:
    """One line for people on what LinuxCNC's rs274 made of a program."""
    if "skipped" in rs:
        return f"rs274: not run: {rs['skipped']}"
    return "rs274: accepted" if rs["accepted"] else f"rs274: REJECTED: {rs['message']}"


def emit_program(result: GcodeResult, outputs: Outputs, contents: dict[str, bytes | str], as_json: bool,
                 summary: Callable[[Console, str], None]) -> None:
    """The end of `camtool gcode`: write `contents` (the program under "-o", the node table...)
    unless a check failed; then the JSON (with the program when no file holds it), the program on
    stdout when it has no file, or `summary(console, headline)` for people; exit 3 on failures.
    A failed program is never printed as a program: it is in the JSON only."""
    from ..errors import EXIT_CHECK_FAILED

    program, failures = result.program, result.failures
    to_file = "-o" in outputs and outputs.targets["-o"].path is not None
    if not failures:
        outputs.write({"-o": program, **contents} if "-o" in outputs else dict(contents))
    if as_json:
        emit_json(result.to_dict() if to_file else {**result.to_dict(), "program": program})
    elif not outputs.uses_stdout and not to_file and not failures:
        click.echo(program, nl=False)
    else:
        o = outputs.targets.get("-o") if "-o" in outputs else None
        where = o.given if o is not None and o.path is not None else "standard output"
        summary(console(stderr=outputs.uses_stdout or not to_file),
                f"wrote {where}" if not failures else f"not written: {where}")
    if failures:
        for f in failures:
            click.echo(f"camtool: {f}", err=True)
        raise click.exceptions.Exit(EXIT_CHECK_FAILED)


def console(stderr: bool = False) -> Console:
    """A rich console on stdout (imported lazily), or on stderr when an output took stdout."""
    import shutil

    from rich.console import Console

    class _Console(Console):
        def on_broken_pipe(self) -> None:
            raise BrokenPipeError  # the CLI's exit code for it, not rich's SystemExit(1)

    # a pipe or CI log has no width: use a wide one rather than rich's 80 columns
    return _Console(highlight=False, width=shutil.get_terminal_size((150, 24)).columns, stderr=stderr)


def key_value_table(title: str, rows: list[tuple[str, str]]) -> Any:
    """A rich table of (what, value) rows for people, the values right-aligned."""
    from rich.table import Table

    t = Table(title=title, show_header=False)
    t.add_column(justify="left")
    t.add_column(justify="right")
    for k, v in rows:
        t.add_row(k, v)
    return t


def fmt(value: float | None, digits: int = 4) -> str:
    """A number for a table: 'inf' for unbounded values, else `digits` significant digits."""
    if value is None:
        return "-"
    if isinstance(value, float) and math.isinf(value):
        return "∞" if value > 0 else "-∞"
    return f"{value:.{digits}g}"


def fixed(value: float | None, decimals: int) -> str:
    """A JSON number with `decimals` places, or "-" where the document has none (JSON's null: a
    value that was not finite, such as the deviation of a wall the program never reached)."""
    return "-" if value is None else f"{value:.{decimals}f}"
