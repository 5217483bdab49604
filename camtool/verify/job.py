"""Verification of a generated plate-cam program: read it back, measure, run rs274."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .. import progress
from ..errors import checked
from ..fitting.path import Arc, Line, compensated_path, distance_to_polyline, offset_path, path_length, sample_path
from ..nc.barrel import BarrelJob
from ..nc.plate import PlateJob
from .backplot import deviation, elements, parse, parse_bk211, rs274_positions, rs274_skip_reason, run_rs274

if TYPE_CHECKING:
    from ..geometry.barrel import BarrelGeometry


#: A programmed point is the job's point when it lies within this many least increments
#: (diagonally) of it: the words round each coordinate by half an increment.
SAME_POINT_INCREMENTS = 2.0
#: A move of rs274's tool path belongs to a wall when every one of its samples lies within this
#: many tolerances, plus one least increment, of the wall's true tool-centre curve. A move farther
#: off is no part of the wall, and the two-sided deviation then shows the stretch it leaves.
ON_CURVE_TOLERANCES = 2.0
ON_CURVE_SAMPLES = 5
#: The step [mm] of the positions in rs274's canonical output (four decimals).
RS274_DIGITS = 1e-4
#: Spacing [mm] of the tool-centre samples whose distance to the walls is measured (the gouge and
#: the wall distance). Along a line or an arc of radius rho the distance to a wall varies
#: smoothly, so a minimum between two samples is missed by about s^2/(8 rho): 0.3 um at rho = 1 mm.
CLEARANCE_STEP_MM = 0.05


#: Two Z positions [mm] are the same depth when this close: depths are words, read back exactly.
SAME_DEPTH_MM = 1e-6


def _at_depth(moves, z):
    """The feed moves at depth z (both ends there)."""
    return [m for m in moves if m.kind != "rapid" and abs(m.start[2] - z) < SAME_DEPTH_MM
            and abs(m.end[2] - z) < SAME_DEPTH_MM]


def _wall_moves(moves, start, cursor: int, near: float):
    """The contour moves of one pass, found from `cursor` on: from the move after the first one
    that ends at `start` (the lead-in's last) to the next one that ends there (the contour's
    last, a closed contour passing its start only at its ends); and the index after them."""
    ends = [k for k in range(cursor, len(moves)) if math.dist(moves[k].end[:2], start) <= near]
    if len(ends) < 2:
        return [], len(moves)
    return moves[ends[0] + 1 : ends[1] + 1], ends[1] + 1


def _tool_path(moves, registers):
    """The tool-centre path of consecutive moves as the control makes it: each compensated run
    offset by its register, entered from and left to the uncompensated points
    (`compensated_path`); the G40 move that ends a run leaves it."""
    out, k = [], 0
    while k < len(moves):
        m = moves[k]
        if m.comp == "off":
            out.extend(elements([m]))
            k += 1
            continue
        j = k
        while j + 1 < len(moves) and moves[j + 1].comp == m.comp and moves[j + 1].register == m.register:
            j += 1
        run = moves[k : j + 2]
        middle = elements(run[1:-1])
        if middle:
            out.extend(compensated_path(run[0].start[:2], middle, run[-1].end[:2], registers.get(m.register, 0.0),
                                        m.comp))
        k = j + 2
    return out


def _wall_distances(tool, wall_true) -> tuple[float, float]:
    """Smallest and largest distance [mm] from a tool-centre path to the wall it cuts."""
    d = distance_to_polyline(sample_path(tool, CLEARANCE_STEP_MM), wall_true)
    return float(d.min()), float(d.max())


def _move_distances(moves, curve) -> np.ndarray:
    """The largest distance of each move's ON_CURVE_SAMPLES samples from `curve` (one query)."""
    if not moves:
        return np.zeros(0)
    samples = np.concatenate([e.sample(ON_CURVE_SAMPLES) for e in moves])
    return distance_to_polyline(samples, curve).reshape(len(moves), ON_CURVE_SAMPLES).max(axis=1)


def _uncut(tool, wall_true, radius: float) -> tuple[float, tuple[float, float]]:
    """How far [mm] the cutter stays from the farthest point of the wall it should cut (0 when
    every point of the wall is touched), and where: an inside corner sharper than the cutter, or
    a neck narrower than it, is left standing."""
    samples = sample_path(tool, CLEARANCE_STEP_MM)
    d = distance_to_polyline(wall_true, samples, closed=False) - radius
    i = int(np.argmax(d))
    return max(0.0, float(d[i])), (float(wall_true[i][0]), float(wall_true[i][1]))


def verify_plate(text: str, job: PlateJob, integer_unit: float | None, tolerance: float, dialect: str = "fanuc",
                 unit: float = 0.01) -> dict:
    """Measurements of the program against the true walls: for each wall, the two-sided deviation
    of the tool centre from the true tool-centre curve and its distance to the wall (read back by
    camtool's parser and, for FANUC decimal words, by rs274), and the gouge: how far the cutter
    reaches into the material anywhere at the final depth, leads included."""
    bp = parse_bk211(text, unit) if dialect == "bk211" else parse(text, integer_unit)
    z = job.depths[-1]
    moves = _at_depth(bp.moves, z)
    near = SAME_POINT_INCREMENTS * unit * math.sqrt(2.0) + 1e-9
    step = max(tolerance / 4, 1e-4)
    R = job.cutter_radius
    rows, cursor, arcs, lines = [], 0, 0, 0
    for w in job.walls:
        mv, cursor = _wall_moves(moves, w.start, cursor, near)
        path = elements(mv)
        row: dict[str, Any] = {"wall": w.name, "side": None, "register": None, "offset_mm": 0.0, "max_deviation_mm": math.inf,
               "programmed_deviation_mm": math.inf, "wall_distance_mm": None, "uncut_mm": math.inf, "uncut_at": None}
        if path:
            side = mv[0].comp if mv[0].comp != "off" else None
            offset = job.registers.get(mv[0].register, 0.0) if side else 0.0
            tool = offset_path(path, offset, side) if side and offset > 0 else path
            # a slot as wide as the cutter has its centre line for a wall: nothing to reach
            uncut, at = _uncut(tool, w.wall_true, R) if w.name != "groove" else (0.0, None)
            row.update(side=side, register=mv[0].register if side else None, offset_mm=offset,
                       max_deviation_mm=deviation(tool, w.tool_centre_true, step),
                       wall_distance_mm=_wall_distances(tool, w.wall_true), uncut_mm=uncut, uncut_at=at)
            # uncompensated, the programmed path is the tool centre's, against the same curve
            same = tool is path and w.path_true is w.tool_centre_true
            row["programmed_deviation_mm"] = row["max_deviation_mm"] if same else deviation(path, w.path_true, step)
            arcs += sum(isinstance(e, Arc) for e in path)
            lines += sum(isinstance(e, Line) for e in path)
        rows.append(row)
    tool_all = _tool_path(moves, job.registers)
    # the gouge is R - clearance where positive: clearances beyond 2R need not be exact
    clearance = (job.material.clearance(sample_path(tool_all, CLEARANCE_STEP_MM), within=2.0 * R)
                 if tool_all else math.inf)
    feed_moves = [m for m in bp.moves if m.kind != "rapid"]
    length = 0.0
    time_s = 0.0
    for m in feed_moves:
        seg = elements([m]) if m.start[:2] != m.end[:2] else []
        L = path_length(seg) if seg else abs(m.end[2] - m.start[2])
        length += L
        time_s += 60.0 * L / (m.feed or job.feed_mm_min)
    report = {
        "cut": job.cut,
        "max_deviation_mm": max(r["max_deviation_mm"] for r in rows),
        "programmed_deviation_mm": max(r["programmed_deviation_mm"] for r in rows),
        "gouge_mm": max(0.0, R - clearance),
        "walls": rows,
        "registers": {f"D{k}": v for k, v in job.registers.items()},
        "arcs": arcs,
        "lines": lines,
        "path_length_mm": length,
        "machining_time_s": time_s,
        "rs274": None,
    }
    skipped = rs274_skip_reason(dialect, bool(integer_unit))
    with progress.task("running rs274") as bar:
        report["rs274"] = {"skipped": skipped} if skipped else _rs274_report(text, job, z, tolerance, unit, step)
        bar.advance()
    return report


def plate_failures(report: dict, tolerance: float) -> list[str]:
    """What fails in a `verify_plate` report: a wall whose tool centre leaves the tolerance, a
    gouge beyond it, or a program rs274 rejects; for camtool's reading and for rs274's alike."""
    out = []
    rs = report["rs274"]
    readings = [("", report["walls"], "max_deviation_mm", report["gouge_mm"])]
    out.extend(rs274_rejection(rs))
    if rs.get("accepted"):
        readings.append(("rs274's reading: ", rs["walls"], "tool_centre_deviation_mm", rs["gouge_mm"]))
    for w in report["walls"]:
        if checked(w.get("uncut_mm", 0.0), f"{w['wall']}'s uncut stock", allow_inf=True) > tolerance:
            at = f" near ({w['uncut_at'][0]:.3f}, {w['uncut_at'][1]:.3f})" if w.get("uncut_at") else ""
            out.append(f"{w['wall']}: the cutter cannot reach all of it: {w['uncut_mm']:.4f} mm is left{at} (an inside "
                       "corner sharper than the cutter, or a gap narrower than it); use a smaller cutter")
    for who, walls, key, gouge in readings:
        checked(gouge, f"{who}the gouge", allow_inf=False)
        for w in walls:
            if checked(w[key], f"{who}{w['wall']}'s deviation", allow_inf=True) > tolerance:
                out.append(f"{who}{w['wall']}: the tool centre deviates {w[key]:.4f} mm from its true curve, more "
                           f"than the tolerance {tolerance:g} mm")
        if gouge > tolerance:
            out.append(f"{who}gouge: the cutter reaches {gouge:.4f} mm into the material (leads included)")
    return out


def barrel_failures(report: dict) -> list[str]:
    """What fails in a `verify_barrel` report: an axis that does not return to zero, a cut that
    misses the node table or leaves the groove path beyond the chord tolerance and the rounding,
    and a program rs274 rejects or reads differently."""
    out = [f"axis {a} does not return to zero ({n:+d} counts)" for a, n in report["closure"].items() if n]
    if not report["nodes_reached"]:
        out.append("the program's cut does not pass through the node table")
    bound = report["deviation_bound_mm"]
    if checked(report["max_deviation_mm"], "the groove's deviation") > bound:
        out.append(f"the cut deviates {report['max_deviation_mm']:.4f} mm from the groove path, more than the chord "
                   f"tolerance and the rounding allow ({bound:.4f} mm); use a smaller step_deg or node_step: chord")
    rs = report["rs274"]
    out.extend(rs274_rejection(rs))
    if rs.get("accepted") and not (rs["nodes_reached"] and rs["returns_home"]):
        out.append("rs274 reads the program differently: " + ("its cut misses nodes of the table"
                   if not rs["nodes_reached"] else "the tool does not return to the origin"))
    return out


def rs274_rejection(rs: dict) -> list[str]:
    """The failure of a program rs274 has rejected (none when it accepted it or did not run)."""
    return [f"rs274 rejects the program: {rs['message']}"] if rs.get("accepted") is False else []


def _rs274_report(text, job, z, tolerance, unit, step) -> dict:
    """LinuxCNC's reading: accepted or not, and its compensated tool path against each wall."""
    R = job.cutter_radius
    tools = {k: 2.0 * v for k, v in job.registers.items()} or {1: 2.0 * R}
    ok, msg, canon = run_rs274(text, tools)
    entry = {"accepted": ok, "message": msg}
    if not ok:
        return entry
    canon_moves = _at_depth(canon, z)
    tool_moves = elements(canon_moves)
    near = ON_CURVE_TOLERANCES * tolerance + unit
    walls, worst, cursor = [], 0.0, 0
    for w in job.walls:
        if w.side is None:  # a tool-centre program: rs274 moves as programmed, so its moves are found by their ends
            mv, cursor = _wall_moves(canon_moves, w.start, cursor, SAME_POINT_INCREMENTS * RS274_DIGITS + unit)
            on = elements(mv)
        else:  # the control's offset path: the moves that follow the wall's true tool-centre curve
            on = [e for e, d in zip(tool_moves, _move_distances(tool_moves, w.tool_centre_true)) if d <= near]
        dev = deviation(on, w.tool_centre_true, step) if on else math.inf
        walls.append({"wall": w.name, "tool_centre_deviation_mm": dev,
                      "wall_distance_mm": _wall_distances(on, w.wall_true) if on else None})
        worst = max(worst, dev)
    clearance = (job.material.clearance(sample_path(tool_moves, CLEARANCE_STEP_MM), within=2.0 * R)
                 if tool_moves else math.inf)
    entry.update(tool_centre_deviation_mm=worst, gouge_mm=max(0.0, R - clearance), walls=walls)
    return entry


def verify_barrel(text: str, job: BarrelJob, dialect: str, units: Sequence[float], tool_diameter_mm: float,
                  g: BarrelGeometry, integer_words: bool = False) -> dict:
    """Closure of every axis, the nodes the cut passes through, the deviation from the groove
    path, the cut against the exact flanks (verify.barrel_cut; the cutter on the cam's radius),
    and (FANUC with decimal words) rs274's reading."""
    # the program's own reading, in counts of each axis's step (X, the table, Z)
    if dialect == "bk211":
        counts = [tuple(round(v) for v in m.end) for m in parse_bk211(text, unit=1.0).moves]
    else:
        moves = parse(text, units[0] if integer_words else None, rotary="A").moves
        counts = [tuple(round(v / u) for v, u in zip(m.end, units)) for m in moves]
    end = counts[-1] if counts else (0, 0, 0)
    sums = dict(zip("XYZ", end))
    # the positions at the cutting depth must pass through every node in turn
    visited = [(x, y) for k, (x, y, z) in enumerate(counts) if z < 0 and (k == 0 or counts[k - 1] != (x, y, z))]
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
        "deviation_bound_mm": _deviation_bound(job.barrel, units),
        "x_pulses_total": cam[-1]["x_pulses"] - cam[0]["x_pulses"],
        "table_pulses_total": cam[-1]["table_pulses"] - cam[0]["table_pulses"],
        **_xa_flanks(cut, job, units, tool_diameter_mm, g),
        "rs274": None,
    }
    skipped = rs274_skip_reason(dialect, integer_words)
    if skipped:
        report["rs274"] = {"skipped": skipped}
    else:
        # LinuxCNC's own reading (of decimal words) of the program: the cut through every node, and home again
        ok, message, ends = rs274_positions(text, tool_diameter_mm)
        at_depth = [(round(e[0] / units[0]), round(e[3] / units[1])) for e in ends if e[2] < 0]
        home = bool(ends) and all(abs(v) < 0.5 * u for v, u in zip((ends[-1][0], ends[-1][3], ends[-1][2]), units))
        report["rs274"] = {"accepted": ok, "message": message, "nodes_reached": at_depth == want, "returns_home": home}
    return report


def _xa_flanks(cut: list[tuple[int, int]], job: BarrelJob, units: Sequence[float], tool_diameter_mm: float,
               g: BarrelGeometry) -> dict:
    """The X-A cut (X and table counts at depth, in the node table's frame) against the main
    groove's exact flanks, the cutter on the cam's radius (Y = 0)."""
    from .barrel_cut import measure, program_frame

    Gn = int(g.main_grooves[0])
    frame = program_frame(g, Gn, [r for r in job.table.rows if r["section"] == "cam"], "table_deg", radial=True)
    path = np.array([(x * units[0], 0.0, y * units[1]) for x, y in cut])
    return measure(g, Gn, frame, path, tool_diameter_mm / 2.0)


def _deviation_bound(cyl, units) -> float:
    """What the cut may deviate [mm]: the chord tolerance plus half a diagonal of the least
    increments (X, and the table's developed at the cam diameter), for the rounding."""
    import math

    from ..nc.barrel_nodes import mm_per_deg

    return cyl.chord_tolerance_mm + 0.5 * math.hypot(units[0], mm_per_deg(cyl.cam_diameter_mm) * units[1])


def _groove_deviation(cut, job, units) -> float:
    """Largest distance [mm, developed at the cam diameter] between the cut's straight blocks and
    the true groove centre path (the node table at 0.01 deg and 1e-6 mm chords)."""
    import dataclasses

    import numpy as np

    from ..fitting.path import Line, sample_path
    from ..nc.barrel_nodes import groove_table, mm_per_deg

    cyl = job.barrel
    per_deg = mm_per_deg(cyl.cam_diameter_mm)
    dense = cyl.settings.model_copy(update={"node_step": "angle", "step_deg": 0.01, "chord_tolerance_mm": 1e-6})
    fine = groove_table(dataclasses.replace(cyl, settings=dense), job.law).rows
    truth = np.array([(r["x_mm"], r["table_deg"] * per_deg) for r in fine])
    pts = [(x * units[0], y * units[1] * per_deg) for x, y in cut]
    path = [Line(a, b) for a, b in zip(pts[:-1], pts[1:]) if a != b]
    return float(distance_to_polyline(sample_path(path, 0.01), truth, closed=False).max()) if path else 0.0
