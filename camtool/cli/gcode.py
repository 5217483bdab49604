"""`camtool gcode`: NC programs for plate cams and barrel cam grooves, verified by reading them
back (the job is `camtool.api.gcode`)."""

from __future__ import annotations

import click

from .options import emit_program, force_option, json_option, spec_argument


def _unit(value):
    """--integer-units, checked by the library's rule (camtool.api.gcode.check_integer_unit)."""
    from ..api.gcode import check_integer_unit
    from ..errors import BadInput

    try:
        return check_integer_unit(value)
    except BadInput as exc:
        raise click.BadParameter(str(exc), param_hint="'--integer-units'") from None


@click.command()
@spec_argument
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write the program here (else to stdout).")
@click.option("--dialect", type=click.Choice(["fanuc", "bk211"]), help="Override machining.dialect.")
@click.option("--arc-format", type=click.Choice(["ij", "r"]), default="ij", show_default=True, help="Arc centre words.")
@click.option("--integer-units", type=float, default=None, metavar="UNIT", callback=lambda ctx, p, v: _unit(v),
              help="Integer least-increment words, e.g. 0.001 (FANUC 3MA style): 0.0001 to 1 mm.")
@click.option("--table", "table_csv", type=click.Path(dir_okay=False), default=None, metavar="FILE.csv",
              help="Barrel cams: write the node table (Table 11-1) here.")
@json_option
@force_option
def gcode(spec: str, output: str | None, dialect: str | None, arc_format: str, integer_units: float | None,
          table_csv: str | None, as_json: bool, force: bool) -> None:
    """Write the NC program that mills a plate cam (book 11.2), a barrel cam's groove (11.1) or a
    roller-gear cam's grooves, and verify it.

    With a machining.barrel section it mills a barrel cam's groove on X and a rotary
    table instead (book 11.1): see docs/barrel.md. With machining.roller_gear it generates a
    roller-gear cam on A and B, the cutter playing the roller: see docs/roller-gear.md.

    The contour comes from the machining section: the parallel-cam synthesis (source: cam1 or
    cam2), a point list, or lines and arcs. It is fitted within machining.tolerance_mm (machining.fit:
    arc_spline, the fewest G1 arcs, by default; biarc; lines);
    the program is read back and its path measured against the true profile (and, where LinuxCNC's
    rs274 is installed, run through it). Exits 3 if the deviation exceeds the tolerance, if the
    cutter would gouge, or if rs274 rejects the program.

    \b
    Example:
      camtool gcode specs/book-11.2-example1.yaml -o cam.ngc
      camtool gcode specs/book-11.1-barrel-cam.yaml -o groove.bk --table nodes.csv
      camtool gcode specs/roller-gear-8stop.yaml -o cam.ngc
    """
    from ..api import gcode as gcode_job
    from ..atomic import Outputs
    from ..errors import BadInput

    outputs = Outputs(force, **{"-o": output, "--table": table_csv})
    if as_json and outputs.uses_stdout:
        raise BadInput("--json writes to standard output; give -o and --table file names")
    result = gcode_job(spec, dialect=dialect, arc_format=arc_format, integer_units=integer_units,
                       node_table=bool(table_csv))
    contents: dict[str, bytes | str] = {}
    if table_csv and result.node_table_csv is not None:  # the job refuses a table it cannot make
        contents["--table"] = result.node_table_csv
    emit_program(result, outputs, contents, as_json)
