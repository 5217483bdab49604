"""Indexer catalogues: sizes, ratings against index rate, configurations (book 5.9, Table 5-3).

A catalogue is a YAML file (format in docs/sizing.md). `cf3` is built in
(camtool/data/cf3.yaml); its ratings are estimates, documented in the file.
"""

from __future__ import annotations

import re
from importlib import resources
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, ValidationError, field_validator, model_validator

from ..errors import BadInput
from ..spec.model import Indexer, MotionSpec, Section

BUILTIN = ("cf3",)
# a catalogue's torques, rates, distances and inertias: finite and positive
Positive = Annotated[float, Field(gt=0, le=1e9)]


class RatingTable(Section):
    """Rated output torque at listed index rates (a vendor table); log-log interpolation."""

    rates_per_min: list[Positive] = Field(min_length=2)
    torque_Nm: list[Positive] = Field(min_length=2)

    @model_validator(mode="after")
    def _shape(self):
        if len(self.rates_per_min) != len(self.torque_Nm):
            raise ValueError("rates_per_min and torque_Nm need the same length")
        if any(b <= a for a, b in zip(self.rates_per_min, self.rates_per_min[1:])):
            raise ValueError("rates_per_min must increase")
        return self


class CatalogueSize(Section):
    size: str
    center_distance_mm: Positive
    rated_torque_Nm: Positive | None = Field(None, description="M_u at the reference rate")
    rating_table: RatingTable | None = None
    static_torque_Nm: Positive = Field(description="M_s, starting torque limit (book 5.9)")
    output_inertia_kgm2: dict[str, Positive] = Field(description="Ja by inertia group (Table 5-3)")

    @model_validator(mode="after")
    def _one_rating(self):
        if (self.rated_torque_Nm is None) == (self.rating_table is None):
            raise ValueError(f"size {self.size}: give rated_torque_Nm or rating_table")
        return self


class Configuration(Section):
    """What the catalogue offers: stops (or strokes) x index angles, with their motion law."""

    kind: Literal["parallel", "barrel", "roller_gear", "oscillator"]
    stops: list[int] | None = None
    strokes_deg: list[Positive] | None = None
    input_angles_deg: list[Positive]
    motion: MotionSpec
    inertia: str = Field(description="key of output_inertia_kgm2 for this configuration")
    Cv: Positive | None = Field(None, description="override the law's velocity coefficient")
    Ca: Positive | None = Field(None, description="override the law's acceleration coefficient")
    k: Positive | None = Field(None, description="override the input-torque coefficient")


class Rating(Section):
    reference_rate_per_min: Positive = 50.0
    rate_exponent: Positive = 0.3
    rated_life_h: Positive = 8000.0


class Designation(Section):
    """How the catalogue names a unit: templates with the placeholders {series}, {size}, {stops}
    and {angle} ({stroke} for an oscillator), filled by plain substitution, never evaluated."""

    indexer: str = Field("{series} {size}-{stops}-{angle}", max_length=100)
    oscillator: str = Field("{series} H{stroke}-{size}-{angle}", max_length=100)

    @field_validator("indexer", "oscillator")
    @classmethod
    def _known_placeholders(cls, v, info):
        allowed = PLACEHOLDERS[info.field_name]
        for name in re.findall(r"\{([^{}]*)\}", v):
            if name not in allowed:
                raise ValueError(f"unknown placeholder {{{name[:20]}}}; use {', '.join('{' + a + '}' for a in allowed)}")
        return v


PLACEHOLDERS = {"indexer": ("series", "size", "stops", "angle"), "oscillator": ("series", "size", "stroke", "angle")}


def fill(template: str, **values: object) -> str:
    """`template` with each {name} replaced by its value (no format mini-language, no attributes)."""
    return re.sub(r"\{(\w+)\}", lambda m: str(values.get(m.group(1), m.group(0))), template)


class Catalogue(Section):
    series: str
    title: str = ""
    estimated: bool = False
    rating: Rating = Field(default_factory=Rating)
    designation: Designation = Field(default_factory=Designation)
    sizes: list[CatalogueSize] = Field(min_length=1)
    configurations: list[Configuration] = Field(min_length=1)

    @model_validator(mode="after")
    def _inertia_groups(self):
        for cfg in self.configurations:
            for s in self.sizes:
                if cfg.inertia not in s.output_inertia_kgm2:
                    raise ValueError(f"size {s.size} has no output_inertia_kgm2 for group {cfg.inertia!r}")
        return self

    # look-ups ---------------------------------------------------------------------------------

    def find_size(self, name: str) -> CatalogueSize | None:
        for s in self.sizes:
            if s.size.lower() == str(name).lower():
                return s
        return None

    def size(self, name: str) -> CatalogueSize:
        """The size `name` of `indexer.size`, or BadInput listing the sizes."""
        found = self.find_size(name)
        if found is not None:
            return found
        raise BadInput(
            f"indexer.size: {name!r} is not in catalogue {self.series}; sizes: {', '.join(s.size for s in self.sizes)}"
        )

    def offers(self, kind: str) -> bool:
        """Whether the catalogue has indexers of `kind` (indexer.kind)."""
        return any(c.kind == kind for c in self.configurations)

    def configuration(self, indexer: Indexer) -> Configuration:
        """The configuration offering `indexer` (kind, stops or stroke, index angle), or BadInput."""
        kind = indexer.kind
        mine = [c for c in self.configurations if c.kind == kind]
        if not mine:
            raise BadInput(f"indexer.kind: catalogue {self.series} has no {kind} indexers")
        if indexer.oscillates:
            key, value, field, offered = "strokes_deg", indexer.stroke_deg, "stroke_deg", "strokes"
            angle, angle_field = indexer.rise_angle_deg, "rise_angle_deg"
        else:
            key, value, field, offered = "stops", indexer.stops, "stops", "stops"
            angle, angle_field = indexer.input_angle_deg, "input_angle_deg"
        matching = [c for c in mine if any(abs(v - value) < 1e-9 for v in (getattr(c, key) or []))]
        if not matching:
            have = sorted({v for c in mine for v in (getattr(c, key) or [])})
            raise BadInput(
                f"indexer.{field}: {value:g} not offered by catalogue {self.series} "
                f"({offered}: {', '.join(f'{v:g}' for v in have)})"
            )
        assert angle is not None  # the Indexer model requires the angle of its kind
        for c in matching:
            if any(abs(a - angle) < 1e-9 for a in c.input_angles_deg):
                return c
        have = sorted({a for c in matching for a in c.input_angles_deg})
        raise BadInput(
            f"indexer.{angle_field}: {angle:g} not offered for {field} {value:g} by catalogue {self.series} "
            f"(offers {', '.join(f'{a:g}' for a in have)})"
        )

    def rated_torque(self, size: CatalogueSize, rate_per_min: float) -> float:
        """Rated output torque M_u [N*m] of `size` at `rate_per_min` (book 3.5, 5.9).

        With a single rating at the reference rate n0: M_u(n) = M_u(n0) (n0/n)^0.3, never above
        the static limit. With a rating table: log-log interpolation, the first value held below
        the table; above the table the size is not rated (returns 0).
        """
        if size.rating_table is not None:
            t = size.rating_table
            if rate_per_min > t.rates_per_min[-1]:
                return 0.0
            return float(
                np.exp(np.interp(np.log(rate_per_min), np.log(t.rates_per_min), np.log(t.torque_Nm)))
            )
        r = self.rating
        assert size.rated_torque_Nm is not None  # a size has a rating or a rating table
        torque = size.rated_torque_Nm * (r.reference_rate_per_min / rate_per_min) ** r.rate_exponent
        return float(min(torque, size.static_torque_Nm))

    def designation_of(self, size: CatalogueSize, indexer: Indexer) -> str:
        """The order designation of `size` for `indexer`, from the catalogue's template."""
        if indexer.oscillates:
            return fill(self.designation.oscillator, series=self.series, size=size.size,
                        stroke=f"{indexer.stroke_deg:g}", angle=f"{indexer.rise_angle_deg:g}")
        return fill(self.designation.indexer, series=self.series, size=size.size, stops=indexer.stops,
                    angle=f"{indexer.input_angle_deg:g}")


def load_catalogue(name_or_path: str | None, base: Path | None = None) -> Catalogue:
    """The built-in catalogue `name_or_path`, or a catalogue YAML file (relative to `base`)."""
    from ..spec.load import CATALOGUE_RENAMES, parse_yaml, problems_from, read_text_file, renamed_keys

    name = name_or_path or "cf3"
    if name.lower() in BUILTIN:
        text = resources.files("camtool.data").joinpath(f"{name.lower()}.yaml").read_text(encoding="utf-8")
        source = f"built-in catalogue {name}"
    else:
        shown = name if len(name) <= 60 else name[:59] + "…"
        if not name.lower().endswith((".yaml", ".yml")):
            raise BadInput(f"catalogue: {shown!r} is neither a built-in catalogue ({', '.join(BUILTIN)}) nor a "
                           "catalogue file (.yaml); give cf3 or the path of a catalogue YAML, relative to the spec")
        path = Path(name)
        if not path.is_absolute() and base is not None:
            path = base / path
        try:
            exists = path.is_file()
        except OSError:
            exists = False
        if not exists:
            raise BadInput(f"catalogue: {shown!r}: no such catalogue file (paths are relative to the spec)")
        text, source = read_text_file(path, "catalogue"), str(path)
    data, node = parse_yaml(text, source)
    old = renamed_keys(data, node, CATALOGUE_RENAMES)
    if old:
        raise BadInput(f"catalogue: {old[0].render(source)}")
    try:
        return Catalogue.model_validate(data)
    except ValidationError as exc:
        first = problems_from(exc, node, root=Catalogue)[0]
        raise BadInput(f"catalogue: {first.render(source)}") from None
