"""The form of a job's report for people, which the CLI renders: a headline, tables of rows of
text, and lines of advice; and the number formats they share. Each kind's result writes its own
report (camtool/kinds/), so that the CLI only prints."""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Table:
    """Rows of text under a title: with `columns` a table with a header, every column
    right-aligned; without, rows of (what, value)."""

    title: str
    rows: tuple[tuple[str, ...], ...]
    columns: tuple[str, ...] = ()


@dataclass(frozen=True)
class Report:
    """What `camtool profile` prints of a design: the headline, its tables, then (after the
    result's failures) the advice, then the result's warnings."""

    headline: str
    tables: tuple[Table, ...] = ()
    advice: tuple[str, ...] = field(default=())


def fmt(value: float | None, digits: int = 4) -> str:
    """A number for a table: 'inf' for unbounded values, else `digits` significant digits."""
    if value is None:
        return "-"
    if isinstance(value, float) and math.isinf(value):
        return "∞" if value > 0 else "-∞"
    return f"{value:.{digits}g}"


def fixed(value: float | None, decimals: int) -> str:
    """A JSON number with `decimals` places, or "-" where the document has none (JSON's null: a
    value that was not finite, such as the deviation of a wall the program never reached)."""
    return "-" if value is None else f"{value:.{decimals}f}"


def rs274_line(rs: dict) -> str:
    """One line for people on what LinuxCNC's rs274 made of a program."""
    if "skipped" in rs:
        return f"rs274: not run: {rs['skipped']}"
    return "rs274: accepted" if rs["accepted"] else f"rs274: REJECTED: {rs['message']}"
