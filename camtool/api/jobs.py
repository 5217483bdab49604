"""The library's jobs over one spec: `size`, `life` and `profile` (`gcode` has its own module).
Each takes a path, a mapping or a Spec, raises BadInput (exit 2) for bad input, and returns a
frozen result whose `failures` say whether the required checks pass (exit 0 or 3)."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

from .results import BarrelProfileResult, LifeResult, ProfileResult, RollerGearProfileResult, SizeResult
from ..jsondoc import jsonable
from .source import SpecLike, about, open_spec

if TYPE_CHECKING:
    from ..drawing.step import Blank, StepSolid
    from ..geometry.solid_mesh import BodyMesh
    from ..geometry.barrel_design import BarrelDesign
    from ..geometry.roller_gear_design import RollerGearDesign
    from ..geometry.solid_mesh import GrooveModel
    from ..life.analysis import LifeAnalysis
    from ..life.load import PressureAngle
    from ..spec.model import Spec
    from ..verify.roller_sim import SimulationReport, Turret


_T = TypeVar("_T")


def _computed(spec: SpecLike, base_dir: str | os.PathLike[str] | None,
              compute: Callable[[Spec, Path | None], _T]) -> _T:
    """`compute(spec, base_dir)` over the validated spec, its messages naming the spec's file."""
    src = open_spec(spec, base_dir)
    with about(src.label):
        return compute(src.spec, src.base_dir)


def size(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None) -> SizeResult:
    """Size the indexer (sections indexer, timing, load, life_h, catalogue; chapter 5)."""
    from ..sizing.selection import size_indexer

    sizing = _computed(spec, base_dir, size_indexer)
    return SizeResult(failures=tuple(sizing.failures), warnings=tuple(sizing.warnings),
                      document=jsonable(sizing.as_dict()), sizing=sizing)


def life(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None) -> LifeResult:
    """Follower, bearing, system and indexer life (section life, and the sizing sections for a
    follower's load history; chapter 4)."""
    analysis = _computed(spec, base_dir, life_of_spec)
    return LifeResult(failures=tuple(analysis.failures), warnings=tuple(analysis.warnings),
                      document=jsonable(analysis.as_dict()), analysis=analysis)


#: How closely the B-rep's volume must agree with the mesh's (--step, issue: within 0.5 %).
STEP_VOLUME_AGREEMENT = 0.005


def _barrel_result(barrel: BarrelDesign, solid: bool, step: bool) -> BarrelProfileResult:
    """The barrel design's result, with its solid made and simulated when asked for, and with
    `step` its B-rep as well."""
    from ..geometry.barrel_body import cam_body, groove_model
    from ..verify.barrel_sim import Turret

    g = barrel.geometry

    def brep(body: BodyMesh) -> tuple[StepSolid | None, dict[str, Any], list[str]]:
        from ..drawing.step import cylinder_blank

        return _brep(groove_model(g), cylinder_blank(g.outer_radius_m, body.x_range_m), "barrel cam", body)

    parts = _solid(barrel, solid or step, lambda: cam_body(g, barrel.mesh_tolerance_m), lambda: Turret.of(g),
                   brep if step else None, "docs/barrel.md")
    return BarrelProfileResult(design=barrel, **parts)


def _roller_gear_result(ribs: RollerGearDesign, solid: bool, step: bool) -> RollerGearProfileResult:
    """The roller-gear design's result, with its solid made and simulated when asked for."""
    from ..geometry.roller_gear_body import cam_body, groove_model
    from ..verify.roller_gear_sim import GloboidTurret

    g = ribs.geometry

    def brep(body: BodyMesh) -> tuple[StepSolid | None, dict[str, Any], list[str]]:
        from ..drawing.step import globoid_blank

        return _brep(groove_model(g), globoid_blank(g.center_distance_m, g.waist_radius_m, g.length_m),
                     "roller-gear cam", body)

    parts = _solid(ribs, solid or step, lambda: cam_body(g, ribs.mesh_tolerance_m), lambda: GloboidTurret.of(g),
                   brep if step else None, "docs/roller-gear.md")
    return RollerGearProfileResult(design=ribs, **parts)


def _solid(design: BarrelDesign | RollerGearDesign, wanted: bool, make_body: Callable[[], BodyMesh],
           turret: Callable[[], Turret],
           make_brep: Callable[[BodyMesh], tuple[StepSolid | None, dict[str, Any], list[str]]] | None,
           doc: str) -> dict[str, Any]:
    """The fields of a right-angle cam's result (api.results.SolidCamResult): the design's
    document and failures, with, when `wanted` and the design lets it close (an undercut flank
    folds over), its solid made, the rollers simulated against it (verify.roller_sim), and its
    B-rep (`make_brep`), each with why it is not to be written (the kind's limits are in `doc`)."""
    from .. import progress
    from ..verify.roller_sim import simulate

    d = design.as_dict()
    failures = list(design.failures)
    body = report = brep = None
    solid_problem = step_problem = None
    if wanted and design.undercut:
        solid_problem = "the solid cannot be made: a flank of the groove is undercut (folds over itself)"
    elif wanted:
        with progress.task("making the cam's solid and simulating the rollers"):
            try:
                body = make_body()
            except ValueError as exc:
                solid_problem = f"the solid cannot be made: {exc}"
                failures.append(solid_problem)
            else:
                report = simulate(body.vertices, body.faces, turret(), body.tolerance_m)
    if body is not None and report is not None:
        found = _simulation_failures(report, body.tolerance_m, doc)
        failures += found
        if report.max_penetration_m > body.tolerance_m:
            solid_problem = "the solid is not written: " + found[-1]
        d["solid"] = {"volume_mm3": body.volume_m3 * 1e9, "triangles": int(len(body.faces)),
                      "mesh_tolerance_mm": body.tolerance_m * 1000.0,
                      "x_range_mm": [v * 1000.0 for v in body.x_range_m], "simulation": report.as_dict()}
        if make_brep is not None:
            with progress.task("making the cam's B-rep solid"):
                brep, d["solid"]["step"], problems = make_brep(body)
            failures += problems
            step_problem = problems[0] if problems else None
    d["failures"] = failures
    d["feasible"] = not failures
    return dict(failures=tuple(failures), warnings=tuple(d["warnings"]), document=jsonable(d), body=body,
                simulation=report, brep=brep, solid_problem=solid_problem, step_problem=step_problem)


def _simulation_failures(report: SimulationReport, tolerance_m: float, doc: str) -> list[str]:
    """What the rollers carried through a cam turn found beyond the solid's tolerance, with the
    reason when they found no flank within the rays' reach or a roller in material."""
    from ..verify.roller_sim import REACH_TOLERANCES

    reach = REACH_TOLERANCES * tolerance_m * (1.0 - 1e-9)
    found = [("gap between a flank and a roller", report.max_gap_m,
              "the roller nearest the line of centres, which carries the load, finds no flank within reach on one "
              "side, where the groove beside it has taken the land between them (space the rollers wider or make "
              "them smaller)"),
             # the groove is what the rollers sweep: a roller in material is the solid's fault
             ("penetration of a roller", report.max_penetration_m,
              "the solid, bounded by the flanks' envelope, is not the volume the rollers sweep here (the envelope "
              f"folds over itself: a known limit, {doc})")]
    return [f"the simulated rollers against the solid: the largest {what} is {value * 1000:.4f} mm, beyond "
            f"cam.mesh_tolerance_mm = {tolerance_m * 1000:g}" + (f"; {why}" if value >= reach else "")
            for what, value, why in found if not value <= tolerance_m]


def _brep(model: GrooveModel, blank: Blank, name: str,
          body: BodyMesh) -> tuple[StepSolid | None, dict[str, Any], list[str]]:
    """The cam as a B-rep (drawing.step) with the flanks fitted within the solid's tolerance over
    FLANK_FIT_SHARE, checked: one valid solid whose volume agrees with the mesh's."""
    from ..drawing.step import cam_step
    from ..fitting.groove_surfaces import FLANK_FIT_SHARE, groove_surfaces

    fit = body.tolerance_m / FLANK_FIT_SHARE
    try:
        surfaces = groove_surfaces(model, fit)
        brep = cam_step(surfaces, blank, name)
    except ValueError as exc:
        return None, {"flank_fit_tolerance_mm": fit * 1000.0}, [f"the B-rep solid (--step) cannot be made: {exc}"]
    agreement = brep.volume_m3 / body.volume_m3 - 1.0
    d = {"flank_fit_tolerance_mm": fit * 1000.0, "flank_fit_deviation_mm": surfaces.flank_deviation_m * 1000.0,
         "volume_mm3": brep.volume_m3 * 1e9, "volume_against_mesh": agreement, "faces": brep.faces,
         "solids": brep.solids, "valid": brep.valid}
    problems = []
    if not (brep.valid and brep.solids == 1):
        problems.append(f"the B-rep (--step) is not one valid solid: the kernel finds {brep.solids} solid(s), "
                        f"{'valid' if brep.valid else 'with faults'}")
    if not abs(agreement) <= STEP_VOLUME_AGREEMENT:
        problems.append(f"the B-rep's volume (--step) differs from the mesh's by {agreement:.2%}, beyond "
                        f"{STEP_VOLUME_AGREEMENT:.1%}")
    return (None if problems else brep), d, problems


def _step_possible(kind: str) -> None:
    """BadInput unless a STEP solid can be made: a barrel or roller-gear cam, and the CAD kernel
    installed."""
    from ..drawing.step import available
    from ..errors import BadInput

    if kind not in ("barrel", "roller_gear"):
        raise BadInput("--step: the B-rep solid is made for barrel and roller-gear cams; a parallel cam's plates are "
                       "drawn with --dxf")
    if not available():
        raise BadInput("--step needs the CAD kernel OCP: pip install 'camtool[cad]'")


def life_of_spec(spec: Spec, base_dir: Path | None) -> LifeAnalysis:
    """`life_analysis` with the pressure history of the spec's own cam (geometry), when a
    follower's load history needs it."""
    from ..geometry.design import pressure_history
    from ..life.analysis import life_analysis
    from ..spec.model import ParallelCam

    def history() -> PressureAngle | None:
        cam = spec.cam
        return pressure_history(cam) if isinstance(cam, ParallelCam) else None

    return life_analysis(spec, base_dir, history)


def profile(spec: SpecLike, *, base_dir: str | os.PathLike[str] | None = None,
            solid: bool = True, step: bool = False) -> ProfileResult | BarrelProfileResult | RollerGearProfileResult:
    """Synthesise, check and verify by simulation the plates of the cam section (3.3.1), check
    the ribs of a roller-gear cam (3.3.5-3.3.6), or check the groove of a barrel cam (3.3.2-3.3.4) and, with `solid`, make its solid and verify
    it by carrying the rollers through a cam turn against it; with `step`, also its B-rep for a
    STEP file (needs camtool[cad]), checked against the mesh."""
    from .. import progress
    from ..geometry.design import check_hub, design_parallel
    from ..verify.conjugacy import simulate_design

    src = open_spec(spec, base_dir)
    with about(src.label):
        cam = src.spec.require("cam", command="profile")
    if step:
        _step_possible(cam.kind)  # of the option, not of the spec
    with about(src.label):
        if cam.kind == "barrel":
            from ..geometry.barrel_design import design_barrel

            with progress.task("checking the barrel groove"):
                barrel = design_barrel(cam)
            return _barrel_result(barrel, solid, step)
        if cam.kind == "roller_gear":
            from ..geometry.roller_gear_design import design_roller_gear

            with progress.task("checking the roller-gear ribs"):
                ribs = design_roller_gear(cam)
            return _roller_gear_result(ribs, solid, step)
        design = design_parallel(src.spec, src.base_dir)
        check_hub(design, cam)
    with progress.task("simulating the mechanism"):
        conjugacy = simulate_design(design)
    d = design.as_dict(conjugacy)
    return ProfileResult(failures=tuple(d["failures"]), warnings=tuple(d["warnings"]), document=jsonable(d),
                         design=design, conjugacy=conjugacy, cam=cam, name=src.spec.name)
