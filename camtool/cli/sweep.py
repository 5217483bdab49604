"""`camtool sweep`: one job of a spec over a grid of its keys, ranked by an objective."""

from __future__ import annotations

import click

from .options import console, emit_json, force_option, json_option, spec_argument

#: Rows of the ranked table printed for people (the CSV has every point).
SHOWN = 25


def _report(result, out) -> None:
    from rich.table import Table

    feasible = sum(p.feasible for p in result.points)
    t = Table(title=f"camtool sweep: {result.job}, {len(result.points)} points, {feasible} feasible "
                    f"({result.ran_on})")
    t.add_column("rank", justify="right")
    for a in result.axes:
        t.add_column(a.key, justify="right")
    if result.objective is not None:
        t.add_column(f"{result.objective} ({'max' if result.maximize else 'min'})", justify="right")
    t.add_column("feasible / reason", overflow="fold")
    for k, p in enumerate(result.ranked()[:SHOWN], 1):
        row = [str(k) if p.feasible else "", *(f"{p.values[a.key]:g}" if isinstance(p.values[a.key], float)
                                               else str(p.values[a.key]) for a in result.axes)]
        if result.objective is not None:
            row.append("" if p.objective is None else f"{p.objective:.6g}")
        row.append("yes" if p.feasible else p.reason)
        t.add_row(*row)
    out.print(t)
    if len(result.points) > SHOWN:
        out.print(f"({len(result.points) - SHOWN} more points in --csv or --json)")


@click.command()
@spec_argument
@click.option("--vary", "vary", multiple=True, required=True, metavar="KEY=START:STOP:N|KEY=A,B",
              help="A spec key by its dotted path and its values: N from START to STOP, or a list. Repeat for a grid.")
@click.option("--job", type=click.Choice(["size", "life", "profile", "gcode", "servo"]), default=None,
              help="The job at each point [default: profile with a cam section, else size].")
@click.option("--objective", default=None, metavar="KEY", help="A reported JSON key to rank the points by (minimised).")
@click.option("--maximize", is_flag=True, help="Maximise the objective instead.")
@click.option("--where", "where", multiple=True, metavar="KEY OP VALUE",
              help="A constraint on a reported key (<= >= == != < >), e.g. max_pressure_angle_deg<=45. Repeatable.")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None,
              help="Write every point: the varied keys, the reported keys, objective, feasible, reason.")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False), default=None,
              help="Write the feasibility map over the two varied keys, coloured by the objective (png, svg, pdf).")
@click.option("--jobs", "workers", type=click.IntRange(1, 256), default=None,
              help="Local worker processes [default: the CPU count].")
@click.option("--scheduler", default=None, metavar="ADDRESS|local:N",
              help="Run the points on a Dask cluster (camtool[dask]): a scheduler's address, or local:N for a local one.")
@json_option
@force_option
def sweep(spec: str, vary: tuple[str, ...], job: str | None, objective: str | None, maximize: bool,
          where: tuple[str, ...], csv_path: str | None, plot_path: str | None, workers: int | None,
          scheduler: str | None, as_json: bool, force: bool) -> None:
    """Evaluate one job of SPEC at every point of a grid of its keys, rank the feasible points by
    an objective and record the infeasible ones with their reasons. A point is feasible when its
    spec is valid, the job passes its checks and every --where holds. Exit 0 when some point is
    feasible, 3 when none is.

    \b
    Example:
      camtool sweep specs/parallel-4stop.yaml --vary cam.roller_pitch_radius_mm=44:50:4 \\
          --vary cam.index_angle_deg=160:240:5 --objective outer_radius_mm \\
          --where max_pressure_angle_deg<=50 --where undercut==false --csv sweep.csv
    """
    from ..api.sweep import csv_text, parse_vary, parse_where, run_sweep, to_dict
    from ..atomic import Outputs
    from ..errors import EXIT_CHECK_FAILED, BadInput

    axes = [parse_vary(v) for v in vary]
    conditions = [parse_where(w) for w in where]
    outputs = Outputs(force, **{"--csv": csv_path, "--plot": plot_path})
    if outputs.uses_stdout and as_json:
        raise BadInput("--json writes to standard output; give --csv and --plot file names")
    figure_fmt = None
    if plot_path:
        from ..plots import figure_format

        figure_fmt = figure_format(plot_path)
        if len(axes) != 2:
            raise BadInput(f"--plot: the map is over two varied keys; this sweep varies {len(axes)}")
    result = run_sweep(spec, axes, job=job, objective=objective, maximize=maximize, where=conditions,
                       workers=workers, scheduler=scheduler)
    contents: dict[str, bytes | str] = {}
    if csv_path:
        contents["--csv"] = csv_text(result)
    if plot_path and figure_fmt is not None:
        contents["--plot"] = result.figure(figure_fmt)
    outputs.write(contents)
    if as_json:
        emit_json(to_dict(result))
    elif not outputs.uses_stdout:
        _report(result, console())
    if not any(p.feasible for p in result.points):
        if not as_json:
            click.echo("camtool sweep: no point is feasible", err=True)
        raise click.exceptions.Exit(EXIT_CHECK_FAILED)
