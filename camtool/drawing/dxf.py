"""DXF drawing of a pair of parallel-indexer plate cams (R2010, millimetres).

Layers: CAM1, CAM2 the closed working contours; ROLLERS1, ROLLERS2 the rollers at the start of
an index; PITCH1, PITCH2 the roller-centre paths that form each contour. The cam centre is at
the origin and the follower centre at (c, 0).
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

LAYERS = {
    "CAM1": 1, "CAM2": 5, "ROLLERS1": 3, "ROLLERS2": 4, "PITCH1": 8, "PITCH2": 9, "CENTRES": 7,
}


def parallel_dxf(contours_mm: Mapping[int, np.ndarray], pitch_mm: Mapping[int, Sequence[np.ndarray]],
                 rollers_mm: Mapping[int, Sequence[tuple[float, float]]], roller_radius_mm: float,
                 center_distance_mm: float) -> bytes:
    """The drawing as the bytes of a DXF file.

    contours_mm: {1: (N, 2) points, 2: ...} closed contours; pitch_mm: {1: [(M, 2) ...], 2: ...}
    open polylines; rollers_mm: {1: [(x, y) ...], 2: ...} roller centres.
    """
    import ezdxf

    doc = ezdxf.new("R2010", setup=True)
    doc.header["$INSUNITS"] = 4  # millimetres
    doc.header["$MEASUREMENT"] = 1  # metric
    for name, color in LAYERS.items():
        doc.layers.add(name, color=color)
    msp = doc.modelspace()
    for plate, pts in contours_mm.items():
        msp.add_lwpolyline([tuple(map(float, p)) for p in pts], close=True, dxfattribs={"layer": f"CAM{plate}"})
    for plate, lines in pitch_mm.items():
        for pts in lines:
            msp.add_lwpolyline([tuple(map(float, p)) for p in pts], dxfattribs={"layer": f"PITCH{plate}"})
    for plate, centres in rollers_mm.items():
        for x, y in centres:
            msp.add_circle((float(x), float(y)), roller_radius_mm, dxfattribs={"layer": f"ROLLERS{plate}"})
    msp.add_point((0.0, 0.0), dxfattribs={"layer": "CENTRES"})
    msp.add_point((float(center_distance_mm), 0.0), dxfattribs={"layer": "CENTRES"})
    stream = io.StringIO()
    doc.write(stream)
    return stream.getvalue().encode(doc.output_encoding)


#: Layers of the developed barrel groove, by curve.
BARREL_LAYERS = {"centre": ("CENTRE", 7), "pressing": ("FLANK_PRESSING", 1), "releasing": ("FLANK_RELEASING", 5)}


def developed_groove_dxf(curves_mm: Mapping[str, Sequence[np.ndarray]], effective_radius_mm: float) -> bytes:
    """The developed (unrolled) groove of a barrel cam as the bytes of a DXF file (R2010, mm):
    u = R_c times the angle about the cam axis horizontally, x along the cam axis vertically.
    Layers CENTRE (the roller centre line), FLANK_PRESSING and FLANK_RELEASING (the contact
    lines of the flanks at R_c), and OUTLINE (one turn of the cam at R_c)."""
    import math

    import ezdxf

    doc = ezdxf.new("R2010", setup=True)
    doc.header["$INSUNITS"] = 4
    doc.header["$MEASUREMENT"] = 1
    for name, color in BARREL_LAYERS.values():
        doc.layers.add(name, color=color)
    doc.layers.add("OUTLINE", color=8)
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
    stream = io.StringIO()
    doc.write(stream)
    return stream.getvalue().encode(doc.output_encoding)


def audit(path: Path) -> tuple[int, int]:
    """(errors, fixes) that ezdxf's audit finds in the file."""
    import ezdxf

    doc = ezdxf.readfile(path)
    auditor = doc.audit()
    return len(auditor.errors), len(auditor.fixes)
