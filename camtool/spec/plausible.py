"""Values a spec may hold but a cam-driven indexer seldom has: a load's body over 10 m across,
over 100 t, an input over 3000 r/min. The model accepts them (its ranges bound what the numerics
can take, spec.model); these warn, naming the field and its unit, because a number in the wrong
unit (a diameter in mm written into `diameter_m`) passes every other check. `--strict` makes
them errors."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

#: (the section's path, the field name's unit suffix, the largest plausible value, the unit, the
#: likely slip).
LIMITS = (
    ("load", "_m", 10.0, "m", "a length in mm written as m?"),
    ("load", "_kg", 1e5, "kg", "a mass in g written as kg?"),
    ("load", "_kgm2", 1e4, "kg·m²", "an inertia in kg·mm² written as kg·m²?"),
    ("timing", "_rpm", 3000.0, "r/min", "a speed in r/s or rad/s?"),
    ("timing", "_per_min", 3000.0, "per minute", "a rate per hour?"),
)


def _leaves(value: Any, path: str) -> Iterator[tuple[str, Any]]:
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, f"{path}.{k}" if path else str(k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _leaves(v, f"{path}[{i}]")
    else:
        yield path, value


def implausible(spec: Any) -> list[str]:
    """A warning for each value of `spec` (a validated Spec) beyond LIMITS, naming the field."""
    out = []
    for path, value in _leaves(spec.model_dump(exclude_none=True), ""):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            continue
        for section, suffix, limit, unit, slip in LIMITS:
            if path.startswith(section + ".") and path.endswith(suffix) and abs(value) > limit:
                out.append(f"{path} = {value:g} {unit} is over {limit:g} {unit}, implausible for a cam-driven "
                           f"indexer: {slip} (--strict refuses it)")
    return out
