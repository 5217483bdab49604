"""Reading NC programs back: our own parser, LinuxCNC's rs274 interpreter, and the deviation of
the tool-centre path from the true profile offset by the cutter radius.

The parser handles what camtool writes (G00/G01/G02/G03 with I/J or R, G17, G40/G41/G42,
decimal or integer words); it is written from the ISO conventions, not from the writer.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..fitting.path import Arc, Line

_WORD = re.compile(r"([A-Z])([-+]?\d*\.?\d*)")


@dataclass
class Move:
    kind: str  # rapid | line | arc
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    center: tuple[float, float] | None = None
    ccw: bool = False
    comp: str = "off"  # off | left | right
    feed: float | None = None


@dataclass
class Backplot:
    moves: list[Move] = field(default_factory=list)
    words: int = 0


def parse(text: str, integer_unit: float | None = None) -> Backplot:
    """Moves of a program (positions in mm)."""
    scale = integer_unit if integer_unit else 1.0
    pos = [0.0, 0.0, 0.0]
    motion, comp, feed = None, "off", None
    out = Backplot()
    for raw in text.splitlines():
        line = re.sub(r"\(.*?\)", "", raw).strip().upper()
        if not line or line in ("%",) or line.startswith("O"):
            continue
        words = _WORD.findall(line.replace(" ", ""))
        out.words += len(words)
        vals: dict[str, float] = {}
        gcodes = []
        for letter, num in words:
            if letter == "G":
                gcodes.append(int(float(num)))
            elif num not in ("", "+", "-"):
                v = float(num)
                vals[letter] = v * scale if (integer_unit and "." not in num and letter in "XYZIJR") else v
        for g in gcodes:
            if g in (0, 1, 2, 3):
                motion = g
            elif g == 40:
                comp = "off"
            elif g == 41:
                comp = "left"
            elif g == 42:
                comp = "right"
        if "F" in vals:
            feed = vals["F"]
        if not any(k in vals for k in "XYZ") or motion is None:
            continue
        end = [vals.get("X", pos[0]), vals.get("Y", pos[1]), vals.get("Z", pos[2])]
        if motion in (0, 1):
            out.moves.append(Move("rapid" if motion == 0 else "line", tuple(pos), tuple(end), comp=comp, feed=feed))
        else:
            if "R" in vals:
                center = _center_from_r(pos, end, vals["R"], motion == 3)
            else:
                center = (pos[0] + vals.get("I", 0.0), pos[1] + vals.get("J", 0.0))
            out.moves.append(Move("arc", tuple(pos), tuple(end), center, motion == 3, comp, feed))
        pos = end
    return out


def parse_bk211(text: str, unit: float = 0.01) -> Backplot:
    """Moves of a BK211 program: incremental signed least-increment words (Table 11-2)."""
    pos = [0.0, 0.0, 0.0]
    out = Backplot()
    comp = "off"
    for raw in text.splitlines():
        line = raw.strip().upper()
        if not line:
            continue
        if line.endswith("CR"):
            line = line[:-2]
        words = re.findall(r"([A-Z])([-+]?\d+)", line)
        out.words += len(words)
        delta = {"X": 0.0, "Y": 0.0, "Z": 0.0}
        for letter, num in words:
            if letter == "G" and num in ("41", "42"):
                comp = "left" if num == "41" else "right"
            elif letter == "G" and num == "40":
                comp = "off"
            elif letter in delta:
                delta[letter] = int(num) * unit
        if any(delta.values()):
            end = [pos[0] + delta["X"], pos[1] + delta["Y"], pos[2] + delta["Z"]]
            out.moves.append(Move("line", tuple(pos), tuple(end), comp=comp))
            pos = end
    return out


def _center_from_r(p, q, r, ccw):
    (x0, y0), (x1, y1) = p[:2], q[:2]
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    dx, dy = x1 - x0, y1 - y0
    d = math.hypot(dx, dy)
    h = math.sqrt(max(r * r - d * d / 4, 0.0))
    # left of the chord for a ccw arc of less than 180 deg; R < 0 means more than 180 deg
    s = (1 if ccw else -1) * (1 if r > 0 else -1)
    return (mx - s * h * dy / d, my + s * h * dx / d)


def elements(moves, z=None):
    """Line/Arc elements of the XY feed moves (at depth z, if given)."""
    out = []
    for m in moves:
        if m.kind == "rapid" or (z is not None and abs(m.end[2] - z) > 1e-9) or m.start[:2] == m.end[:2]:
            continue
        if m.kind == "line":
            out.append(Line(m.start[:2], m.end[:2]))
        else:
            out.append(Arc(m.start[:2], m.end[:2], m.center, m.ccw))
    return out


def _rs274(text: str, tool_diameter_mm: float, tool_number: int = 1) -> tuple[bool, str, str]:
    """LinuxCNC's standalone interpreter on the program: (accepted, message, canonical output).

    The tool table of the standalone interpreter is in inches. rs274 exits 0 even on errors; a
    program is accepted when the interpreter reaches PROGRAM_END."""
    exe = shutil.which("rs274")
    if exe is None:
        raise FileNotFoundError("rs274")
    with tempfile.TemporaryDirectory() as tmp:
        prog = Path(tmp) / "prog.ngc"
        prog.write_text(text)
        tbl = Path(tmp) / "tool.tbl"
        tbl.write_text(f"T{tool_number} P{tool_number} D{tool_diameter_mm / 25.4:.6f}\n")
        res = subprocess.run([exe, "-t", str(tbl), "-g", str(prog)], capture_output=True, text=True, timeout=120)
    out = res.stdout + res.stderr
    ok = "PROGRAM_END()" in out
    message = ""
    if not ok:
        lines = [ln for ln in out.splitlines() if "N....." not in ln and ln.strip() and not ln.startswith("executing")]
        message = lines[0] if lines else "rs274 did not reach the end of the program"
    return ok, message, out


def run_rs274(text: str, tool_diameter_mm: float, tool_number: int = 1) -> tuple[bool, str, list]:
    """Run rs274 on the program: (accepted, message, tool-centre moves from the canonical output)."""
    ok, message, out = _rs274(text, tool_diameter_mm, tool_number)
    return ok, message, _canon_moves(out)


def rs274_positions(text: str, tool_diameter_mm: float) -> tuple[bool, str, list[tuple]]:
    """Run rs274 on the program: (accepted, message, the end of every straight move as
    rs274 reports it, all axes: x, y, z, a, b, c)."""
    ok, message, out = _rs274(text, tool_diameter_mm)
    ends = [tuple(float(v) for v in re.findall(_NUM, ln.split("(", 1)[1]))
            for ln in out.splitlines() if "STRAIGHT_FEED(" in ln or "STRAIGHT_TRAVERSE(" in ln]
    return ok, message, ends


_NUM = r"([-+]?\d+\.?\d*(?:[eE][-+]?\d+)?)"


def _canon_moves(out: str) -> list[Move]:
    moves, pos = [], (0.0, 0.0, 0.0)
    for ln in out.splitlines():
        if "STRAIGHT_FEED(" in ln or "STRAIGHT_TRAVERSE(" in ln:
            nums = [float(v) for v in re.findall(_NUM, ln.split("(", 1)[1])[:3]]
            end = tuple(nums)
            moves.append(Move("line" if "FEED" in ln else "rapid", pos, end))
            pos = end
        elif "ARC_FEED(" in ln:
            v = [float(x) for x in re.findall(_NUM, ln.split("(", 1)[1])]
            end = (v[0], v[1], v[5])
            moves.append(Move("arc", pos, end, (v[2], v[3]), v[4] > 0))
            pos = end
    return moves


def distance_to_polyline(q, points, closed: bool = True) -> np.ndarray:
    """Distance from points q to a densely sampled polyline (closed unless `closed` is false):
    to the two segments at the nearest vertex."""
    from scipy.spatial import cKDTree

    P = np.asarray(points, float)
    q = np.atleast_2d(np.asarray(q, float))
    m = len(P)
    _, idx = cKDTree(P).query(q)
    best = np.full(len(q), np.inf)
    for a_i in (idx - 1, idx):
        if closed:
            a_i, b_i = a_i % m, (a_i + 1) % m
        else:
            a_i = np.clip(a_i, 0, m - 2)
            b_i = a_i + 1
        a, d = P[a_i], P[b_i] - P[a_i]
        L2 = np.einsum("ij,ij->i", d, d)
        s = np.clip(np.einsum("ij,ij->i", q - a, d) / np.where(L2 > 0, L2, 1), 0, 1)
        best = np.minimum(best, np.linalg.norm(q - (a + s[:, None] * d), axis=1))
    return best


def deviation(path_elements, true_points, step: float, closed: bool = True) -> float:
    """Two-sided largest distance between a path and a densely sampled true curve (a closed
    polyline unless `closed` is false)."""
    from ..fitting.path import distance_to_path, sample_path

    P = np.asarray(true_points, float)
    d_path = distance_to_polyline(sample_path(path_elements, step), P, closed)
    closed_pts = np.vstack([P, P[:1]]) if closed else P
    d_true = distance_to_path(closed_pts, path_elements)
    return float(max(d_path.max(), d_true.max()))
