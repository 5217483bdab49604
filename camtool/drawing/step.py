"""A right-angle cam (barrel or roller gear) as one B-rep solid in a STEP file (AP214, mm),
through the OpenCASCADE kernel (OCP, the optional extra camtool[cad]).

The groove of each thread is built as a closed shell: its index faces are the B-spline
surfaces of fitting.groove_surfaces, each dwell is the last edges of the index before it turned
about the cam axis (exact surfaces of revolution), and both ends of the chain, off the cam, are
closed by Coons patches on their four edges. The faces share their edges by construction and are
sewn; the blank (a cylinder, or a globoid) less every groove, one thread after another, is the
cam, the blank's seam laid across the dwells (`seam_angle`).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..fitting.bspline_surface import DEGREE, BSplineSurface, knots_and_multiplicities
from ..fitting.groove_surfaces import GrooveSurfaces

#: STEP's length unit here, and the model's: mm.
MM_PER_M = 1000.0
#: How far apart [mm] edges of two faces may lie and still be sewn into one (the faces' edges
#: coincide to rounding by construction).
SEWING_MM = 1e-4
#: How far beyond the blank [mm] each groove is kept before it is taken from the blank.
TRIM_MM = 1.0
#: How far round its half-turn [rad] the waist circle of a grown globoid may run (80 deg).
GROWN_ARC = 1.3962634015954636


@dataclass(frozen=True)
class StepSolid:
    """The cam as a B-rep: the STEP file's bytes and what the kernel says of the solid."""

    data: bytes
    volume_m3: float
    solids: int  # how many solids the shape holds (one)
    valid: bool  # BRepCheck_Analyzer finds no fault
    faces: int


def available() -> bool:
    """Whether the CAD kernel (OCP) can be imported."""
    import importlib.util

    return importlib.util.find_spec("OCP") is not None


def _quiet() -> None:
    """Keep the kernel's transfer statistics off standard output (the CLI's JSON goes there)."""
    from OCP.Message import Message, Message_Gravity

    for printer in Message.DefaultMessenger_s().Printers():
        printer.SetTraceLevel(Message_Gravity.Message_Fail)


def geom_surface(s: BSplineSurface) -> Any:
    """A Geom_BSplineSurface in mm from the fitted surface."""
    from OCP.collections import Array1_double, Array1_int, Array2_gp_Pnt
    from OCP.Geom import Geom_BSplineSurface
    from OCP.gp import gp_Pnt

    nu, nv = s.poles.shape[:2]
    poles = Array2_gp_Pnt(1, nu, 1, nv)
    mm = s.poles * MM_PER_M
    for i in range(nu):
        for j in range(nv):
            poles.SetValue(i + 1, j + 1, gp_Pnt(*(float(c) for c in mm[i, j])))

    def knots(vector: np.ndarray) -> tuple[Any, Any]:
        distinct, counts = knots_and_multiplicities(vector)
        K, M = Array1_double(1, len(distinct)), Array1_int(1, len(distinct))
        for i, (k, m) in enumerate(zip(distinct, counts)):
            K.SetValue(i + 1, float(k))
            M.SetValue(i + 1, int(m))
        return K, M

    (UK, UM), (VK, VM) = knots(s.u_knots), knots(s.v_knots)
    return Geom_BSplineSurface(poles, UK, VK, UM, VM, DEGREE, DEGREE)


def _groove_shell(chain: list, dwell_angle_rad: float) -> Any:
    """One thread's groove as a closed solid."""
    from OCP.BRepBuilderAPI import (BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace, BRepBuilderAPI_MakeSolid,
                                    BRepBuilderAPI_Sewing)
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeRevol
    from OCP.GeomFill import GeomFill_BSplineCurves, GeomFill_CoonsStyle
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt
    from OCP.ShapeFix import ShapeFix_Solid
    from OCP.TopAbs import TopAbs_SHELL
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    # the cam frame at theta = 0 sees the dwell's sections turned by -theta about x (Eq 3-21)
    axis = gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(-1.0, 0.0, 0.0))
    faces: list[Any] = []
    first: list[Any] = []
    last: list[Any] = []
    for index in chain:
        surfaces = [geom_surface(s) for s in index.faces]
        faces += [BRepBuilderAPI_MakeFace(S, SEWING_MM / 10.0).Face() for S in surfaces]
        ends = [S.UIso(1.0) for S in surfaces]
        faces += [BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeEdge(C).Edge(), axis, dwell_angle_rad).Shape() for C in ends]
        first = first or [S.UIso(0.0) for S in surfaces]
        last = [C.Rotated(axis, dwell_angle_rad) for C in ends]
    for ring in (first, last):
        cap = GeomFill_BSplineCurves(*ring, GeomFill_CoonsStyle)
        faces.append(BRepBuilderAPI_MakeFace(cap.Surface(), SEWING_MM / 10.0).Face())
    sewing = BRepBuilderAPI_Sewing(SEWING_MM)
    for f in faces:
        sewing.Add(f)
    sewing.Perform()
    found = TopExp_Explorer(sewing.SewedShape(), TopAbs_SHELL)
    shells = []
    while found.More():
        shells.append(TopoDS.Shell(found.Current()))
        found.Next()
    if len(shells) != 1 or sewing.NbFreeEdges():
        raise ValueError(f"the groove's faces do not close into one shell ({len(shells)} shells, "
                         f"{sewing.NbFreeEdges()} free edges)")
    fix = ShapeFix_Solid(BRepBuilderAPI_MakeSolid(shells[0]).Solid())
    fix.Perform()  # outward normals
    return fix.Solid()


#: A blank as a function of how far [mm] it is grown on every side (the groove is trimmed to the
#: blank grown by TRIM_MM) and of the angle about the cam axis [rad, from y towards z] of its
#: seam (`seam_angle`).
Blank = Callable[[float, float], Any]


def seam_angle(surfaces: GrooveSurfaces, blank: Blank) -> float:
    """Where the blank's seam goes: the middle of the widest angle about the cam axis [rad, from y
    towards z] that no index face crosses within the bounds of the blank grown by TRIM_MM. Through the B-spline
    faces the seam line of the blank's surface is an edge the kernel has to intersect with them,
    and there (a 12-stop barrel cam, its seam where the kernel puts it) the cut can fail silently,
    returning the blank whole; across the dwells the groove's faces are surfaces of revolution
    about the cam's own axis, which meet the seam in exact circles. 0 where no face is on the
    blank."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib

    box = Bnd_Box()
    BRepBndLib.Add_s(blank(TRIM_MM, 0.0), box)
    lo, hi = box.CornerMin(), box.CornerMax()
    reach = max(abs(lo.Y()), abs(hi.Y()), abs(lo.Z()), abs(hi.Z()))
    u = np.linspace(0.0, 1.0, 65)[:, None]
    points = []
    for chain in surfaces.chains:
        for index in chain:
            for face in index.faces:
                v = np.linspace(face.v_knots[0], face.v_knots[-1], 17)[None, :]
                points.append(face(u, v).reshape(-1, 3) * MM_PER_M)
    P = np.concatenate(points)
    near = (P[:, 0] >= lo.X()) & (P[:, 0] <= hi.X()) & (np.hypot(P[:, 1], P[:, 2]) <= reach)
    if not np.any(near):
        return 0.0
    angles = np.sort(np.arctan2(P[near, 2], P[near, 1]))
    gaps = np.diff(np.append(angles, angles[0] + 2.0 * np.pi))
    widest = int(np.argmax(gaps))
    return float(angles[widest] + gaps[widest] / 2.0)


def cylinder_blank(outer_radius_m: float, x_range_m: tuple[float, float]) -> Blank:
    """A barrel cam's blank: the cylinder of `outer_radius_m` along x over `x_range_m`."""
    import math

    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    x_lo, x_hi = (x * MM_PER_M for x in x_range_m)
    radius = outer_radius_m * MM_PER_M

    def blank(grow: float, seam: float) -> Any:
        frame = gp_Ax2(gp_Pnt(x_lo - grow, 0.0, 0.0), gp_Dir(1.0, 0.0, 0.0), gp_Dir(0.0, math.cos(seam), math.sin(seam)))
        return BRepPrimAPI_MakeCylinder(frame, radius + grow, x_hi - x_lo + 2.0 * grow).Shape()

    return blank


def globoid_blank(center_distance_m: float, waist_radius_m: float, length_m: float) -> Blank:
    """A roller-gear cam's blank: between the end faces |x| <= length / 2, outside the torus that
    the waist circle (radius r2c about the turret axis, c1 from the cam axis) sweeps about x; the
    profile (an arc of the waist circle, the ends and the axis) revolved about x. Grown by g, the
    ends move out by g and the waist circle shrinks by g; where its arc would no longer reach the
    grown ends (a short waist circle), it stops at GROWN_ARC of its half-turn and straight lines
    go on to the ends' rim."""
    import math

    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace, BRepBuilderAPI_MakeWire
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeRevol
    from OCP.GC import GC_MakeArcOfCircle, GC_MakeSegment
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt

    c1, r2c, half = center_distance_m * MM_PER_M, waist_radius_m * MM_PER_M, length_m / 2.0 * MM_PER_M

    def blank(grow: float, seam: float) -> Any:
        h, r = half + grow, r2c - grow
        x_arc = min(h, r * math.sin(GROWN_ARC))
        R_arc = c1 - math.sqrt(r * r - x_arc * x_arc)
        R_rim = max(R_arc, c1 - math.sqrt(max(r2c * r2c - half * half, 0.0)) + grow)
        corners = [(-h, 0.0), (h, 0.0), (h, R_rim), (x_arc, R_arc), (0.0, c1 - r), (-x_arc, R_arc), (-h, R_rim)]
        p = [gp_Pnt(x, y * math.cos(seam), y * math.sin(seam)) for x, y in corners]  # the profile on the seam
        wire = BRepBuilderAPI_MakeWire()
        curves = [GC_MakeSegment(p[0], p[1]).Value(), GC_MakeSegment(p[1], p[2]).Value()]
        if p[2].Distance(p[3]) > SEWING_MM:
            curves.append(GC_MakeSegment(p[2], p[3]).Value())
        curves.append(GC_MakeArcOfCircle(p[3], p[4], p[5]).Value())
        if p[5].Distance(p[6]) > SEWING_MM:
            curves.append(GC_MakeSegment(p[5], p[6]).Value())
        curves.append(GC_MakeSegment(p[6], p[0]).Value())
        for curve in curves:
            wire.Add(BRepBuilderAPI_MakeEdge(curve).Edge())
        face = BRepBuilderAPI_MakeFace(wire.Wire(), True).Face()
        return BRepPrimAPI_MakeRevol(face, gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(1.0, 0.0, 0.0)), 2.0 * math.pi).Shape()

    return blank


def cam_step(surfaces: GrooveSurfaces, blank: Blank, name: str) -> StepSolid:
    """The blank less the groove of every thread, as a STEP file in mm."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Common, BRepAlgoAPI_Cut
    from OCP.BRepCheck import BRepCheck_Analyzer
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps
    from OCP.Interface import Interface_Static
    from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer
    from OCP.TopAbs import TopAbs_FACE, TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer

    _quiet()
    # each groove trimmed first to the blank grown a little: where the grooves of two threads run
    # side by side beyond the cam, their shells would meet, and the kernel would spend minutes on
    # intersections that the blank takes away anyway
    seam = seam_angle(surfaces, blank)
    shape = blank(0.0, seam)
    for chain in surfaces.chains:
        groove = BRepAlgoAPI_Common(_groove_shell(chain, surfaces.dwell_angle_rad), blank(TRIM_MM, seam))
        cut = BRepAlgoAPI_Cut(shape, groove.Shape())
        if not (groove.IsDone() and cut.IsDone()):
            raise ValueError("the CAD kernel could not take the groove from the blank")
        shape = cut.Shape()

    def count(kind: Any) -> int:
        found, n = TopExp_Explorer(shape, kind), 0
        while found.More():
            n += 1
            found.Next()
        return n

    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, props)
    Interface_Static.SetCVal_s("write.step.schema", "AP214IS")
    Interface_Static.SetCVal_s("write.step.product.name", name)
    writer = STEPControl_Writer()
    writer.Transfer(shape, STEPControl_AsIs)
    fd, path = tempfile.mkstemp(suffix=".step")  # the writer takes a file name only
    os.close(fd)
    try:
        writer.Write(path)
        with open(path, "rb") as fh:
            data = fh.read()
    finally:
        os.unlink(path)
    return StepSolid(data=data, volume_m3=props.Mass() / MM_PER_M**3, solids=count(TopAbs_SOLID),
                     valid=bool(BRepCheck_Analyzer(shape).IsValid()), faces=count(TopAbs_FACE))
