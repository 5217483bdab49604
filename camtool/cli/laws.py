"""`camtool laws`: the motion-law library with characteristic values (book Tables 3-1, 3-2)."""

from __future__ import annotations

import click

from .options import console, emit_json, fmt, force_option, json_option, plot_target

_UNBOUNDED_KEYS = ("Cv", "Am_pos", "Am_neg", "AVmax", "AVmin", "Jm_pos", "Jm_neg")


def _parse_params(items: tuple[str, ...]) -> dict[str, float | str]:
    from ..errors import BadInput

    params: dict[str, float | str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            raise BadInput(f"--param {item!r}: write NAME=VALUE, e.g. --param F=0.3333")
        params[key.strip()] = value.strip()
    return params


def _record(law, chars) -> dict:
    rec = {"name": law.name, "title": law.definition.title, "source": law.definition.source}
    rec.update(chars.as_dict())
    rec["continuity"] = law.definition.continuity
    rec["unbounded"] = [k for k in _UNBOUNDED_KEYS if abs(rec[k]) == float("inf")]
    return rec


@click.command()
@click.argument("law_name", metavar="[LAW]", required=False)
@click.option("-p", "--param", "params", multiple=True, metavar="NAME=VALUE", help="Law parameter, e.g. F=0.3333.")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False),
              help="Draw S, v, a, j of LAW to a figure (.png, .jpg, .svg or .pdf).")
@json_option
@force_option
def laws(law_name: str | None, params: tuple[str, ...], plot_path: str | None, as_json: bool, force: bool) -> None:
    """List the motion laws with their characteristic values, or show one LAW.

    Values are computed from each law's definition: Cv = max v, Am = max/min a,
    AVmax = max(v·a), Jm = max/min j, and T, v where S = 0.25, 0.5, 0.75 (Tables 3-1, 3-2).
    --json prints one object, {"laws": [...]}, a record per law; unbounded values (the book's ∞)
    are null there and listed under "unbounded".

    \b
    Example:
      camtool laws
      camtool laws msc -p F=0.3333 --json
      camtool laws modified_sine --plot ms.png
    """
    from ..errors import BadInput
    from ..motion import get_law, law_names
    from ..motion.characteristics import characteristics

    if plot_path and not law_name:
        raise BadInput("--plot needs a LAW, e.g. camtool laws modified_sine --plot ms.png")
    if params and not law_name:
        raise BadInput("--param needs a LAW, e.g. camtool laws msc -p F=0.5")
    outputs, figure_fmt = plot_target(plot_path, force, as_json)
    try:
        selected = [get_law(law_name, **_parse_params(params))] if law_name else [get_law(n) for n in law_names()]
    except ValueError as exc:
        raise BadInput(str(exc)) from None
    rows = [(law, characteristics(law)) for law in selected]

    if figure_fmt is not None:
        from ..plots.motion import plot_law

        outputs.write({"--plot": plot_law(*rows[0], figure_fmt)})
        if outputs.uses_stdout:
            return

    if as_json:
        emit_json({"laws": [_record(law, c) for law, c in rows]})
        return
    from rich.table import Table

    table = Table(title="Motion laws (book Table 3-1, 3-2); values computed from the definitions")
    for col in ("law", "Cv", "Am+", "Am−", "(v·a)max", "Jm+", "Jm−", "T25", "v25", "T75", "v75"):
        table.add_column(col, justify="left" if col == "law" else "right")
    for law, c in rows:
        table.add_row(
            law.label(), fmt(c.Cv), fmt(c.Am_pos), fmt(c.Am_neg), fmt(c.AVmax), fmt(c.Jm_pos), fmt(c.Jm_neg),
            f"{c.T25:.5f}", f"{c.v25:.4f}", f"{c.T75:.5f}", f"{c.v75:.4f}",
        )
    out = console()
    out.print(table)
    if plot_path:
        out.print(f"wrote {plot_path}")
