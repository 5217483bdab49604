"""The `gcode` job: from the machining section to a verified NC program, by the section's kind
(camtool/kinds/): a plate cam (11.2): its contour, the fitted job, the program in the dialect
and its reading back; a barrel cam's groove (machining.barrel, 11.1): the node table, the
program and its closure; a roller-gear cam (machining.roller_gear): the 4-axis generating
program, its nodes, its deviation on the pitch surface and the flanks its cutter leaves."""

from __future__ import annotations

import math
import os

from ..errors import BadInput
from .results import GcodeResult
from .source import Source, SpecLike, about, noted, open_spec

#: The least increments `integer_units` accepts [mm]: IS-C (0.0001) to a whole millimetre.
INTEGER_UNIT_RANGE_MM = (1e-4, 1.0)


def check_integer_unit(value: float | None) -> float | None:
    """`integer_units`: None (decimal words) or a finite least increment within
    INTEGER_UNIT_RANGE_MM; BadInput otherwise."""
    lo, hi = INTEGER_UNIT_RANGE_MM
    if value is not None and not (math.isfinite(value) and lo <= value <= hi):
        raise BadInput(f"the least increment must be a number from {lo:g} to {hi:g} mm, got {value:g}")
    return value


def gcode(spec: SpecLike, *, dialect: str | None = None, arc_format: str = "ij", integer_units: float | None = None,
          node_table: bool = False, base_dir: str | os.PathLike[str] | None = None) -> GcodeResult:
    """The NC program of the spec's machining section, read back and measured against the true
    profile (and run through LinuxCNC's rs274 where it is installed).

    `dialect` overrides machining.dialect (fanuc | bk211); `arc_format` is "ij" or "r";
    `integer_units` gives integer least-increment words (mm); `node_table` also makes a barrel
    cam's node table (Table 11-1) as CSV. Raises BadInput for bad input and CheckFailed when no
    program can be made (a gouge, no room for a lead); a program made but out of tolerance
    comes back with its `failures`."""
    check_integer_unit(integer_units)
    from ..dialects import DIALECTS

    if dialect is not None and dialect not in DIALECTS:
        raise BadInput(f"dialect: {dialect!r} is not a dialect camtool writes; use one of {', '.join(sorted(DIALECTS))}")
    if arc_format not in ("ij", "r"):
        raise BadInput(f"arc_format: 'ij' or 'r', not {arc_format!r}")
    from ..kinds.registry import GcodeOptions, of_machining

    src = open_spec(spec, base_dir)
    with about(src.label):
        m = src.spec.require("machining", command="gcode")
    name = dialect or m.dialect
    problem = m.dialect_problem(name)  # the options' own faults (not the spec's): named by the option
    changed = m.for_dialect(name) if problem and dialect and dialect != m.dialect else None
    if problem and changed is None:
        who = "--dialect" if dialect and dialect != m.dialect else f"{src.label}: machining.dialect"
        raise BadInput(f"{who} {name}: {problem}")
    note = ""
    if changed is not None:  # the override, where the program can be made: the section as it writes it
        m, note = changed
        src = Source(src.spec.model_copy(update={"machining": m}), src.base_dir, src.label)
    kind = of_machining(m)
    options = GcodeOptions(dialect=name, arc_format=arc_format, integer_units=integer_units, node_table=node_table)
    refused = kind.option_problem(options)
    if refused:
        raise BadInput(refused)
    with about(src.label):
        result = kind.gcode(src.spec, src.base_dir, options)
    return noted(result, [*src.spec.deprecations, *([note] if note else [])])
