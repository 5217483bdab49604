"""The measurements of an indexer test rig (book chapter 9): the output angle against the input
angle over several revolutions, as a CSV file.

Format (docs/analyze.md):
- UTF-8 text; blank lines and lines starting with `#` are skipped.
- The first other line is the header `input_deg,output_deg`.
- Every further line holds two angles separated by a comma. An angle is decimal degrees
  (`90.0034`, `-1.5e-3`) or degrees, minutes and seconds as the rig displays them:
  `90°00'12.3"` (also with ′ and ″, or `d`, `m`, `s`: `90d00m12.3s`) or `90:00:12.3`; the
  minutes and seconds below 60, a sign only in front. A field may be quoted as CSV quotes it.
- Both angles may run on over the revolutions or start again at 0 each turn: each column is
  unwrapped (a step of more than 180° backwards is a new turn). The input must then increase.

Anything else is refused with its line number.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import BadInput

#: The header the file must start with.
HEADER = ("input_deg", "output_deg")
#: The largest file read, and the most rows.
MAX_BYTES = 200_000_000
MAX_ROWS = 2_000_000
#: The fewest rows a file must hold.
MIN_ROWS = 20

_NUMBER = r"\d+(?:\.\d*)?|\.\d+"
_DECIMAL = re.compile(rf"^[+-]?(?:{_NUMBER})(?:[eE][+-]?\d+)?$")
_DMS = re.compile(rf"^([+-]?)(\d+)\s*(?:°|d|:)\s*(?:(\d+(?:\.\d*)?)\s*(?:'|′|m|:)\s*)?(?:({_NUMBER})\s*(?:\"|″|s)?)?$")


@dataclass(frozen=True)
class RigData:
    input_rad: np.ndarray  # unwrapped, increasing
    output_rad: np.ndarray  # unwrapped
    lines: np.ndarray  # the 1-based line of the file each row came from
    source: str


def parse_angle(text: str) -> float:
    """An angle in degrees from decimal degrees or degrees-minutes-seconds; ValueError otherwise."""
    t = text.strip()
    if len(t) >= 2 and t[0] == t[-1] == '"':
        t = t[1:-1].replace('""', '"').strip()
    if _DECIMAL.match(t):
        value = float(t)
    else:
        m = _DMS.match(t)
        if not m or (m.group(3) is None and m.group(4) is not None and t[-1] not in '"″s'):
            raise ValueError(f"{text.strip()[:40]!r} is not an angle")
        minutes = float(m.group(3) or 0.0)
        seconds = float(m.group(4) or 0.0)
        if minutes >= 60 or seconds >= 60:
            raise ValueError(f"{text.strip()[:40]!r}: minutes and seconds must be below 60")
        value = float(m.group(2)) + minutes / 60.0 + seconds / 3600.0
        if m.group(1) == "-":
            value = -value
    if not math.isfinite(value) or abs(value) > 1e7:
        raise ValueError(f"{text.strip()[:40]!r} is not a finite angle below 10^7 degrees")
    return value


def read_rig(path: str | Path) -> RigData:
    """The rig file at `path`, checked; BadInput naming the line and the fix otherwise."""
    p = Path(path)
    try:
        if not p.is_file():
            raise BadInput(f"{path}: no such file" if not p.exists() else f"{path}: not a regular file")
        if p.stat().st_size > MAX_BYTES:
            raise BadInput(f"{path}: larger than {MAX_BYTES} bytes")
        raw = p.read_bytes()
    except OSError as exc:
        raise BadInput(f"{path}: cannot read it ({exc.strerror or exc.__class__.__name__})") from None
    if b"\0" in raw:
        raise BadInput(f"{path}: a binary file, not a CSV of input_deg,output_deg")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise BadInput(f"{path}: not UTF-8 text (byte {exc.start})") from None
    return parse_rig(text, str(path))


def parse_rig(text: str, source: str = "data") -> RigData:
    """The rig measurements in `text` (the file format of this module)."""
    header_seen = False
    rows: list[tuple[float, float]] = []
    lines: list[int] = []
    for number, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        fields = s.split(",")
        if not header_seen:
            if tuple(f.strip().strip('"').lower() for f in fields) != HEADER:
                raise BadInput(f"{source}: line {number}: the header must be {','.join(HEADER)}, not {s[:60]!r}")
            header_seen = True
            continue
        if len(fields) != 2:
            raise BadInput(f"{source}: line {number}: {len(fields)} fields; write two angles, input_deg,output_deg")
        row = []
        for column, field in zip(HEADER, fields):
            try:
                row.append(parse_angle(field))
            except ValueError as exc:
                raise BadInput(f"{source}: line {number}: {column}: {exc}; write decimal degrees (90.0034) or "
                               "degrees, minutes and seconds (90°00'12.3\" or 90:00:12.3)") from None
        rows.append((row[0], row[1]))
        lines.append(number)
        if len(rows) > MAX_ROWS:
            raise BadInput(f"{source}: more than {MAX_ROWS} rows")
    if not header_seen:
        raise BadInput(f"{source}: empty; the first line must be the header {','.join(HEADER)}")
    if len(rows) < MIN_ROWS:
        raise BadInput(f"{source}: {len(rows)} rows; the analysis needs at least {MIN_ROWS}")
    a = np.radians(np.array(rows))
    inp = np.unwrap(a[:, 0])
    out = np.unwrap(a[:, 1])
    step = np.diff(inp)
    if np.any(step <= 0.0):
        k = int(np.nonzero(step <= 0.0)[0][0]) + 1
        raise BadInput(f"{source}: line {lines[k]}: input_deg does not increase from line {lines[k - 1]}; the rig "
                       "turns the input one way (sort the rows, or remove the repeated one)")
    return RigData(inp, out, np.array(lines), source)

