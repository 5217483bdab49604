"""The YAML design spec: pydantic models (`model`) and reading with clear errors (`load`).

The names below are imported when first used, so that a module needing only the vocabulary of
motion laws (`spec.laws`) does not build the pydantic models (a tenth of a second)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .load import SpecInvalid, SpecProblem, load_spec, validate
    from .model import Spec

__all__ = ["Spec", "SpecInvalid", "SpecProblem", "load_spec", "validate"]


def __getattr__(name: str) -> Any:
    if name == "Spec":
        from .model import Spec

        return Spec
    if name in ("SpecInvalid", "SpecProblem", "load_spec", "validate"):
        from . import load

        return getattr(load, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
