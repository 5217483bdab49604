"""What the library's jobs return: a verdict (`failures`, empty when every required check
passes), `warnings`, the document `to_dict()` (the command's `--json`), the numbers as the core
computed them, and the artefacts (program text, drawing, tables) as attributes that nothing
writes to a file."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ..accuracy.analysis import AccuracyAnalysis
    from ..drawing.dxf import PlatesDrawing
    from ..drawing.plates import FittedPlate
    from ..drawing.step import StepSolid
    from ..geometry.barrel_design import BarrelDesign
    from ..geometry.design import ParallelDesign
    from ..geometry.roller_gear_design import RollerGearDesign
    from ..geometry.solid_mesh import BodyMesh, FlankMesh
    from ..life.analysis import LifeAnalysis
    from ..nc.barrel import BarrelJob
    from ..nc.plate import PlateJob
    from ..nc.roller_gear import RollerGearJob
    from ..servo.analysis import ServoAnalysis
    from ..sizing.results import Sizing
    from ..spec.model import ParallelCam
    from ..verify.conjugacy import ConjugacyReport
    from ..verify.roller_sim import SimulationReport


@dataclass(frozen=True, kw_only=True)
class JobResult:
    failures: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    document: dict[str, Any] = field(default_factory=dict, repr=False)

    @property
    def passed(self) -> bool:
        """Every required check passed (the command exits 0)."""
        return not self.failures

    def to_dict(self) -> dict[str, Any]:
        """The command's `--json` document (a copy: the result stays as it was)."""
        return copy.deepcopy(self.document)


@dataclass(frozen=True, kw_only=True)
class SizeResult(JobResult):
    """`size`: torques, power and catalogue size (chapter 5)."""

    sizing: Sizing


@dataclass(frozen=True, kw_only=True)
class LifeResult(JobResult):
    """`life`: component, system and indexer life (chapter 4)."""

    analysis: LifeAnalysis


@dataclass(frozen=True, kw_only=True)
class ServoResult(JobResult):
    """`servo`: the feed drive's models, errors and matching checks (chapter 6)."""

    analysis: ServoAnalysis

    def figure(self, fmt: str = "png") -> bytes:
        """Step response, following error of a ramp and the Bode plot of the full model (png, jpg,
        svg or pdf; needs matplotlib)."""
        from ..plots.servo import plot_servo

        return plot_servo(self.analysis, fmt)


@dataclass(frozen=True, kw_only=True)
class AnalyzeResult(JobResult):
    """`analyze`: a test rig's measurements against the theory, and their error analysis
    (chapters 9-10)."""

    analysis: AccuracyAnalysis

    def figure(self, fmt: str = "png") -> bytes:
        """Measured against theoretical output, the error curve and the histogram of the dwell
        errors with the fitted normal (png, jpg, svg or pdf; needs matplotlib)."""
        from ..plots.accuracy import plot_accuracy

        return plot_accuracy(self.analysis, fmt)


@dataclass(frozen=True, kw_only=True)
class ProfileResult(JobResult):
    """`profile`: the checked and verified plates of a parallel indexer (3.3.1, chapter 8). The
    drawing and the point table are made when first asked for."""

    design: ParallelDesign
    conjugacy: ConjugacyReport | None = None  # the simulated mechanism (None: it could not run)
    cam: ParallelCam  # the tolerance and hub of the drawing
    name: str = "cam"  # the spec's name, in the drawing's data block

    @cached_property
    def fitted(self) -> list[FittedPlate]:
        """Each plate's contour fitted as the drawing has it (drawing.plates.FittedPlate): the G1
        arc spline within cam.chord_tolerance_mm, measured both ways against the true profile."""
        from ..drawing.plates import fitted_plates

        return fitted_plates(self.design, self.cam, fit=self._closed)

    @property
    def _closed(self) -> bool:
        return all(p.closed for p in self.design.plates)

    @cached_property
    def dxf(self) -> bytes:
        """The DXF drawing (R2010, mm, drawing.dxf.plates_dxf): the assembly in modelspace and a
        sheet per plate beside it, each with its layout; the contours as fitted arcs (as points
        when a plate does not close)."""
        from ..drawing.dxf import plates_dxf

        return plates_dxf(self._drawing(self.fitted), points=not self._closed)

    @cached_property
    def dxf_points(self) -> bytes:
        """The same drawing with the contours as point polylines, the form before fitted arcs."""
        from ..drawing.dxf import plates_dxf
        from ..drawing.plates import fitted_plates

        return plates_dxf(self._drawing(fitted_plates(self.design, self.cam, fit=False)), points=True)

    def pdf(self) -> bytes:
        """The plates' sheets as a PDF, one page per plate, rendered from the DXF drawing by
        ezdxf's drawing add-on with matplotlib."""
        from ..plots.sheets import sheets_pdf

        return sheets_pdf(self.dxf)

    def _drawing(self, fitted: list[FittedPlate]) -> PlatesDrawing:
        from .. import __version__
        from ..drawing.plates import plates_drawing

        return plates_drawing(self.design, self.cam, self.name, __version__, fitted)

    @cached_property
    def csv(self) -> str:
        """The drawn contour points: plate, x_mm, y_mm."""
        from ..geometry.design import profile_table

        lines = ["plate,x_mm,y_mm"] + [f"{p},{x:.6f},{y:.6f}" for p, x, y in profile_table(self.design)]
        return "\n".join(lines) + "\n"

    def figure(self, fmt: str = "png") -> bytes:
        """Plates and pressure angle as a figure (png, jpg, svg or pdf; needs matplotlib)."""
        from ..plots.profile import plot_parallel

        return plot_parallel(self.design, fmt)


@dataclass(frozen=True, kw_only=True)
class SolidCamResult(JobResult):
    """`profile` of a right-angle cam made as a solid (barrel, roller gear): its design, and, when
    asked for, its solid, the rollers simulated against it and its B-rep, with why any of them
    is not to be written."""

    design: BarrelDesign | RollerGearDesign
    body: BodyMesh | None = None  # when the solid was made
    simulation: SimulationReport | None = None  # the rollers carried against the body
    brep: StepSolid | None = None  # when the B-rep was asked for and passed its checks
    solid_problem: str | None = None  # why the solid is not written (None: it may be)
    step_problem: str | None = None  # why the B-rep is not written

    LABEL = "cam"

    @cached_property
    def stl(self) -> bytes:
        """The cam's solid, the blank less the grooves, as a binary STL file in mm."""
        from ..drawing.stl import stl_bytes

        if self.body is None:
            raise ValueError("the solid was not made (api.profile(..., solid=True))")
        return stl_bytes(self.body.vertices, self.body.faces, self.LABEL)

    @property
    def solid_is_the_groove(self) -> bool:
        """Whether the simulated rollers found the solid right where they run: no roller in its
        material beyond the tolerance (a solid with a roller in it is not written, even with
        --allow-infeasible; docs/barrel.md)."""
        return (self.body is not None and self.simulation is not None
                and self.simulation.max_penetration_m <= self.body.tolerance_m)

    def flank_mesh(self) -> FlankMesh:
        """The mesh of the cam's flanks."""
        raise NotImplementedError

    @cached_property
    def flanks_stl(self) -> bytes:
        """Both flanks of every groove on the cam, index and dwell, as an open binary STL in mm,
        the facets' normals out of the material."""
        from ..drawing.stl import stl_bytes

        mesh = self.flank_mesh()
        return stl_bytes(mesh.vertices, mesh.faces, f"{self.LABEL} flanks")

    @property
    def step(self) -> bytes:
        """The cam's solid as one B-rep in a STEP file (AP214, mm)."""
        if self.brep is None:
            raise ValueError("the B-rep was not made, or failed its checks (api.profile(..., step=True))")
        return self.brep.data


@dataclass(frozen=True, kw_only=True)
class BarrelProfileResult(SolidCamResult):
    """`profile` of a barrel cam: its groove checked (3.3.2-3.3.4), and its solid."""

    design: BarrelDesign
    LABEL = "barrel cam"

    def flank_mesh(self) -> FlankMesh:
        from ..geometry.barrel_body import flank_mesh

        return flank_mesh(self.design.geometry, self.design.mesh_tolerance_m)

    @cached_property
    def dxf(self) -> bytes:
        """The developed groove at the effective radius (R2010, mm): centre line and flanks."""
        from ..drawing.dxf import developed_groove_dxf
        from ..geometry.barrel_design import developed_groove

        g = self.design.geometry
        return developed_groove_dxf(developed_groove(g), g.effective_radius_m * 1000.0)

    @cached_property
    def csv(self) -> str:
        """The theta-tau and theta-x-y machining coordinates of the main grooves (Eq 3-13, 3-14)."""
        from ..geometry.barrel_design import machining_table

        cols = ("groove", "theta_deg", "tau_deg", "tau_p_deg", "x_mm", "y_mm")
        rows = machining_table(self.design.geometry)
        lines = [",".join(cols)] + [
            f"{r['groove']}," + ",".join(f"{r[c]:.6f}" for c in cols[1:]) for r in rows]
        return "\n".join(lines) + "\n"

    def figure(self, fmt: str = "png") -> bytes:
        """Pressure angles over the index and along the roller (png, jpg, svg or pdf)."""
        from ..plots.profile import plot_barrel

        return plot_barrel(self.design, fmt)


@dataclass(frozen=True, kw_only=True)
class GcodeResult(JobResult):
    """`gcode`: the NC program of a plate cam (11.2) or a barrel cam's groove (11.1), read back
    and measured; a program with failures must not go to a machine."""

    program: str
    job: PlateJob | BarrelJob | RollerGearJob
    node_table_csv: str | None = None  # a barrel cam's node table (Table 11-1)


@dataclass(frozen=True, kw_only=True)
class RollerGearProfileResult(SolidCamResult):
    """`profile` of a roller-gear cam: its ribs checked (3.3.5-3.3.6), and its solid."""

    design: RollerGearDesign
    LABEL = "roller-gear cam"

    def flank_mesh(self) -> FlankMesh:
        from ..geometry.roller_gear_body import flank_mesh

        return flank_mesh(self.design.geometry, self.design.mesh_tolerance_m)

    def figure(self, fmt: str = "png") -> bytes:
        """The pressure angle of each rib over the index and along the roller (png, jpg, svg or
        pdf; needs matplotlib)."""
        from ..plots.profile import plot_roller_gear

        return plot_roller_gear(self.design, fmt)
