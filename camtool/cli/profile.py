"""`camtool profile`: synthesise, check and verify the plate cams of a parallel indexer, the
groove of a barrel cam, or the ribs of a roller-gear cam."""

from __future__ import annotations

import click

from .options import console, emit_json, fmt, force_option, json_option, key_value_table, spec_argument


def _barrel_report(job, out) -> None:
    d = job.design.as_dict()
    out.print(f"barrel cam: n = {d['stops']}, Gm = {d['threads']}, θh = {d['index_angle_deg']:g}°, {d['hand']} hand, "
              f"kp = {d['kp']:.4f}, law {d['motion_law']}")
    psi, r_for = d["max_pressure_angle_deg"], d["effective_radius_for_limit_mm"]
    rows = [
        ("largest pressure angle, main groove (exact, Eq 3-23)", f"{psi['exact']:.2f}°"),
        ("  planar approximation at R_c (Eq 3-10)", f"{psi['approximate']:.2f}°"),
        ("  straight-line follower (Eq 3-12)", f"{psi['straight_follower']:.2f}°"),
        ("pressure angle limit", f"{d['pressure_angle_limit_deg']:g}°"),
        ("R_c for the limit: Fig 3-21 / roller's inner end",
         f"{r_for['approximate']:.2f} / {r_for['exact']:.2f} mm" if r_for else "-"),
        ("outer radius, groove depth", f"{d['outer_radius_mm']:.3f}, {d['groove_depth_mm']:.3f} mm"),
        ("smallest flank radius in the roller's section", f"{d['min_flank_curvature_radius_mm']:.3f} mm"),
        ("undercut", "YES" if d["undercut"] else "no"),
    ]
    out.print(key_value_table("Design checks", rows))
    _flank_table(out, "Grooves (Eq 3-9): where each roller meets the cam", d["grooves"], "groove", "l3",
                 "max ψ Eq 3-10")
    _verdicts(job, out)


def _roller_gear_report(job, out) -> None:
    d = job.design.as_dict()
    out.print(f"roller-gear cam: n = {d['stops']}, Gm = {d['threads']}, θh = {d['index_angle_deg']:g}°, {d['hand']} "
              f"hand, l/c1 = {d['l_over_c']:.4f}, law {d['motion_law']}")
    psi = d["max_pressure_angle_deg"]
    rows = [
        ("largest pressure angle, main rib (exact, Eq 3-38)", f"{psi['exact']:.2f}°"),
        ("  at the pitch point (Eq 3-29) / Eq 3-30", f"{psi['approximate']:.2f}° / {psi['eq_3_30']:.2f}°"),
        ("pressure angle limit", f"{d['pressure_angle_limit_deg']:g}°"),
        ("l/c1 for the limit (Eq 3-30)", fmt(d["l_over_c_for_limit"])),
        ("outer radius at the waist; cam length", f"{d['outer_radius_mm']:.3f}; {d['length_mm']:.3f} mm"),
        ("roller from the turret axis", f"{d['roller_span_mm'][0]:.3f} .. {d['roller_span_mm'][1]:.3f} mm"),
        ("smallest flank radius in the roller's section", f"{d['min_flank_curvature_radius_mm']:.3f} mm"),
        ("undercut", "YES" if d["undercut"] else "no"),
    ]
    out.print(key_value_table("Design checks", rows))
    _flank_table(out, "Ribs (Eq 3-32): where each roller meets the cam", d["ribs"], "rib", "r2", "max ψ Eq 3-29")
    _verdicts(job, out)


def _flank_table(out, title: str, reports: list[dict], label: str, along: str, approximate: str) -> None:
    """One row per groove or rib (geometry.flank_checks.FlankReport.as_dict): its largest
    pressure angle exactly, where, by the approximation, its smallest flank radius, undercut."""
    from rich.table import Table

    t = Table(title=title)
    for col in (label, "τ0", "max ψ exact", f"at T, {along}", approximate, "min flank radius", "undercut"):
        t.add_column(col, justify="right")
    for r in reports:
        at = r["max_pressure_angle_at"]
        t.add_row(f"{r[label]}{' (main)' if r['main'] else ''}", f"{r['tau_0_deg']:.2f}°",
                  f"{fmt(r['max_pressure_angle_deg']['exact'])}°",
                  f"{at['T']:.3f}, {at[f'{along}_mm']:.2f} mm" if at else "-",
                  f"{fmt(r['max_pressure_angle_deg']['approximate'])}°", f"{fmt(r['min_flank_curvature_radius_mm'])} mm",
                  "YES" if r["undercut"] else "no")
    out.print(t)


def _verdicts(job, out) -> None:
    """The result's failures (the design's, and its solid's, simulation's and B-rep's) and
    warnings."""
    for p in job.failures:
        out.print(f"[red]infeasible[/red]: {p}")
    for w in job.warnings:
        out.print(f"[yellow]warning[/yellow]: {w}")


def _report(job, out) -> None:
    import math

    from rich.table import Table

    from ..api.results import BarrelProfileResult, RollerGearProfileResult

    if isinstance(job, BarrelProfileResult):
        _barrel_report(job, out)
        return
    if isinstance(job, RollerGearProfileResult):
        _roller_gear_report(job, out)
        return
    d = job.design.as_dict()  # the numbers as computed (an unbounded radius is inf, not JSON's null)
    g = job.design.geometry
    out.print(
        f"parallel cam: n = {g.stops}, Gm = {g.rollers_per_index}, θh = {math.degrees(g.index_angle_rad):g}°, "
        f"l/c = {d['l_over_c']:.4f}, law {g.law.label()}"
    )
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
    out.print(key_value_table("Design checks", rows))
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
    from ..api.results import ProfileResult, RollerGearProfileResult, SolidCamResult
    from ..atomic import Outputs
    from ..errors import EXIT_CHECK_FAILED, BadInput, CheckFailed

    outputs = Outputs(force, **{"--dxf": dxf_path, "--pdf": pdf_path, "--csv": csv_path, "--plot": plot_path,
                                "--stl": stl_path, "--flanks-stl": flanks_path, "--step": step_path})
    if as_json and outputs.uses_stdout:
        raise BadInput("--json writes to standard output; give the other outputs file names")
    if dxf_points and not dxf_path:
        raise BadInput("--dxf-points: the point form of the --dxf drawing; give --dxf FILE too")
    figure_fmt = None
    if plot_path or pdf_path:
        from ..plots import figure_format, pyplot

        figure_fmt = figure_format(plot_path) if plot_path else None
        pyplot()  # --pdf draws with matplotlib as well
    result = profile_job(spec, step=bool(step_path))
    solid = result if isinstance(result, SolidCamResult) else None
    if (dxf_points or pdf_path) and not isinstance(result, ProfileResult):
        raise BadInput(f"{'--dxf-points' if dxf_points else '--pdf'}: the plates' drawing is a parallel cam's; "
                       "this cam's drawing is --dxf (barrel) or its solid --stl")
    if isinstance(result, RollerGearProfileResult) and (dxf_path or csv_path):
        raise BadInput(f"{'--dxf' if dxf_path else '--csv'}: a roller-gear cam's drawing and tables are not built "
                       "yet; camtool profile checks its ribs and makes its solid (--stl, --flanks-stl)")
    if flanks_path and solid is None:
        raise BadInput("--flanks-stl: the flanks are a barrel or roller-gear cam's; a parallel cam's plates are drawn "
                       "with --dxf")
    writing = result.passed or allow_infeasible
    if stl_path or step_path:
        option = "--stl" if stl_path else "--step"
        if solid is None:
            raise BadInput(f"{option}: the solid is made for barrel and roller-gear cams; a parallel cam's plates are "
                           "drawn with --dxf")
        if writing and solid.solid_problem:
            raise CheckFailed(f"{option}: {solid.solid_problem}")
        if step_path and writing and solid.step_problem:
            raise CheckFailed(solid.step_problem)
    if writing:
        contents: dict[str, bytes | str | None] = {"--plot": result.figure(figure_fmt) if figure_fmt else None}
        if not isinstance(result, RollerGearProfileResult):  # its drawing and table were refused above
            drawing = None
            if dxf_path:
                drawing = result.dxf_points if dxf_points and isinstance(result, ProfileResult) else result.dxf
            contents |= {"--dxf": drawing, "--csv": result.csv if csv_path else None}
            if pdf_path and isinstance(result, ProfileResult):
                contents["--pdf"] = result.pdf()
        if solid is not None:
            contents |= {"--stl": solid.stl if stl_path else None, "--step": solid.step if step_path else None,
                         "--flanks-stl": solid.flanks_stl if flanks_path else None}
        outputs.write({k: v for k, v in contents.items() if v is not None})
    if as_json:
        emit_json(result.to_dict())
    else:
        _report(result, console(stderr=outputs.uses_stdout))
    if not result.passed and not allow_infeasible:
        click.echo("camtool: the design is infeasible (see above); --allow-infeasible writes it anyway", err=True)
        raise click.exceptions.Exit(EXIT_CHECK_FAILED)
