"""The nodes of a barrel cam's exact groove program (machining.barrel.axes: xya): the cutter, of
the roller's diameter, stands where the roller does, its axis parallel to the roller's (the
machine's Z), while the table turns the cam (book 3.3.3, Eq 3-13, 3-14; docs/barrel.md).

In the fixed frame of Fig 3-23 roller Gn's axis is the line x = x4, y = y4 parallel to z, with
x4 = -b2 sin tau_p and y4 = b2 cos tau_p - c (Eq 3-15; Eq 3-14's x and y are -x4 and -y4), and
the cam has turned by theta = theta_h T. A machine whose X is the cam axis, whose Y is across it
and whose A turns the cam puts the cutter on that line with X = x4, Y = y4 and A = theta: every
point of the cutter's side then sweeps what the roller's side sweeps, so both flanks are cut
exactly, along the roller's whole length. The program's X and A keep the book's node table's
frame (its X at the start of the cam curve, D1, and its table running negative, 11.1), so the
entry arcs and the dwell grooves are the book's, at the Y of the roller that stands in them.

The straight blocks between nodes move X, Y and A linearly together; at a cam angle between two
nodes the cutter's axis is off the roller's by the distance between (X, Y) interpolated and
(x4, y4) at that angle, in the plane normal to the axis, whatever the radius. The nodes are as
few as keep that within the share FIT_SHARE of the tolerance (the rest is for the words' rounding).

Lengths in mm and angles in degrees here: this module writes a machine table, at the edge.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import barrel as b
from .nodes import greedy_nodes

#: Share of the tolerance the straight blocks may take between nodes.
FIT_SHARE = 0.8
#: Cam angle [deg] between the fine samples the nodes are chosen from.
SAMPLE_DEG = 0.01


def roller_axis_mm(g: b.BarrelGeometry, Gn: int, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(x4, y4) [mm] of roller Gn's axis at instants T of its index (Eq 3-15)."""
    R4 = b.roller_centre(g, T, 0.0, float(g.start_angle(Gn)))
    return R4[..., 0] * 1000.0, R4[..., 1] * 1000.0


def exact_nodes(g: b.BarrelGeometry, Gn: int, tolerance_mm: float) -> np.ndarray:
    """Instants T of the nodes over roller Gn's index: as few as keep every straight X-Y-A block
    within FIT_SHARE x tolerance of the roller's axis."""
    n = int(math.ceil(math.degrees(g.index_angle_rad) / SAMPLE_DEG))
    T = np.linspace(0.0, 1.0, n + 1)
    x, y = roller_axis_mm(g, Gn, T)
    limit = FIT_SHARE * tolerance_mm

    def fits(i: int, j: int) -> bool:
        u = (T[i:j + 1] - T[i]) / (T[j] - T[i])
        dx = x[i] + u * (x[j] - x[i]) - x[i:j + 1]
        dy = y[i] + u * (y[j] - y[i]) - y[i:j + 1]
        return bool(np.max(np.hypot(dx, dy)) <= limit)

    return T[greedy_nodes(len(T), fits)]


def exact_rows(rows: list[dict], g: b.BarrelGeometry, Gn: int, tolerance_mm: float) -> list[dict]:
    """The groove path of the node table `rows` (nc.barrel_nodes.groove_table) for the exact
    program: its cam curve replaced by the nodes of roller Gn's axis (`exact_nodes`), each row
    with the machine's Y (`y_axis_mm`) and A (`a_deg`); before the cam curve Y is the roller's at
    the index's start, after it at the end (the dwell grooves are circles about the cam axis: a
    roller beside the axis cuts the flanks a radial cutter does)."""
    cam = [r for r in rows if r["section"] == "cam"]
    first, last = cam[0], cam[-1]
    T = exact_nodes(g, Gn, tolerance_mm)
    x4, y4 = roller_axis_mm(g, Gn, T)
    x_sense = (last["x_mm"] - first["x_mm"]) / (x4[-1] - x4[0])
    a_sense = (last["table_deg"] - first["table_deg"]) / math.degrees(g.index_angle_rad)
    exact = [{"node": f"D{k + 1}" if k < len(T) - 1 else last["node"], "section": "cam",
              "theta_deg": float(math.degrees(g.index_angle_rad * t)),
              "x_mm": float(first["x_mm"] + x_sense * (x - x4[0])), "y_axis_mm": float(y),
              "a_deg": float(first["table_deg"] + a_sense * math.degrees(g.index_angle_rad * t))}
             for k, (t, x, y) in enumerate(zip(T, x4, y4))]
    before = [r for r in rows[:rows.index(first)]]
    after = [r for r in rows[rows.index(last) + 1:]]

    def plain(r: dict, y: float) -> dict:
        return {"node": r["node"], "section": r["section"], "theta_deg": None, "x_mm": r["x_mm"],
                "y_axis_mm": float(y), "a_deg": r["table_deg"]}

    return [plain(r, y4[0]) for r in before] + exact + [plain(r, y4[-1]) for r in after]


#: The columns of the exact program's node table (`camtool gcode --table`).
EXACT_COLUMNS = ("node", "section", "theta_deg", "x_mm", "y_axis_mm", "a_deg")


def exact_table_csv(rows: list[dict]) -> str:
    """The exact program's nodes as CSV: the cam angle of each cam-curve node, X, Y and A."""
    lines = [",".join(EXACT_COLUMNS)]
    for r in rows:
        lines.append(",".join(str(r[c]) if c in ("node", "section") else ("" if r[c] is None else f"{r[c]:.6f}")
                              for c in EXACT_COLUMNS))
    return "\n".join(lines) + "\n"
