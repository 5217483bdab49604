"""The roller-gear (globoidal) cam, book 3.3.5-3.3.6: its ribs checked at the pitch point and
exactly along the roller, its solid made and verified by carrying the rollers against it; and
its grooves generated on a 4-axis machine, A on the cam axis and B about the turret axis, the
cutter playing the roller, the program measured on the pitch surface and on the flanks its
cutter leaves (docs/roller-gear.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..jsondoc import jsonable
from ..report import Report, fixed, fmt, rs274_line
from ..spec.model import RollerGearCam, RollerGearMachining
from .registry import GcodeOptions, KindBase, own, register
from .results import GcodeResult
from .solid import SolidCamResult, brep_of, flank_table, solid_fields, solid_report

if TYPE_CHECKING:
    from collections.abc import Callable

    from ..drawing.step import StepSolid
    from ..geometry.roller_gear import RollerGearGeometry
    from ..geometry.roller_gear_design import RollerGearDesign
    from ..geometry.solid_mesh import BodyMesh, FlankMesh
    from ..life.load import PressureAngle
    from ..nc.roller_gear import RollerGearJob
    from ..spec.model import CamSection, Spec


@dataclass(frozen=True, kw_only=True)
class RollerGearProfileResult(SolidCamResult):
    """`profile` of a roller-gear cam: its ribs checked (3.3.5-3.3.6), and its solid."""

    design: RollerGearDesign
    LABEL = "roller-gear cam"
    MAKES = ("dxf", "plot", "stl", "flanks_stl", "step")
    BATCH_FILES = {"profile.dxf": "dxf", "cam.stl": "stl", "cam.step": "step"}

    @classmethod
    def not_made(cls, artefact: str) -> str:
        if artefact == "csv":
            return ("a roller-gear cam's table is not built yet; camtool profile checks its ribs, draws them (--dxf) "
                    "and makes its solid (--stl, --flanks-stl)")
        return super().not_made(artefact)

    @cached_property
    def dxf(self) -> bytes:
        """The cam in the turret's plane with the turret and its rollers at the index's start, and
        the ribs developed on the pitch surface (R2010, mm; drawing.dxf.roller_gear_dxf)."""
        import numpy as np

        from .. import __version__
        from ..drawing.dxf import RollerGearSheet, roller_gear_dxf
        from ..geometry import roller_gear as rg

        g, d = self.design.geometry, self.document
        mm = 1000.0
        half = g.length_m / 2.0
        x = np.linspace(-half, half, 121)
        r = g.blank_radius(x)
        outline = np.vstack([np.column_stack([x, r]), np.column_stack([x[::-1], -r[::-1]])]) * mm
        c1, l, b6 = g.center_distance_m, g.pitch_radius_m, g.roller_radius_m
        lo, hi = g.roller_span_m
        rollers = []
        for Gn in range(1, g.threads * g.stops + 1):
            tau = float(g.start_angle(Gn))
            axis, side = np.array([-np.sin(tau), np.cos(tau)]), np.array([np.cos(tau), np.sin(tau)])
            centre = np.array([0.0, -c1])
            rollers.append(np.array([centre + a * axis + s * b6 * side for a, s in ((lo, -1), (hi, -1), (hi, 1), (lo, 1))])
                           * mm)
        T = np.linspace(0.0, g.turn_T, 721)
        waist = c1 - l  # the pitch point's radius about the cam axis on the line of centres
        developed = []
        for rib in self.design.ribs:
            P = rg.follower(g, T, rib.tau_0_rad).tau_p
            developed.append(np.column_stack([g.index_angle_rad * T * waist, P * l]) * mm)
        data = (f"n = {d['stops']}, Gm = {d['threads']}, θh = {d['index_angle_deg']:g}°, {d['hand']} hand, "
                f"law {d['motion_law']}",
                f"c1 = {c1 * mm:g} mm, l = {l * mm:g} mm (l/c1 = {d['l_over_c']:.4f}), rollers {2 * b6 * mm:g} x "
                f"{(hi - lo) * mm:g} mm",
                f"cam: outer radius {d['outer_radius_mm']:.3f} mm at the waist, length {d['length_mm']:.3f} mm",
                f"largest pressure angle {d['max_pressure_angle_deg']['exact']:.2f}° (Eq 3-38; limit "
                f"{d['pressure_angle_limit_deg']:g}°)",
                "right: the ribs developed on the pitch surface (round the cam axis at c1 - l, round the turret at l)",
                f"camtool {__version__}")
        sheet = RollerGearSheet(title=self.name, data=data, outline=outline, turret_centre=(0.0, -c1 * mm),
                                pitch_radius_mm=l * mm, rollers=tuple(rollers), developed=tuple(developed),
                                index_u_mm=(0.0, g.index_angle_rad * waist * mm))
        return roller_gear_dxf(sheet)

    def flank_mesh(self) -> FlankMesh:
        from ..geometry.roller_gear_body import flank_mesh

        return flank_mesh(self.design.geometry, self.design.mesh_tolerance_m)

    def figure(self, fmt: str = "png") -> bytes:
        """The pressure angle of each rib over the index and along the roller (png, jpg, svg or
        pdf; needs matplotlib)."""
        from ..plots.profile import plot_roller_gear

        return plot_roller_gear(self.design, fmt)

    def report(self) -> Report:
        d = self.design.as_dict()
        psi = d["max_pressure_angle_deg"]
        rows = (
            ("largest pressure angle, main rib (exact, Eq 3-38)", f"{psi['exact']:.2f}°"),
            ("  at the pitch point (Eq 3-29) / Eq 3-30", f"{psi['approximate']:.2f}° / {psi['eq_3_30']:.2f}°"),
            ("pressure angle limit", f"{d['pressure_angle_limit_deg']:g}°"),
            ("l/c1 for the limit (Eq 3-30)", fmt(d["l_over_c_for_limit"])),
            ("outer radius at the waist; cam length", f"{d['outer_radius_mm']:.3f}; {d['length_mm']:.3f} mm"),
            ("roller from the turret axis", f"{d['roller_span_mm'][0]:.3f} .. {d['roller_span_mm'][1]:.3f} mm"),
        )
        return solid_report(d, "roller-gear", f"l/c1 = {d['l_over_c']:.4f}", rows,
                            flank_table("Ribs (Eq 3-32): where each roller meets the cam", d["ribs"], "rib", "r2",
                                        "max ψ Eq 3-29"))


@dataclass(frozen=True, kw_only=True)
class RollerGearGcodeResult(GcodeResult):
    """`gcode` of a roller-gear cam: the 4-axis generating program, its deviation on the pitch
    surface and the flanks its cutter leaves."""

    job: RollerGearJob

    def summary(self, headline: str) -> list[str]:
        d = self.document
        fl = d["flanks"] or {}
        return [f"{headline}: {d['blocks']} blocks, {d['nodes_per_index']} nodes per index, "
                f"{len(d['passes'])} pass(es) of a {d['cutter_diameter_mm']:g} mm cutter; index "
                f"{d['index_pulses']['A']} A and {d['index_pulses']['B']} B pulses; deviation on the pitch surface "
                f"{fixed(d['pitch_deviation_mm'], 4)} mm, flanks {fixed(fl.get('max_stock_mm', math.inf), 4)} mm "
                f"stock, {fixed(fl.get('max_gouge_mm', math.inf), 4)} mm gouge (tolerance {d['tolerance_mm']:g})",
                rs274_line(d["rs274"])]


class RollerGear(KindBase):
    name = "roller_gear"
    cam_section = RollerGearCam
    machining_section = RollerGearMachining
    profile_result = RollerGearProfileResult

    def profile(self, spec: Spec, base_dir: Path | None, *, solid: bool, step: bool) -> RollerGearProfileResult:
        """The ribs checked (3.3.5-3.3.6) and, with `solid`, the cam's solid made and verified by
        carrying the rollers through a cam turn against it; with `step` its B-rep too."""
        from .. import progress
        from ..geometry.roller_gear_body import cam_body, groove_model
        from ..geometry.roller_gear_design import design_roller_gear
        from ..verify.roller_gear_sim import GloboidTurret

        with progress.task("checking the roller-gear ribs"):
            ribs = design_roller_gear(own(spec.cam, RollerGearCam))
        g = ribs.geometry

        def brep(body: BodyMesh) -> tuple[StepSolid | None, dict[str, Any], list[str]]:
            from ..drawing.step import globoid_blank

            return brep_of(groove_model(g), globoid_blank(g.center_distance_m, g.waist_radius_m, g.length_m),
                           "roller-gear cam", body)

        parts = solid_fields(ribs, solid or step, lambda: cam_body(g, ribs.mesh_tolerance_m),
                             lambda: GloboidTurret.of(g), brep if step else None, "docs/roller-gear.md")
        return RollerGearProfileResult(design=ribs, name=spec.name, **parts)

    def follower_pressure(self, cam: CamSection) -> Callable[[], PressureAngle | None] | None:
        """The main rib's exact pressure angle at the rollers' pitch point (Eq 3-38 at r2 = l)."""
        from ..geometry import roller_gear as rg
        from ..geometry.roller_gear_design import roller_gear_geometry
        from .solid import follower_pressure

        g = roller_gear_geometry(own(cam, RollerGearCam))
        return follower_pressure(rg, g, g.pitch_radius_m)

    def option_problem(self, options: GcodeOptions) -> str | None:
        """The program writes decimal words, and makes no node table."""
        refused = super().option_problem(options)
        if refused is None and options.integer_units:
            refused = "--integer-units: the roller-gear program writes decimal words (degrees on A and B)"
        return refused

    def _job(self, spec: Spec) -> tuple[RollerGearJob, RollerGearGeometry, RollerGearMachining]:
        from ..geometry.roller_gear_design import roller_gear_geometry
        from ..nc.roller_gear import build_roller_gear_job

        m = own(spec.machining, RollerGearMachining)
        g = roller_gear_geometry(own(spec.cam, RollerGearCam))
        return build_roller_gear_job(spec.name, m, g), g, m

    def check_machining(self, spec: Spec, base_dir: Path | None) -> None:
        self._job(spec)

    def gcode(self, spec: Spec, base_dir: Path | None, options: GcodeOptions) -> RollerGearGcodeResult:
        """The 4-axis generating program, read back and measured on the pitch surface and the
        flanks its cutter leaves."""
        from ..dialects.base import count_blocks, get_dialect, render
        from ..verify.roller_gear_cut import roller_gear_failures, verify_roller_gear

        job, g, m = self._job(spec)
        # words fine enough that every pulse reads back as written: 10^decimals >= the pulses per degree
        # (equal: the pulses are the words' own step; more: a word is within half a pulse)
        finest = max(m.roller_gear.a_pulses_per_deg, m.roller_gear.b_pulses_per_deg)
        text = render(get_dialect("fanuc", decimals=max(4, math.ceil(math.log10(finest) - 1e-12))), job.program)
        report = verify_roller_gear(text, job, g)
        failures = roller_gear_failures(report, m.tolerance_mm, m.cutter_diameter_mm, 2000.0 * g.roller_radius_m)
        document = {
            "dialect": "fanuc", "blocks": count_blocks(text), "tolerance_mm": m.tolerance_mm,
            "cutter_diameter_mm": m.cutter_diameter_mm,
            "passes": [{"flank": p.flank} for p in job.passes],
            "threads": [{"rollers": chain} for chain in job.chains],
            "rounding_mm": job.rounding_mm, **report, "failures": failures,
        }
        return RollerGearGcodeResult(failures=tuple(failures), document=jsonable(document), program=text, job=job)


KIND = register(RollerGear())
