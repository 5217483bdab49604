"""`camtool servo`: the NC feed drive that cuts the cam (book chapter 6)."""

from __future__ import annotations

import click

from .options import (
    finish_with_figure, fixed, fmt, force_option, json_option, key_value_table, plot_target, print_warnings,
    spec_argument,
)


def _report(job, out) -> None:
    from rich.table import Table

    d = job.to_dict()
    dr, mo = d["drive"], d["motor"]
    loop = "closed (a scale on the table)" if d["loop"] == "closed" else "semi-closed (the motor's encoder)"
    rows = [
        ("loop", loop),
        ("load inertia at the motor J_L (6.2.2)", f"{fmt(dr['load_inertia_kgm2'])} kg·m² "
         f"({dr['load_to_motor_inertia']:.3f} J_M)"),
        ("drive stiffness at the table k (Eq 6-7)", f"{fmt(dr['stiffness_N_per_um'])} N/µm"),
        ("natural frequency ω_n, damping ratio ξ (Eq 6-18)", f"{fmt(d['omega_n_rad_s'])} rad/s, {d['damping_ratio']:.4g}"),
        ("motor k_M, T_M, T_E (Eq 6-23)", f"{fmt(mo['k_M_rad_s_per_V'])} rad/s/V, {fmt(mo['T_M_s'] * 1000)} ms "
         f"({fmt(mo['T_M_loaded_s'] * 1000)} ms loaded), {fmt(mo['T_E_s'] * 1000)} ms"),
        ("velocity loop time constant (Eq 6-42)", f"{fmt(d['velocity_loop_time_constant_s'] * 1000)} ms"),
        ("system gain k_s (Eq 6-40), k_N", f"{fmt(d['system_gain_1_s'])} 1/s, {fmt(d['position_amplifier_gain_V_per_mm'])} V/mm"),
        ("bandwidth of the position loop", f"{fmt(d['bandwidth_rad_s'])} rad/s"),
        (f"following error at {d['feed_mm_min']:g} mm/min (Eq 6-38)", f"{fixed(d['following_error_mm'], 4)} mm"),
        ("start acceleration F·k_s (Eq 6-36)", f"{fmt(d['start_acceleration_m_s2'])} m/s²"),
        ("positioning error (Eq 6-43/6-44)", f"{fixed(d['positioning_error_mm'], 5)} mm against "
         f"{fmt(d['friction_at_table_N'])} N of friction; resolution {d['encoder_resolution_mm']:g} mm"),
        ("servo stiffness (Eq 6-48/6-49)", f"{fmt(d['servo_stiffness_N_per_um'])} N/µm"),
        ("motor speed, torque at the start", f"{fmt(d['motor_speed_rpm'])} r/min, {fmt(d['motor_torque_Nm'])} N·m"),
    ]
    c = d["contour"]
    if c is not None:
        rows.append((f"contour error, tightest arc r = {c['radius_mm']:.4g} mm ({c['where']})",
                     f"{c['error_mm']:.3g} mm (first order {c['first_order_error_mm']:.3g}); tolerance "
                     f"{c['tolerance_mm']:g} mm"))
    out.print(key_value_table("Feed drive (chapter 6)", rows))
    t = Table(title="Matching checks (6.5, Table 6-1)")
    for col in ("check", "value", "limit", "book", "result"):
        t.add_column(col, justify="right" if col == "value" else "left")
    for ch in d["checks"]:
        verdict = {True: "pass", False: "FAIL", None: "not evaluated"}[ch["passed"]]
        t.add_row(ch["name"], fmt(ch["value"]), ch["limit"], ch["reference"], verdict)
    out.print(t)
    print_warnings(d["warnings"], out)


@click.command()
@spec_argument
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False),
              help="Write the step response, the ramp's following error and the Bode plot (png, svg, pdf).")
@json_option
@force_option
def servo(spec: str, plot_path: str | None, as_json: bool, force: bool) -> None:
    """Analyse the NC feed drive of SPEC's servo section (book chapter 6): inertia, stiffness and
    damping referred to the motor, the mechanical and motor models, the system gain, following
    and positioning errors, servo stiffness, and the matching checks of 6.5 and Table 6-1.
    With a plate cam's machining section, the program is made and the contour error on its
    tightest arc compared with the fit's tolerance.

    A violated check is a warning, or a failure (exit 3) when servo.required names it; an
    unstable drive always fails.

    \b
    Example:
      camtool servo specs/feed-drive.yaml
      camtool servo specs/feed-drive.yaml --json --plot servo.png
    """
    from ..api import servo as servo_job
    outputs, figure_fmt = plot_target(plot_path, force, as_json)
    result = servo_job(spec)
    finish_with_figure(result, outputs, figure_fmt, _report, as_json)
