"""Every rule that a command enforces as bad input (exit 2), run without the command's heavy
work, so that `camtool check` reports what `size`, `life`, `profile` and `gcode` would refuse.

Each rule has one home, in the module of the command that needs it; this module only calls
them: the sizing chain (timing, catalogue, configuration) and the life chain are cheap and run
whole; the cam's geometry rules; and the machining section's contour and plan, up to the fit.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from ..errors import BadInput, CheckFailed
from ..spec.model import (BarrelCam, BarrelMachining, ParallelCam, PlateMachining, RollerGearCam, RollerGearMachining,
                          Spec)


def preflight(spec: Spec, base_dir: Path | None = None) -> list[str]:
    """The bad-input messages the commands would give for this spec (empty when none)."""
    found: list[str] = []

    def run(rule: Callable[[], object]) -> None:
        try:
            rule()
        except BadInput as exc:
            found.append(str(exc))
        except CheckFailed:
            pass  # a failed result (exit 3), not bad input

    if not spec.missing_sections("size"):
        from ..sizing.selection import size_indexer

        run(lambda: size_indexer(spec, base_dir))
    if spec.life is not None:
        from .jobs import life_of_spec

        run(lambda: life_of_spec(spec, base_dir))
    cam = spec.cam
    if isinstance(cam, ParallelCam):  # barrel and roller-gear rules are all in their models
        from ..geometry.design import geometry_from_spec

        run(lambda: geometry_from_spec(cam))
        if cam.hub is not None:
            from ..geometry.design import check_hub, design_parallel

            run(lambda: check_hub(design_parallel(spec, base_dir), cam))
    if spec.machining is not None:
        run(lambda: _machining(spec, base_dir))
    return list(dict.fromkeys(found))


def _machining(spec: Spec, base_dir: Path | None) -> None:
    m, cam = spec.machining, spec.cam
    if isinstance(m, RollerGearMachining):
        from ..geometry.roller_gear_design import roller_gear_geometry
        from ..nc.roller_gear import build_roller_gear_job

        assert isinstance(cam, RollerGearCam)  # the spec model holds one beside this section
        build_roller_gear_job(spec.name, m, roller_gear_geometry(cam))
        return
    if isinstance(m, BarrelMachining):
        from ..motion.laws import law_of
        from ..nc.barrel import build_barrel_job
        from ..nc.barrel_nodes import groove_of

        assert isinstance(cam, BarrelCam)  # the spec model holds one beside this section
        build_barrel_job(spec.name, m, groove_of(cam, m.barrel), law_of(cam.motion))
        return
    from ..dialects.base import get_dialect
    from ..nc.plate import plan_plate_job, spec_contour

    assert isinstance(m, PlateMachining)  # the caller has a machining section
    plan_plate_job(spec_contour(spec, m, base_dir), m, get_dialect(m.dialect).unit)
