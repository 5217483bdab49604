"""The roller-gear (globoidal) cam, book 3.3.5-3.3.6: its ribs checked at the pitch point and
exactly along the roller, its solid made and verified by carrying the rollers against it; and
its grooves generated on a 4-axis machine, A on the cam axis and B about the turret axis, the
cutter playing the roller, the program measured on the pitch surface and on the flanks its
cutter leaves (docs/roller-gear.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass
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

    from ..life.load import PressureAngle
    from ..spec.model import CamSection
    from ..drawing.step import StepSolid
    from ..geometry.roller_gear import RollerGearGeometry
    from ..geometry.roller_gear_design import RollerGearDesign
    from ..geometry.solid_mesh import BodyMesh, FlankMesh
    from ..nc.roller_gear import RollerGearJob
    from ..spec.model import Spec


@dataclass(frozen=True, kw_only=True)
class RollerGearProfileResult(SolidCamResult):
    """`profile` of a roller-gear cam: its ribs checked (3.3.5-3.3.6), and its solid."""

    design: RollerGearDesign
    LABEL = "roller-gear cam"

    @classmethod
    def not_made(cls, artefact: str) -> str:
        if artefact in ("dxf", "csv"):
            return ("a roller-gear cam's drawing and tables are not built yet; camtool profile checks its ribs and "
                    "makes its solid (--stl, --flanks-stl)")
        return super().not_made(artefact)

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
        return RollerGearProfileResult(design=ribs, **parts)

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
