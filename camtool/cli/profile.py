"""`camtool profile`: design, check and verify the spec's cam by its kind: the plate cams of a
parallel indexer, the groove of a barrel cam, or the ribs of a roller-gear cam (camtool/kinds/)."""

from __future__ import annotations

import click

from .options import console, emit_json, force_option, json_option, print_report, spec_argument


@click.command()
@spec_argument
@click.option("--dxf", "dxf_path", type=click.Path(dir_okay=False),
              help="Write a DXF drawing (mm, R2010): the plates (the assembly, and a sheet per plate with its "
              "layout; contours as fitted arcs), or a barrel cam's developed groove.")
@click.option("--dxf-points", is_flag=True,
              help="With --dxf: a parallel cam's contours as point polylines instead of fitted arcs.")
@click.option("--pdf", "pdf_path", type=click.Path(dir_okay=False),
              help="Write the plates' sheets as a PDF, one page per plate (needs matplotlib).")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False),
              help="Write the contour points (mm), or a barrel cam's machining coordinates (Eq 3-13, 3-14).")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False),
              help="Draw the cam and its pressure angles to a figure (.png, .jpg, .svg or .pdf).")
@click.option("--stl", "stl_path", type=click.Path(dir_okay=False),
              help="Write a barrel cam's solid (the blank less the groove) as binary STL, mm.")
@click.option("--flanks-stl", "flanks_path", type=click.Path(dir_okay=False),
              help="Write a barrel cam's flanks (every groove, index and dwell, out of the material) as binary STL, mm.")
@click.option("--step", "step_path", type=click.Path(dir_okay=False),
              help="Write a barrel cam's solid as one B-rep in a STEP file (AP214, mm; needs camtool[cad]).")
@click.option("--allow-infeasible", is_flag=True, help="Exit 0 and write outputs even when a check fails.")
@json_option
@force_option
def profile(spec: str, dxf_path: str | None, dxf_points: bool, pdf_path: str | None, csv_path: str | None,
            plot_path: str | None, stl_path: str | None, flanks_path: str | None, step_path: str | None,
            allow_infeasible: bool, as_json: bool, force: bool) -> None:
    """Synthesise the two conjugate plates of a parallel indexer (book 3.3.1, chapter 8), or
    check the groove of a barrel cam (3.3.2-3.3.4).

    Reads the cam section of SPEC. A parallel cam: checks pressure angles, Eq 3-5/3-6/3-7,
    curvature and undercut, Table 3-3 and continuous transmission, and verifies conjugacy by
    simulating the mechanism through a whole turn. A barrel cam: the pressure angle of every
    groove by the planar approximation and exactly along the roller, the flanks' curvature and
    undercut, and the cam's solid, verified by carrying the rollers through a cam turn against it
    (docs/barrel.md). Exits 3 for an infeasible design unless --allow-infeasible.

    \b
    Example:
      camtool profile specs/parallel-4stop.yaml --dxf cam.dxf --pdf cam.pdf
      camtool profile specs/parallel-4stop.yaml --json --csv cam.csv --plot cam.png
      camtool profile specs/barrel-6stop.yaml --dxf groove.dxf --csv groove.csv --stl cam.stl
      camtool profile specs/barrel-6stop.yaml --step cam.step --flanks-stl flanks.stl
    """
    from ..api import profile as profile_job
    from ..atomic import Outputs
    from ..errors import EXIT_CHECK_FAILED, BadInput, CheckFailed

    paths = {"--dxf": dxf_path, "--pdf": pdf_path, "--csv": csv_path, "--plot": plot_path, "--stl": stl_path,
             "--flanks-stl": flanks_path, "--step": step_path}
    outputs = Outputs(force, **paths)
    if as_json and outputs.uses_stdout:
        raise BadInput("--json writes to standard output; give the other outputs file names")
    if dxf_points and not dxf_path:
        raise BadInput("--dxf-points: the point form of the --dxf drawing; give --dxf FILE too")
    # each output option and the artefact of the result it takes (kinds.results.ARTEFACTS)
    wanted = {option: option[2:].replace("-", "_") for option, path in paths.items() if path}
    if dxf_points:
        wanted["--dxf"] = "dxf_points"
    figure_fmt = None
    if plot_path or pdf_path:
        from ..plots import figure_format, pyplot

        figure_fmt = figure_format(plot_path) if plot_path else None
        pyplot()  # --pdf draws with matplotlib as well
    result = profile_job(spec, step=bool(step_path), artefacts=tuple(wanted.values()))
    writing = result.passed or allow_infeasible
    if writing:
        for option, artefact in wanted.items():
            problem = result.problem(artefact)
            if problem:
                raise CheckFailed(f"{option}: {problem}")
        outputs.write({option: result.artefact(artefact, figure_fmt or "png") for option, artefact in wanted.items()})
    if as_json:
        emit_json(result.to_dict())
    else:
        print_report(result.report(), result, console(stderr=outputs.uses_stdout))
    if not result.passed and not allow_infeasible:
        click.echo("camtool: the design is infeasible (see above); --allow-infeasible writes it anyway", err=True)
        raise click.exceptions.Exit(EXIT_CHECK_FAILED)
