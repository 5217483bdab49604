"""Plain JSON data from the core's numbers: the documents of `--json` and of the library's
results."""

from __future__ import annotations

import math
from typing import Any


def jsonable(obj: Any) -> Any:
    """`obj` as plain JSON data: numpy scalars and arrays as numbers and lists, tuples as lists,
    keys as text; +/-inf and nan become None (JSON has no infinity)."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if hasattr(obj, "tolist"):  # numpy scalar or array
        return jsonable(obj.tolist())
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def dumps(obj: Any) -> str:
    """`obj` as the text of a JSON document, as every `--json` prints it and `batch` writes it."""
    import json

    return json.dumps(jsonable(obj), indent=2, ensure_ascii=False, allow_nan=False) + "\n"


def flatten(document: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A document's numbers, flags and texts by dotted key (`torque_Nm.design`); lists left out."""
    out: dict[str, Any] = {}
    for k, v in document.items():
        if isinstance(v, dict):
            out.update(flatten(v, f"{prefix}{k}."))
        elif not isinstance(v, list):
            out[f"{prefix}{k}"] = v
    return out
