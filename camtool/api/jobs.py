"""The library's jobs over one spec: `size`, `life` and `profile` (`gcode` has its own module).
Each takes a path, a mapping or a Spec, raises BadInput (exit 2) for bad input, and returns a
frozen result whose `failures` say whether the required checks pass (exit 0 or 3)."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

from ..errors import BadInput
from .results import LifeResult, ProfileResult, SizeResult
from ..jsondoc import jsonable
from .source import SpecLike, about, open_spec

if TYPE_CHECKING:
    from ..life.analysis import LifeAnalysis
    from ..spec.model import Spec


_T = TypeVar("_T")


def _computed(spec: SpecLike, base_dir: str | os.PathLike[str] | None,
              compute: Callable[[Spec, Path | None], _T]) -> _T:
    """`compute(spec, base_dir)` over the validated spec, its messages naming the spec's file."""
    src = open_spec(spec, base_dir)
    with about(src.label):
        return compute(src.spec, src.base_dir)


def size(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None, strict: bool = False) -> SizeResult:
    """Size the indexer (sections indexer, timing, load, life_h, catalogue; chapter 5). A value
    beyond what an indexer plausibly has (spec.plausible) is a warning, with `strict` bad input."""
    from ..sizing.selection import size_indexer
    from ..spec.plausible import implausible

    src = open_spec(spec, base_dir)
    with about(src.label):
        odd = implausible(src.spec)
        if strict and odd:
            raise BadInput(odd[0])
        sizing = size_indexer(src.spec, src.base_dir)
    document = jsonable(sizing.as_dict())
    document["warnings"] = odd + list(document.get("warnings", []))
    return SizeResult(failures=tuple(sizing.failures), warnings=tuple(odd) + tuple(sizing.warnings),
                      document=document, sizing=sizing)


def life(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None) -> LifeResult:
    """Follower, bearing, system and indexer life (section life, and the sizing sections for a
    follower's load history; chapter 4)."""
    analysis = _computed(spec, base_dir, life_of_spec)
    return LifeResult(failures=tuple(analysis.failures), warnings=tuple(analysis.warnings),
                      document=jsonable(analysis.as_dict()), analysis=analysis)


def life_of_spec(spec: Spec, base_dir: Path | None) -> LifeAnalysis:
    """`life_analysis` with the pressure history of the spec's own cam, made by its kind, when a
    follower's load history needs it."""
    from ..kinds import registry
    from ..life.analysis import life_analysis

    history = registry.of_cam(spec.cam).follower_pressure(spec.cam) if spec.cam is not None else None
    return life_analysis(spec, base_dir, history)


def profile(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None, solid: bool = True,
            step: bool = False, artefacts: Sequence[str] = ()) -> ProfileResult:
    """Design, check and verify the spec's cam section by its kind (camtool/kinds/): the plates of
    a parallel cam synthesised and the mechanism simulated (3.3.1), a barrel cam's groove
    (3.3.2-3.3.4) or a roller-gear cam's ribs (3.3.5-3.3.6) checked and, with `solid`, its solid
    made and verified by carrying the rollers through a cam turn against it; with `step`, also
    its B-rep for a STEP file (needs camtool[cad]), checked against the mesh. `artefacts` names
    what the caller will take of the result (kinds.results.ARTEFACTS: "dxf", "stl", ...), so
    that one the kind does not make is refused (BadInput) before the work."""
    from ..kinds import registry

    src = open_spec(spec, base_dir)
    with about(src.label):
        cam = src.spec.require("cam", command="profile")
        kind = registry.of_cam(cam)
        made = kind.profile_result
        if made is None:
            raise BadInput(f"cam.kind: {kind.name} has no design (camtool profile)")
    made.check_artefacts(tuple(artefacts) + (("step",) if step else ()))  # the options', not the spec's
    with about(src.label):
        return kind.profile(src.spec, src.base_dir, solid=solid, step=step)
