"""The design spec: one pydantic model per section of the YAML document.

Units are part of every field name (`mass_kg`, `index_angle_deg`). Unknown keys are errors,
so a misspelt key is never silently ignored. The spec keeps the units the engineer writes
(mm, degrees); the core converts them to SI where it reads them.
"""

from __future__ import annotations

import math
import types
import typing
from fractions import Fraction
from typing import Annotated, Any, ClassVar, Literal, Union

from pydantic import (
    BaseModel, BeforeValidator, ConfigDict, Discriminator, Field, GetCoreSchemaHandler, PrivateAttr, Tag,
    WithJsonSchema,
    field_validator, model_validator,
)
from pydantic_core import CoreSchema

from .laws import bind

def _fraction(value):
    """Accept ratios written as fractions, e.g. `ratio: 1/6`; not true, false or a plain number
    in quotes (`NotANumber`)."""
    if isinstance(value, (bool, QuotedNumber)) and not (isinstance(value, str) and "/" in value):
        return NotANumber(value)
    if isinstance(value, str) and "/" in value:
        try:
            return float(Fraction(value.replace(" ", "")))
        except (ValueError, ZeroDivisionError):
            return value
    return value


# Every physical field has a finite range a real machine can have, so that no absurd value reaches
# the numerics: Field(gt=lo, le=hi) is (lo, hi], ge=lo is [lo, hi]. The ranges, by quantity (the
# message names the unit from the field's suffix):
BodyLength = Annotated[float, Field(gt=0, le=100)]  # m: a load's dimensions
BodyOffset = Annotated[float, Field(ge=0, le=100)]  # m
Mass = Annotated[float, Field(gt=0, le=1e6)]  # kg
Inertia = Annotated[float, Field(gt=0, le=1e7)]  # kg m^2
Force = Annotated[float, Field(ge=-1e8, le=1e8)]  # N
ForceMagnitude = Annotated[float, Field(ge=0, le=1e8)]  # N
Load_N = Annotated[float, Field(gt=0, le=1e9)]  # N: bearing loads and ratings
MachineLength = Annotated[float, Field(gt=0, le=10_000)]  # mm: a cam, a cutter, a depth
MachineOffset = Annotated[float, Field(ge=0, le=10_000)]  # mm
CamLength = Annotated[float, Field(gt=0, le=5_000)]  # mm: centre distance and the turret
Coordinate = Annotated[float, Field(ge=-10_000, le=10_000)]  # mm: contour points
Speed = Annotated[float, Field(gt=0, le=100_000)]  # r/min
Rate = Annotated[float, Field(gt=0, le=100_000)]  # per minute
Count = Annotated[int, Field(ge=1, le=10_000)]
Point2 = tuple[Coordinate, Coordinate]
WidthDeviation = Annotated[float, Field(ge=-10, le=10)]  # mm: a tolerance band's limit
_FRACTION_SCHEMA = {
    "anyOf": [
        {"type": "number", "minimum": 1e-3, "maximum": 1e3},
        {"type": "string", "pattern": r"^\s*\d+\s*/\s*[1-9]\d*\s*$", "description": "a fraction, e.g. 1/6"},
    ]
}
PositiveRatio = Annotated[float, BeforeValidator(_fraction), Field(ge=1e-3, le=1e3), WithJsonSchema(_FRACTION_SCHEMA)]


#: Longest free text of a spec (a name, a note, a path).
MAX_TEXT_CHARS = 500
#: Longest list of a spec (bodies, points, elements, passes, components).
MAX_ITEMS = 100_000


#: Units by the suffix of a field's name, for messages and the schema.
UNITS = {"_mm": " mm", "_m": " m", "_kg": " kg", "_s": " s", "_N": " N", "_Nm": " N·m", "_deg": " deg",
         "_rpm": " r/min", "_per_min": " per minute", "_h": " h", "_cSt": " cSt", "_kgm2": " kg·m²", "_MPa": " MPa",
         "_GPa": " GPa", "_C": " °C", "_pct": " %", "_HRC": " HRC", "_min": " mm/min", "_ohm": " Ω", "_H": " H",
         "_Nm_per_A": " N·m/A", "_Nm_per_rad": " N·m/rad", "_Nm_s_per_rad": " N·m·s/rad", "_N_per_um": " N/µm",
         "_N_s_per_m": " N·s/m", "_V_s_per_rad": " V·s/rad", "_1_s": " 1/s", "_rad_s": " rad/s", "_um": " µm"}


def unit_of(field: str) -> str:
    """The unit a field's name carries (`mass_kg` -> " kg"), or nothing."""
    for suffix in sorted(UNITS, key=len, reverse=True):
        if field.endswith(suffix):
            return UNITS[suffix]
    return ""


def _units_in_schema(schema: dict, model) -> None:
    """`camtool schema`: each property's description ends with the unit its name carries."""
    for name, prop in schema.get("properties", {}).items():
        unit = unit_of(name).strip()
        text = prop.get("description", "")
        if unit and not any(f"{a}{unit}{b}" in text for a, b in (("(", ")"), ("[", "]"), (" ", ""))):
            prop["description"] = f"{text} [{unit}]".strip()


class NotANumber:
    """What a number field was given instead of a number: true or false (which would read as 1
    and 0) or a number as quoted text. No number validator takes it; its repr is the input."""

    def __init__(self, value: bool | str) -> None:
        self.value = value

    def __repr__(self) -> str:
        if isinstance(self.value, bool):
            return str(self.value).lower()
        return f"the text {self.value!r} (write the number without quotes)"


class QuotedNumber(str):
    """A number written in quotes in a spec file ("12"), as the spec's loader reads it
    (spec.load): text to YAML, which pydantic would turn into a number unseen."""


def _is_number_field(field: Any) -> bool:
    """Whether a field holds a number (int or float, optional or constrained) and no text: a
    fraction field (`PositiveRatio`, "1/6") takes text by design."""
    if any(isinstance(m, BeforeValidator) for m in field.metadata):
        return False
    return _is_number_type(field.annotation)


def _is_number_type(t: Any) -> bool:
    """Whether a type is a number (int or float, optional or constrained, or a choice of whole
    numbers: Literal[1, 2, 4], which true would pass as 1)."""
    if t in (int, float):
        return True
    if typing.get_origin(t) is Literal:
        return all(isinstance(a, int) and not isinstance(a, bool) for a in typing.get_args(t))
    args = [a for a in typing.get_args(t) if a is not type(None)]
    if typing.get_origin(t) is Annotated:
        return _is_number_type(args[0])
    return bool(args) and typing.get_origin(t) in (Union, types.UnionType) and all(_is_number_type(a) for a in args)


class Section(BaseModel):
    """Base of every spec section: unknown keys are rejected, values are validated on edit, and
    no number may be NaN or infinite (nor the strings "nan" and "inf"): a check that compares a
    NaN passes or fails for no reason. A number is a number as written: neither true or false
    (which pydantic would read as 1 and 0) nor quoted text ("12")."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, frozen=False, allow_inf_nan=False,
                              str_max_length=MAX_TEXT_CHARS, json_schema_extra=_units_in_schema)

    @model_validator(mode="before")
    @classmethod
    def _numbers_as_written(cls, data: Any) -> Any:
        """A number field given true, false or a number in quotes (`QuotedNumber`) gets a value
        no number parses (`NotANumber`), so that the field itself is refused with its place and
        its input. Text that is no number is refused by the field as it always was."""
        if not isinstance(data, dict):
            return data
        out = None
        for name, value in data.items():
            field = cls.model_fields.get(name)
            if field is None:
                continue
            if isinstance(value, (bool, QuotedNumber)) and _is_number_field(field):
                marked: Any = NotANumber(value)
            elif isinstance(value, (list, tuple)) and _holds_numbers(field.annotation):
                marked = [NotANumber(v) if isinstance(v, (bool, QuotedNumber)) else v for v in value]
                if all(a is b for a, b in zip(marked, value)):
                    continue
            else:
                continue
            out = dict(data) if out is None else out
            out[name] = marked
        return data if out is None else out


def _holds_numbers(annotation: Any) -> bool:
    """Whether a field is a list or tuple of numbers (optional or constrained): each item is
    held to the rule of a number field."""
    args = [a for a in typing.get_args(annotation) if a is not type(None) and a is not Ellipsis]
    origin = typing.get_origin(annotation)
    if origin is Annotated or origin in (Union, types.UnionType):
        return any(_holds_numbers(a) for a in args)
    if origin in (list, tuple) and args:
        return all(_is_number_type(a) for a in args)
    return False


class MotionSpec(BaseModel):
    """A motion law by name with its parameters, e.g. `{law: msc, F: 0.3333}` (book 3.1)."""

    model_config = ConfigDict(extra="allow", allow_inf_nan=False)

    law: str = Field(description="registered law name; `camtool laws` lists them")

    @model_validator(mode="after")
    def _law_exists(self):
        bind(self.law, self.parameters())  # raises ValueError naming the problem
        return self

    def parameters(self) -> dict[str, Any]:
        return dict(self.model_extra or {})


# indexer ------------------------------------------------------------------------------------


#: The indexer kinds whose output swings out and back in one cam turn instead of stepping on.
OSCILLATING = ("oscillator",)


class Indexer(Section):
    """What the indexer must do (book 5.1). An oscillator gives its stroke instead of stops."""

    kind: Literal["parallel", "barrel", "roller_gear", "oscillator"] = Field(
        "parallel", description="parallel, barrel, roller_gear, or oscillator (a stroke out and back)"
    )
    stops: Annotated[int, Field(ge=1, le=60)] | None = Field(None, description="S, stops per output turn")
    stroke_deg: Annotated[float, Field(gt=0, lt=360)] | None = Field(None, description="H, oscillator stroke")
    rise_angle_deg: Annotated[float, Field(gt=0, lt=360)] | None = Field(
        None, description="oscillator: cam angle of one stroke"
    )
    input_angle_deg: Annotated[float, Field(gt=0, lt=360)] | None = Field(
        None, description="beta, the input (drive shaft) angle of one index, below 360 deg; the cam angle "
        "theta_h of a cam section is cam.index_angle_deg"
    )
    motion: MotionSpec | None = Field(None, description="default: the catalogue's law for the configuration")
    size: str | None = Field(None, description="fix a catalogue size, e.g. 130P, to report its margin")

    @property
    def oscillates(self) -> bool:
        """The output swings out and back in one cam turn (a stroke H over rise_angle_deg, book
        5.1) instead of stepping on by a station."""
        return self.kind in OSCILLATING

    @model_validator(mode="after")
    def _kind_fields(self):
        if self.oscillates:
            for name in ("stroke_deg", "rise_angle_deg"):
                if getattr(self, name) is None:
                    raise ValueError(f"an oscillator needs {name}")
        else:
            if self.stops is None:
                raise ValueError(f"a {self.kind} indexer needs stops (the number of stations S)")
            if self.input_angle_deg is None:
                raise ValueError("needs input_angle_deg (beta, the input angle of one index)")
        return self


class Timing(Section):
    """Cycle timing (Eq 5-1..5-5): index and dwell times, or the input speed or index rate.

    `input: continuous` (default): the input turns steadily and the index angle fixes the ratio
    t1/t2 (Eq 5-1). `input: start_stop`: the motor stops during the dwell (book 5.2), so the
    dwell time is free and only t1 and the index angle set the cam speed.
    """

    input: Literal["continuous", "start_stop"] = Field(
        "continuous", description="continuous: the input turns steadily; start_stop: the motor stops in the dwell (5.2)"
    )
    index_time_s: Annotated[float, Field(gt=1e-3, le=1e5)] | None = Field(None, description="t1, 0.001 s to 100000 s")
    dwell_time_s: Annotated[float, Field(ge=0, le=1e6)] | None = Field(None, description="t2")
    input_speed_rpm: Speed | None = Field(None, description="n_e, continuous input speed")
    index_rate_per_min: Rate | None = Field(None, description="n_n, indexes per minute")

    @model_validator(mode="after")
    def _enough(self):
        given = [k for k, v in self.model_dump().items() if v is not None and k != "input"]
        if not given:
            raise ValueError(
                "give index_time_s and dwell_time_s, or input_speed_rpm, or index_rate_per_min"
            )
        if self.dwell_time_s is not None and self.index_time_s is None:
            raise ValueError("dwell_time_s needs index_time_s")
        return self


# load ---------------------------------------------------------------------------------------


class _Body(Section):
    name: str | None = Field(None, description="a label for the tables")
    count: Count = Field(1, description="how many equal bodies")
    side: Literal["output", "driven"] = Field(
        "output", description="driven bodies are reflected to the output by i^2"
    )


class _Mass(_Body):
    mass_kg: Mass = Field(description="m, mass of one body (kg)")


class Disc(_Mass):
    """Solid disc or cylinder about its own axis (Table 5-2)."""

    shape: Literal["disc"] = Field(description="disc: a solid disc or cylinder about its own axis")
    diameter_m: BodyLength = Field(description="D, diameter (m)")


class _Annulus(_Mass):
    outer_diameter_m: BodyLength = Field(description="D, outer diameter (m)")
    inner_diameter_m: BodyOffset = Field(description="d, inner diameter (m)")

    @model_validator(mode="after")
    def _inner_smaller(self):
        if self.inner_diameter_m >= self.outer_diameter_m:
            raise ValueError("inner_diameter_m must be smaller than outer_diameter_m")
        return self


class HollowDisc(_Annulus):
    """Hollow disc, ring or tube about its own axis (Table 5-2)."""

    shape: Literal["hollow_disc", "ring"] = Field(description="hollow_disc or ring: about its own axis")


class _Offset(_Mass):
    offset_m: BodyOffset = Field(0.0, description="f, distance of the rotation axis from the centroid")


class CylinderTransverse(_Offset):
    """Solid cylinder about a transverse axis through (or offset from) its centre (Table 5-2)."""

    shape: Literal["cylinder_transverse"] = Field(
        description="cylinder_transverse: a solid cylinder about a transverse axis"
    )
    diameter_m: BodyLength = Field(description="D, diameter (m)")
    length_m: BodyLength = Field(description="C, length (m)")


class HollowCylinderTransverse(_Annulus):
    """Hollow cylinder about a transverse axis, optionally offset by f (Table 5-2)."""

    shape: Literal["hollow_cylinder_transverse"] = Field(
        description="hollow_cylinder_transverse: a tube about a transverse axis"
    )
    length_m: BodyLength = Field(description="C, length (m)")
    offset_m: BodyOffset = Field(0.0, description="f, distance of the rotation axis from the centroid")


class RectangularPlate(_Offset):
    """Rectangular plate a x b about the axis normal to it, optionally offset by f (Table 5-2)."""

    shape: Literal["plate"] = Field(description="plate: a rectangular plate about the axis normal to it")
    length_m: BodyLength = Field(description="a")
    width_m: BodyLength = Field(description="b")


class RectangularFrame(_Offset):
    """Rectangular frame: plate a x b with a rectangular hole a1 x b1 (Table 5-2)."""

    shape: Literal["hollow_plate"] = Field(description="hollow_plate: a rectangular frame about the axis normal to it")
    length_m: BodyLength = Field(description="a")
    width_m: BodyLength = Field(description="b")
    inner_length_m: BodyLength = Field(description="a1")
    inner_width_m: BodyLength = Field(description="b1")

    @model_validator(mode="after")
    def _hole_inside(self):
        if self.inner_length_m >= self.length_m or self.inner_width_m >= self.width_m:
            raise ValueError("the hole (inner_length_m x inner_width_m) must fit inside the plate")
        return self


class PointMass(_Mass):
    """A mass whose size is small against its radius: J = m r^2 (Table 5-2)."""

    shape: Literal["point"] = Field(description="point: a small mass at a radius")
    radius_m: BodyOffset = Field(description="r, radius of its centre (m)")


class ThinRing(_Mass):
    """A thin ring (mass on a circle of radius R): J = m R^2 (Table 5-2)."""

    shape: Literal["thin_ring"] = Field(description="thin_ring: a mass on a circle")
    radius_m: BodyLength = Field(description="R, radius of the ring (m)")


class GivenInertia(_Body):
    """A moment of inertia taken from CAD or a data sheet."""

    shape: Literal["inertia"] = Field(description="inertia: a moment of inertia from CAD or a data sheet")
    inertia_kgm2: Inertia = Field(description="J about the rotation axis (kg m^2)")


Body = Annotated[
    Union[
        Disc, HollowDisc, CylinderTransverse, HollowCylinderTransverse, RectangularPlate, RectangularFrame,
        PointMass, ThinRing, GivenInertia,
    ],
    Field(discriminator="shape"),
]

class Friction(Section):
    """Friction on the output during the index: M_F = G_F r_F mu i (Eq 5-9)."""

    normal_force_N: ForceMagnitude = Field(0.0, description="G_F, normal force on the sliding guide (N)")
    radius_m: BodyOffset = Field(0.0, description="r_F, radius at which the friction acts (m)")
    mu: Annotated[float, Field(ge=0, le=1)] = Field(0.0, description="friction coefficient, 0 to 1")


class TangentialForce(Section):
    """An external tangential force at a radius on the driven member (Eq 5-10, 5-12)."""

    force_N: Force = Field(0.0, description="tangential force on the driven member (N), signed")
    radius_m: BodyOffset = Field(0.0, description="radius at which it acts (m)")


class Load(Section):
    """What the output drives (book 5.1-5.8)."""

    ratio: PositiveRatio = Field(1.0, description="i = speed of the driven member / speed of the output; 1/6 allowed")
    bodies: list[Body] = Field(
        default_factory=list, max_length=1000, description="the bodies the output drives (Table 5-2 shapes)"
    )
    friction: Friction = Field(default_factory=Friction, description="friction during the index (Eq 5-9)")
    external_index: TangentialForce = Field(
        default_factory=TangentialForce, description="external tangential force during the index (Eq 5-10)"
    )
    external_dwell: TangentialForce = Field(
        default_factory=TangentialForce, description="external tangential force during the dwell (Eq 5-12)"
    )
    fixture_center_distance_m: BodyLength | None = Field(
        None, description="L_s, for the check L_s/L <= 4 (Eq 5-15)"
    )


# cam ----------------------------------------------------------------------------------------


class CamSection(Section):
    """The base of every cam section: its `kind` names the kind's module (camtool/kinds/), which
    registers the section's model (`register_sections`) with the steps that design it."""

    kind: str


class MachiningSection(Section):
    """The base of every machining section. `union_tag` names it among the sections; `marker` is
    the key that tells it apart in a mapping (None: the section a mapping without any marker is)."""

    union_tag: ClassVar[str]
    marker: ClassVar[str | None] = None

    def dialect_problem(self, dialect: str) -> str | None:
        """What keeps `dialect` from writing this machining section, or None."""
        return None

    def cam_problem(self, cam: CamSection | None) -> str | None:
        """What keeps this section from milling the spec's cam section `cam` (None: it can)."""
        return None

    def for_dialect(self, dialect: str) -> tuple[MachiningSection, str] | None:
        """This section as `dialect` (a command line's override) can write it, with what was
        changed, or None where it cannot (the section as it is, when it can already)."""
        return (self, "") if self.dialect_problem(dialect) is None else None


class IndexingCam(CamSection):
    """What every indexing cam has: the stops of its output, the cam angle of one index and the
    motion law (book 3.3)."""

    stops: Annotated[int, Field(ge=1, le=60)] = Field(description="n, stops per output turn")
    index_angle_deg: Annotated[float, Field(gt=0, lt=360)] = Field(
        description="theta_h, cam angle of one index (deg); the indexer's input angle is indexer.input_angle_deg"
    )
    motion: MotionSpec = Field(default_factory=lambda: MotionSpec(law="modified_sine"),
                               description="the motion law of the index (book 3.1)")


class Hub(Section):
    """The bore and keyway of the plates (the drawing's hub), and where the keyway lies against
    the start of the index."""

    bore_diameter_mm: CamLength = Field(description="diameter of the bore")
    keyway_width_mm: CamLength | None = Field(None, description="width of the keyway; none: a plain bore")
    keyway_depth_mm: CamLength | None = Field(None, description="depth of the keyway beyond the bore (t2)")
    keyway_angle_deg: Annotated[float, Field(ge=-360, le=360)] = Field(
        0.0, description="the keyway's direction from the phase mark (the line of centres at the index start), "
        "counter-clockwise as drawn")

    @model_validator(mode="after")
    def _keyway(self):
        if (self.keyway_width_mm is None) != (self.keyway_depth_mm is None):
            raise ValueError("give keyway_width_mm and keyway_depth_mm together (or neither, for a plain bore)")
        if self.keyway_width_mm is not None and self.keyway_width_mm >= self.bore_diameter_mm:
            raise ValueError("keyway_width_mm must be smaller than bore_diameter_mm")
        return self


class ParallelCam(IndexingCam):
    """The two conjugate plate cams of a parallel indexer (book 3.3.1 and chapter 8)."""

    kind: Literal["parallel"] = Field("parallel", description="the indexer family: parallel (conjugate plate cams)")
    cam_rotation: Literal["cw", "ccw"] = Field("ccw", description="sense of the cam's rotation, seen as drawn")
    rollers_per_index: Literal[1, 2, 4] = Field(2, description="Gm, rollers driven per index (Eq 3-1)")
    center_distance_mm: CamLength = Field(description="c, cam to turret centre distance (mm)")
    roller_pitch_radius_mm: CamLength = Field(description="l, radius of the roller centres on the turret (mm)")
    roller_radius_mm: CamLength = Field(description="r, roller radius (mm)")
    roller_width_mm: CamLength | None = Field(None, description="roller width (mm), the cam's contact length")
    chord_tolerance_mm: Annotated[float, Field(ge=1e-5, le=1.0)] | None = Field(
        0.001, description="largest chord sag of the sampled contour, 0.00001 mm to 1 mm"
    )
    points: Annotated[int, Field(ge=16, le=200_000)] | None = Field(
        None, description="or points per plate, even by arc length"
    )
    hub: Hub | None = Field(None, description="the plates' bore and keyway, for the drawing")

    @model_validator(mode="after")
    def _geometry(self):
        """The turret and the cam fit together (book 3.3.1): the rollers alternate between the two
        plates, a half-turn cam indexes twice per turn, and neighbouring rollers do not overlap."""
        if self.roller_pitch_radius_mm >= self.center_distance_mm:
            raise ValueError("roller_pitch_radius_mm must be smaller than center_distance_mm")
        if self.stops * self.rollers_per_index % 2:
            raise ValueError(
                "the rollers alternate between two planes, so stops x rollers_per_index must be even "
                f"(got {self.stops} x {self.rollers_per_index})"
            )
        if self.rollers_per_index == 1 and self.index_angle_deg >= 180.0:
            raise ValueError(
                "a half-turn cam (rollers_per_index 1) indexes twice per turn, so index_angle_deg must be "
                f"below 180 (got {self.index_angle_deg:g})"
            )
        gap = math.sin(math.pi / (self.stops * self.rollers_per_index))
        if self.roller_radius_mm >= self.roller_pitch_radius_mm * gap:
            raise ValueError("roller_radius_mm: neighbouring rollers of the turret overlap; use smaller rollers")
        return self


class _SolidCam(IndexingCam):
    """What the right-angle cams, made as solids, share."""

    mesh_tolerance_mm: Annotated[float, Field(ge=0.001, le=1.0)] = Field(
        0.02, description="how far the cam's solid (--stl) may lie from its true surfaces (mm), 0.001 to 1; the "
        "simulated rollers are held to it, and the B-rep's flanks (--step) to a tenth of it"
    )
    hand: Literal["right", "left"] = Field(
        "right", description="right (LH = 0): a right-hand groove or rib, tau_h > 0, the turret turns "
        "counter-clockwise seen from +z; left (LH = 1): its mirror (3.3.4 (1), Eq 3-32)"
    )
    pressure_angle_limit_deg: Annotated[float, Field(gt=0, lt=90)] = Field(
        50.0, description="largest pressure angle allowed on the main groove or rib (deg); the book: about 50 "
        "(3.3.2)"
    )


class BarrelCam(_SolidCam):
    """A barrel (cylindrical) cam driving a turret of rollers whose axis is perpendicular to the
    cam's (book 3.3.2-3.3.4, frames of Fig 3-23): one index per cam turn."""

    kind: Literal["barrel"] = Field(description="the indexer family: barrel (a cylindrical cam)")
    stops: Annotated[int, Field(ge=2, le=60)] = Field(description="n, stops per turret turn: tau_h = 360/n (Eq 3-8)")
    threads: Annotated[int, Field(ge=1, le=4)] = Field(
        1, description="Gm, grooves of the cam (1 single, 2 double, 3 triple): rollers = Gm x stops (Eq 3-9)"
    )
    center_distance_mm: CamLength = Field(description="c, from the cam axis to the turret axis (mm)")
    roller_pitch_radius_mm: CamLength = Field(description="b2 = R_r, from the turret axis to the roller axes (mm)")
    roller_radius_mm: CamLength = Field(description="b6, roller radius (mm); the groove is twice as wide")
    roller_length_mm: CamLength = Field(description="roller length along its axis (mm)")
    effective_radius_mm: CamLength = Field(
        description="R_c = l3 at the roller's mid-length (mm), the radius of the planar approximation (Eq 3-10)"
    )
    outer_radius_mm: CamLength | None = Field(
        None, description="r_c, radius of the cam's cylinder (mm); default the roller's outer end, R_c + length/2"
    )
    groove_depth_mm: CamLength | None = Field(
        None, description="groove depth from the cylinder (mm); default the roller's length inside the cam"
    )

    @property
    def outer_radius(self) -> float:
        """r_c [mm], given or the roller's outer end."""
        return self.outer_radius_mm if self.outer_radius_mm is not None else (
            self.effective_radius_mm + self.roller_length_mm / 2.0)

    @property
    def groove_depth(self) -> float:
        """The groove depth [mm], given or down to the roller's inner end."""
        if self.groove_depth_mm is not None:
            return self.groove_depth_mm
        return self.outer_radius - (self.effective_radius_mm - self.roller_length_mm / 2.0)

    @model_validator(mode="after")
    def _geometry(self):
        """The turret's rollers fit side by side, reach into the groove, and meet its flanks at
        the effective radius (book 3.3.2, 3.3.4)."""
        rollers = self.threads * self.stops
        if self.roller_radius_mm >= self.roller_pitch_radius_mm * math.sin(math.pi / rollers):
            raise ValueError(f"roller_radius_mm: neighbouring rollers of the turret ({rollers} on radius "
                             f"{self.roller_pitch_radius_mm:g} mm) overlap; use smaller rollers or a larger "
                             "roller_pitch_radius_mm")
        r_c, depth, R_c, half = self.outer_radius, self.groove_depth, self.effective_radius_mm, self.roller_length_mm / 2
        if depth >= r_c:
            raise ValueError(f"groove_depth_mm: {depth:g} mm reaches the cam axis (outer radius {r_c:g} mm); use a "
                             "shallower groove")
        if not r_c - depth <= R_c <= r_c:
            raise ValueError(f"effective_radius_mm: {R_c:g} mm lies outside the groove ({r_c - depth:g} .. {r_c:g} mm "
                             "from the cam axis); the roller meets the flanks there")
        if R_c + half <= r_c - depth or R_c - half >= r_c:
            raise ValueError("roller_length_mm: the roller does not reach into the groove")
        # the roller's effective point is inside the cam's cylinder on the line of centres and at
        # the dwell stations beside it (tau_p = 0, +/- tau_h / (2 Gm), Eq 3-9)
        station = math.pi / (self.stops * self.threads)
        reach = max(math.hypot(self.roller_pitch_radius_mm * math.cos(tau_p) - self.center_distance_mm, R_c)
                    for tau_p in (0.0, station, -station))
        if reach > r_c:
            raise ValueError(f"center_distance_mm: the roller does not reach the cam: its effective point passes "
                             f"{reach:.3f} mm from the cam axis, beyond the outer radius {r_c:g} mm; make c - b2 small "
                             "against the effective radius")
        return self


#: The largest turret angle [deg] at which a roller-gear cam's ends may stand on its waist circle.
MAX_END_ANGLE_DEG = 75.0


class RollerGearCam(_SolidCam):
    """A roller-gear (globoidal) cam driving a turret whose rollers stand radially on it, the
    turret's axis perpendicular to the cam's (book 3.3.5-3.3.6, frames of Fig 3-27): one index per
    cam turn."""

    kind: Literal["roller_gear"] = Field(description="the indexer family: roller_gear (a globoidal cam)")
    stops: Annotated[int, Field(ge=2, le=60)] = Field(description="n, stops per turret turn: tau_h = 360/n (Eq 3-32)")
    threads: Annotated[int, Field(ge=1, le=4)] = Field(
        1, description="Gm, ribs of the cam (1 single, 2 double, ...): rollers = Gm x stops (Eq 3-32)"
    )
    center_distance_mm: CamLength = Field(description="c1, from the cam axis to the turret axis (mm)")
    roller_pitch_radius_mm: CamLength = Field(
        description="l, from the turret axis to the rollers' pitch points, their mid-lengths (mm) (Eq 3-29)"
    )
    roller_radius_mm: CamLength = Field(description="b6, roller radius (mm)")
    roller_length_mm: CamLength = Field(description="roller length along its (radial) axis, centred on the pitch point (mm)")
    outer_radius_mm: CamLength | None = Field(
        None, description="r_c, the cam's outer radius (mm); default where the rollers' inner ends (nearest the "
        "turret axis) pass the cam axis on the line of centres, c1 - (l - length/2)"
    )
    length_mm: CamLength | None = Field(
        None, description="the cam's length along its axis, centred on the turret's plane (mm); default where a "
        "roller stands half a roller pitch beyond the main rollers' travel, 2 (c1 - r_c) sin(tau_h/2 + tau_h/(2 Gm)), "
        "at most 75 deg from the line of centres"
    )

    @property
    def outer_radius(self) -> float:
        """r_c [mm], given or where the rollers' inner ends pass on the line of centres."""
        if self.outer_radius_mm is not None:
            return self.outer_radius_mm
        return self.center_distance_mm - (self.roller_pitch_radius_mm - self.roller_length_mm / 2.0)

    @property
    def length(self) -> float:
        """The cam's length [mm], given or the default (docs/roller-gear.md): the globoid's waist
        circle, of radius c1 - r_c about the turret axis, to the turret angle
        tau_e = tau_h (1 + 1/Gm) / 2 on either side, capped at MAX_END_ANGLE_DEG."""
        if self.length_mm is not None:
            return self.length_mm
        tau_e = min(math.pi / self.stops * (1.0 + 1.0 / self.threads), math.radians(MAX_END_ANGLE_DEG))
        return 2.0 * (self.center_distance_mm - self.outer_radius) * math.sin(tau_e)

    @model_validator(mode="after")
    def _geometry(self):
        """The turret's rollers fit side by side, stop short of the cam axis, and meet a rib
        between the cam's outer radius and its root (book 3.3.5, 3.3.6)."""
        rollers = self.threads * self.stops
        inner = self.roller_pitch_radius_mm - self.roller_length_mm / 2.0
        outer = self.roller_pitch_radius_mm + self.roller_length_mm / 2.0
        if inner <= 0:
            raise ValueError(f"roller_length_mm: {self.roller_length_mm:g} mm reaches past the turret axis from the pitch "
                             f"radius {self.roller_pitch_radius_mm:g} mm; use shorter rollers")
        if self.roller_radius_mm >= inner * math.sin(math.pi / rollers):
            raise ValueError(f"roller_radius_mm: neighbouring rollers of the turret ({rollers}) overlap at their inner "
                             f"ends ({inner:g} mm from the turret axis); use smaller or shorter rollers, or a larger "
                             "roller_pitch_radius_mm")
        if outer >= self.center_distance_mm:
            raise ValueError(f"center_distance_mm: the rollers' outer ends ({outer:g} mm from the turret axis) reach the "
                             f"cam axis ({self.center_distance_mm:g} mm away); use a larger centre distance or shorter "
                             "rollers")
        r_c, root = self.outer_radius, self.center_distance_mm - outer
        if not root < r_c <= self.center_distance_mm - inner:
            raise ValueError(f"outer_radius_mm: {r_c:g} mm lies outside the rollers' reach on the line of centres "
                             f"({root:g} .. {self.center_distance_mm - inner:g} mm from the cam axis); leave it out for "
                             "the rollers' inner ends")
        waist = self.center_distance_mm - r_c
        if self.length / 2.0 > waist * math.sin(math.radians(MAX_END_ANGLE_DEG)):
            raise ValueError(f"length_mm: {self.length:g} mm takes the cam's ends more than {MAX_END_ANGLE_DEG:g} deg round "
                             f"the globoid's waist circle ({waist:g} mm about the turret axis), where its surface turns "
                             f"parallel to the cam axis; use at most "
                             f"{2 * waist * math.sin(math.radians(MAX_END_ANGLE_DEG)):.1f} mm")
        return self




# machining ----------------------------------------------------------------------------------


class LineTo(Section):
    """A straight element of a contour, to the point `to` (mm)."""

    to: Point2 = Field(description="end point [x, y] (mm)")


class ArcTo(Section):
    """A circular element to `to` about `center` (mm), in direction `dir`."""

    to: Point2 = Field(description="end point [x, y] (mm)")
    center: Point2 = Field(description="centre [x, y] (mm)")
    dir: Literal["cw", "ccw"] = Field(description="cw or ccw")


def _element_kind(value) -> str:
    """An element with a centre is an arc: a mapping's key, or a model's field (when serialised)."""
    return "arc" if ("center" in value if isinstance(value, dict) else hasattr(value, "center")) else "line"


Element = Annotated[
    Union[Annotated[ArcTo, Tag("arc")], Annotated[LineTo, Tag("line")]], Discriminator(_element_kind)
]


class ContourSection(Section):
    """The plate contour to mill: from the cam synthesis, a point list, or lines and arcs."""

    source: Literal["cam1", "cam2"] | None = Field(
        None, description="cam1 or cam2: a plate of this spec's parallel cam"
    )
    points: list[Point2] | None = Field(
        None, max_length=MAX_ITEMS, description="[x, y] points (mm) of a closed list curve, milled as its parabolic "
        " interpolant (appendix 1)"
    )
    start: Point2 | None = Field(None, description="[x, y] where the lines and arcs start (mm)")
    elements: list[Element] | None = Field(
        None, min_length=1, max_length=10_000, description="lines {to: [x, y]} and arcs {to, center, dir}, closing "
        " on start"
    )

    @model_validator(mode="after")
    def _one_source(self):
        given = [k for k in ("source", "points", "elements") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of source, points or elements")
        if self.points is not None:
            pts = list(self.points)
            if len(pts) > 1 and pts[0] == pts[-1]:
                pts = pts[:-1]  # a closing repeat of the first point is allowed
            if len(pts) < 3:
                raise ValueError("points needs at least 3 distinct points")
            for i in range(len(pts)):
                if pts[i] == pts[i - 1]:
                    raise ValueError(f"points[{i}] repeats the point before it; remove it")
            area = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1]))
            if abs(area) < 1e-9:
                raise ValueError("points lie on one line; a contour must enclose an area")
        if self.elements is not None and self.start is None:
            raise ValueError("elements needs start: [x, y]")
        return self


class Backlash(Section):
    """Backlash take-up distance per axis (book 11.1.7 items 1-2)."""

    x: Annotated[float, Field(ge=0, le=100)] | None = Field(None, description="take-up distance of the X axis (mm)")
    y: Annotated[float, Field(ge=0, le=100)] | None = Field(None, description="take-up distance of the Y axis (mm)")
    z: Annotated[float, Field(ge=0, le=100)] | None = Field(None, description="take-up distance of the Z axis (mm)")
    rotary_deg: Annotated[float, Field(ge=0, le=360)] | None = Field(
        None, description="take-up angle of the rotary table (deg)"
    )


class GuideArcs(Section):
    """Entry and exit of a cylindrical-cam groove (book 11.1.6 (2), Fig 11-9): two tangent arcs,
    an S curve, from outside the cam's end face into the first dwell groove; the exit mirrors it
    out of the other end."""

    radii_mm: tuple[MachineLength, MachineLength] = Field(description="the two arc radii (mm), entry first")
    axial_mm: MachineLength = Field(description="X travel of the S curve (mm)")
    angle_deg: Annotated[float, Field(gt=0, lt=360)] = Field(description="table angle of the S curve (deg)")


class BarrelGroove(Section):
    """How the groove of the spec's barrel cam (its cam section) is milled on X and a rotary
    table (book 11.1): the node table's steps and units, the dwell grooves and the guide arcs."""

    groove_tolerance_mm: tuple[WidthDeviation, WidthDeviation] | None = Field(
        None, description="lower and upper deviation of the width (mm), e.g. 22F8: [0.020, 0.053]"
    )
    step_deg: Annotated[float, Field(ge=0.01, le=30)] = Field(
        1.0, description="cam angle between nodes (deg), 0.01 to 30"
    )
    linear_unit_mm: Annotated[float, Field(ge=1e-4, le=1)] = Field(0.01, description="least increment of X and Z (mm)")
    rotary_pulses_per_deg: Annotated[float, Field(gt=0, le=10_000)] = Field(
        80.0, description="pulses of the rotary table per degree"
    )
    chord_tolerance_mm: Annotated[float, Field(ge=1e-4, le=10)] = Field(
        0.02, description="largest chord deviation of the guide arcs (mm)"
    )
    node_step: Literal["angle", "chord"] = Field(
        "angle", description="angle: a node every step_deg; chord: as few as chord_tolerance_mm allows"
    )
    track_x_mm: Coordinate = Field(0.0, description="X of the first dwell groove's centre line (mm); book: -21.50")
    dwell_deg: Annotated[float, Field(ge=0, le=3600)] = Field(
        0.0, description="table angle of each straight dwell groove (deg); book: 292"
    )
    approach_mm: MachineLength = Field(20.0, description="X feed onto the first node after the take-up (mm); book: 20")
    guide_arcs: GuideArcs | None = Field(None, description="the entry and exit S curves (11.1.6 (2), Fig 11-9)")
    axes: Literal["xya", "xa"] | None = Field(
        None, description="xya: the exact cut, X, Y and A together on the roller's axis (Eq 3-13, 3-14; FANUC); xa: "
        "the book's X and rotary table with the arc correction of Eq 11-1 (11.1; BK211), whose flanks are off where "
        "the roller does not stand radial to the cam; default xya for FANUC, xa for BK211"
    )


class _MachiningCommon(MachiningSection):
    """What every NC job has: the control, the cutter, the feeds and the program's number."""

    dialect: Literal["fanuc", "bk211"] = Field("fanuc", description="the control's program format")
    cutter_diameter_mm: MachineLength = Field(description="diameter of the end mill (mm)")
    feed_mm_min: Annotated[float, Field(gt=0, le=100_000)] = Field(
        200.0, description="cutting feed, at most 100000 mm/min"
    )
    spindle_rpm: Annotated[float, Field(gt=0, le=100_000)] = Field(
        1200.0, description="spindle speed, at most 100000 r/min"
    )
    program_number: Annotated[int, Field(ge=1, le=9999)] = Field(1, description="the O number of the program")
    backlash_takeup_mm: Backlash | None = Field(None, description="backlash take-up per axis (11.1.7 items 1-2)")

    @model_validator(mode="after")
    def _dialect(self):
        """The section's own dialect can write it (`dialect_problem`)."""
        problem = self.dialect_problem(self.dialect)
        if problem:
            raise ValueError(problem)
        return self


class PlateMachining(_MachiningCommon):
    """A plate cam's contour milled with the cutter beside it (book 11.2)."""

    union_tag: ClassVar[str] = "plate"
    tolerance_mm: Annotated[float, Field(ge=1e-4, le=10)] = Field(0.01, description="0.0001 mm to 10 mm")
    fit: Literal["arc_spline", "biarc", "lines"] = Field(
        "arc_spline",
        description="arc_spline: the fewest G1 arcs; biarc; lines: chords (fit: lines needs compensation: none)",
    )
    compensation: Literal["g41", "g42", "none"] = Field(
        "g41", description="g41: climb milling, g42: conventional (with M03), none: program the tool-centre path"
    )
    cut: Literal["outside", "inside", "groove"] = Field(
        "outside",
        description="outside: a disc cam; inside: a pocket wall; groove: the contour is a groove's centre line",
    )
    groove_width_mm: MachineLength | None = Field(None, description="width of the groove (mm), with cut: groove")
    depth_mm: MachineLength | None = Field(None, description="depth of cut (mm); default 1 mm")
    depth_passes_mm: list[MachineLength] | None = Field(
        None, max_length=100, description="depth increments of the passes (mm), adding up to depth_mm"
    )
    contour: ContourSection = Field(description="the contour: source cam1 | cam2, points, or start + elements")

    @field_validator("depth_passes_mm")
    @classmethod
    def _passes_nonempty(cls, v):
        if v is not None and not v:
            raise ValueError("depth_passes_mm must list at least one pass")
        return v

    def dialect_problem(self, dialect: str) -> str | None:
        """What keeps `dialect` from writing this machining section, or None."""
        if dialect == "bk211" and (self.fit != "lines" or self.compensation != "none"):
            return ("BK211 programs move in straight increments of the tool centre (Table 11-2, 11.1.7 item 4); "
                    "use fit: lines and compensation: none")
        return None

    def for_dialect(self, dialect: str) -> tuple[MachiningSection, str] | None:
        """BK211 moves the tool centre in straight increments: the contour fitted with chords and
        no cutter compensation (Table 11-2, 11.1.7 item 4)."""
        if self.dialect_problem(dialect) is None:
            return self, ""
        if dialect == "bk211":
            changed = self.model_copy(update={"fit": "lines", "compensation": "none", "dialect": dialect})
            return changed, ("--dialect bk211: the tool-centre path in chords (fit: lines, compensation: none, "
                             f"in place of the spec's fit: {self.fit}, compensation: {self.compensation})")
        return None

    def cam_problem(self, cam: CamSection | None) -> str | None:
        """A contour from the cam synthesis (source: cam1 | cam2) needs a parallel cam section."""
        if self.contour.source and not isinstance(cam, ParallelCam):
            return (f"machining.contour.source: {self.contour.source} is a plate of a parallel cam; add a cam "
                    "section of kind parallel, or give the contour as points or elements")
        return None

    @model_validator(mode="after")
    def _cut_and_fit(self):
        if (self.cut == "groove") != (self.groove_width_mm is not None):
            raise ValueError("give groove_width_mm with cut: groove, and only then")
        if self.fit == "lines" and self.compensation != "none":
            raise ValueError(
                f"fit: lines with compensation: {self.compensation} cannot hold the tolerance (the control's offset of "
                "a chord polygon bulges at every vertex); use fit: arc_spline or biarc, or compensation: none"
            )
        return self


class BarrelMachining(_MachiningCommon):
    """A barrel cam's groove milled on X and a rotary table (book 11.1)."""

    union_tag: ClassVar[str] = "barrel"
    marker: ClassVar[str | None] = "barrel"
    barrel: BarrelGroove = Field(description="the groove and the machine's steps (Table 11-1)")
    cutter_radius_offset_mm: Annotated[float, Field(ge=0, le=10)] = Field(
        0.0, description="delta of the micro compensation (11.1.7 item 4), mm"
    )
    tolerance_mm: Annotated[float, Field(ge=1e-4, le=1)] = Field(
        0.01, description="how far the cut may lie from the exact flanks where the groove has no groove_tolerance_mm, "
        "and how far the X-Y-A program's straight blocks may leave the roller's axis (mm)"
    )

    @model_validator(mode="before")
    @classmethod
    def _not_both(cls, data):
        if isinstance(data, dict) and "contour" in data:
            raise ValueError("give contour (a plate cam) or barrel (a barrel cam's groove), not both")
        return data

    def dialect_problem(self, dialect: str) -> str | None:
        """Both dialects write the book's X-A program; only FANUC has the Y axis of the exact one."""
        if dialect == "bk211" and self.barrel.axes == "xya":
            return ("machining.barrel.axes: xya moves X, Y and the table together; BK211 drives X and one rotary table "
                    "(Table 11-2): use dialect fanuc, or axes: xa (the book's method)")
        return None


    def axes(self, dialect: str) -> str:
        """The program's axes: as given, else xya where the control has a Y axis (FANUC), xa on BK211."""
        return self.barrel.axes or ("xa" if dialect == "bk211" else "xya")

    @property
    def flank_tolerance_mm(self) -> float:
        """How far the cut may lie from either exact flank: the groove's width tolerance's larger
        deviation, else tolerance_mm."""
        band = self.barrel.groove_tolerance_mm
        return max(abs(band[0]), abs(band[1])) if band is not None else self.tolerance_mm

    def cam_problem(self, cam: CamSection | None) -> str | None:
        """The groove milled is a barrel cam section's."""
        if not isinstance(cam, BarrelCam):
            return ("machining.barrel: the groove milled is the cam's; add a cam section of kind barrel "
                    "(stops, index_angle_deg, roller_pitch_radius_mm, ... : see docs/barrel.md)")
        return None


class Generating(Section):
    """How a roller-gear cam is generated on a 4-axis machine, the cutter playing the roller: the
    blank turns on A (the cam axis), the cutter's axis swings on B about the turret axis (docs/
    roller-gear.md): the nodes and the axes' steps."""

    node_step: Literal["angle", "chord"] = Field(
        "chord", description="angle: a node every step_deg of A; chord: as few as machining.tolerance_mm allows on the "
        "developed pitch path"
    )
    step_deg: Annotated[float, Field(ge=0.01, le=30)] = Field(
        1.0, description="cam angle between nodes (deg) with node_step: angle, 0.01 to 30"
    )
    a_pulses_per_deg: Annotated[float, Field(ge=1, le=100_000)] = Field(
        1000.0, description="pulses of the A axis (the cam's) per degree"
    )
    b_pulses_per_deg: Annotated[float, Field(ge=1, le=100_000)] = Field(
        1000.0, description="pulses of the B axis (the swivel about the turret axis) per degree"
    )
    retract_mm: MachineLength = Field(
        5.0, description="how far the cutter's tip is withdrawn along its axis between passes (mm)"
    )
    plunge_feed_mm_min: Annotated[float, Field(gt=0, le=100_000)] = Field(
        100.0, description="the feed of the cutter onto its depth, off the cam (mm/min)"
    )


class RollerGearMachining(_MachiningCommon):
    """A roller-gear cam's grooves generated on A (the cam axis) and B (about the turret axis),
    the cutter on the roller's axis at the roller's radial place (docs/roller-gear.md)."""

    union_tag: ClassVar[str] = "roller_gear"
    marker: ClassVar[str | None] = "roller_gear"
    roller_gear: Generating = Field(description="the nodes and the axes' steps")
    tolerance_mm: Annotated[float, Field(ge=1e-4, le=1)] = Field(
        0.01, description="how far the cut may lie from the true flanks (mm): the linear A-B interpolation on the pitch "
        "surface, and the flanks the cutter leaves"
    )
    takeup_b_deg: Annotated[float, Field(ge=0, le=90)] | None = Field(
        None, description="take-up angle of the B axis (deg); backlash_takeup_mm.rotary_deg takes up A"
    )

    @model_validator(mode="before")
    @classmethod
    def _not_both(cls, data):
        if isinstance(data, dict) and ("contour" in data or "barrel" in data):
            raise ValueError("give one of contour (a plate cam), barrel (a barrel cam's groove) and roller_gear")
        return data

    def cam_problem(self, cam: CamSection | None) -> str | None:
        """The grooves generated are a roller-gear cam section's, the cutter no larger than its
        rollers."""
        if not isinstance(cam, RollerGearCam):
            return ("machining.roller_gear: the grooves generated are the cam's; add a cam section of kind "
                    "roller_gear (stops, index_angle_deg, center_distance_mm, ... : see docs/roller-gear.md)")
        if self.cutter_diameter_mm > 2.0 * cam.roller_radius_mm:
            return (f"machining.cutter_diameter_mm: {self.cutter_diameter_mm:g} mm is larger than the rollers "
                    f"({2.0 * cam.roller_radius_mm:g} mm); the cutter plays the roller: use its diameter or "
                    "a smaller one (two passes)")
        return None

    def dialect_problem(self, dialect: str) -> str | None:
        """FANUC writes the 4-axis program; BK211 drives X and one table."""
        if dialect != "fanuc":
            return "a roller-gear cam is generated on A and B together; BK211 drives X and one rotary table: use fanuc"
        return None



# the sections of the kinds -------------------------------------------------------------------

#: The cam sections by `kind`, and the machining sections by `union_tag`: the built-in kinds'
#: models, and those a kind's module adds with `register_sections`. The first cam section is the
#: kind of a cam section that names none.
CAM_SECTIONS: dict[str, type[CamSection]] = {"parallel": ParallelCam, "barrel": BarrelCam, "roller_gear": RollerGearCam}
MACHINING_SECTIONS: dict[str, type[MachiningSection]] = {
    m.union_tag: m for m in (PlateMachining, BarrelMachining, RollerGearMachining)}


def _cam_kind(value: Any) -> str:
    default = next(iter(CAM_SECTIONS))
    kind = value.get("kind", default) if isinstance(value, dict) else getattr(value, "kind", default)
    return kind if isinstance(kind, str) else "?"


def _machining_kind(value: Any) -> str:
    if not isinstance(value, dict):
        return str(getattr(value, "union_tag", "?"))
    marked = [tag for tag, m in MACHINING_SECTIONS.items() if m.marker is not None and m.marker in value]
    return marked[0] if marked else next(tag for tag, m in MACHINING_SECTIONS.items() if m.marker is None)


class Registered:
    """A spec field that is one of the registered sections, told apart by `discriminator`: a
    tagged union made when the model's schema is built, and again when a kind registers its
    sections (`register_sections`)."""

    def __init__(self, sections: dict[str, type[CamSection]] | dict[str, type[MachiningSection]],
                 discriminator: Any) -> None:
        self.sections, self.discriminator = sections, discriminator

    def models(self) -> list[type[Section]]:
        """The sections registered now."""
        return list(self.sections.values())

    def __get_pydantic_core_schema__(self, source: Any, handler: GetCoreSchemaHandler) -> CoreSchema:
        members = tuple(Annotated[m, Tag(tag)] for tag, m in self.sections.items())
        return handler.generate_schema(Annotated[Union[members], Discriminator(self.discriminator)])


Cam = Annotated[CamSection, Registered(CAM_SECTIONS, _cam_kind)]
Machining = Annotated[MachiningSection, Registered(MACHINING_SECTIONS, _machining_kind)]


def register_sections(cam: type[CamSection] | None = None, machining: type[MachiningSection] | None = None) -> None:
    """Add a kind's cam section (by its `kind`) and machining section (by its `union_tag`) to the
    spec, and rebuild the spec's model with them. A name already taken by another model is a
    ValueError; the same model again is nothing."""
    for sections, model, name in ((CAM_SECTIONS, cam, "kind"), (MACHINING_SECTIONS, machining, "union_tag")):
        if model is None:
            continue
        tag = _section_tag(model, name)
        if sections.get(tag, model) is not model:
            raise ValueError(f"the {name} {tag!r} is taken by {sections[tag].__qualname__}")
        sections[tag] = model  # type: ignore[assignment]  # each dict holds its own base's models
    Spec.model_rebuild(force=True)


def _section_tag(model: type[Section], name: str) -> str:
    """The tag of a section model: its `kind` literal's one value, or its `union_tag`."""
    if name == "union_tag":
        return str(getattr(model, "union_tag"))
    args = typing.get_args(model.model_fields["kind"].annotation)
    if len(args) != 1 or not isinstance(args[0], str):
        raise ValueError(f"{model.__qualname__}.kind must be a Literal of one name")
    return args[0]


# servo --------------------------------------------------------------------------------------


class ServoMotor(Section):
    """The DC servo motor of a feed drive (book 6.3, Eq 6-19..6-23)."""

    inertia_kgm2: Annotated[float, Field(ge=1e-7, le=100)] = Field(description="J_M, the rotor's inertia")
    torque_constant_Nm_per_A: Annotated[float, Field(ge=1e-3, le=1000)] = Field(description="k_T, torque per ampere")
    resistance_ohm: Annotated[float, Field(ge=1e-3, le=1000)] = Field(description="R_a, armature resistance")
    inductance_H: Annotated[float, Field(ge=1e-6, le=10)] = Field(description="L_a, armature inductance")
    rated_torque_Nm: Annotated[float, Field(gt=0, le=1e5)] = Field(description="continuous rated torque")
    rated_speed_rpm: Speed = Field(description="rated speed")
    back_emf_V_s_per_rad: Annotated[float, Field(ge=1e-3, le=1000)] | None = Field(
        None, description="k_e, back EMF per rad/s; default k_T (equal in SI units for a DC motor)")
    damping_Nm_s_per_rad: Annotated[float, Field(ge=0, le=1e4)] = Field(
        0.0, description="f_a, the motor's viscous damping (Eq 6-19)")


class GearStage(Section):
    """A gear pair or a worm and wheel between the motor and the screw (6.2.2)."""

    kind: Literal["gear", "worm"] = Field(description="gear: a gear pair; worm: a worm and its wheel")
    ratio: PositiveRatio = Field(description="z2/z1, the speed of its input over the speed of its output")
    inertia_kgm2: Annotated[float, Field(ge=0, le=100)] = Field(
        0.0, description="what turns with its output shaft (the wheel, the shaft), about that shaft")
    stiffness_Nm_per_rad: Annotated[float, Field(ge=1e-3, le=1e12)] | None = Field(
        None, description="torsional stiffness of its output shaft and mesh; default rigid")
    damping_Nm_s_per_rad: Annotated[float, Field(ge=0, le=1e6)] = Field(
        0.0, description="viscous damping on its output shaft")


class ScrewStage(Section):
    """The ball screw that drives the table: the last stage (6.2.1, Fig 6-1)."""

    kind: Literal["screw"] = Field(description="screw: a ball screw and nut")
    lead_mm: Annotated[float, Field(ge=0.01, le=1000)] = Field(description="L, table travel per screw turn")
    inertia_kgm2: Annotated[float, Field(ge=0, le=100)] = Field(0.0, description="J_s, the screw about its axis")
    stiffness_N_per_um: Annotated[float, Field(ge=1e-3, le=1e6)] = Field(
        description="k, axial stiffness of screw, nut and thrust bearings in series")
    damping_Nm_s_per_rad: Annotated[float, Field(ge=0, le=1e6)] = Field(
        0.0, description="viscous damping on the screw's shaft")


def _stage_kind(value) -> str:
    kind = value.get("kind") if isinstance(value, dict) else getattr(value, "kind", None)
    return "screw" if kind == "screw" else "gear"


ServoStage = Annotated[
    Union[Annotated[GearStage, Tag("gear")], Annotated[ScrewStage, Tag("screw")]], Discriminator(_stage_kind)]


class VelocityLoop(Section):
    """The velocity loop around the motor (Eq 6-2, 6-41, 6-42)."""

    amplifier_gain: Annotated[float, Field(ge=1e-3, le=1e6)] = Field(
        1000.0, description="k_A, the velocity amplifier's gain, V/V (book 6.4.2: 800-1000)")
    tacho_V_s_per_rad: Annotated[float, Field(ge=1e-6, le=100)] = Field(
        0.005, description="k_V, the velocity feedback (tachogenerator), V per rad/s")


#: The checks of the servo analysis (book 6.5, Table 6-1), by the names `servo.required` uses.
SERVO_CHECKS = ("stable", "inertia_match", "frequency_ratio", "working_band", "mechanical_frequency",
                "position_gain", "motor_speed", "motor_torque", "contour_error")


class Servo(Section):
    """The NC feed drive that cuts the cam: motor, transmission, table and loops (chapter 6)."""

    motor: ServoMotor = Field(description="the DC servo motor")
    stages: list[ServoStage] = Field(
        min_length=1, max_length=20, description="from the motor to the table: gear or worm stages, then the screw")
    table_mass_kg: Annotated[float, Field(ge=0.01, le=1e6)] = Field(description="m, the table with the work and fixture")
    guide_damping_N_s_per_m: Annotated[float, Field(ge=0, le=1e9)] = Field(
        0.0, description="C_r, viscous damping of the guideways (Eq 6-15)")
    friction_N: Annotated[float, Field(ge=0, le=1e7)] = Field(
        0.0, description="f_c, solid friction of the guideways (Eq 6-24)")
    friction_torque_Nm: Annotated[float, Field(ge=0, le=1e5)] = Field(
        0.0, description="T_c, solid friction torque of the transmission at the motor shaft (Eq 6-24)")
    position_gain_1_s: Annotated[float, Field(ge=0.01, le=10_000)] = Field(
        description="k_s, the system gain of the position loop (Eq 6-40)")
    velocity_loop: VelocityLoop = Field(default_factory=VelocityLoop, description="k_A and k_V")
    loop: Literal["semi_closed", "closed"] = Field(
        "semi_closed", description="semi_closed: the motor's encoder closes the loop; closed: a scale on the table")
    encoder_resolution_um: Annotated[float, Field(gt=0, le=1000)] = Field(
        1.0, description="the feedback's least count at the table")
    feed_mm_min: Annotated[float, Field(gt=0, le=100_000)] | None = Field(
        None, description="F, the feed whose following error is reported; default machining.feed_mm_min")
    working_band_rad_s: tuple[Annotated[float, Field(ge=0, le=1e7)], Annotated[float, Field(gt=0, le=1e7)]] | None = (
        Field(None, description="[low, high]: the frequencies the work excites, where no natural frequency may lie"))
    required: list[Literal[SERVO_CHECKS]] = Field(  # type: ignore[valid-type]
        default_factory=list, max_length=len(SERVO_CHECKS),
        description="checks that fail the command (exit 3) rather than warn: " + ", ".join(SERVO_CHECKS[1:])
        + " (stable always fails it)")

    @field_validator("stages")
    @classmethod
    def _screw_last(cls, stages):
        screws = [i for i, s in enumerate(stages) if s.kind == "screw"]
        if screws != [len(stages) - 1]:
            raise ValueError("the table is driven by one ball screw: end the stages with one stage of kind screw "
                             "(gear and worm stages before it)")
        return stages

    @field_validator("working_band_rad_s")
    @classmethod
    def _band_ordered(cls, band):
        if band is not None and not band[0] < band[1]:
            raise ValueError("give [low, high] with low below high")
        return band


# life ---------------------------------------------------------------------------------------

BearingKind = Literal["roller", "ball", "spherical_roller", "tapered_roller", "spherical_thrust_roller"]


class RatingGeometry(Section):
    """Inputs of the dynamic load rating of a roller bearing or cam follower (Eq 4-9)."""

    f_c: Annotated[float, Field(gt=0, le=1000)] = Field(
        description="geometry and material coefficient, from ISO 281's table"
    )
    rows: Annotated[int, Field(ge=1, le=10)] = Field(1, description="i, rows of rollers")
    rolling_elements: Annotated[int, Field(ge=1, le=1000)] = Field(description="Z, rollers per row")
    effective_length_mm: Annotated[float, Field(gt=0, le=1000)] = Field(description="L_a, roller length less chamfers")
    diameter_mm: Annotated[float, Field(gt=0, le=1000)] = Field(description="D_a, roller diameter")
    contact_angle_deg: Annotated[float, Field(ge=0, lt=90)] = Field(0.0, description="alpha, contact angle (deg)")


class LifeComponent(Section):
    """One rolling part whose life counts: a cam follower, an input or output bearing."""

    name: str = Field(min_length=1, description="a label for the tables")
    kind: BearingKind = Field("roller", description="bearing kind: its life exponent and least viscosity")
    dynamic_rating_N: Load_N | None = Field(None, description="C, from the data sheet")
    rating: RatingGeometry | None = Field(None, description="or C by Eq 4-9")
    equivalent_load_N: Load_N | None = Field(
        None, description="P; omit for a cam follower to use the load history of the sizing sections"
    )
    speed_rpm: Speed = Field(description="mean speed of the part")

    @model_validator(mode="after")
    def _one_rating(self):
        if (self.dynamic_rating_N is None) == (self.rating is None):
            raise ValueError("give dynamic_rating_N or rating (Eq 4-9), not both")
        return self


class Oil(Section):
    """Oil by its ISO VG data; its viscosity at operating temperature follows ASTM D341."""

    viscosity_40C_cSt: Annotated[float, Field(ge=2, le=1e5)] = Field(description="2 cSt up: ASTM D341's range")
    viscosity_100C_cSt: Annotated[float, Field(ge=2, le=1e5)] = Field(description="2 cSt up: ASTM D341's range")

    @model_validator(mode="after")
    def _thinner_when_hot(self):
        if self.viscosity_100C_cSt >= self.viscosity_40C_cSt:
            raise ValueError("viscosity_100C_cSt must be below viscosity_40C_cSt")
        return self


class BacklashStage(Section):
    backlash_deg: Annotated[float, Field(ge=0, le=90)] = Field(description="sum of the play of this stage")
    speed_ratio: Annotated[float, Field(gt=0, le=1e4)] = Field(
        description="K, speed of this stage / speed of the indexer input"
    )


class Clearance(Section):
    """The clearance factor a4 (4.4.6): given, from a measured acceleration, or the book's 1.2."""

    a4: Annotated[float, Field(ge=1, le=10)] | None = Field(
        None, description="the clearance factor given directly, 1 to 10"
    )
    measured_accel_ratio: Annotated[float, Field(ge=1, le=100)] | None = Field(
        None, description="B/A, measured peak output acceleration over the cam law's (Eq 4-25)"
    )
    input_stages: list[BacklashStage] | None = Field(None, max_length=100, description="input train play (Eq 4-28)")

    @model_validator(mode="after")
    def _not_both(self):
        if self.a4 is not None and self.measured_accel_ratio is not None:
            raise ValueError("give a4 or measured_accel_ratio, not both")
        return self


class FollowerLoad(Section):
    """How the output torque reaches the cam follower (4.4.1): Q = T / (l cos phi)."""

    pitch_radius_mm: CamLength | None = Field(None, description="l; default cam.roller_pitch_radius_mm")
    pressure_angle_deg: Annotated[float, Field(ge=0, lt=80)] | None = Field(
        None, description="one pressure angle for the whole cycle; omit to take the history of the cam section"
    )
    rollers_in_contact: Annotated[int, Field(ge=1, le=100)] = Field(1, description="rollers that share the load")


class Contact(Section):
    """Roller against cam for the Hertz check (Eq 4-7)."""

    roller_radius_mm: Annotated[float, Field(gt=0, le=1000)] | None = Field(
        None, description="default cam.roller_radius_mm"
    )
    cam_radius_mm: Annotated[float, Field(ge=-10_000, le=10_000)] | None = Field(
        None, description="cam curvature radius at the contact: convex > 0, concave < 0, omit for flat"
    )
    length_mm: Annotated[float, Field(gt=0, le=1000)] | None = Field(
        None, description="contact length; default cam.roller_width_mm"
    )
    load_N: Load_N | None = Field(None, description="default: the peak roller load of the cycle")
    E_GPa: Annotated[float, Field(gt=0, le=1000)] = Field(
        212.0, description="elastic modulus of cam and roller; the book's steel, 212 kN/mm^2"
    )
    poisson: Annotated[float, Field(ge=0, lt=0.5)] = Field(0.3, description="Poisson ratio of cam and roller steel")
    allowable_MPa: Annotated[float, Field(gt=0, le=1e5)] = Field(
        4000.0, description="allowable peak Hertz pressure; 4000 MPa is the reference stress of ISO 76 for "
        "hardened (HRC 58-64) roller steel"
    )

    @field_validator("cam_radius_mm")
    @classmethod
    def _nonzero(cls, v):
        if v is not None and v == 0:
            raise ValueError("cam_radius_mm cannot be 0; omit it for a flat cam")
        return v


class Life(Section):
    """Life of followers, bearings and the indexer (book chapter 4)."""

    reliability_pct: Annotated[float, Field(ge=90, le=99.9)] = Field(
        90.0, description="required reliability (%), 90 to 99.9 (a1, 4.4.3)"
    )
    reliability_standard: Literal["iso281_2007", "iso281_1990"] = Field(
        "iso281_2007", description="the a1 table: ISO 281:2007 or 1990"
    )
    material: Literal["air_melted", "vacuum_degassed", "vacuum_melted"] = Field(
        "air_melted", description="bearing steel making (a2, 4.4.4)"
    )
    oil_viscosity_cSt: Annotated[float, Field(ge=0.1, le=1e5)] | None = Field(
        None, description="nu_T at operating temperature (a3)"
    )
    oil: Oil | None = Field(None, description="or the oil's 40/100 C data with operating_temperature_C")
    operating_temperature_C: Annotated[float, Field(ge=-40, le=300)] = Field(
        40.0, description="operating temperature (deg C): f_t and the oil's viscosity"
    )
    hardness_HRC: Annotated[float, Field(gt=20, le=70)] = Field(60.0, description="raceway hardness (HRC): f_H")
    clearance: Clearance = Field(default_factory=Clearance, description="the clearance factor a4 (4.4.6)")
    follower: FollowerLoad | None = Field(None, description="how the output torque loads the cam follower (4.4.1)")
    contact: Contact | None = Field(None, description="the Hertz check of roller and cam (Eq 4-7)")
    components: list[LifeComponent] = Field(
        min_length=1, max_length=100, description="the followers and bearings whose lives count"
    )

    @model_validator(mode="after")
    def _one_oil(self):
        if self.oil_viscosity_cSt is not None and self.oil is not None:
            raise ValueError("give oil_viscosity_cSt or oil, not both")
        return self


# reference ------------------------------------------------------------------------------------


class Printed(Section):
    """Values as a source prints them, in its own (possibly mixed) units."""

    J_T: Annotated[float, Field(ge=-1e12, le=1e12)] | None = Field(
        None, description="total inertia as printed (the book rounds it before use)"
    )
    M_J: Annotated[float, Field(ge=-1e12, le=1e12)] | None = Field(None, description="inertia torque as printed")
    M_D: Annotated[float, Field(ge=-1e12, le=1e12)] | None = Field(None, description="dynamic torque as printed")
    M_V: Annotated[float, Field(ge=-1e12, le=1e12)] | None = Field(None, description="design torque as printed")
    M_e: Annotated[float, Field(ge=-1e12, le=1e12)] | None = Field(None, description="input peak torque as printed")
    P_kW: Annotated[float, Field(ge=-1e12, le=1e12)] | None = Field(None, description="power as printed (kW)")


class PrintedCoefficients(Section):
    """Catalogue coefficients as a source prints them (5.12: "from the catalogue: Cv, Ca, k")."""

    Cv: Annotated[float, Field(gt=0, le=100)] | None = Field(None, description="Cv as printed")
    Ca: Annotated[float, Field(gt=0, le=1000)] | None = Field(None, description="Ca as printed")
    k: Annotated[float, Field(gt=0, le=100)] | None = Field(None, description="k as printed")


class Reference(Section):
    """Where a spec comes from, and the values its source prints (shown in `book_comparison`)."""

    source: str = Field(description="where the printed values come from")
    printed: Printed = Field(default_factory=Printed, description="the source's printed results")
    coefficients: PrintedCoefficients = Field(
        default_factory=PrintedCoefficients, description="the cam coefficients as the source prints them"
    )
    size: str | None = Field(None, description="the size the source selected")
    notes: list[str] = Field(default_factory=list, max_length=100, description="remarks shown beside the comparison")


# the document -------------------------------------------------------------------------------


class Spec(Section):
    """A camtool design spec. Each command needs some sections; `require` names what is missing."""

    #: Keys of an earlier spec read under their new names, as warnings (spec.load.migrate).
    _deprecations: list[str] = PrivateAttr(default_factory=list)

    @property
    def deprecations(self) -> list[str]:
        """The warnings of the renamed keys this spec was read with (none for a current spec)."""
        return list(self._deprecations)

    name: str = Field(min_length=1, max_length=200, description="the design's name, in tables and program titles")
    indexer: Indexer | None = Field(None, description="what the indexer must do (5.1)")
    timing: Timing | None = Field(None, description="the cycle (Eq 5-1..5-5)")
    load: Load | None = Field(None, description="what the output drives (5.3-5.8)")
    life_h: Annotated[float, Field(gt=0, le=1e7)] | None = Field(
        None, description="required life L in hours (Table 5-1)"
    )
    catalogue: str | None = Field(None, description="built-in catalogue name, or a path to a catalogue YAML")
    cam: Cam | None = Field(None, description="the cam, by kind (parallel, barrel, roller_gear)")
    machining: Machining | None = Field(
        None, description="the NC job: a plate cam's contour, a barrel cam's groove (chapter 11) or a roller-gear "
        "cam's grooves generated on A and B"
    )
    life: Life | None = Field(None, description="life of the followers, bearings and indexer (chapter 4)")
    reference: Reference | None = Field(None, description="a source's printed values, for the book comparison")
    servo: Servo | None = Field(None, description="the NC feed drive that cuts the cam (chapter 6)")
    run: list[Literal["size", "life", "profile", "gcode", "servo"]] | None = Field(
        None, min_length=1, description="the jobs `camtool batch` runs on this spec, in this order (default: every "
        "job its sections allow)"
    )

    #: The sections each job needs (`require`'s command names them too).
    JOB_SECTIONS: ClassVar[dict[str, tuple[str, ...]]] = {
        "size": ("indexer", "timing", "load"), "life": ("life",), "profile": ("cam",), "gcode": ("machining",),
        "servo": ("servo",)}

    def missing_sections(self, job: str) -> list[str]:
        """The sections `job` needs that this spec does not have (an indexing cam section stands
        for the indexer section of `size`: it has the stops, the index angle and the law)."""
        present = {s for s in self.JOB_SECTIONS[job] if getattr(self, s) is not None}
        if job == "size" and isinstance(self.cam, IndexingCam):
            present.add("indexer")
        return [s for s in self.JOB_SECTIONS[job] if s not in present]

    def jobs(self) -> list[str]:
        """The jobs `camtool batch` runs: the `run` list, or every job whose sections are here."""
        if self.run is not None:
            return list(dict.fromkeys(self.run))
        return [job for job in self.JOB_SECTIONS if not self.missing_sections(job)]

    @model_validator(mode="after")
    def _runs_have_sections(self):
        """Each job of `run` has the sections it needs."""
        for job in self.run or ():
            missing = self.missing_sections(job)
            if missing:
                raise ValueError(f"run: {job} needs the section{'s' if len(missing) > 1 else ''} "
                                 f"{', '.join(missing)}; add {'them' if len(missing) > 1 else 'it'} or leave {job} out")
        return self

    @model_validator(mode="after")
    def _sections_fit(self):
        """A machining section that mills the spec's cam needs a cam of its kind; a servo section
        needs a feed, its own or the machining section's."""
        m = self.machining
        problem = m.cam_problem(self.cam) if m is not None else None
        if problem:
            raise ValueError(problem)
        if self.servo is not None and self.servo.feed_mm_min is None and m is None:
            raise ValueError("servo.feed_mm_min: missing; give the feed whose following error is reported (mm/min), "
                             "or a machining section with its feed_mm_min")
        return self

    def require(self, *sections: str, command: str) -> Any:
        """Return the named sections, or raise BadInput naming the first that is missing."""
        from ..errors import BadInput

        for s in sections:
            if getattr(self, s) is None:
                raise BadInput(f"{s}: missing section; `camtool {command}` needs it (see README, spec walkthrough)")
        values = tuple(getattr(self, s) for s in sections)
        return values[0] if len(values) == 1 else values
