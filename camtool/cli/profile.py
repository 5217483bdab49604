"""`camtool profile`: synthesise, check and verify the plate cams of a parallel indexer."""

from __future__ import annotations

import click

from .options import console, emit_json, fmt, force_option, json_option, spec_argument


def _report(job, out) -> None:
    import math

    from rich.table import Table

    d = job.design.as_dict()  # the numbers as computed (an unbounded radius is inf, not JSON's null)
    g = job.design.geometry
    out.print(
        f"parallel cam: n = {g.stops}, Gm = {g.rollers_per_index}, θh = {math.degrees(g.index_angle_rad):g}°, "
        f"l/c = {d['l_over_c']:.4f}, law {g.law.label()}"
    )
    t = Table(title="Design checks", show_header=False)
    t.add_column()
    t.add_column(justify="right")
    band = d["recommended_l_over_c"]
    rows = [
        ("largest pressure angle (governing flank)",
         f"{d['max_pressure_angle_deg']:.2f}° at T = {d['max_pressure_angle_at_T']:.3f}"
         if d["max_pressure_angle_deg"] is not None else "-"),
        ("dwell pressure angle (Eq 3-7)", f"{d['dwell_pressure_angle_deg']:.2f}°"),
        ("θh min, outer diameter (Eq 3-5)", f"{d['theta_h_min_outer_deg']:.1f}°"),
        ("θh min, undercut (Eq 3-6)", f"{d['theta_h_min_undercut_deg']:.1f}°"),
        ("recommended l/c (Table 3-3)", f"{band[0]:g} .. {band[1]:g}" if band else "-"),
        ("smallest pitch-curve radius (convex)", f"{d['min_curvature_radius_mm']:.3f} mm"),
        ("undercut", "YES" if d["undercut"] else "no"),
        ("continuous transmission", "yes" if d["continuous_transmission"] else "NO"),
        ("outer / root radius", f"{d['outer_radius_mm']:.3f} / {d['root_radius_mm']:.3f} mm"),
        ("conjugacy error (simulated)", f"{fmt(d['conjugacy_error_deg'])}°"),
        ("smallest clearance of free rollers", f"{fmt(d['min_clearance_mm'])} mm"),
    ]
    for k, v in rows:
        t.add_row(k, v)
    out.print(t)
    f = Table(title="Flanks: which roller carries which torque")
    for col in ("plate", "roller", "torque", "T from", "T to", "max pressure angle"):
        f.add_column(col, justify="right")
    for row in d["flanks"]:
        f.add_row(str(row["plate"]), str(row["roller"]), row["torque"], f"{row['T_from']:.3f}", f"{row['T_to']:.3f}",
                  f"{row['max_pressure_angle_deg']:.1f}°")
    out.print(f)
    for p in d["failures"]:
        out.print(f"[red]infeasible[/red]: {p}")
    if d["problems"]:
        nf = d["nearest_feasible"]
        ways = []
        if nf.get("index_angle_deg") is not None:
            ways.append(f"cam.index_angle_deg: {nf['index_angle_deg']:g} at this pitch radius")
        if nf.get("roller_pitch_radius_mm") is not None:
            ways.append(f"cam.roller_pitch_radius_mm: {nf['roller_pitch_radius_mm']:g} (l/c = {nf['l_over_c']:.3f}) "
                        "at this index angle")
        out.print("nearest feasible (verified by synthesis): " + (", or ".join(ways) if ways else
                  "none by changing the index angle or the pitch radius alone"))
    for w in d["warnings"]:
        out.print(f"[yellow]warning[/yellow]: {w}")


@click.command()
@spec_argument
@click.option("--dxf", "dxf_path", type=click.Path(dir_okay=False), help="Write a DXF drawing (mm, R2010).")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), help="Write the contour points (mm).")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False),
              help="Draw plates and pressure angle to a figure (.png, .jpg, .svg or .pdf).")
@click.option("--allow-infeasible", is_flag=True, help="Exit 0 and write outputs even when a check fails.")
@json_option
@force_option
def profile(spec: str, dxf_path: str | None, csv_path: str | None, plot_path: str | None, allow_infeasible: bool,
            as_json: bool, force: bool) -> None:
    """Synthesise the two conjugate plates of a parallel indexer (book 3.3.1, chapter 8).

    Reads the cam section of SPEC; checks pressure angles, Eq 3-5/3-6/3-7, curvature and
    undercut, Table 3-3 and continuous transmission; and verifies conjugacy by simulating the
    mechanism through a whole turn. Exits 3 for an infeasible design unless --allow-infeasible.

    \b
    Example:
      camtool profile specs/parallel-4stop.yaml --dxf cam.dxf
      camtool profile specs/parallel-4stop.yaml --json --csv cam.csv --plot cam.png
    """
    from ..api import profile as profile_job
    from ..atomic import Outputs
    from ..errors import EXIT_CHECK_FAILED, BadInput

    outputs = Outputs(force, **{"--dxf": dxf_path, "--csv": csv_path, "--plot": plot_path})
    if as_json and outputs.uses_stdout:
        raise BadInput("--json writes to standard output; give the other outputs file names")
    figure_fmt = None
    if plot_path:
        from ..plots import figure_format

        figure_fmt = figure_format(plot_path)
    result = profile_job(spec)
    if result.passed or allow_infeasible:
        contents = {"--dxf": result.dxf if dxf_path else None, "--csv": result.csv if csv_path else None,
                    "--plot": result.figure(figure_fmt) if figure_fmt else None}
        outputs.write({k: v for k, v in contents.items() if v is not None})
    if as_json:
        emit_json(result.to_dict())
    else:
        _report(result, console(stderr=outputs.uses_stdout))
    if not result.passed and not allow_infeasible:
        click.echo("camtool: the design is infeasible (see above); --allow-infeasible writes it anyway", err=True)
        raise click.exceptions.Exit(EXIT_CHECK_FAILED)
