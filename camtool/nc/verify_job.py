"""Verification of a generated plate-cam program: read it back, measure, run rs274."""

from __future__ import annotations

import shutil

from ..fitting.path import Arc, Line, offset_path, path_length
from ..verify.backplot import deviation, distance_to_polyline, elements, parse, parse_bk211, rs274_positions, run_rs274


def contour_moves(moves, z):
    """Feed moves at depth z, less the entry line and lead-in arc (first two) and the lead-out
    arc and exit line (last two)."""
    at_depth = [m for m in moves if m.kind != "rapid" and abs(m.start[2] - z) < 1e-6 and abs(m.end[2] - z) < 1e-6]
    return at_depth[2:-2]


def _on_curve(moves, curve, radius):
    """The interpreter's tool-centre moves that run along the curve: both ends on it, and not
    the corner arcs the control adds where the lead-in and lead-out meet the contour."""
    keep = []
    for e in moves:
        d = distance_to_polyline(e.sample(5), curve)
        if d.max() <= 0.05:
            keep.append(e)
    return keep


def verify_plate(text, job, integer_unit, tolerance, dialect: str = "fanuc", unit: float = 0.01):
    """Measurements of the program against the true contour (and tool-centre curve)."""
    bp = parse_bk211(text, unit) if dialect == "bk211" else parse(text, integer_unit)
    z = job.depths[-1]
    contour = elements(contour_moves(bp.moves, z))
    step = max(tolerance / 4, 1e-4)
    # the tool centre: the programmed path itself, or (G41/G42) that path offset by the cutter radius
    side = {"g41": "left", "g42": "right"}.get(job.comp)
    tool = offset_path(contour, job.cutter_radius, side) if side else contour
    dev = deviation(tool, job.tool_centre_true, step)
    programmed = deviation(contour, job.contour_true, step) if side else dev
    feed_moves = [m for m in bp.moves if m.kind != "rapid"]
    length = 0.0
    time_s = 0.0
    for m in feed_moves:
        seg = elements([m]) if m.start[:2] != m.end[:2] else []
        L = path_length(seg) if seg else abs(m.end[2] - m.start[2])
        length += L
        time_s += 60.0 * L / (m.feed or job.feed_mm_min)
    report = {
        "max_deviation_mm": dev,
        "programmed_deviation_mm": programmed,
        "arcs": sum(isinstance(e, Arc) for e in contour),
        "lines": sum(isinstance(e, Line) for e in contour),
        "path_length_mm": length,
        "machining_time_s": time_s,
        "rs274": None,
    }
    if shutil.which("rs274") and not integer_unit and dialect != "bk211":  # LinuxCNC reads ISO decimal words
        ok, msg, canon = run_rs274(text, 2 * job.cutter_radius)
        entry = {"accepted": ok, "message": msg}
        if ok:
            tool = _on_curve(elements([m for m in canon if m.kind != "rapid" and abs(m.start[2] - z) < 1e-6
                                       and abs(m.end[2] - z) < 1e-6]), job.tool_centre_true, job.cutter_radius)
            entry["tool_centre_deviation_mm"] = deviation(tool, job.tool_centre_true, step=max(tolerance / 4, 1e-4))
        report["rs274"] = entry
    return report


def program_increments(text: str, dialect: str, units) -> list[dict]:
    """The axis words of every block of an incremental program, in counts: {"X": n, "Y": n, "Z": n}
    (a FANUC program's A is its rotary axis, counted as Y). `units` = the steps of X [mm], the
    table [deg] and Z [mm]. Read from the text alone, not from the job."""
    import re

    out = []
    for raw in text.splitlines():
        line = raw.strip().upper()
        if not line or line in ("%",) or line.startswith("("):
            continue
        if dialect == "bk211":
            words = re.findall(r"([XYZ])([-+]\d+)", line)
            counts = {a: int(v) for a, v in words}
        else:
            # a FANUC word with a decimal point is in mm or degrees, one without is in least increments
            words = re.findall(r"([XAZ])(-?\d+\.?\d*)", line.split("(")[0])
            step = {"X": units[0], "A": units[1], "Z": units[2]}
            counts = {("Y" if a == "A" else a): (round(float(v) / step[a]) if "." in v else int(v)) for a, v in words}
        if counts:
            out.append(counts)
    return out


def verify_barrel(text, job, dialect: str, units, tool_diameter_mm: float, integer_words: bool = False) -> dict:
    """Closure of every axis, the nodes the cut passes through, the deviation from the groove
    path, and (FANUC with decimal words) rs274's reading."""
    blocks = program_increments(text, dialect, units)
    sums = {a: sum(b.get(a, 0) for b in blocks) for a in "XYZ"}
    # walk the program; the blocks at the cutting depth must pass through every node in turn
    pos, visited = {"X": 0, "Y": 0, "Z": 0}, []
    for b in blocks:
        for a in "XYZ":
            pos[a] += b.get(a, 0)
        if pos["Z"] < 0:
            visited.append((pos["X"], pos["Y"]))
    rows = job.table.rows
    want = [(round(r["x_mm"] / units[0]), round(r["table_deg"] / units[1])) for r in rows]
    want = [p for i, p in enumerate(want) if i == 0 or p != want[i - 1]]  # a zero-length step writes no block
    shift = (visited[0][0] - want[0][0], visited[0][1] - want[0][1]) if visited else (0, 0)
    cut = [(x - shift[0], y - shift[1]) for x, y in visited]
    nodes_ok = cut == want
    cam = [r for r in rows if r["section"] == "cam"]
    report = {
        "closure": sums,
        "nodes_reached": nodes_ok,
        "max_deviation_mm": _groove_deviation(cut, job, units),
        "deviation_bound_mm": _deviation_bound(job.cylinder, units),
        "x_pulses_total": cam[-1]["x_pulses"] - cam[0]["x_pulses"],
        "table_pulses_total": cam[-1]["table_pulses"] - cam[0]["table_pulses"],
        "rs274": None,
    }
    if dialect != "bk211" and not integer_words and shutil.which("rs274"):
        # LinuxCNC's own reading (of decimal words) of the program: the cut through every node, and home again
        ok, message, ends = rs274_positions(text, tool_diameter_mm)
        at_depth = [(round(e[0] / units[0]), round(e[3] / units[1])) for e in ends if e[2] < 0]
        home = bool(ends) and all(abs(v) < 0.5 * u for v, u in zip((ends[-1][0], ends[-1][3], ends[-1][2]), units))
        report["rs274"] = {"accepted": ok, "message": message, "nodes_reached": at_depth == want, "returns_home": home}
    return report


def _deviation_bound(cyl, units) -> float:
    """What the cut may deviate [mm]: the chord tolerance plus half a diagonal of the least
    increments (X, and the table's developed at the cam diameter), for the rounding."""
    import math

    from .cylinder import mm_per_deg

    return cyl.chord_tolerance_mm + 0.5 * math.hypot(units[0], mm_per_deg(cyl.cam_diameter_mm) * units[1])


def _groove_deviation(cut, job, units) -> float:
    """Largest distance [mm, developed at the cam diameter] between the cut's straight blocks and
    the true groove centre path (the node table at 0.01 deg and 1e-6 mm chords)."""
    import numpy as np

    from ..fitting.path import Line, sample_path
    from .cylinder import groove_table, mm_per_deg

    cyl = job.cylinder
    per_deg = mm_per_deg(cyl.cam_diameter_mm)
    fine = groove_table(cyl.model_copy(update={"node_step": "angle", "step_deg": 0.01, "chord_tolerance_mm": 1e-6}),
                        job.law).rows
    truth = np.array([(r["x_mm"], r["table_deg"] * per_deg) for r in fine])
    pts = [(x * units[0], y * units[1] * per_deg) for x, y in cut]
    path = [Line(a, b) for a, b in zip(pts[:-1], pts[1:]) if a != b]
    return float(distance_to_polyline(sample_path(path, 0.01), truth, closed=False).max()) if path else 0.0
