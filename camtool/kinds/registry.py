"""The registry of kinds: each kind of cam (cam.kind) and of NC job (the machining section's
`union_tag`) is one module of camtool/kinds/ that registers one object implementing `Kind`.
The jobs of camtool.api, `camtool check`, batch, sweep, the CLI's outputs and the spec's unions
(`spec.model.register_sections`) reach a kind only through this registry, so that nothing
outside a kind's module asks which kind it is.

Kinds of other packages register through the entry-point group `camtool.kinds` (as pytest's
plugins do through `pytest11`): the entry point names a module that registers its kind when
imported, or the kind object itself (docs/extending.md)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Protocol, TypeVar, runtime_checkable

from ..errors import BadInput

if TYPE_CHECKING:
    from ..life.load import PressureAngle
    from ..fitting.contour import Contour
    from ..servo.analysis import ContourArc
    from ..spec.model import CamSection, MachiningSection, Spec
    from .results import GcodeResult, ProfileResult

#: The entry-point group of the kinds of other packages.
ENTRY_POINT_GROUP = "camtool.kinds"


@dataclass(frozen=True)
class GcodeOptions:
    """What `camtool gcode` asks of a machining section beyond the spec: the dialect to write
    (checked against the section's `dialect_problem` already), the arc words, integer
    least-increment words [mm] and the node table."""

    dialect: str
    arc_format: str = "ij"
    integer_units: float | None = None
    node_table: bool = False


@runtime_checkable
class Kind(Protocol):
    """One kind: a cam section with its design (`profile`) and checks, a machining section with
    its NC job (`gcode`), or both. `KindBase` gives the steps a kind does not have, refused."""

    @property
    def name(self) -> str:
        """cam.kind, or the machining section's union_tag."""
        ...

    @property
    def cam_section(self) -> type[CamSection] | None:
        """The spec model of its cam section."""
        ...

    @property
    def machining_section(self) -> type[MachiningSection] | None:
        """The spec model of its machining section."""
        ...

    @property
    def profile_result(self) -> type[ProfileResult] | None:
        """What `profile` returns: its artefacts (ProfileResult.MAKES) and report."""
        ...

    @property
    def node_table(self) -> bool:
        """Its gcode job makes a node table (`camtool gcode --table`)."""
        ...

    def profile(self, spec: Spec, base_dir: Path | None, *, solid: bool, step: bool) -> ProfileResult:
        """The cam section designed, checked and verified; with `solid` its solid made and
        verified, with `step` its B-rep too (only where `profile_result` makes "step")."""
        ...

    def check(self, spec: Spec, base_dir: Path | None) -> None:
        """BadInput for what `profile` would refuse of the cam section beyond its model's own
        rules, without the heavy work (`camtool check`)."""
        ...

    def follower_pressure(self, cam: CamSection) -> Callable[[], PressureAngle | None] | None:
        """The follower's pressure angle over the cycle from the synthesised cam, for the life
        job's load history (None: the kind gives none; the function's None: the cam is
        infeasible)."""
        ...

    def cam_turns_per_index(self, stops: int) -> float:
        """How many turns the cam makes per index of an indexer of this kind with `stops`
        stations (the sizing's cycle, Eq 5-3..5-5)."""
        ...

    def plate_contour(self, spec: Spec, base_dir: Path | None, source: str, tolerance_mm: float) -> Contour:
        """The contour `machining.contour.source` names among this cam's plates, in mm."""
        ...

    def gcode(self, spec: Spec, base_dir: Path | None, options: GcodeOptions) -> GcodeResult:
        """The NC program of the machining section, read back and measured against the true walls."""
        ...

    def option_problem(self, options: GcodeOptions) -> str | None:
        """Why the gcode job refuses `options` for this kind's program (None: it takes them),
        naming the option."""
        ...

    def check_machining(self, spec: Spec, base_dir: Path | None) -> None:
        """BadInput for what `gcode` would refuse of the machining section, up to the fit."""
        ...

    def contour_arc(self, spec: Spec, base_dir: Path | None) -> ContourArc | None:
        """The tool centre's tightest arc of the program, for the servo job's contour error
        (None: the kind's program has none the servo model reads)."""
        ...


class KindBase:
    """The steps a kind does not have, each refused with the field to change; a kind's class
    derives from it and gives what it has."""

    name: str
    cam_section: type[CamSection] | None = None
    machining_section: type[MachiningSection] | None = None
    profile_result: type[ProfileResult] | None = None
    node_table: bool = False

    def profile(self, spec: Spec, base_dir: Path | None, *, solid: bool, step: bool) -> ProfileResult:
        raise BadInput(f"cam.kind: {self.name} has no design; `camtool profile` designs the cam kinds "
                       f"{', '.join(k.name for k in cam_kinds())}")

    def check(self, spec: Spec, base_dir: Path | None) -> None:
        return None

    def follower_pressure(self, cam: CamSection) -> Callable[[], PressureAngle | None] | None:
        return None

    def cam_turns_per_index(self, stops: int) -> float:
        """One index per cam turn (the right-angle cams, book 3.3.2, 3.3.5)."""
        return 1.0

    def plate_contour(self, spec: Spec, base_dir: Path | None, source: str, tolerance_mm: float) -> Contour:
        raise BadInput(f"machining.contour.source: a {self.name} cam has no plate {source}; give the contour as "
                       "points or elements")

    def gcode(self, spec: Spec, base_dir: Path | None, options: GcodeOptions) -> GcodeResult:
        raise BadInput(f"machining: camtool writes no program for a {self.name} section")

    def option_problem(self, options: GcodeOptions) -> str | None:
        if options.node_table and not self.node_table:
            return (f"--table: node tables are for barrel cams (machining.barrel); this spec mills a "
                    f"{self.name.replace('_', '-')} cam")
        return None

    def check_machining(self, spec: Spec, base_dir: Path | None) -> None:
        return None

    def contour_arc(self, spec: Spec, base_dir: Path | None) -> ContourArc | None:
        return None


_S = TypeVar("_S")


def own(section: object, model: type[_S]) -> _S:
    """`section` as the kind's own model: the registry hands a kind only the sections it
    registered (and the spec model pairs a machining section with its cam: `cam_problem`)."""
    assert isinstance(section, model), f"a {model.__name__} section, not {type(section).__name__}"
    return section


_CAM: dict[str, Kind] = {}
_MACHINING: dict[str, Kind] = {}
_plugins_loaded = False


def register(kind: Kind) -> Kind:
    """Enter `kind` under its cam section's kind and its machining section's tag, and its
    sections into the spec's unions. A name another kind holds is a ValueError; the same kind
    again is nothing. Returns the kind (a module's `KIND = register(...)`)."""
    from ..spec.model import register_sections

    if not isinstance(kind, Kind):
        raise TypeError(f"{kind!r} does not implement camtool.kinds.registry.Kind")
    for table, section in ((_CAM, kind.cam_section), (_MACHINING, kind.machining_section)):
        if section is not None and table.get(kind.name, kind) is not kind:
            raise ValueError(f"the kind {kind.name!r} is registered already, by {table[kind.name]!r}")
    register_sections(cam=kind.cam_section, machining=kind.machining_section)
    if kind.cam_section is not None:
        _CAM[kind.name] = kind
    if kind.machining_section is not None:
        _MACHINING[kind.name] = kind
    return kind


def load_plugins() -> None:
    """Import the kinds of other packages (the entry points of ENTRY_POINT_GROUP), once. A
    plugin that fails to load is a BadInput naming it, not a traceback."""
    global _plugins_loaded
    if _plugins_loaded:
        return
    _plugins_loaded = True
    for ep in sorted(metadata.entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        try:
            obj = ep.load()
        except Exception as exc:  # a third party's fault: named, and the built-in kinds still work
            raise BadInput(f"the cam kind plugin {ep.name} ({ep.value}) cannot be loaded: "
                           f"{exc.__class__.__name__}: {exc}") from None
        if not isinstance(obj, ModuleType):  # a module registers its kind as it is imported
            register(obj)


def cam_kinds() -> Iterator[Kind]:
    """The kinds with a cam section, in the order they registered."""
    return iter(list(_CAM.values()))


def named(name: str) -> Kind | None:
    """The cam kind of that name (an indexer.kind), or None (the oscillator has no cam kind)."""
    return _CAM.get(name)


def of_cam(cam: CamSection) -> Kind:
    """The kind of a cam section."""
    return _CAM[cam.kind]


def of_machining(machining: MachiningSection) -> Kind:
    """The kind of a machining section."""
    return _MACHINING[machining.union_tag]
