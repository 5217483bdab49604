"""`camtool batch`: run folders of specs through their jobs in worker processes, for CI."""

from __future__ import annotations

import click

from .options import console


def _report(result, out) -> None:
    from rich.table import Table

    t = Table(title=f"camtool batch: {len({r.spec for r in result.records})} specs")
    for col in ("spec", "job", "result", "s", "outputs or reason"):
        t.add_column(col, justify="right" if col == "s" else "left", overflow="fold")
    for r in result.records:
        why = ", ".join(o.split("/", 1)[1] for o in r.outputs) if r.status == "passed" else \
            "; ".join(r.failures) if r.status == "failed" else (r.message or "")
        t.add_row(r.folder, r.job, r.status if r.status == "passed" else f"{r.status} (exit {r.exit_code})",
                  f"{r.seconds:.1f}", why)
    out.print(t)


@click.command()
@click.argument("paths", nargs=-1, required=True, type=click.Path(path_type=str))
@click.option("--out", "out_dir", default="camtool-out", show_default=True, type=click.Path(file_okay=False),
              help="Each spec's outputs go to OUT/<spec file stem>/ (size.json, profile.dxf, program.ngc, ...).")
@click.option("--jobs", "workers", type=click.IntRange(1, 256), default=None,
              help="Worker processes, each running one spec at a time [default: the CPU count].")
@click.option("--timeout", type=click.FloatRange(min=0.1, max=1e6), default=None,
              help="Seconds a spec may take; a spec past it is stopped and is an error.")
@click.option("--json", "summary_path", type=click.Path(dir_okay=False), default=None,
              help="Write the summary: one record per spec and job (exit class, failures, key figures, seconds).")
@click.option("--junit", "junit_path", type=click.Path(dir_okay=False), default=None,
              help="Write a JUnit XML report: one test case per spec and job.")
@click.option("--step", is_flag=True, help="Also write a barrel or roller-gear cam's cam.step (needs camtool[cad]).")
@click.option("--force", is_flag=True, help="Overwrite existing output files.")
def batch(paths: tuple[str, ...], out_dir: str, workers: int | None, timeout: float | None, summary_path: str | None,
          junit_path: str | None, step: bool, force: bool) -> None:
    """Run every spec in PATHS (files, or folders searched for *.yaml at any depth) through the
    jobs of its `run:` list, or every job its sections allow (size, life, profile, gcode).

    Specs run in worker processes; one that fails, crashes or times out never stops the others.
    Outputs go under fixed names (size.json, life.json, profile.json, profile.dxf, cam.stl,
    cam.step, gcode.json, program.ngc or program.bk, nodes.csv), only for jobs that pass. Exits 0
    if every job passed, 2 if a spec could not be read, else 3; Ctrl-C stops the workers and
    still writes the reports of what finished (exit 130).

    \b
    Example:
      camtool batch specs/ --out build/cams --junit build/cams.xml --json build/cams.json
    """
    import sys

    from ..api.batch import find_specs, junit_xml, run_batch, summary
    from ..atomic import Outputs
    from ..jsondoc import dumps
    from .main import EXIT_INTERRUPTED

    specs = find_specs(paths)
    reports = Outputs(force, **{"--json": summary_path, "--junit": junit_path})
    if any(t.path is None for t in reports.targets.values()):
        raise click.BadParameter("the reports need files (the table is on standard output)", param_hint="--json/--junit")
    bar = None
    if sys.stderr.isatty():  # a progress bar for people; none in a CI log
        from rich.progress import Progress

        bar = Progress(console=console(stderr=True), transient=True)
        task = bar.add_task("specs", total=len(specs))
        bar.start()
    try:
        result = run_batch(specs, out_dir, workers=workers, timeout=timeout, force=force, step=step,
                           on_spec=(lambda records: bar.advance(task)) if bar is not None else None)
    finally:
        if bar is not None:
            bar.stop()
    contents: dict[str, bytes | str] = {}
    if summary_path:
        contents["--json"] = dumps(summary(result))
    if junit_path:
        contents["--junit"] = junit_xml(result)
    reports.write(contents)
    _report(result, console())
    if result.interrupted:
        click.echo("camtool batch: interrupted; the reports hold the specs that finished", err=True)
        raise click.exceptions.Exit(EXIT_INTERRUPTED)
    raise click.exceptions.Exit(result.exit_code)
