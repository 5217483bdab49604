"""Every rule that a command enforces as bad input (exit 2), run without the command's heavy
work, so that `camtool check` reports what `size`, `life`, `profile` and `gcode` would refuse.

Each rule has one home, in the module of the command that needs it; this module only calls
them: the sizing chain (timing, catalogue, configuration) and the life chain are cheap and run
whole; the cam's rules and the machining section's (its contour and plan, up to the fit), each
by its kind (kinds.registry.Kind.check, check_machining).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from ..errors import BadInput, CheckFailed
from ..kinds import registry
from ..spec.model import Spec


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
        from .jobs import sizing_of

        run(lambda: sizing_of(spec, base_dir))
    if spec.life is not None:
        from .jobs import life_of_spec

        run(lambda: life_of_spec(spec, base_dir))
    cam, machining = spec.cam, spec.machining
    if cam is not None:
        run(lambda: registry.of_cam(cam).check(spec, base_dir))
    if machining is not None:
        run(lambda: registry.of_machining(machining).check_machining(spec, base_dir))
    return list(dict.fromkeys(found))
