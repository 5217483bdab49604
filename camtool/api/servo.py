"""The `servo` job: the feed drive of the spec's servo section (book chapter 6), and, with a
plate cam's machining section, the contour error its following error leaves on the program's
tightest arc."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

from ..jsondoc import jsonable
from .results import ServoResult
from .source import SpecLike, about, open_spec

if TYPE_CHECKING:
    from ..nc.plate import PlateJob
    from ..servo.analysis import ContourArc


def servo(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None) -> ServoResult:
    """Models, errors and matching checks of the servo section at servo.feed_mm_min (default
    machining.feed_mm_min). With a plate cam's machining section, its program is made (as
    `gcode` makes it, not read back: only its paths are needed) and the tool centre's tightest
    arc run through the model."""
    from ..servo.analysis import servo_analysis
    from ..spec.model import PlateMachining

    src = open_spec(spec, base_dir)
    with about(src.label):
        section = src.spec.require("servo", command="servo")
        m = src.spec.machining
        feed = section.feed_mm_min if section.feed_mm_min is not None else getattr(m, "feed_mm_min", None)
        assert feed is not None, "a servo section has a feed or a machining section (spec.model.Spec._sections_fit)"
        arc = None
        if isinstance(m, PlateMachining):
            from .gcode import plate_job

            arc = tightest_arc(plate_job(src, m, m.dialect)[0], m.tolerance_mm)
        analysis = servo_analysis(section, feed / 60_000.0, arc)
    return ServoResult(failures=tuple(analysis.failures), warnings=tuple(analysis.warnings),
                       document=jsonable(analysis.as_dict()), analysis=analysis)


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
