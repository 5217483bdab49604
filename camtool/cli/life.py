"""`camtool life`: follower, bearing and indexer life (book chapter 4)."""

from __future__ import annotations

import click

from .options import finish, json_option, print_warnings, spec_argument


def _report(job, out) -> None:
    from rich.table import Table

    result = job.analysis
    d = result.as_dict()  # the numbers as computed (inf stays inf)
    f = d["factors"]
    out.print(
        f"factors: a1 {f['a1']:.3f} (reliability), a2 {f['a2']:g} (material), a4 {f['a4']:.3g} (clearance), "
        f"f_t {f['f_t']:.3g} (temperature), f_H {f['f_H']:.3g} (hardness)"
        + (f", oil {f['viscosity_cSt']:.3g} cSt" if f["viscosity_cSt"] is not None else "")
    )
    t = Table(title="Component lives (L10 at 90 %, adjusted = a1 a2 a3 L10)")
    for col in ("component", "C N", "P N", "load from", "n r/min", "L10 10⁶ rev", "L10 h", "fn", "fh", "a3", "adjusted h"):
        t.add_column(col, justify="left" if col in ("component", "load from") else "right")
    for c in result.components:
        t.add_row(c.name, f"{c.dynamic_rating_N:.0f}", f"{c.equivalent_load_N:.0f}", c.load_source, f"{c.speed_rpm:g}",
                  f"{c.L10_rev:.4g}", f"{c.L10_h:,.0f}", f"{c.fn:.3f}", f"{c.fh:.3f}", f"{c.a3:.2f}",
                  f"{c.adjusted_life_h:,.0f}")
    out.print(t)
    need = f" (required {result.required_life_h:,.0f} h)" if result.required_life_h is not None else ""
    out.print(f"[bold]system life[/bold] (Eq 4-6): {result.system_life_h:,.0f} h{need}, limited by "
              f"{result.limiting_component}")
    for c in result.components:
        if c.equivalent_load_book:
            b = c.equivalent_load_book
            out.print(
                f"{c.name}: equivalent load over the cycle (Eq 4-12) {c.equivalent_load_N:.0f} N; the book's "
                f"two-level forms with the peak {b['peak_index_load_N']:.0f} N: Eq 4-13 {b['eq_4_13_N']:.0f} N, "
                f"Eq 4-15 {b['eq_4_15_N']:.0f} N"
            )
    if result.hertz:
        h = result.hertz
        out.print(f"Hertz pressure (Eq 4-7): {h['pressure_MPa']:.0f} MPa at {h['load_N']:.0f} N, half-width "
                  f"{h['half_width_mm']:.3f} mm; allowable {h['allowable_MPa']:.0f} MPa, margin {h['margin']:.2f}")
    if result.indexer:
        i = result.indexer
        line = (f"indexer {i['size']} (Eq 4-16): rated {i['rated_torque_Nm']:.4g} N·m against {i['load_torque_Nm']:.4g} "
                f"N·m, life {i['life_h']:.4g} h")
        if i["required_life_h"]:
            line += (f"; for {i['required_life_h']:g} h it needs {i['required_rated_torque_Nm']:.4g} N·m: "
                     f"{i['size_for_required_life'] or 'no catalogue size'}")
        out.print(line)
    print_warnings(result.warnings, out)


@click.command()
@spec_argument
@json_option
def life(spec: str, as_json: bool) -> None:
    """Life of cam followers, bearings and the indexer (book chapter 4).

    Reads the life section of SPEC; a cam follower whose equivalent_load_N is omitted takes
    its load history from the sizing sections (indexer, timing, load) and life.follower.
    Exits 3 when the system life falls short of life_h (naming the rating the limiting part
    needs) or the Hertz pressure exceeds the allowable.

    \b
    Example:
      camtool life specs/rotary-table-life.yaml
      camtool life specs/rotary-table-life.yaml --json
    """
    from ..api import life as life_job

    finish(life_job(spec), _report, as_json)
