"""Options and output helpers shared by every command.

Commands import only click at module level; numpy, scipy, ezdxf and matplotlib are imported
inside the command body, so that `camtool --help` and `--version` stay fast.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any

import click

from ..report import fixed, fmt  # noqa: F401  (the commands' number formats; a module of no package)

if TYPE_CHECKING:
    from rich.console import Console

    from ..api.results import GcodeResult, JobResult
    from ..atomic import Outputs
    from ..report import Report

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


def emit_program(result: GcodeResult, outputs: Outputs, contents: dict[str, bytes | str], as_json: bool) -> None:
    """The end of `camtool gcode`: write `contents` (the program under "-o", the node table...)
    unless a check failed; then the JSON (with the program when no file holds it), the program on
    stdout when it has no file, or the result's summary after the headline for people; exit 3 on
    failures. A failed program is never printed as a program: it is in the JSON only."""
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
        out = console(stderr=outputs.uses_stdout or not to_file)
        for line in result.summary(f"wrote {where}" if not failures else f"not written: {where}"):
            out.print(line)
        print_warnings(result.warnings, out)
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


def print_report(report: Report, result: JobResult, out: Console) -> None:
    """A kind's report for people (camtool.report.Report): the headline, its tables, then the
    result's failures, the report's advice and the result's warnings."""
    from rich.table import Table

    out.print(report.headline)
    for table in report.tables:
        if not table.columns:
            out.print(key_value_table(table.title, [(k, v) for k, v in table.rows]))
            continue
        t = Table(title=table.title)
        for col in table.columns:
            t.add_column(col, justify="right")
        for row in table.rows:
            t.add_row(*row)
        out.print(t)
    for p in result.failures:
        out.print(f"[red]infeasible[/red]: {p}")
    for line in report.advice:
        out.print(line)
    print_warnings(result.warnings, out)


def print_warnings(warnings: Iterable[str], out: Console) -> None:
    """A job's warnings for people, one a line, after its report."""
    for w in warnings:
        out.print(f"[yellow]warning[/yellow]: {w}")
