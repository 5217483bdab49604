"""`camtool gcode`: NC programs for plate cams, verified by reading them back."""

from __future__ import annotations

import click

from .options import count_blocks, emit_program, force_option, json_option, rs274_line, spec_argument


#: The least increments --integer-units accepts [mm]: IS-C (0.0001) to a whole millimetre.
INTEGER_UNIT_RANGE_MM = (1e-4, 1.0)


def _unit(value):
    """--integer-units: a finite least increment within INTEGER_UNIT_RANGE_MM, or None."""
    import math

    lo, hi = INTEGER_UNIT_RANGE_MM
    if value is not None and not (math.isfinite(value) and lo <= value <= hi):
        raise click.BadParameter(f"the least increment must be a number from {lo:g} to {hi:g} mm, got {value:g}",
                                 param_hint="'--integer-units'")
    return value


@click.command()
@spec_argument
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write the program here (else to stdout).")
@click.option("--dialect", type=click.Choice(["fanuc", "bk211"]), help="Override machining.dialect.")
@click.option("--arc-format", type=click.Choice(["ij", "r"]), default="ij", show_default=True, help="Arc centre words.")
@click.option("--integer-units", type=float, default=None, metavar="UNIT", callback=lambda ctx, p, v: _unit(v),
              help="Integer least-increment words, e.g. 0.001 (FANUC 3MA style): 0.0001 to 1 mm.")
@click.option("--table", "table_csv", type=click.Path(dir_okay=False), default=None, metavar="FILE.csv",
              help="Cylindrical cams: write the node table (Table 11-1) here.")
@json_option
@force_option
def gcode(spec, output, dialect, arc_format, integer_units, table_csv, as_json, force):
    """Write the NC program that mills a plate cam (book 11.2) or a cylindrical cam's groove (11.1), and verify it.

    With a machining.cylinder section it mills a cylindrical cam's groove on X and a rotary
    table instead (book 11.1): see docs/cylinder.md.

    The contour comes from the machining section: the parallel-cam synthesis (source: cam1 or
    cam2), a point list, or lines and arcs. It is fitted within machining.tolerance_mm (machining.fit:
    arc_spline, the fewest G1 arcs, by default; biarc; lines);
    the program is read back and its path measured against the true profile (and, where LinuxCNC's
    rs274 is installed, run through it). Exits 3 if the deviation exceeds the tolerance, if the
    cutter would gouge, or if rs274 rejects the program.

    \b
    Example:
      camtool gcode specs/book-11.2-example1.yaml -o cam.ngc
      camtool gcode specs/book-11.1-cylindrical-cam.yaml -o groove.bk --table nodes.csv
    """
    from pathlib import Path

    from ..atomic import Outputs
    from ..dialects.base import get_dialect
    from ..errors import BadInput
    from ..nc.plate import build_plate_job, spec_contour
    from ..nc.verify_job import plate_failures, verify_plate
    from ..spec import load_spec
    from .options import about

    outputs = Outputs(force, **{"-o": output, "--table": table_csv})
    if as_json and outputs.uses_stdout:
        raise BadInput("--json writes to standard output; give -o and --table file names")
    spec_obj = load_spec(spec)
    with about(spec):
        m = spec_obj.require("machining", command="gcode")
    name = dialect or m.dialect
    if m.cylinder is not None:
        from .gcode_cylinder import run_cylinder

        return run_cylinder(spec, spec_obj, m, name, outputs, integer_units, as_json)
    if table_csv:
        raise BadInput("--table: node tables are for cylindrical cams (machining.cylinder); this spec mills a plate cam")
    with about(spec):
        problem = m.dialect_problem(name)
        if problem:
            raise BadInput(f"--dialect {name}: {problem}")
        contour = spec_contour(spec_obj, m, Path(spec).parent)
        writer = get_dialect(name, arc_format=arc_format, integer_unit=integer_units)
        resolution = getattr(writer, "unit", None) or integer_units or 1e-4
        job = build_plate_job(spec_obj.name, contour, m, arcs=name != "bk211", resolution=resolution)
        try:
            text = writer.render(job.program)
        except ValueError as exc:
            from ..errors import BadInput

            raise BadInput(f"machining.dialect: {exc}") from None
        report = verify_plate(text, job, integer_units, m.tolerance_mm, name, getattr(writer, "unit", 0.01))
    blocks = count_blocks(text)
    failures = plate_failures(report, m.tolerance_mm)
    rs = report["rs274"]
    result = {
        "dialect": name,
        "tolerance_mm": m.tolerance_mm,
        **report,
        "blocks": blocks,
        "passes": len(job.depths),
        "output": output,
        "failures": failures,
    }

    def summary(out, headline):
        walls = ", ".join(f"{w['wall']} {w['max_deviation_mm']:.5f}" for w in report["walls"])
        out.print(f"{headline}: {m.cut} cut, {blocks} blocks, {report['arcs']} arcs and {report['lines']} lines per "
                  f"pass, {len(job.depths)} depth passes; deviation {walls} mm (tolerance {m.tolerance_mm:g}); "
                  f"path {report['path_length_mm']:.1f} mm, {report['machining_time_s']:.0f} s")
        if report["registers"]:
            out.print("offset registers: " + ", ".join(f"{k} = {v:.4f} mm" for k, v in report["registers"].items()))
        out.print(rs274_line(rs))

    emit_program(text, result, outputs, {}, as_json, failures, summary)
