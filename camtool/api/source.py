"""Where a job's spec comes from: a file, a mapping or a validated `Spec`, with the folder its
relative names (the catalogue, a point list) are resolved in and the label its messages carry."""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar, Union

from .. import kinds  # noqa: F401  (every kind's sections are in the spec's unions before a spec is read)
from ..errors import BadInput
from ..spec.load import load_spec, validate
from ..spec.model import Spec

if TYPE_CHECKING:
    from ..kinds.results import JobResult

#: What every job accepts as its spec.
SpecLike = Union[str, "os.PathLike[str]", Mapping[str, Any], Spec]


@dataclass(frozen=True)
class Source:
    spec: Spec
    base_dir: Path  # relative file names in the spec are resolved here
    label: str  # the file's path, or "spec" for a mapping or a Spec


def open_spec(spec: SpecLike, base_dir: str | os.PathLike[str] | None = None) -> Source:
    """The validated spec of `spec`: a path to a YAML file (its folder is the base), a mapping as
    YAML would give it, or a `Spec`; `base_dir` overrides the base (default: the file's folder,
    else the working folder). Bad input raises BadInput (exit 2) naming the field."""
    if isinstance(spec, Spec):
        return Source(spec, Path(base_dir or "."), "spec")
    if isinstance(spec, Mapping):
        return Source(validate(dict(spec), "spec"), Path(base_dir or "."), "spec")
    if isinstance(spec, (str, os.PathLike)):
        path = Path(spec)
        return Source(load_spec(path), Path(base_dir) if base_dir is not None else path.parent, str(path))
    raise BadInput(f"spec: a path, a mapping or a Spec, not {type(spec).__name__}")


@contextmanager
def about(label: str) -> Iterator[None]:
    """Prefix the message of a BadInput raised inside with the spec's label (its path)."""
    try:
        yield
    except BadInput as exc:
        if str(exc).startswith(str(label)):
            raise
        raise BadInput(f"{label}: {exc}") from None


_R = TypeVar("_R", bound="JobResult")


def noted(result: _R, notes: Sequence[str]) -> _R:
    """`result` with `notes` first among its warnings, in the document too: the renamed keys its
    spec was read with (Spec.deprecations), an option that changed the section (gcode --dialect)."""
    if not notes:
        return result
    document = {**result.document, "warnings": [*notes, *result.document.get("warnings", [])]}
    return dataclasses.replace(result, warnings=(*notes, *result.warnings), document=document)


def spec_schema() -> dict[str, object]:
    """The JSON Schema of the design spec, with the sections of every registered kind (those of
    other packages too; camtool.kinds)."""
    return Spec.model_json_schema()
