"""`camtool size`: indexer selection of book chapter 5, in SI, with the book comparison."""

from __future__ import annotations

import click

from .options import finish, json_option, key_value_table, print_warnings, spec_argument


def _print_report(job, out) -> None:
    from rich.table import Table

    result = job.sizing
    d = result.as_dict()  # the numbers as computed (inf stays inf)
    c = result.cycle
    co = result.coefficients
    rows = [
        ("input angle of one index β", f"{d['input_angle_deg']:.1f}°  (cam {d['cam_angle_per_index_deg']:.1f}° per index)"),
        ("output angle per index τh", f"{d['output_angle_per_index_deg']:.2f}°"),
        ("index time t1", f"{c.index_time_s:.4g} s"),
        ("index rate n_u / input speed n_e", f"{c.index_rate_per_min:.2f} /min / {c.input_speed_rpm:.2f} r/min"),
        ("motion law", f"{co.law}  (coefficients from the {co.source})"),
        ("Cv / Ca / k", f"{co.Cv:.4f} / {co.Ca:.4f} / {co.k:.4f}"),
        ("ω_max / α_max", f"{result.omega_max_rad_s:.4g} rad/s / {result.alpha_max_rad_s2:.4g} rad/s²"),
        ("life factor Cd", f"{result.life_factor:.4f}"),
    ]
    out.print(key_value_table("Cycle and cam", rows))

    inertia = Table(title=f"Inertia at the output, J_T = {result.inertia_kgm2:.5g} kg·m²")
    for col in ("body", "shape", "count", "side", "J kg·m²"):
        inertia.add_column(col, justify="right" if col in ("count", "J kg·m²") else "left")
    for p in result.inertia_parts:
        inertia.add_row(p["name"], p["shape"], str(p["count"]), p["side"], f"{p['inertia_kgm2']:.5g}")
    out.print(inertia)

    cmp = result.book_comparison["quantities"]
    t = result.torques
    tor = Table(title="Torques (N·m) and power, with the book's arithmetic beside them")
    for col in ("quantity", "camtool (SI)", "book method", "book printed", "why they differ"):
        tor.add_column(col, justify="left" if col in ("quantity", "why they differ") else "right", overflow="fold")

    def book(key):
        q = cmp[key]
        printed = "" if q["printed"] is None else f"{q['printed']:g}"
        return f"{q['book_method']:.3f}", printed, q["reason"]

    lines = [
        ("inertia M_J", t.inertia, "M_J"),
        ("friction M_F", t.friction, None),
        ("external, index M_L", t.external, None),
        ("dynamic M_D", t.dynamic, "M_D"),
        ("dwell M_P", t.dwell, None),
        ("design M_V = max(M_D, M_P)·Cd", t.design, "M_V"),
        ("internal inertia M_1", t.internal_inertia, None),
        ("input peak M_e", t.input_peak, "M_e"),
    ]
    for label, value, key in lines:
        tor.add_row(label, f"{value:.2f}", *(book(key) if key else ("", "", "")))
    tor.add_row("power P (kW)", f"{result.power_W / 1000:.3f}", *book("P_kW"))
    out.print(tor)

    s = result.selection
    if s is not None:
        fixed = " (fixed by indexer.size)" if s.fixed else ""
        out.print(
            f"[bold]selection[/bold]: {s.designation}{fixed}: rated {s.rated_torque_Nm:.4g} N·m at "
            f"{c.index_rate_per_min:.1f} index/min against M_V {t.design:.4g} N·m, margin {s.margin:.3f}; "
            f"static limit {s.static_torque_Nm:.4g} N·m against M_P {t.dwell:.4g} N·m"
        )
    bc = result.book_comparison
    if bc.get("book_size"):
        out.print(f"book selected {bc['book_size']}; camtool selects {bc['camtool_size']}"
                  + (f": {bc['size_reason']}" if bc.get("size_reason") else ""))
    for note in bc.get("notes", []):
        out.print(f"book note: {note}")
    print_warnings(job.warnings, out)


@click.command()
@spec_argument
@click.option("--strict", is_flag=True, help="Refuse a value beyond what an indexer plausibly has (a 40 m body, "
              "a 5000 r/min input), and a renamed key of an earlier spec, instead of warning.")
@json_option
def size(spec: str, strict: bool, as_json: bool) -> None:
    """Size an indexer: torques, input torque, power and catalogue size (book chapter 5).

    Reads the sections indexer, timing, load, life_h and catalogue of SPEC. Everything is
    computed in SI; the book's own arithmetic (with its daN·m / N·m mix-up and the 974
    divisor) is shown beside it in a book comparison.

    The built-in catalogue `cf3` has ESTIMATED ratings, not vendor data (see its file,
    camtool/data/cf3.yaml); give a vendor catalogue file with `catalogue: path.yaml`.

    Exits 3 when no catalogue size carries the load, or a size fixed with indexer.size does not.

    \b
    Example:
      camtool size specs/book-5.12-ex1.yaml
      camtool size specs/book-5.12-ex2.yaml --json
    """
    from ..api import size as size_job

    finish(size_job(spec, strict=strict), _print_report, as_json)
