"""`camtool analyze`: a test rig's measurements of an indexer (book chapters 9-10)."""

from __future__ import annotations

import click

from .options import finish_with_figure, fmt, force_option, json_option, key_value_table, plot_target


def _report(job, out) -> None:
    from rich.table import Table

    d = job.to_dict()
    de, dv = d["displacement_error"], d["derivatives"]
    phase = f"{d['phase_deg']:.3f}° ({'fitted' if d['phase_fitted'] else 'given'})"
    rows = [
        ("rows, in the dwells", f"{d['rows']}, {d['dwell_rows']} (each dwell less {d['dwell_margin']:.0%} at either end)"),
        ("theory", f"{d['law']}, {d['stops']} stops, index over {d['index_angle_deg']:g}° of the input"),
        ("where an index starts (input)", phase),
        ("displacement error, largest / rms", f"{fmt(de['max_abs_arcsec'])}\" / {fmt(de['rms_arcsec'])}\""),
        ("mean, σ (Bessel, Eq 10-18) of the dwell errors", f"{d['mean_arcsec']:.3f}\", {d['sigma_arcsec']:.3f}\""),
        ("random part σ (each station's mean off)", f"{d['random_sigma_arcsec']:.3f}\""),
        (f"outliers (Grubbs, α = {d['alpha']:g})", ", ".join(f"line {n}" for n in d["outliers"]) or "none"),
        ("periodic systematic error (Abbe, Eq 10-9)", "not evaluated" if d["abbe"] is None else
         f"{'yes' if d['periodic_error'] else 'no'} ({d['abbe']['value']:.3g} against {d['abbe']['bound']:.3g}; "
         f"the book's bound {d['abbe']['book_bound']:.3g})"),
        ("progressive systematic error (Malikov, Eq 10-10)", "not evaluated" if d["malikov"] is None else
         f"{'yes' if d['progressive_error'] else 'no'} (D = {d['malikov']['value']:.4g}\" against "
         f"{d['malikov']['bound']:.4g}\")"),
        ("normal (χ², 10.2.3)", "not evaluated" if d["normal"] is None else
         f"{'yes' if d['normal'] else 'no'} (χ² {d['chi2']:.4g}, {d['chi2_dof']} dof, p = {d['p_value']:.3g})"),
        ("skewness, excess kurtosis", f"{fmt(d['skewness'], 3)}, {fmt(d['excess_kurtosis'], 3)}"),
        ("indexing accuracy (stop positions about their mean)", f"±{d['indexing_accuracy_arcsec']:.2f}\""),
        ("largest error of one index", f"{fmt(d['index_step_error_arcsec'])}\""),
    ]
    if "skipped" not in dv:
        rows.append((f"velocity / acceleration / jerk peaks, Savitzky-Golay {dv['window_deg']:.3g}°", " / ".join(
            f"{fmt(dv[k]['peak_measured'])} ({fmt(dv[k]['peak_theory'])})" for k in ("velocity", "acceleration", "jerk"))
            + " measured (theory)"))
    out.print(key_value_table("Indexer accuracy (chapters 9-10), arc-seconds on the output", rows))
    t = Table(title="Stations (dwell positioning error)")
    for col in ("station", "dwells", "rows", "mean \"", "σ \""):
        t.add_column(col, justify="right")
    for s in d["stations"]:
        t.add_row(str(s["station"]), str(s["dwells"]), str(s["rows"]), f"{s['mean_arcsec']:.2f}", fmt(s["sigma_arcsec"], 3))
    out.print(t)
    ci = Table(title="Confidence intervals of the dwell errors (Eq 10-15)")
    for col in ("level %", "k", "mean ± kσ \""):
        ci.add_column(col, justify="right")
    for c in d["confidence_intervals_arcsec"]:
        ci.add_row(f"{c['level_pct']:g}", f"{c['k']:.4f}", f"{c['low']:.2f} .. {c['high']:.2f}")
    out.print(ci)
    for w in d["warnings"]:
        out.print(f"[yellow]note[/yellow]: {w}")


@click.command()
@click.argument("data", type=click.Path(dir_okay=False, path_type=str))
@click.option("--spec", "spec", required=True, type=click.Path(dir_okay=False, path_type=str),
              help="The indexer the rig measured: its cam section, or its indexer section.")
@click.option("--phase-deg", type=float, default=None, help="The input angle where an index starts [default: fitted].")
@click.option("--alpha", type=click.Choice(["0.05", "0.01"]), default="0.05", show_default=True,
              help="Grubbs' risk and the χ² test's level (10.2.1).")
@click.option("--dwell-margin", type=float, default=0.1, show_default=True,
              help="The share of each dwell left out at either end (the settling after an index).")
@click.option("--window-deg", type=float, default=None,
              help="The Savitzky-Golay window of the derivatives [default: a tenth of the index angle].")
@click.option("--tolerance-arcsec", type=float, default=None,
              help="Exit 3 when the indexing accuracy exceeds ± this.")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False),
              help="Write measured against theory, the error curve and the histogram (png, svg, pdf).")
@json_option
@force_option
def analyze(data: str, spec: str, phase_deg: float | None, alpha: str, dwell_margin: float, window_deg: float | None,
            tolerance_arcsec: float | None, plot_path: str | None, as_json: bool, force: bool) -> None:
    """Analyse a test rig's measurements of an indexer (book chapters 9-10).

    DATA is a CSV file with the header input_deg,output_deg and one row per reading: decimal
    degrees, or degrees, minutes and seconds (90°00'12.3" or 90:00:12.3); '#' lines are
    comments. The theory is the law, index angle and stops of SPEC. Reports the displacement
    error, velocity, acceleration and jerk by Savitzky-Golay, each station's dwell error, the
    indexing accuracy, and the statistics of chapter 10: mean and Bessel's σ, Grubbs' outliers,
    Abbe's and Malikov's criteria, the χ² test of normality, skewness, kurtosis and confidence
    intervals.

    \b
    Example:
      camtool analyze specs/rig/parallel-4stop-rig.csv --spec specs/parallel-4stop.yaml
      camtool analyze specs/rig/parallel-4stop-rig.csv --spec specs/parallel-4stop.yaml --json --plot rig.png
    """
    from ..api import analyze as analyze_job
    outputs, figure_fmt = plot_target(plot_path, force, as_json)
    result = analyze_job(data, spec, phase_deg=phase_deg, alpha=float(alpha), dwell_margin=dwell_margin,
                         window_deg=window_deg, tolerance_arcsec=tolerance_arcsec)
    finish_with_figure(result, outputs, figure_fmt, _report, as_json)
