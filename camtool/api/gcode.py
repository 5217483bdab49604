"""The `gcode` job: from the machining section to a verified NC program. A plate cam (11.2):
its contour, the fitted job, the program in the dialect and its reading back; a barrel cam's
groove (machining.barrel, 11.1): the node table, the program and its closure; a roller-gear
cam (machining.roller_gear): the 4-axis generating program, its nodes, its deviation on the
pitch surface and the flanks its cutter leaves."""

from __future__ import annotations

import math
import os
from typing import TYPE_CHECKING

from ..errors import BadInput
from ..spec.model import BarrelCam, BarrelMachining, RollerGearCam, RollerGearMachining
from .results import GcodeResult
from ..jsondoc import jsonable
from .source import Source, SpecLike, about, open_spec

if TYPE_CHECKING:
    from ..dialects.base import Dialect
    from ..nc.blocks import Program
    from ..nc.plate import PlateJob
    from ..spec.model import PlateMachining, Spec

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
    src = open_spec(spec, base_dir)
    with about(src.label):
        m = src.spec.require("machining", command="gcode")
    name = dialect or m.dialect
    barrel = isinstance(m, BarrelMachining)
    generating = isinstance(m, RollerGearMachining)
    # the options' own faults (not the spec's): named by the option
    if not barrel and node_table:
        raise BadInput("--table: node tables are for barrel cams (machining.barrel); this spec mills "
                       + ("a roller-gear cam" if generating else "a plate cam"))
    if generating and integer_units:
        raise BadInput("--integer-units: the roller-gear program writes decimal words (degrees on A and B)")
    problem = m.dialect_problem(name)
    if problem:
        who = "--dialect" if dialect and dialect != m.dialect else f"{src.label}: machining.dialect"
        raise BadInput(f"{who} {name}: {problem}")
    with about(src.label):
        if barrel:
            return _barrel(src.spec, m, name, integer_units, node_table)
        if generating:
            return _roller_gear(src.spec, m)
        return _plate(src, m, name, arc_format, integer_units)


def _render(writer: Dialect, program: Program) -> str:
    try:
        return writer.render(program)
    except ValueError as exc:
        raise BadInput(f"machining.dialect: {exc}") from None


def plate_job(src: Source, m: PlateMachining, name: str, arc_format: str = "ij",
              integer_units: float | None = None) -> tuple[PlateJob, Dialect]:
    """(job, writer): the plate program of the machining section `m` for the dialect `name`,
    before it is written and read back (`gcode`, and the servo job, which needs its paths only)."""
    from ..dialects.base import get_dialect
    from ..nc.plate import build_plate_job, spec_contour

    contour = spec_contour(src.spec, m, src.base_dir)
    writer = get_dialect(name, arc_format=arc_format, integer_unit=integer_units)
    return build_plate_job(src.spec.name, contour, m, arcs=name != "bk211", resolution=writer.unit), writer


def _plate(src: Source, m: PlateMachining, name: str, arc_format: str, integer_units: float | None) -> GcodeResult:
    from ..dialects.base import count_blocks
    from ..verify.job import plate_failures, verify_plate

    job, writer = plate_job(src, m, name, arc_format, integer_units)
    text = _render(writer, job.program)
    report = verify_plate(text, job, integer_units, m.tolerance_mm, name, writer.unit)
    failures = plate_failures(report, m.tolerance_mm)
    document = {"dialect": name, "tolerance_mm": m.tolerance_mm, **report, "blocks": count_blocks(text),
                "passes": len(job.depths), "failures": failures}
    return GcodeResult(failures=tuple(failures), document=jsonable(document), program=text, job=job)


def _barrel(spec: Spec, m: BarrelMachining, name: str, integer_units: float | None,
            node_table: bool) -> GcodeResult:
    from ..dialects.base import count_blocks, get_dialect
    from ..motion.laws import law_of
    from ..nc.barrel import build_barrel_job
    from ..nc.barrel_nodes import groove_of, node_table_csv
    from ..verify.job import barrel_failures, verify_barrel

    cam = spec.cam
    assert isinstance(cam, BarrelCam)  # the spec model holds a barrel cam beside a barrel machining section
    cyl = groove_of(cam, m.barrel)
    job = build_barrel_job(spec.name, m, cyl, law_of(cam.motion))
    if name == "bk211":
        writer = get_dialect("bk211", unit=cyl.linear_unit_mm, rotary_unit=1.0 / cyl.rotary_pulses_per_deg)
        units = (cyl.linear_unit_mm, 1.0 / cyl.rotary_pulses_per_deg, cyl.linear_unit_mm)
    else:
        writer = get_dialect("fanuc", integer_unit=integer_units, incremental=True, rotary="A")
        units = (writer.unit,) * 3
    text = _render(writer, job.program)
    report = verify_barrel(text, job, name, units, m.cutter_diameter_mm, integer_words=bool(integer_units))
    failures = barrel_failures(report)
    document = {
        "dialect": name,
        "blocks": count_blocks(text),
        "nodes": len(job.table.rows),
        "x_pulses_total": report["x_pulses_total"],
        "table_pulses_total": report["table_pulses_total"],
        "closure": report["closure"],
        "max_deviation_mm": report["max_deviation_mm"],
        "deviation_bound_mm": report["deviation_bound_mm"],
        "width_gain_min_mm": job.gain_min_mm,
        "width_gain_max_mm": job.gain_max_mm,
        "groove_width_min_mm": job.width_min_mm,
        "groove_width_max_mm": job.width_max_mm,
        "cutter_radius_offset_mm": m.cutter_radius_offset_mm,
        "passes": job.passes,
        "rs274": report["rs274"],
        "failures": failures,
    }
    return GcodeResult(failures=tuple(failures), document=jsonable(document), program=text, job=job,
                       node_table_csv=node_table_csv(job.table.rows) if node_table else None)


def _roller_gear(spec: Spec, m: RollerGearMachining) -> GcodeResult:
    from ..dialects.base import count_blocks, get_dialect
    from ..geometry.roller_gear_design import roller_gear_geometry
    from ..nc.roller_gear import build_roller_gear_job
    from ..verify.roller_gear_cut import roller_gear_failures, verify_roller_gear

    assert isinstance(spec.cam, RollerGearCam)  # the spec model holds a roller-gear cam beside this section
    g = roller_gear_geometry(spec.cam)
    job = build_roller_gear_job(spec.name, m, g)
    # words fine enough that every pulse reads back as written: 10^decimals >= the pulses per degree
    # (equal: the pulses are the words' own step; more: a word is within half a pulse)
    finest = max(m.roller_gear.a_pulses_per_deg, m.roller_gear.b_pulses_per_deg)
    text = _render(get_dialect("fanuc", decimals=max(4, math.ceil(math.log10(finest) - 1e-12))), job.program)
    report = verify_roller_gear(text, job, g)
    failures = roller_gear_failures(report, m.tolerance_mm, m.cutter_diameter_mm, 2000.0 * g.roller_radius_m)
    document = {
        "dialect": "fanuc", "blocks": count_blocks(text), "tolerance_mm": m.tolerance_mm,
        "cutter_diameter_mm": m.cutter_diameter_mm,
        "passes": [{"flank": p.flank} for p in job.passes],
        "threads": [{"rollers": chain} for chain in job.chains],
        "rounding_mm": job.rounding_mm, **report, "failures": failures,
    }
    return GcodeResult(failures=tuple(failures), document=jsonable(document), program=text, job=job)
