"""The library's jobs over one spec: `size`, `life` and `profile` (`gcode` has its own module).
Each takes a path, a mapping or a Spec, raises BadInput (exit 2) for bad input, and returns a
frozen result whose `failures` say whether the required checks pass (exit 0 or 3)."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import BadInput
from .results import LifeResult, ProfileResult, SizeResult
from ..jsondoc import jsonable
from .source import SpecLike, about, noted, open_spec

if TYPE_CHECKING:
    from ..life.analysis import LifeAnalysis
    from ..sizing.results import Sizing
    from ..spec.model import Indexer, IndexingCam, Spec


def size(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None, strict: bool = False) -> SizeResult:
    """Size the indexer (sections indexer, timing, load, life_h, catalogue; chapter 5). A value
    beyond what an indexer plausibly has (spec.plausible), and a renamed key the spec was read
    with (Spec.deprecations), are warnings, with `strict` bad input."""
    from ..spec.plausible import implausible

    src = open_spec(spec, base_dir)
    with about(src.label):
        odd = implausible(src.spec)
        if strict and (src.spec.deprecations or odd):
            raise BadInput((src.spec.deprecations + odd)[0])
        sizing = sizing_of(src.spec, src.base_dir)
    document = jsonable(sizing.as_dict())
    document["warnings"] = odd + list(document.get("warnings", []))
    return noted(SizeResult(failures=tuple(sizing.failures), warnings=tuple(odd) + tuple(sizing.warnings),
                            document=document, sizing=sizing), src.spec.deprecations)


def life(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None) -> LifeResult:
    """Follower, bearing, system and indexer life (section life, and the sizing sections for a
    follower's load history; chapter 4)."""
    src = open_spec(spec, base_dir)
    with about(src.label):
        analysis = life_of_spec(src.spec, src.base_dir)
    return noted(LifeResult(failures=tuple(analysis.failures), warnings=tuple(analysis.warnings),
                            document=jsonable(analysis.as_dict()), analysis=analysis), src.spec.deprecations)


def sizing_of(spec: Spec, base_dir: Path | None) -> Sizing:
    """`size_indexer` of the spec's indexer, its cam turning per index as its kind does (the
    kind's `cam_turns_per_index`: Eq 5-4, 5-5 for a parallel indexer, one turn for a barrel or
    roller-gear one). Without an indexer section, the indexing cam section is the indexer (its
    stops, index angle and law); with both, they must describe the same machine (BadInput naming
    both fields)."""
    from ..kinds import registry
    from ..sizing.selection import size_indexer
    from ..spec.model import Indexer, IndexingCam

    cam = spec.cam if isinstance(spec.cam, IndexingCam) else None
    indexer = spec.indexer
    name = indexer.kind if indexer is not None else cam.kind if cam is not None else None
    kind = registry.named(name) if name is not None else None
    if indexer is None and cam is not None and kind is not None:
        indexer = Indexer(kind=cam.kind, stops=cam.stops,
                          input_angle_deg=cam.index_angle_deg / kind.cam_turns_per_index(cam.stops), motion=cam.motion)
    elif indexer is not None and cam is not None and not indexer.oscillates:
        _agree(indexer, cam, kind.cam_turns_per_index(cam.stops) if kind is not None else 1.0)
    if indexer is None:
        spec.require("indexer", command="size")
    assert indexer is not None
    return size_indexer(spec, base_dir, indexer=indexer,
                        turns=kind.cam_turns_per_index(indexer.stops) if kind is not None and indexer.stops else None)


def _agree(indexer: Indexer, cam: IndexingCam, turns: float) -> None:
    """BadInput where the indexer and cam sections disagree on the machine they describe."""
    from ..motion.laws import law_of

    if indexer.kind != cam.kind:
        raise BadInput(f"indexer.kind: {indexer.kind}, but cam.kind is {cam.kind}; the two sections describe one "
                       "machine: make them agree (or leave the indexer section out: size reads the cam's)")
    if indexer.stops != cam.stops:
        raise BadInput(f"indexer.stops: {indexer.stops}, but cam.stops is {cam.stops}; make them agree (or leave the "
                       "indexer section out: size reads the cam's)")
    angle = cam.index_angle_deg / turns
    if indexer.input_angle_deg is not None and abs(indexer.input_angle_deg - angle) > 1e-6 * angle:
        raise BadInput(f"indexer.input_angle_deg: {indexer.input_angle_deg:g}, but cam.index_angle_deg "
                       f"{cam.index_angle_deg:g} at {turns:g} cam turns per index is an input angle of {angle:g}; "
                       "make them agree (or leave the indexer section out)")
    if indexer.motion is not None and law_of(indexer.motion).label() != law_of(cam.motion).label():
        raise BadInput(f"indexer.motion: {law_of(indexer.motion).label()}, but cam.motion is "
                       f"{law_of(cam.motion).label()}; make them agree (or leave the indexer section out)")


def life_of_spec(spec: Spec, base_dir: Path | None) -> LifeAnalysis:
    """`life_analysis` with the pressure history of the spec's own cam, made by its kind, when a
    follower's load history needs it."""
    from ..kinds import registry
    from ..life.analysis import life_analysis

    history = registry.of_cam(spec.cam).follower_pressure(spec.cam) if spec.cam is not None else None
    return life_analysis(spec, base_dir, history, lambda: sizing_of(spec, base_dir))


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
        return noted(kind.profile(src.spec, src.base_dir, solid=solid, step=step), src.spec.deprecations)
