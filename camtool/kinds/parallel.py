"""The parallel indexer's two conjugate plate cams, book 3.3.1 and chapter 8: synthesised,
checked (pressure angle, Eq 3-5..3-7, curvature and undercut, Table 3-3, continuous
transmission) and verified by simulating the mechanism from the drawn contours; drawn as DXF
with fitted arcs, tabled, plotted; their plates the contours of plate machining (11.2), their
pressure angle the follower's load history of the life job (4.4.1)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

from ..jsondoc import jsonable
from ..report import Report, Table, fmt
from ..spec.model import ParallelCam
from .registry import KindBase, own, register
from .results import ProfileResult

if TYPE_CHECKING:
    from ..drawing.dxf import PlatesDrawing
    from ..drawing.plates import FittedPlate
    from ..geometry.design import ParallelDesign
    from ..life.load import PressureAngle
    from ..fitting.contour import Contour
    from ..spec.model import CamSection, Spec
    from ..verify.conjugacy import ConjugacyReport


@dataclass(frozen=True, kw_only=True)
class ParallelProfileResult(ProfileResult):
    """`profile`: the checked and verified plates of a parallel indexer (3.3.1, chapter 8). The
    drawing and the point table are made when first asked for."""

    design: ParallelDesign
    conjugacy: ConjugacyReport | None = None  # the simulated mechanism (None: it could not run)
    cam: ParallelCam  # the tolerance and hub of the drawing
    name: str = "cam"  # the spec's name, in the drawing's data block

    MAKES = ("dxf", "dxf_points", "pdf", "csv", "plot")
    BATCH_FILES = {"profile.dxf": "dxf"}

    @classmethod
    def not_made(cls, artefact: str) -> str:
        if artefact == "flanks_stl":
            return "the flanks are a barrel or roller-gear cam's; a parallel cam's plates are drawn with --dxf"
        if artefact == "step":
            return "the B-rep solid is made for barrel and roller-gear cams; a parallel cam's plates are drawn with --dxf"
        if artefact == "stl":
            return "the solid is made for barrel and roller-gear cams; a parallel cam's plates are drawn with --dxf"
        return super().not_made(artefact)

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

    def report(self) -> Report:
        d = self.design.as_dict(self.conjugacy)  # the numbers as computed (an unbounded radius is inf, not null)
        g = self.design.geometry
        band = d["recommended_l_over_c"]
        rows = (
            ("largest pressure angle (governing flank)",
             f"{d['max_pressure_angle_deg']:.2f}° at T = {d['max_pressure_angle_at_T']:.3f}"
             if d["max_pressure_angle_deg"] is not None else "-"),
            ("dwell pressure angle (Eq 3-7)", f"{d['dwell_pressure_angle_deg']:.2f}°"),
            ("θh min, outer diameter (Eq 3-5)", f"{d['theta_h_min_outer_deg']:.1f}°"),
            ("θh min, undercut (Eq 3-6)", f"{d['theta_h_min_undercut_deg']:.1f}°"),
            ("recommended l/c (Table 3-3)", f"{band[0]:g} .. {band[1]:g}" if band else "-"),
            ("smallest pitch-curve radius (convex)", f"{d['min_curvature_radius_mm']:.3f} mm"),
            ("undercut", "YES" if d["undercut"] else "no"),
            ("continuous transmission", "yes" if d["continuous_transmission"] else "NO"),
            ("outer / root radius", f"{d['outer_radius_mm']:.3f} / {d['root_radius_mm']:.3f} mm"),
            ("conjugacy error (simulated)", f"{fmt(d['conjugacy_error_deg'])}°"),
            ("smallest clearance of free rollers", f"{fmt(d['min_clearance_mm'])} mm"),
        )
        flanks = tuple((str(r["plate"]), str(r["roller"]), r["torque"], f"{r['T_from']:.3f}", f"{r['T_to']:.3f}",
                        f"{r['max_pressure_angle_deg']:.1f}°") for r in d["flanks"])
        advice: tuple[str, ...] = ()
        if d["problems"]:
            nf = d["nearest_feasible"]
            ways = []
            if nf.get("index_angle_deg") is not None:
                ways.append(f"cam.index_angle_deg: {nf['index_angle_deg']:g} at this pitch radius")
            if nf.get("roller_pitch_radius_mm") is not None:
                ways.append(f"cam.roller_pitch_radius_mm: {nf['roller_pitch_radius_mm']:g} "
                            f"(l/c = {nf['l_over_c']:.3f}) at this index angle")
            advice = ("nearest feasible (verified by synthesis): " + (", or ".join(ways) if ways else
                      "none by changing the index angle or the pitch radius alone"),)
        return Report(
            headline=f"parallel cam: n = {g.stops}, Gm = {g.rollers_per_index}, "
                     f"θh = {math.degrees(g.index_angle_rad):g}°, l/c = {d['l_over_c']:.4f}, law {g.law.label()}",
            tables=(Table("Design checks", rows),
                    Table("Flanks: which roller carries which torque (each flank's largest angle over its stretch; "
                          "where two flanks of one sense touch, the smaller angle governs (3.3.1 (3)), and the "
                          "governing one's largest is the largest pressure angle above)", flanks,
                          ("plate", "roller", "torque", "T from", "T to", "max pressure angle"))),
            advice=advice)


class Parallel(KindBase):
    name = "parallel"
    cam_section = ParallelCam
    profile_result = ParallelProfileResult

    def profile(self, spec: Spec, base_dir: Path | None, *, solid: bool, step: bool) -> ParallelProfileResult:
        """The plates synthesised and checked (3.3.1), the hub against their root, and the
        mechanism simulated from the drawn contours (verify.conjugacy)."""
        from .. import progress
        from ..geometry.design import check_hub, design_parallel
        from ..verify.conjugacy import simulate_design

        cam = own(spec.cam, ParallelCam)
        design = design_parallel(cam)
        check_hub(design, cam)
        with progress.task("simulating the mechanism"):
            conjugacy = simulate_design(design)
        d = design.as_dict(conjugacy)
        return ParallelProfileResult(failures=tuple(d["failures"]), warnings=tuple(d["warnings"]),
                                     document=jsonable(d), design=design, conjugacy=conjugacy, cam=cam, name=spec.name)

    def cam_turns_per_index(self, stops: int) -> float:
        """A whole turn for 1-4 stops, half a turn for 6 and 8 (Eq 5-4, 5-5)."""
        from ..sizing.timing import cam_turns_per_index

        return cam_turns_per_index(stops)

    def check(self, spec: Spec, base_dir: Path | None) -> None:
        """The geometry's rules, and with a hub, the bore and keyway against the plates' root."""
        from ..geometry.design import check_hub, design_parallel, geometry_from_spec

        cam = own(spec.cam, ParallelCam)
        geometry_from_spec(cam)
        if cam.hub is not None:
            check_hub(design_parallel(cam), cam)

    def follower_pressure(self, cam: CamSection) -> Callable[[], PressureAngle | None] | None:
        """The governing flank's pressure angle over the index, Eq 3-7 in the dwell (3.3.1 (3))."""
        from ..geometry.design import pressure_history

        mine = own(cam, ParallelCam)
        return lambda: pressure_history(mine)

    def plate_contour(self, spec: Spec, base_dir: Path | None, source: str, tolerance_mm: float) -> Contour:
        """Plate 1 or 2 (source cam1 | cam2) as drawn, sampled far finer than the fit."""
        from ..errors import BadInput
        from ..geometry.design import design_parallel
        from ..fitting.contour import plate_contour

        design = design_parallel(own(spec.cam, ParallelCam))
        if not design.feasible:
            raise BadInput(f"machining.contour.source: the cam is infeasible ({design.report.problems[0]})")
        return plate_contour(design, int(source[-1]), tolerance_mm)


KIND = register(Parallel())
