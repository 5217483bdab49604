"""`camtool profile`: design, check and verify the spec's cam by its kind: the plate cams of a
parallel indexer, the groove of a barrel cam, or the ribs of a roller-gear cam (camtool/kinds/)."""

from __future__ import annotations

import click

from ..artefacts import ARTEFACTS, FORMS, option  # a module of no package: the options' vocabulary
from .options import console, emit_json, force_option, json_option, print_report, spec_argument


def _artefact_options(command):
    """An option for each artefact of camtool.artefacts: a file to write, or a flag for a form of
    another's file (--dxf-points)."""
    for name, text in reversed(ARTEFACTS.items()):
        if name in FORMS:
            command = click.option(option(name), name, is_flag=True, help=text)(command)
        else:
            command = click.option(option(name), name, type=click.Path(dir_okay=False), help=text)(command)
    return command


@click.command()
@spec_argument
@_artefact_options
@click.option("--allow-infeasible", is_flag=True, help="Exit 0 and write outputs even when a check fails.")
@json_option
@force_option
def profile(spec: str, allow_infeasible: bool, as_json: bool, force: bool, **artefacts: str | bool | None) -> None:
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
    from ..errors import EXIT_CHECK_FAILED, ArtefactFailed, BadInput, CheckFailed

    paths = {option(name): str(path) if path else None for name, path in artefacts.items() if name not in FORMS}
    outputs = Outputs(force, **paths)
    if as_json and outputs.uses_stdout:
        raise BadInput("--json writes to standard output; give the other outputs file names")
    # each output option and the artefact of the result it takes: its own, or the form asked for
    wanted = {option(name): name for name, path in artefacts.items() if name not in FORMS and path}
    for form, of in FORMS.items():
        if artefacts[form] and option(of) not in wanted:
            raise BadInput(f"{option(form)}: a form of the {option(of)} file; give {option(of)} FILE too")
        if artefacts[form]:
            wanted[option(of)] = form
    figure_fmt = None
    if artefacts["plot"] or artefacts["pdf"]:
        from ..plots import figure_format, pyplot

        figure_fmt = figure_format(str(artefacts["plot"])) if artefacts["plot"] else None
        pyplot()  # --pdf draws with matplotlib as well
    result = profile_job(spec, step=bool(artefacts["step"]), artefacts=tuple(wanted.values()))
    for opt, artefact in wanted.items():
        fault = result.fault(artefact)
        if fault:
            raise ArtefactFailed(f"{opt}: {fault}")
    writing = result.passed or allow_infeasible
    skipped: dict[str, str] = {}
    if writing:
        for opt, artefact in wanted.items():
            problem = result.problem(artefact)
            if problem and not allow_infeasible:
                raise CheckFailed(f"{opt}: {problem}")
            if problem:  # --allow-infeasible writes every output that can be made
                skipped[opt] = problem
        outputs.write({opt: result.artefact(artefact, figure_fmt or "png") for opt, artefact in wanted.items()
                       if opt not in skipped})
    for opt, why in skipped.items():
        click.echo(f"camtool: {opt} not written: {why}", err=True)
    if as_json:
        emit_json(result.to_dict())
    else:
        print_report(result.report(), result, console(stderr=outputs.uses_stdout))
    if not result.passed and not allow_infeasible:
        click.echo("camtool: the design is infeasible (see above); --allow-infeasible writes it anyway", err=True)
        raise click.exceptions.Exit(EXIT_CHECK_FAILED)
