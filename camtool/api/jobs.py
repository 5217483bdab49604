"""The library's jobs over one spec: `size`, `life` and `profile` (`gcode` has its own module).
Each takes a path, a mapping or a Spec, raises BadInput (exit 2) for bad input, and returns a
frozen result whose `failures` say whether the required checks pass (exit 0 or 3)."""

from __future__ import annotations

import os

from .results import LifeResult, ProfileResult, SizeResult, jsonable
from .source import SpecLike, about, open_spec


def _computed(spec: SpecLike, base_dir, compute):
    """`compute(spec, base_dir)` over the validated spec, its messages naming the spec's file."""
    src = open_spec(spec, base_dir)
    with about(src.label):
        return compute(src.spec, src.base_dir)


def size(spec: SpecLike, base_dir: str | os.PathLike[str] | None = None) -> SizeResult:
    """Size the indexer (sections indexer, timing, load, life_h, catalog; chapter 5)."""
    from ..sizing.selection import size_indexer

    sizing = _computed(spec, base_dir, size_indexer)
    return SizeResult(failures=tuple(sizing.failures), warnings=tuple(sizing.warnings),
                      document=jsonable(sizing.as_dict()), sizing=sizing)


def life(spec: SpecLike, base_dir: str | os.PathLike[str] | None = None) -> LifeResult:
    """Follower, bearing, system and indexer life (section life, and the sizing sections for a
    follower's load history; chapter 4)."""
    from ..life.analysis import life_analysis

    analysis = _computed(spec, base_dir, life_analysis)
    return LifeResult(failures=tuple(analysis.failures), warnings=tuple(analysis.warnings),
                      document=jsonable(analysis.as_dict()), analysis=analysis)


def profile(spec: SpecLike, base_dir: str | os.PathLike[str] | None = None) -> ProfileResult:
    """Synthesise, check and verify by simulation the plates of the cam section (3.3.1)."""
    from ..geometry.design import design_parallel

    design = _computed(spec, base_dir, design_parallel)
    d = design.as_dict()
    return ProfileResult(failures=tuple(design.failures), warnings=tuple(d["warnings"]), document=jsonable(d),
                         design=design)
