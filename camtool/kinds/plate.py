"""The plate cam's NC job (book 11.2): a contour (a plate of the spec's cam, a list curve or
lines and arcs) fitted within the tolerance, milled beside the cutter, the program read back and
measured against the true walls (and run through LinuxCNC's rs274 where it is installed)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ..jsondoc import jsonable
from ..report import fixed, rs274_line
from ..spec.model import PlateMachining
from .registry import GcodeOptions, KindBase, of_cam, own, register
from .results import GcodeResult

if TYPE_CHECKING:
    from ..dialects.base import Dialect
    from ..fitting.contour import Contour
    from ..nc.plate import PlateJob
    from ..servo.analysis import ContourArc
    from ..spec.model import Spec


@dataclass(frozen=True, kw_only=True)
class PlateGcodeResult(GcodeResult):
    """`gcode` of a plate cam (11.2): the program, its walls and their measured deviations."""

    job: PlateJob

    def summary(self, headline: str) -> list[str]:
        d = self.document
        walls = ", ".join(f"{w['wall']} {fixed(w['max_deviation_mm'], 5)}" for w in d["walls"])
        lines = [f"{headline}: {d['cut']} cut, {d['blocks']} blocks, {d['arcs']} arcs and {d['lines']} lines per "
                 f"pass, {d['passes']} depth passes; deviation {walls} mm (tolerance {d['tolerance_mm']:g}); "
                 f"path {fixed(d['path_length_mm'], 1)} mm, {fixed(d['machining_time_s'], 0)} s"]
        if d["registers"]:
            lines.append("offset registers: " + ", ".join(f"{k} = {v:.4f} mm" for k, v in d["registers"].items()))
        return lines + [rs274_line(d["rs274"])]


def spec_contour(spec: Spec, m: PlateMachining, base_dir: Path | None = None) -> Contour:
    """The contour the spec's machining section names, in mm: a plate of its cam (source: cam1 |
    cam2, made by the cam's kind), a list curve (points, densified to its parabolic interpolant)
    or lines and arcs; BadInput (exit 2) when it cannot be made."""
    from ..fitting.contour import Contour, contour_from_elements

    c = m.contour
    if c.source:
        assert spec.cam is not None  # the spec model holds a cam beside a contour source (cam_problem)
        return of_cam(spec.cam).plate_contour(spec, base_dir, c.source, m.tolerance_mm)
    if c.points:
        from ..fitting.newton import densify

        # the list curve's true shape is its parabolic interpolant (appendix 1), sampled finely
        return Contour.from_points(densify(c.points, m.tolerance_mm * 0.02))
    assert c.start is not None and c.elements is not None  # ContourSection holds one of the three
    return contour_from_elements(c.start, c.elements)


def plate_job(spec: Spec, base_dir: Path | None, name: str, arc_format: str = "ij",
              integer_units: float | None = None) -> tuple[PlateJob, Dialect]:
    """(job, writer): the plate program of the spec's machining section for the dialect `name`,
    before it is written and read back (`gcode`, and the servo job, which needs its paths only)."""
    from ..dialects.base import get_dialect
    from ..nc.plate import build_plate_job

    m = own(spec.machining, PlateMachining)
    contour = spec_contour(spec, m, base_dir)
    writer = get_dialect(name, arc_format=arc_format, integer_unit=integer_units)
    return build_plate_job(spec.name, contour, m, arcs=name != "bk211", resolution=writer.unit), writer


def tightest_arc(job: PlateJob, tolerance_mm: float) -> ContourArc | None:
    """The smallest arc the tool centre runs along a wall of the plate program `job`: the
    programmed path offset by the register under compensation (fitting.path.offset_path)."""
    from ..fitting.path import Arc, offset_path
    from ..servo.analysis import ContourArc

    best: tuple[float, str] | None = None
    for wall in job.walls:
        tool = (offset_path(wall.elements, wall.offset_mm, wall.side) if wall.side and wall.offset_mm > 0
                else wall.elements)
        for i, e in enumerate(tool):
            if isinstance(e, Arc) and (best is None or e.radius < best[0]):
                best = (e.radius, f"{wall.name}, element {i + 1}")
    if best is None:
        return None
    return ContourArc(radius_m=best[0] / 1000.0, tolerance_m=tolerance_mm / 1000.0, where=best[1])


class Plate(KindBase):
    name = "plate"
    machining_section = PlateMachining

    def gcode(self, spec: Spec, base_dir: Path | None, options: GcodeOptions) -> PlateGcodeResult:
        """The contour's program, read back and measured against the true walls."""
        from ..dialects.base import count_blocks, render
        from ..verify.job import plate_failures, verify_plate

        m, name, integer_units = own(spec.machining, PlateMachining), options.dialect, options.integer_units
        job, writer = plate_job(spec, base_dir, name, options.arc_format, integer_units)
        text = render(writer, job.program)
        report = verify_plate(text, job, integer_units, m.tolerance_mm, name, writer.unit)
        failures = plate_failures(report, m.tolerance_mm)
        document = {"dialect": name, "tolerance_mm": m.tolerance_mm, **report, "blocks": count_blocks(text),
                    "passes": len(job.depths), "failures": failures}
        return PlateGcodeResult(failures=tuple(failures), document=jsonable(document), program=text, job=job)

    def check_machining(self, spec: Spec, base_dir: Path | None) -> None:
        """The contour and the plate's plan, up to the fit."""
        from ..dialects.base import get_dialect
        from ..nc.plate_plan import plan_plate_job

        m = own(spec.machining, PlateMachining)
        plan_plate_job(spec_contour(spec, m, base_dir), m, get_dialect(m.dialect).unit)

    def contour_arc(self, spec: Spec, base_dir: Path | None) -> ContourArc | None:
        """The tool centre's tightest arc of the program in the section's own dialect."""
        m = own(spec.machining, PlateMachining)
        return tightest_arc(plate_job(spec, base_dir, m.dialect)[0], m.tolerance_mm)


KIND = register(Plate())
