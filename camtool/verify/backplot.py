"""Reading NC programs back: our own parser, LinuxCNC's rs274 interpreter, and the deviation of
the tool-centre path from the true profile offset by the cutter radius.

The parser handles what camtool writes (G00/G01/G02/G03 with I/J or R, G17, G40/G41/G42 with D,
M98/M99 subprograms, decimal or integer words); it is written from the ISO conventions, not from
the writer.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Union
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from ..fitting.path import Arc, Element, Line

#: The cutters of a program: the diameter [mm] of tool 1, or {offset register: diameter [mm]}.
Tools = Union[float, Mapping[int, float]]

_WORD = re.compile(r"([A-Z])([-+]?\d*\.?\d*)")


@dataclass
class Move:
    kind: str  # rapid | line | arc
    start: tuple[float, ...]  # (x, y, z)
    end: tuple[float, ...]
    center: tuple[float, ...] | None = None
    ccw: bool = False
    comp: str = "off"  # off | left | right
    feed: float | None = None
    register: int | None = None  # the offset register (D) in force


@dataclass
class Backplot:
    moves: list[Move] = field(default_factory=list)
    words: int = 0


#: Deepest nesting of subprogram calls the parser follows (FANUC allows four levels).
MAX_CALL_DEPTH = 4


def _programs(text: str) -> tuple[list[str], dict[int, list[str]]]:
    """The main program's lines and each subprogram's (by its O number), comments removed."""
    main: list[str] = []
    subs: dict[int, list[str]] = {}
    current: list[str] | None = None
    for raw in text.splitlines():
        line = re.sub(r"\(.*?\)", "", raw).strip().upper()
        if not line or line == "%":
            continue
        m = re.fullmatch(r"O(\d+)", line.replace(" ", ""))
        if m:
            current = None if not main and not subs else subs.setdefault(int(m.group(1)), [])
            continue
        (main if current is None else current).append(line)
    return main, subs


def parse(text: str, integer_unit: float | None = None, rotary: str | None = None) -> Backplot:
    """Moves of an ISO (FANUC) program (positions in mm), absolute (G90) or incremental (G91),
    following M98 P.. (L..) into its subprograms and back at M99. Each move carries the
    compensation side and the offset register (D) in force. `rotary` = "A" reads a rotary table's
    A words (degrees) as the second coordinate, in place of Y."""
    scale = integer_unit if integer_unit else 1.0
    main, subs = _programs(text)
    second = rotary or "Y"
    st = {"pos": [0.0, 0.0, 0.0], "motion": None, "comp": "off", "feed": None, "register": None,
          "incremental": False}
    out = Backplot()

    def run(lines, depth):
        for line in lines:
            words = _WORD.findall(line.replace(" ", ""))
            out.words += len(words)
            vals: dict[str, float] = {}
            gcodes, mcodes = [], []
            for letter, num in words:
                if letter == "G":
                    gcodes.append(int(float(num)))
                elif letter == "M":
                    mcodes.append(int(float(num)))
                elif num not in ("", "+", "-"):
                    v = float(num)
                    scaled = integer_unit and "." not in num and letter in ("X", "Y", "Z", "I", "J", "R", second)
                    vals[letter] = v * scale if scaled else v
            for g in gcodes:
                if g in (0, 1, 2, 3):
                    st["motion"] = g
                elif g in (90, 91):
                    st["incremental"] = g == 91
                elif g == 40:
                    st["comp"] = "off"
                elif g in (41, 42):
                    st["comp"] = "left" if g == 41 else "right"
            if "D" in vals:
                st["register"] = int(vals["D"])
            if "F" in vals:
                st["feed"] = vals["F"]
            if 98 in mcodes:
                number = int(vals.get("P", -1))
                if number not in subs:
                    raise ValueError(f"M98 calls O{number}, which the program does not hold")
                if depth >= MAX_CALL_DEPTH:
                    raise ValueError(f"subprogram calls nest deeper than {MAX_CALL_DEPTH}")
                for _ in range(max(1, int(vals.get("L", 1)))):
                    if not run(subs[number], depth + 1):
                        return False
                continue
            if 99 in mcodes:
                return True
            if mcodes and set(mcodes) & {2, 30}:
                return False
            axes = ("X", second, "Z")
            if not any(k in vals for k in axes) or st["motion"] is None:
                continue
            pos = st["pos"]
            if st["incremental"]:
                end = [p + vals.get(k, 0.0) for p, k in zip(pos, axes)]
            else:
                end = [vals.get(k, p) for p, k in zip(pos, axes)]
            motion, comp, feed = st["motion"], st["comp"], st["feed"]
            if motion in (0, 1):
                out.moves.append(Move("rapid" if motion == 0 else "line", tuple(pos), tuple(end), comp=comp,
                                      feed=feed, register=st["register"]))
            else:
                if "R" in vals:
                    center = _center_from_r(pos, end, vals["R"], motion == 3)
                else:
                    center = (pos[0] + vals.get("I", 0.0), pos[1] + vals.get("J", 0.0))
                out.moves.append(Move("arc", tuple(pos), tuple(end), center, motion == 3, comp, feed, st["register"]))
            st["pos"] = end
        return True

    run(main, 0)
    return out


def axis_positions(text: str) -> list[tuple[str, dict[str, float]]]:
    """The motion blocks of an absolute (G90) ISO program with any axes (X Y Z A B C): each as
    its motion (G00 or G01, modal) and every axis's position after it (modal; 0 until first
    programmed). Comments, subprograms and arcs are not read (a 4-axis generating program has
    none of the last two)."""
    main, _ = _programs(text)
    pos = dict.fromkeys("XYZABC", 0.0)
    motion = None
    out = []
    for line in main:
        words = {k: v for k, v in _WORD.findall(line.replace(" ", "")) if v not in ("", "+", "-", ".")}
        for g in re.findall(r"G(\d+)", line):
            if int(g) in (0, 1):
                motion = f"G0{int(g)}"
        moved = {k: float(v) for k, v in words.items() if k in pos}
        if moved and motion:
            pos.update(moved)
            out.append((motion, dict(pos)))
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


def elements(moves: Iterable[Move], z: float | None = None) -> list[Element]:
    """Line/Arc elements of the XY feed moves (at depth z, if given)."""
    out: list[Element] = []
    for m in moves:
        if m.kind == "rapid" or (z is not None and abs(m.end[2] - z) > 1e-9) or m.start[:2] == m.end[:2]:
            continue
        if m.kind == "line":
            out.append(Line(m.start[:2], m.end[:2]))
        else:
            assert m.center is not None  # every arc move has its centre
            out.append(Arc(m.start[:2], m.end[:2], m.center, m.ccw))
    return out


def _rs274(text: str, tools: Tools) -> tuple[bool, str, str]:
    """LinuxCNC's standalone interpreter on the program: (accepted, message, canonical output).
    `tools` is the diameter [mm] of tool 1, or {tool number: diameter [mm]}: the offset
    registers D1, D2 ... of the program, whose radius the control offsets by.

    The tool table of the standalone interpreter is in inches. rs274 exits 0 even on errors; a
    program is accepted when the interpreter reaches PROGRAM_END. LinuxCNC keeps the tool table it
    reads in a file mapped into memory at $HOME/.tool.mmap, one for every interpreter of the same
    HOME: two runs at once (a batch's workers, a test suite's) read each other's tools and reject
    sound programs ("Requested tool 2 not found in the tool table"), so each run has a HOME of
    its own."""
    exe = shutil.which("rs274")
    if exe is None:
        raise FileNotFoundError("rs274")
    table = dict(tools) if isinstance(tools, Mapping) else {1: float(tools)}
    with tempfile.TemporaryDirectory() as tmp:
        prog = Path(tmp) / "prog.ngc"
        prog.write_text(text)
        tbl = Path(tmp) / "tool.tbl"
        tbl.write_text("".join(f"T{n} P{n} D{d / 25.4:.6f}\n" for n, d in sorted(table.items())))
        res = subprocess.run([exe, "-t", str(tbl), "-g", str(prog)], capture_output=True, text=True, timeout=120,
                             env={**os.environ, "HOME": tmp})
    out = res.stdout + res.stderr
    ok = "PROGRAM_END()" in out
    message = ""
    if not ok:
        lines = [ln for ln in out.splitlines() if "N....." not in ln and ln.strip() and not ln.startswith("executing")]
        message = lines[0] if lines else "rs274 did not reach the end of the program"
    return ok, message, out


def run_rs274(text: str, tools: Tools) -> tuple[bool, str, list[Move]]:
    """Run rs274 on the program (`tools` as for `_rs274`): (accepted, message, tool-centre moves
    from the canonical output)."""
    ok, message, out = _rs274(text, tools)
    return ok, message, _canon_moves(out)


def rs274_skip_reason(dialect: str, integer_words: bool) -> str | None:
    """Why LinuxCNC's rs274 cannot read a program, or None when it can."""
    if dialect == "bk211":
        return "rs274 reads ISO words; BK211 programs are not ISO"
    if integer_words:
        return "rs274 reads decimal words; to it X149997 would be 149997 mm"
    if not shutil.which("rs274"):
        return "rs274 is not installed (Debian package linuxcnc-uspace)"
    return None


def rs274_positions(text: str, tool_diameter_mm: float) -> tuple[bool, str, list[tuple]]:
    """Run rs274 on the program: (accepted, message, the end of every straight move as
    rs274 reports it, all axes: x, y, z, a, b, c)."""
    ok, message, out = _rs274(text, tool_diameter_mm)
    ends = [tuple(float(v) for v in re.findall(_NUM, ln.split("(", 1)[1]))
            for ln in out.splitlines() if "STRAIGHT_FEED(" in ln or "STRAIGHT_TRAVERSE(" in ln]
    return ok, message, ends


_NUM = r"([-+]?\d+\.?\d*(?:[eE][-+]?\d+)?)"


def _canon_moves(out: str) -> list[Move]:
    moves: list[Move] = []
    pos: tuple[float, ...] = (0.0, 0.0, 0.0)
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


def deviation(path_elements: Sequence[Element], true_points: ArrayLike, step: float, closed: bool = True) -> float:
    """Two-sided largest distance between a path and a densely sampled true curve (a closed
    polyline unless `closed` is false): from the path sampled every `step` (found in two passes,
    `fitting.path.largest_distance_to_polyline`), and from every point of the curve."""
    from ..fitting.path import distance_to_path, largest_distance_to_polyline

    P = np.asarray(true_points, float)
    d_path = largest_distance_to_polyline(path_elements, P, step, closed)
    closed_pts = np.vstack([P, P[:1]]) if closed else P
    d_true = distance_to_path(closed_pts, path_elements)
    return float(max(d_path, d_true.max()))
