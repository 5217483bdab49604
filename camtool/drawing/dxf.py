"""DXF drawings (R2010, millimetres): the plates of a parallel indexer, and a barrel cam's
developed groove.

The plates' drawing (`plates_dxf`): modelspace holds the assembly in cam coordinates, the cam
centre at the origin and the turret centre at (c, 0), on the layers CAM1, CAM2 (the contours as
LWPOLYLINEs of lines and arcs, the G1 fit within the tolerance), ROLLERS1, ROLLERS2 (the rollers
at the start of an index), PITCH1, PITCH2 (the roller-centre paths), CENTRES (centre marks), HUB
(bore and keyway) and PHASE (the line of centres at the index start). Beside it, one sheet per
plate, each a block inserted to the right, none overlapping another or the assembly: the plate's
contour and its roller-centre paths, centre marks, bore and keyway, phase mark, the dwell circle
and the turret's roller circle, dimensions (centre distance, dwell radius, outer radius, bore), a
data block and a frame. Each sheet also has a
paperspace layout ("Plate 1", "Plate 2") whose viewport shows it on an A3 page.
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np

    from ..fitting.path import Element

#: Layers of the plates' drawing: (colour, line type); contours continuous, centre lines dash-dot.
LAYERS = {
    "CAM1": (1, "CONTINUOUS"), "CAM2": (5, "CONTINUOUS"), "ROLLERS1": (3, "CONTINUOUS"),
    "ROLLERS2": (4, "CONTINUOUS"), "PITCH1": (6, "DASHED"), "PITCH2": (6, "DASHED"), "CENTRES": (7, "CENTER"),
    "HUB": (7, "CONTINUOUS"), "PHASE": (2, "CENTER"), "CIRCLES": (3, "CENTER"), "DIMENSIONS": (7, "CONTINUOUS"),
    "TEXT": (7, "CONTINUOUS"), "FRAME": (7, "CONTINUOUS"), "SHEETS": (7, "CONTINUOUS"),
}
#: The page of a sheet's layout [mm]: A3 landscape, and its margin.
PAGE_MM = (420.0, 297.0)
PAGE_MARGIN_MM = 10.0


@dataclass(frozen=True)
class HubDrawing:
    bore_diameter_mm: float
    keyway_width_mm: float | None
    keyway_depth_mm: float | None
    keyway_angle_deg: float  # from the phase mark, counter-clockwise as drawn


@dataclass(frozen=True)
class PlateSheet:
    """One plate as drawn [mm]."""

    number: int
    elements: Sequence[Element]  # the contour, lines and arcs, closed
    points: np.ndarray  # the dense contour, for the point form
    pitch: Sequence[np.ndarray]  # roller-centre paths
    rollers: Sequence[tuple[float, float]]  # roller centres at the start of an index
    dwell_radius_mm: float
    outer_radius_mm: float
    outer_point: tuple[float, float]  # where the contour is farthest from the centre


@dataclass(frozen=True)
class PlatesDrawing:
    title: str
    plates: Sequence[PlateSheet]
    roller_radius_mm: float
    center_distance_mm: float
    pitch_radius_mm: float  # l, the turret's roller circle
    phase_deg: float  # the direction of the line of centres at the index start, as drawn
    hub: HubDrawing | None
    data: Sequence[str]  # the data block's lines


def plates_dxf(d: PlatesDrawing, points: bool = False) -> bytes:
    """The plates' drawing as the bytes of a DXF file; `points`: the contours as point polylines
    (the form before fitted arcs), everything else the same."""
    doc = _document()
    for name, (color, linetype) in LAYERS.items():
        doc.layers.add(name, color=color, linetype=linetype)
    msp = doc.modelspace()
    c = d.center_distance_mm
    for plate in d.plates:
        _contour(msp, plate, f"CAM{plate.number}", points)
        for pts in plate.pitch:
            msp.add_lwpolyline([tuple(map(float, p)) for p in pts], dxfattribs={"layer": f"PITCH{plate.number}"})
        for x, y in plate.rollers:
            msp.add_circle((float(x), float(y)), d.roller_radius_mm, dxfattribs={"layer": f"ROLLERS{plate.number}"})
    size = max(p.outer_radius_mm for p in d.plates)
    _centre_mark(msp, (0.0, 0.0), 0.25 * size)
    _centre_mark(msp, (c, 0.0), 0.25 * size)
    _phase(msp, d, size)
    if d.hub is not None:
        _hub(msp, d)
    # the sheets, one per plate, to the right of the assembly
    right = max(c + d.pitch_radius_mm + d.roller_radius_mm, size)
    x = right + 0.5 * size
    for plate in d.plates:
        block = doc.blocks.new(f"PLATE_{plate.number}")
        left, right, half = _sheet(block, d, plate, points)
        msp.add_blockref(block.name, (x - left, 0.0), dxfattribs={"layer": "SHEETS"})
        _layout(doc, plate.number, (x, -half), (x + right - left, half))
        x += right - left + 0.5 * size
    return _bytes(doc)


def _contour(space: Any, plate: PlateSheet, layer: str, points: bool) -> None:
    if points:
        space.add_lwpolyline([tuple(map(float, p)) for p in plate.points], close=True, dxfattribs={"layer": layer})
    else:
        space.add_lwpolyline(bulge_vertices(plate.elements), format="xyb", close=True, dxfattribs={"layer": layer})


def bulge_vertices(elements: Sequence[Element]) -> list[tuple[float, float, float]]:
    """(x, y, bulge) of a closed path of lines and arcs as an LWPOLYLINE holds it: each vertex
    starts a segment, its bulge tan(sweep / 4), positive counter-clockwise; an arc over a half
    turn is split at its middle, so that no bulge exceeds 1."""
    from ..fitting.path import Arc, halves

    out = []
    for e in elements:
        parts = halves(e) if isinstance(e, Arc) and e.sweep > math.pi else [e]
        for part in parts:
            b = math.tan(part.sweep / 4.0) * (1.0 if part.ccw else -1.0) if isinstance(part, Arc) else 0.0
            out.append((float(part.start[0]), float(part.start[1]), b))
    return out


def _centre_mark(space: Any, at: tuple[float, float], half: float) -> None:
    x, y = at
    space.add_line((x - half, y), (x + half, y), dxfattribs={"layer": "CENTRES"})
    space.add_line((x, y - half), (x, y + half), dxfattribs={"layer": "CENTRES"})


def _phase(space: Any, d: PlatesDrawing, size: float) -> None:
    """The phase mark: the line of centres at the start of an index, from the cam centre past
    the plate, labelled."""
    a = math.radians(d.phase_deg)
    end = (1.15 * size * math.cos(a), 1.15 * size * math.sin(a))
    space.add_line((0.0, 0.0), end, dxfattribs={"layer": "PHASE", "lineweight": 50})
    space.add_text("INDEX START", height=max(2.0, 0.03 * size), rotation=d.phase_deg,
                   dxfattribs={"layer": "PHASE"}).set_placement((end[0], end[1] + 0.02 * size))


def _hub(space: Any, d: PlatesDrawing) -> None:
    """The bore, broken by the keyway where there is one: a closed LWPOLYLINE."""
    h = d.hub
    assert h is not None
    R = 0.5 * h.bore_diameter_mm
    if h.keyway_width_mm is None or h.keyway_depth_mm is None:
        space.add_circle((0.0, 0.0), R, dxfattribs={"layer": "HUB"})
        return
    w, t = 0.5 * h.keyway_width_mm, h.keyway_depth_mm
    a = math.radians(d.phase_deg + h.keyway_angle_deg)
    ca, sa = math.cos(a), math.sin(a)
    rot = lambda u, v: (u * ca - v * sa, u * sa + v * ca)  # noqa: E731
    x0 = math.sqrt(R * R - w * w)
    gap = math.asin(w / R)
    sweep = 2.0 * math.pi - 2.0 * gap  # the bore from one side of the keyway round to the other
    b = math.tan(sweep / 8.0)  # in two halves
    mid = rot(-R, 0.0)
    pts = [(*rot(x0, w), b), (*mid, b), (*rot(x0, -w), 0.0), (*rot(R + t, -w), 0.0), (*rot(R + t, w), 0.0)]
    space.add_lwpolyline(pts, format="xyb", close=True, dxfattribs={"layer": "HUB"})


def _sheet(block: Any, d: PlatesDrawing, plate: PlateSheet, points: bool) -> tuple[float, float, float]:
    """One plate's sheet in `block`, its centre at the block's origin; returns its frame's left
    and right x and its half height [mm] (the frame is symmetric about y = 0)."""
    import numpy as np

    R = plate.outer_radius_mm
    reach = max([R] + [float(np.max(np.hypot(p[:, 0], p[:, 1]))) for p in plate.pitch if len(p)])
    half = max(1.3 * R, reach + 0.15 * R)
    c, l = d.center_distance_mm, d.pitch_radius_mm
    text_h = max(2.5, 0.035 * R)
    dim = _dimension(text_h)
    # the circles first, so that a viewer draws the contour over the dwell circle it runs along
    block.add_circle((0.0, 0.0), plate.dwell_radius_mm, dxfattribs={"layer": "CIRCLES"})
    block.add_circle((c, 0.0), l, dxfattribs={"layer": "CIRCLES"})
    for pts in plate.pitch:
        block.add_lwpolyline([tuple(map(float, p)) for p in pts], dxfattribs={"layer": f"PITCH{plate.number}"})
    _contour(block, plate, f"CAM{plate.number}", points)
    _centre_mark(block, (0.0, 0.0), 0.25 * R)
    _centre_mark(block, (c, 0.0), 0.25 * R)
    _phase(block, d, R)
    if d.hub is not None:
        _hub(block, d)
        block.add_diameter_dim((0.0, 0.0), radius=0.5 * d.hub.bore_diameter_mm, angle=135.0, **dim).render()
    block.add_linear_dim(base=(0.5 * c, -(half - 0.12 * R)), p1=(0.0, 0.0), p2=(c, 0.0), **dim).render()
    block.add_radius_dim((0.0, 0.0), radius=plate.dwell_radius_mm, angle=225.0, **dim).render()
    block.add_radius_dim((0.0, 0.0), mpoint=plate.outer_point, **dim).render()
    left, right = -half, c + l + 0.2 * R
    top, bottom = half, -half
    text = "\\P".join([f"PLATE {plate.number}", d.title, *d.data])
    width = 0.8 * text_h * max(len(line) for line in [d.title, *d.data])
    block.add_mtext(text, dxfattribs={"layer": "TEXT", "char_height": text_h, "width": width}).set_location(
        (right + 0.1 * R, top - 0.1 * R))
    right += 0.2 * R + width
    block.add_lwpolyline([(left, bottom), (right, bottom), (right, top), (left, top)], close=True,
                         dxfattribs={"layer": "FRAME"})
    return left, right, half


def _document() -> Any:
    """A new R2010 drawing in millimetres, metric, decimal units."""
    import ezdxf

    doc = ezdxf.new("R2010", setup=True)
    doc.header["$INSUNITS"] = 4  # millimetres
    doc.header["$MEASUREMENT"] = 1  # metric
    doc.header["$LUNITS"] = 2  # decimal
    return doc


def _dimension(text_h: float) -> dict[str, Any]:
    """The keywords of a dimension on layer DIMENSIONS with text `text_h` high, 3 decimals."""
    return {"dimstyle": "Standard", "dxfattribs": {"layer": "DIMENSIONS"},
            "override": {"dimtxt": text_h, "dimasz": text_h, "dimdec": 3, "dimdsep": ord("."), "dimexe": 0.5 * text_h,
                         "dimexo": 0.5 * text_h, "dimgap": 0.3 * text_h}}


def _data_and_frame(doc: Any, lines: Sequence[str], text_h: float, width: float, at: tuple[float, float],
                    box: tuple[float, float, float, float], layout: str) -> None:
    """A sheet in modelspace: the data block `lines` at `at`, the frame `box` (left, bottom,
    right, top) and an A3 layout of that name onto it."""
    msp = doc.modelspace()
    msp.add_mtext("\\P".join(lines), dxfattribs={"layer": "TEXT", "char_height": text_h, "width": width}
                  ).set_location(at)
    left, bottom, right, top = box
    msp.add_lwpolyline([(left, bottom), (right, bottom), (right, top), (left, top)], close=True,
                       dxfattribs={"layer": "FRAME"})
    _layout(doc, layout, (left, bottom), (right, top))


def _bytes(doc: Any) -> bytes:
    """The drawing as the bytes of its DXF file, without ezdxf's empty default layout."""
    if "Layout1" in doc.layouts:
        doc.layouts.delete("Layout1")
    stream = io.StringIO()
    doc.write(stream)
    return stream.getvalue().encode(doc.output_encoding)


def _layout(doc: Any, name: int | str, low: tuple[float, float], high: tuple[float, float]) -> None:
    """A paperspace layout with one viewport onto a sheet's region of modelspace, scaled to fit
    an A3 page: "Plate N" for a plate's number, else the name given."""
    layout = doc.layouts.new(f"Plate {name}" if isinstance(name, int) else name)
    W, H = PAGE_MM
    m = PAGE_MARGIN_MM
    layout.page_setup(size=(W, H), margins=(m, m, m, m), units="mm")
    w, h = high[0] - low[0], high[1] - low[1]
    vw, vh = W - 2 * m, H - 2 * m
    view_height = max(h, w * vh / vw)
    layout.add_viewport(center=(W / 2 - m, H / 2 - m), size=(vw, vh),
                        view_center_point=((low[0] + high[0]) / 2, (low[1] + high[1]) / 2), view_height=view_height)


#: Layers of the developed barrel groove, by curve.
BARREL_LAYERS = {"centre": ("CENTRE", 7), "pressing": ("FLANK_PRESSING", 1), "releasing": ("FLANK_RELEASING", 5)}


def developed_groove_dxf(curves_mm: Mapping[str, Sequence[np.ndarray]], effective_radius_mm: float,
                         title: str = "barrel cam", data: Sequence[str] = (),
                         lift_mm: tuple[float, float] | None = None) -> bytes:
    """The developed (unrolled) groove of a barrel cam as the bytes of a DXF file (R2010, mm):
    u = R_c times the angle about the cam axis horizontally, x along the cam axis vertically.
    Layers CENTRE (the roller centre line), FLANK_PRESSING and FLANK_RELEASING (the contact
    lines of the flanks at R_c), OUTLINE (one turn of the cam at R_c); a sheet as the plates
    have: DIMENSIONS (the turn at R_c, and the main groove's lift along the cam axis between its
    x at the index's start and end, `lift_mm`), TEXT (the title and the data block `data`),
    FRAME, and an A3 layout "Developed groove"."""
    import math

    doc = _document()
    for name, color in BARREL_LAYERS.values():
        doc.layers.add(name, color=color)
    doc.layers.add("OUTLINE", color=8)
    for name, (color, linetype) in LAYERS.items():
        if name in ("DIMENSIONS", "TEXT", "FRAME"):
            doc.layers.add(name, color=color, linetype=linetype)
    msp = doc.modelspace()
    for curve, polylines in curves_mm.items():
        for pts in polylines:
            msp.add_lwpolyline([tuple(map(float, p)) for p in pts], dxfattribs={"layer": BARREL_LAYERS[curve][0]})
    xs = [float(p[1]) for lines in curves_mm.values() for pts in lines for p in pts]
    if xs:
        turn = 2.0 * math.pi * effective_radius_mm
        lo, hi = min(xs), max(xs)
        for u in (0.0, turn):
            msp.add_line((u, lo), (u, hi), dxfattribs={"layer": "OUTLINE"})
        c_lo, c_hi = sorted(lift_mm) if lift_mm is not None else (lo, hi)
        text_h = max(2.5, 0.015 * turn)
        dim = _dimension(text_h)
        span = hi - lo
        msp.add_linear_dim(base=(0.5 * turn, lo - 0.15 * span - 4 * text_h), p1=(0.0, lo), p2=(turn, lo),
                           **dim).render()  # one turn at R_c
        msp.add_linear_dim(base=(-0.06 * turn - 4 * text_h, 0.5 * (c_lo + c_hi)), p1=(0.0, c_lo), p2=(0.0, c_hi),
                           angle=90.0, **dim).render()  # the main groove's lift along the cam axis
        lines = [title, *data]
        width = 0.8 * text_h * max(len(line) for line in lines)
        left, right = -0.12 * turn - 8 * text_h, turn + 0.05 * turn + width
        bottom, top = lo - 0.3 * span - 8 * text_h, hi + 0.15 * span + 4 * text_h
        _data_and_frame(doc, lines, text_h, width, (turn + 0.03 * turn, top - 2 * text_h), (left, bottom, right, top),
                        "Developed groove")
    return _bytes(doc)


def audit(path: Path) -> tuple[int, int]:
    """(errors, fixes) that ezdxf's audit finds in the file."""
    import ezdxf

    doc = ezdxf.readfile(path)
    auditor = doc.audit()
    return len(auditor.errors), len(auditor.fixes)


@dataclass(frozen=True)
class RollerGearSheet:
    """What the roller-gear cam's drawing shows, in mm: the cam's section in the turret's plane
    (the blank's outline: `outline`, a closed polyline), the turret's centre and pitch circle, the
    rollers at the index's start (each a closed outline), and the rib centre lines developed on
    the pitch surface (`developed`: polylines of u = the pitch point's travel round the cam axis,
    v = its travel round the turret axis), with the index's ends, and the data block."""

    title: str
    data: tuple[str, ...]
    outline: np.ndarray
    turret_centre: tuple[float, float]
    pitch_radius_mm: float
    rollers: tuple[np.ndarray, ...]
    developed: tuple[np.ndarray, ...]
    index_u_mm: tuple[float, float]


def roller_gear_dxf(s: RollerGearSheet) -> bytes:
    """The roller-gear cam's drawing as the bytes of a DXF file (R2010, mm): left, the cam in the
    turret's plane (layers OUTLINE, CIRCLES, ROLLERS1, CENTRES); right, the ribs developed on the
    pitch surface (CENTRE, with the index's start and end on OUTLINE); DIMENSIONS (the centre
    distance, the cam's length), TEXT (the data block), FRAME, and an A3 layout "Roller-gear cam"."""
    import numpy as np

    doc = _document()
    for name, (color, linetype) in LAYERS.items():
        doc.layers.add(name, color=color, linetype=linetype)
    doc.layers.add("OUTLINE", color=8)
    doc.layers.add("CENTRE", color=7)
    msp = doc.modelspace()
    msp.add_lwpolyline([tuple(map(float, p)) for p in s.outline], close=True, dxfattribs={"layer": "OUTLINE"})
    cx, cy = s.turret_centre
    msp.add_circle((cx, cy), s.pitch_radius_mm, dxfattribs={"layer": "CIRCLES"})
    for r in s.rollers:
        msp.add_lwpolyline([tuple(map(float, p)) for p in r], close=True, dxfattribs={"layer": "ROLLERS1"})
    size = float(np.ptp(s.outline[:, 0])) + 1.0
    _centre_mark(msp, (0.0, 0.0), 0.3 * size)
    _centre_mark(msp, (cx, cy), 0.3 * size)
    text_h = max(2.5, 0.03 * size)
    dim = _dimension(text_h)
    x_lo, x_hi = float(s.outline[:, 0].min()), float(s.outline[:, 0].max())
    y_hi = float(s.outline[:, 1].max())
    msp.add_linear_dim(base=(0.5 * (x_lo + x_hi), y_hi + 6 * text_h), p1=(x_lo, y_hi), p2=(x_hi, y_hi),
                       **dim).render()  # the cam's length
    msp.add_linear_dim(base=(x_hi + 0.4 * size, 0.5 * cy), p1=(0.0, 0.0), p2=(cx, cy), angle=90.0,
                       **dim).render()  # the centre distance
    # the developed ribs to the right of the turret
    left_of_ribs = max(cx + s.pitch_radius_mm, x_hi) + 0.6 * size
    dev = [p + [left_of_ribs, cy] for p in s.developed]
    for p in dev:
        msp.add_lwpolyline([tuple(map(float, q)) for q in p], dxfattribs={"layer": "CENTRE"})
    v = np.concatenate([p[:, 1] for p in dev]) if dev else np.array([cy])
    for u in s.index_u_mm:
        msp.add_line((left_of_ribs + u, float(v.min())), (left_of_ribs + u, float(v.max())), dxfattribs={"layer": "OUTLINE"})
    u_hi = max(float(p[:, 0].max()) for p in dev) if dev else left_of_ribs
    lines = [s.title, *s.data]
    width = 0.8 * text_h * max(len(line) for line in lines)
    right = u_hi + 0.1 * size + width
    bottom = min(cy - s.pitch_radius_mm, float(v.min())) - 0.3 * size
    top = max(y_hi + 10 * text_h, float(v.max())) + 0.2 * size
    left = min(x_lo, cx - s.pitch_radius_mm) - 0.3 * size
    _data_and_frame(doc, lines, text_h, width, (u_hi + 0.05 * size, top - 2 * text_h), (left, bottom, right, top),
                    "Roller-gear cam")
    return _bytes(doc)
