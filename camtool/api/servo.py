"""The `servo` job: the feed drive of the spec's servo section (book chapter 6), and, with a
plate cam's machining section, the contour error its following error leaves on the program's
tightest arc."""

from __future__ import annotations

import os

from ..jsondoc import jsonable
from .results import ServoResult
from .source import SpecLike, about, noted, open_spec


def servo(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None) -> ServoResult:
    """Models, errors and matching checks of the servo section at servo.feed_mm_min (default
    machining.feed_mm_min). With a machining section whose kind has one (a plate cam's),
    the tool centre's tightest arc of its program (made as `gcode` makes it, not read back: only
    its paths are needed) is run through the model."""
    from ..kinds import registry
    from ..servo.analysis import servo_analysis

    src = open_spec(spec, base_dir)
    with about(src.label):
        section = src.spec.require("servo", command="servo")
        m = src.spec.machining
        feed = section.feed_mm_min if section.feed_mm_min is not None else getattr(m, "feed_mm_min", None)
        assert feed is not None, "a servo section has a feed or a machining section (spec.model.Spec._sections_fit)"
        arc = registry.of_machining(m).contour_arc(src.spec, src.base_dir) if m is not None else None
        analysis = servo_analysis(section, feed / 60_000.0, arc)
    return noted(ServoResult(failures=tuple(analysis.failures), warnings=tuple(analysis.warnings),
                             document=jsonable(analysis.as_dict()), analysis=analysis), src.spec.deprecations)
