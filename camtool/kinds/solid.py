"""What the right-angle cams made as solids (barrel, roller gear) share in `profile`: the
result with its solid, the rollers simulated against it and its B-rep, each checked, and the
report's table of grooves or ribs."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any, ClassVar

from ..jsondoc import jsonable
from ..report import Report, Table, fmt
from .results import ProfileResult

if TYPE_CHECKING:
    from ..drawing.step import Blank, StepSolid
    from ..geometry.flank_checks import Family
    from ..life.load import PressureAngle
    from ..geometry.barrel_design import BarrelDesign
    from ..geometry.roller_gear_design import RollerGearDesign
    from ..geometry.solid_mesh import BodyMesh, FlankMesh, GrooveModel
    from ..verify.roller_sim import SimulationReport, Turret

#: How closely the B-rep's volume must agree with the mesh's (--step, issue: within 0.5 %).
STEP_VOLUME_AGREEMENT = 0.005


@dataclass(frozen=True, kw_only=True)
class SolidCamResult(ProfileResult):
    """`profile` of a right-angle cam made as a solid (barrel, roller gear): its design, and, when
    asked for, its solid, the rollers simulated against it and its B-rep, with why any of them
    is not to be written."""

    design: BarrelDesign | RollerGearDesign
    body: BodyMesh | None = None  # when the solid was made
    simulation: SimulationReport | None = None  # the rollers carried against the body
    brep: StepSolid | None = None  # when the B-rep was asked for and passed its checks
    solid_problem: str | None = None  # why the solid is not written (None: it may be)
    step_problem: str | None = None  # why the B-rep is not written
    name: str = "cam"  # the spec's name, the drawing's title

    LABEL: ClassVar[str] = "cam"
    MAKES: ClassVar[tuple[str, ...]] = ("plot", "stl", "flanks_stl", "step")
    BATCH_FILES = {"cam.stl": "stl", "cam.step": "step"}

    @classmethod
    def refusal(cls, artefact: str) -> str | None:
        """As every kind's, and a B-rep needs the CAD kernel installed."""
        from ..drawing.step import available

        if artefact == "step" and not available():
            return "--step needs the CAD kernel OCP: pip install 'camtool[cad]'"
        return super().refusal(artefact)

    @classmethod
    def not_made(cls, artefact: str) -> str:
        if artefact in ("dxf_points", "pdf"):
            return "the plates' drawing is a parallel cam's; this cam's drawing is --dxf (barrel) or its solid --stl"
        return super().not_made(artefact)

    def problem(self, artefact: str) -> str | None:
        """The solid is written when it was made and the rollers found it where they run; the
        B-rep when it was made and passed its checks (`fault` says why a sound design has none)."""
        if artefact in ("stl", "step") and self.solid_problem:
            return self.solid_problem
        if artefact == "stl" and self.body is None:
            return "the solid was not made (api.profile(..., solid=True))"
        if artefact == "step" and self.brep is None and not self.step_problem:
            return "the B-rep was not made (api.profile(..., step=True))"
        return None

    def fault(self, artefact: str) -> str | None:
        """Why the B-rep of a design whose solid is sound could not be made (the builder's or
        the kernel's limit, not the design's), with the design's parameters."""
        if artefact != "step" or self.brep is not None or not self.step_problem or self.solid_problem:
            return None
        d = self.document
        keys = ("kind", "stops", "threads", "index_angle_deg", "hand", "motion_law")
        params = ", ".join(f"{k} {d[k]:g}" if isinstance(d[k], float) else f"{k} {d[k]}" for k in keys if k in d)
        return (f"{self.step_problem}; a limit of camtool's B-rep builder (docs/roller-gear.md, docs/barrel.md), not of "
                f"the design, whose solid (--stl) is sound; the design: {params}")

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
        --allow-infeasible, which writes the other outputs; docs/barrel.md)."""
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


def solid_report(d: dict[str, Any], what: str, ratio: str, rows: tuple[tuple[str, str], ...], flanks: Table) -> Report:
    """A right-angle cam's report: the headline of the design's document `d` (`what` cam, its
    stops, threads, index angle, hand, the kind's `ratio` and law), its checks' `rows` and the
    table of its grooves or ribs (`flank_table`)."""
    rows = rows + (("smallest flank radius in the roller's section", f"{d['min_flank_curvature_radius_mm']:.3f} mm"),
                   ("undercut", "YES" if d["undercut"] else "no"))
    return Report(headline=f"{what} cam: n = {d['stops']}, Gm = {d['threads']}, θh = {d['index_angle_deg']:g}°, "
                           f"{d['hand']} hand, {ratio}, law {d['motion_law']}",
                  tables=(Table("Design checks", rows), flanks))


def follower_pressure(family: Family, g: Any, along_m: float) -> Callable[[], PressureAngle]:
    """The follower's pressure angle over the cycle of a right-angle cam, for the life job's load
    history (4.4.1): the main groove's or rib's exact |psi| at `along_m` on the roller (the
    effective radius R_c, or the pitch point), Eq 3-23 or 3-38, of the first main roller
    (`indexing.main_rollers`); in the dwell, its value at the index's end, where the roller stands."""
    import numpy as np

    from ..geometry.indexing import main_rollers

    tau_0 = float(g.start_angle(int(main_rollers(g.threads)[0])))

    def phi(T: np.ndarray, torque: np.ndarray, indexing: np.ndarray) -> np.ndarray:
        return np.abs(family.pressure_angle(g, np.where(indexing, T, 1.0), along_m, tau_0))

    return lambda: phi


def flank_table(title: str, reports: list[dict[str, Any]], label: str, along: str, approximate: str) -> Table:
    """One row per groove or rib (geometry.flank_checks.FlankReport.as_dict), main or secondary:
    its largest pressure angle exactly, where, by the approximation, its smallest flank radius,
    undercut."""
    rows = []
    for r in reports:
        at = r["max_pressure_angle_at"]
        rows.append((f"{r[label]} ({'main' if r['main'] else 'secondary'})", f"{r['tau_0_deg']:.2f}°",
                     f"{fmt(r['max_pressure_angle_deg']['exact'])}°",
                     f"{at['T']:.3f}, {at[f'{along}_mm']:.2f} mm" if at else "-",
                     f"{fmt(r['max_pressure_angle_deg']['approximate'])}°",
                     f"{fmt(r['min_flank_curvature_radius_mm'])} mm", "YES" if r["undercut"] else "no"))
    columns = (label, "τ0", "max ψ exact", f"at T, {along}", approximate, "min flank radius", "undercut")
    # a secondary one's exact angle may pass the limit (up to 90 deg where its roller just meets the
    # cam's edge): the design checks hold the main ones to it (3.3.2), so the table says which is which
    note = f"; the limit holds for the main {label}s, a secondary one (a roller entering or leaving) carries load only beside them"
    return Table(title + note, tuple(rows), columns)


def solid_fields(design: BarrelDesign | RollerGearDesign, wanted: bool, make_body: Callable[[], BodyMesh],
                 turret: Callable[[], Turret],
                 make_brep: Callable[[BodyMesh], tuple[StepSolid | None, dict[str, Any], list[str]]] | None,
                 doc: str) -> dict[str, Any]:
    """The fields of a right-angle cam's result (SolidCamResult): the design's document and
    failures, with, when `wanted` and the design lets it close (an undercut flank folds over),
    its solid made, the rollers simulated against it (verify.roller_sim), and its B-rep
    (`make_brep`), each with why it is not to be written (the kind's limits are in `doc`)."""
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
            # the B-rep is camtool's construction of the same flanks: where it cannot be made, the
            # design is not the worse for it (SolidCamResult.fault), and its verdict stays as it is
            with progress.task("making the cam's B-rep solid"):
                brep, d["solid"]["step"], problems = make_brep(body)
            d["solid"]["step"]["problems"] = problems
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


def brep_of(model: GrooveModel, blank: Blank, name: str,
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
