"""The barrel (cylindrical) cam, book 3.3.2-3.3.4: its groove checked by the planar
approximation and exactly along the roller, its solid made and verified by carrying the rollers
against it, its developed groove drawn; and its groove milled on X and a rotary table (11.1,
Table 11-1), the program read back and closed (docs/barrel.md)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import BadInput
from ..jsondoc import jsonable
from ..report import Report, fixed, rs274_line
from ..spec.model import BarrelCam, BarrelMachining
from .registry import GcodeOptions, KindBase, own, register
from .results import GcodeResult
from .solid import SolidCamResult, brep_of, flank_table, solid_fields, solid_report

if TYPE_CHECKING:
    from collections.abc import Callable

    from ..drawing.step import StepSolid
    from ..geometry.barrel_design import BarrelDesign
    from ..geometry.solid_mesh import BodyMesh, FlankMesh
    from ..life.load import PressureAngle
    from ..nc.barrel import BarrelJob
    from ..spec.model import CamSection, Spec


@dataclass(frozen=True, kw_only=True)
class BarrelProfileResult(SolidCamResult):
    """`profile` of a barrel cam: its groove checked (3.3.2-3.3.4), and its solid."""

    design: BarrelDesign
    LABEL = "barrel cam"
    MAKES = ("dxf", "csv", "plot", "stl", "flanks_stl", "step")
    BATCH_FILES = {"profile.dxf": "dxf", "cam.stl": "stl", "cam.step": "step"}

    def flank_mesh(self) -> FlankMesh:
        from ..geometry.barrel_body import flank_mesh

        return flank_mesh(self.design.geometry, self.design.mesh_tolerance_m)

    @cached_property
    def dxf(self) -> bytes:
        """The developed groove at the effective radius (R2010, mm): centre line and flanks."""
        from ..drawing.dxf import developed_groove_dxf
        from ..geometry.barrel_design import developed_groove

        from .. import __version__

        g, d = self.design.geometry, self.document
        data = (f"n = {d['stops']}, Gm = {d['threads']}, θh = {d['index_angle_deg']:g}°, {d['hand']} hand, "
                f"law {d['motion_law']}",
                f"developed at Rc = {g.effective_radius_m * 1000.0:g} mm; kp = {d['kp']:.4f}",
                f"groove {2000.0 * g.roller_radius_m:g} mm wide, {d['groove_depth_mm']:g} mm deep in the "
                f"{2.0 * d['outer_radius_mm']:g} mm cylinder",
                f"largest pressure angle {d['max_pressure_angle_deg']['exact']:.2f}° (Eq 3-23; limit "
                f"{d['pressure_angle_limit_deg']:g}°)",
                f"camtool {__version__}")
        from ..geometry import barrel as b

        tau_0 = float(g.start_angle(int(g.main_grooves[0])))
        lift = tuple(float(b.roller_centre(g, T, 0.0, tau_0)[0]) * 1000.0 for T in (0.0, 1.0))
        return developed_groove_dxf(developed_groove(g), g.effective_radius_m * 1000.0, self.name, data,
                                    (lift[0], lift[1]))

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

    def report(self) -> Report:
        d = self.design.as_dict()
        psi, r_for = d["max_pressure_angle_deg"], d["effective_radius_for_limit_mm"]
        rows = (
            ("largest pressure angle, main groove (exact, Eq 3-23)", f"{psi['exact']:.2f}°"),
            ("  planar approximation at R_c (Eq 3-10)", f"{psi['approximate']:.2f}°"),
            ("  straight-line follower (Eq 3-12)", f"{psi['straight_follower']:.2f}°"),
            ("pressure angle limit", f"{d['pressure_angle_limit_deg']:g}°"),
            ("R_c for the limit: Fig 3-21 / roller's inner end",
             f"{r_for['approximate']:.2f} / {r_for['exact']:.2f} mm" if r_for else "-"),
            ("outer radius, groove depth", f"{d['outer_radius_mm']:.3f}, {d['groove_depth_mm']:.3f} mm"),
        )
        return solid_report(d, "barrel", f"kp = {d['kp']:.4f}", rows,
                            flank_table("Grooves (Eq 3-9): where each roller meets the cam", d["grooves"], "groove",
                                        "l3", "max ψ Eq 3-10"))


@dataclass(frozen=True, kw_only=True)
class BarrelGcodeResult(GcodeResult):
    """`gcode` of a barrel cam's groove (11.1): the program, its node table and its closure."""

    job: BarrelJob

    def summary(self, headline: str) -> list[str]:
        d = self.document
        flanks = (f"flanks {fixed(d['flank_error_mm'], 4)} mm off the exact ones ({fixed(d['flank_stock_mm'], 4)} "
                  f"left, {fixed(d['flank_gouge_mm'], 4)} gouged; tolerance {d['flank_tolerance_mm']:g})")
        if d["axes"] == "xya":
            lines = [f"{headline}: exact X-Y-A, {d['blocks']} blocks over {d['nodes']} nodes; the blocks within "
                     f"{fixed(d['axis_deviation_mm'], 4)} mm of the roller's axis; {flanks}"]
        else:
            c = d["closure"]
            lines = [f"{headline}: {d['blocks']} blocks over {d['nodes']} nodes; cam curve "
                     f"{d['x_pulses_total']:+d} X and {d['table_pulses_total']:+d} table pulses; "
                     f"closure X {c['X']:+d}, table {c['Y']:+d}, Z {c['Z']:+d}; "
                     f"deviation {fixed(d['max_deviation_mm'], 4)} mm (bound {fixed(d['deviation_bound_mm'], 4)}) "
                     f"from the developed path; {flanks}"]
            if d["cutter_radius_offset_mm"] > 0:
                lines.append(f"micro compensation {d['cutter_radius_offset_mm']:g} mm: groove "
                             f"{d['groove_width_min_mm']:.3f} ... {d['groove_width_max_mm']:.3f} mm; offsets "
                             + ", ".join(f"{p['flank']} {p['offset_mm']:.3f}" for p in d["passes"]))
        return lines + [rs274_line(d["rs274"])]


class Barrel(KindBase):
    name = "barrel"
    cam_section = BarrelCam
    machining_section = BarrelMachining
    profile_result = BarrelProfileResult
    node_table = True

    def profile(self, spec: Spec, base_dir: Path | None, *, solid: bool, step: bool) -> BarrelProfileResult:
        """The groove checked (3.3.2-3.3.4) and, with `solid`, the cam's solid made and verified
        by carrying the rollers through a cam turn against it; with `step` its B-rep too."""
        from .. import progress
        from ..geometry.barrel_body import cam_body, groove_model
        from ..geometry.barrel_design import design_barrel
        from ..verify.barrel_sim import Turret

        with progress.task("checking the barrel groove"):
            barrel = design_barrel(own(spec.cam, BarrelCam))
        g = barrel.geometry

        def brep(body: BodyMesh) -> tuple[StepSolid | None, dict[str, Any], list[str]]:
            from ..drawing.step import cylinder_blank

            return brep_of(groove_model(g), cylinder_blank(g.outer_radius_m, body.x_range_m), "barrel cam", body)

        parts = solid_fields(barrel, solid or step, lambda: cam_body(g, barrel.mesh_tolerance_m),
                             lambda: Turret.of(g), brep if step else None, "docs/barrel.md")
        return BarrelProfileResult(design=barrel, name=spec.name, **parts)

    def follower_pressure(self, cam: CamSection) -> Callable[[], PressureAngle | None] | None:
        """The main groove's exact pressure angle at the effective radius R_c (Eq 3-23)."""
        from ..geometry import barrel as b
        from ..geometry.barrel_design import barrel_geometry
        from .solid import follower_pressure

        g = barrel_geometry(own(cam, BarrelCam))
        return follower_pressure(b, g, g.effective_radius_m)

    def _job(self, spec: Spec, dialect: str) -> BarrelJob:
        """The groove's job for `dialect`: the exact X-Y-A program (axes: xya) or the book's X-A one."""
        from ..geometry.barrel_design import barrel_geometry
        from ..motion.laws import law_of
        from ..nc.barrel import build_barrel_job, build_barrel_xya_job
        from ..nc.barrel_nodes import groove_of

        cam, m = own(spec.cam, BarrelCam), own(spec.machining, BarrelMachining)
        cyl, law = groove_of(cam, m.barrel), law_of(cam.motion)
        if m.axes(dialect) == "xya":
            return build_barrel_xya_job(spec.name, m, cyl, law, barrel_geometry(cam))
        return build_barrel_job(spec.name, m, cyl, law)

    def check_machining(self, spec: Spec, base_dir: Path | None) -> None:
        self._job(spec, own(spec.machining, BarrelMachining).dialect)

    def gcode(self, spec: Spec, base_dir: Path | None, options: GcodeOptions) -> BarrelGcodeResult:
        """The groove's program, read back and measured against the exact flanks: the exact
        X-Y-A program (nc.barrel_exact), or the book's on X and the table (11.1) with its node
        table (Table 11-1) and closure."""
        from ..dialects.base import count_blocks, get_dialect, render
        from ..geometry.barrel_design import barrel_geometry
        from ..nc.barrel_exact import exact_table_csv
        from ..nc.barrel_nodes import node_table_csv
        from ..verify.barrel_cut import flank_problem, verify_exact
        from ..verify.job import barrel_failures, verify_barrel

        cam, m = own(spec.cam, BarrelCam), own(spec.machining, BarrelMachining)
        name, integer_units = options.dialect, options.integer_units
        axes = m.axes(name)
        if axes == "xya" and integer_units:
            raise BadInput("--integer-units: the exact X-Y-A program writes decimal words; leave it out, or use "
                           "machining.barrel.axes: xa")
        job = self._job(spec, name)
        g = barrel_geometry(cam)
        cyl = job.barrel
        if axes == "xya":
            text = render(get_dialect("fanuc"), job.program)
            report = verify_exact(text, job, g, m.cutter_diameter_mm)
            failures = _exact_failures(report, m.tolerance_mm)
            table = exact_table_csv(job.exact or []) if options.node_table else None
            document: dict = {"dialect": name, "axes": axes, "blocks": count_blocks(text), "nodes": len(job.exact or []),
                              "axis_deviation_mm": report["axis_deviation_mm"], "tolerance_mm": m.tolerance_mm}
        else:
            if name == "bk211":
                writer = get_dialect("bk211", unit=cyl.linear_unit_mm, rotary_unit=1.0 / cyl.rotary_pulses_per_deg)
                units = (cyl.linear_unit_mm, 1.0 / cyl.rotary_pulses_per_deg, cyl.linear_unit_mm)
            else:
                writer = get_dialect("fanuc", integer_unit=integer_units, incremental=True, rotary="A")
                units = (writer.unit,) * 3
            text = render(writer, job.program)
            report = verify_barrel(text, job, name, units, m.cutter_diameter_mm, g, integer_words=bool(integer_units))
            failures = barrel_failures(report)
            table = node_table_csv(job.table.rows) if options.node_table else None
            document = {
                "dialect": name, "axes": axes,
                "blocks": count_blocks(text),
                "nodes": len(job.table.rows),
                "x_pulses_total": report["x_pulses_total"],
                "table_pulses_total": report["table_pulses_total"],
                "closure": report["closure"],
                "max_deviation_mm": report["max_deviation_mm"],
                "deviation_bound_mm": report["deviation_bound_mm"],
                "width_gain_min_mm": job.gain_min_mm,
                "width_gain_max_mm": job.gain_max_mm,
                "groove_width_min_mm": job.width_min_mm,
                "groove_width_max_mm": job.width_max_mm,
                "cutter_radius_offset_mm": m.cutter_radius_offset_mm,
                "passes": job.passes,
            }
        tolerance = m.flank_tolerance_mm
        flanks = {k: report[k] for k in ("flank_error_mm", "flank_stock_mm", "flank_gouge_mm", "flank_error_at",
                                         "flank_error_at_effective_radius_mm")}
        problem = flank_problem(report, tolerance, axes, m.cutter_diameter_mm, 2.0 * cam.roller_radius_mm)
        warnings = []
        if problem and m.barrel.axes == "xa":  # the book's method chosen: its flank error is known and said
            warnings.append(problem)
        elif problem:
            failures.append(problem)
        document.update(flanks, flank_tolerance_mm=tolerance, rs274=report["rs274"], failures=failures,
                        warnings=warnings)
        return BarrelGcodeResult(failures=tuple(failures), warnings=tuple(warnings), document=jsonable(document),
                                 program=text, job=job, node_table_csv=table)


def _exact_failures(report: dict, tolerance_mm: float) -> list[str]:
    """What fails in an exact program's reading (verify.barrel_cut.verify_exact) besides its
    flanks: a cut that misses its nodes, blocks beyond the tolerance, and rs274's rejection."""
    from ..verify.job import rs274_rejection

    out = []
    if not report["nodes_reached"]:
        out.append("the program's cut does not pass through its nodes")
    elif report["axis_deviation_mm"] > tolerance_mm:
        out.append(f"the program's blocks leave the roller's axis by {report['axis_deviation_mm']:.4f} mm, beyond "
                   f"machining.tolerance_mm = {tolerance_mm:g}")
    rs = report["rs274"]
    out.extend(rs274_rejection(rs))
    if rs.get("accepted") and not rs["nodes_reached"]:
        out.append("rs274 reads the program differently: its cut misses nodes of the program")
    return out


KIND = register(Barrel())
