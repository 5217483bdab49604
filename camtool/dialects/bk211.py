"""BK211 programs, reconstructed from the book's listing (Table 11-2).

No public documentation of the BK211 control was found; this writer follows what the listing
shows and nothing more:

- blocks numbered with three digits (N001 ... N999) and ended by CR;
- incremental moves in signed least-increment words (X+4000, X-337), so the words of a program
  add up to its closure exactly;
- F feed codes (F7 for moves in the air, F6 for plunging, F1 for cutting in the listing);
- G17 for moves in the XY plane and G18 around Z moves;
- G39 with G41 on an approach block for the tool-radius "micro compensation" (11.1.7 item 4),
  cancelled by G40; the block's word is the move less the real cutter radius (N003: 2000 - 1100
  = 900 pulses), and the control adds the radius offset it holds;
- a rotary table on Y in its own pulses (1/80 deg on the book's XK5040) when `rotary_unit` is set:
  Y positions are then table angles in degrees;
- M02 to end.

The listing moves only in straight increments, so this writer refuses arcs: use `fit: lines`.
"""

from __future__ import annotations

from ..errors import CheckFailed
from ..nc.blocks import ArcMove, Comment, CompOff, CompOn, Coolant, Feed, Program, Rapid, Spindle, StretchedFeed
from .base import Dialect, register

MAX_BLOCKS = 999


@register
class BK211(Dialect):
    name = "bk211"

    def __init__(self, unit: float = 0.01, feed_codes: dict[str, int] | None = None, arc_format: str | None = None,
                 integer_unit: float | None = None, rotary_unit: float | None = None):
        self.unit = integer_unit or unit
        self.units = (self.unit, rotary_unit or self.unit, self.unit)
        self.codes = {"rapid": 7, "plunge": 6, "cut": 1, **(feed_codes or {})}

    def render(self, program: Program) -> str:
        pos = [0, 0, 0]  # absolute position in counts
        out, plane, feed_code, pending = [], None, None, []  # the first block names its plane (N001 G01 G17)

        def emit(words):
            out.append(" ".join(w for w in words if w))

        def word(letter, delta):
            return f"{letter}{delta:+d}" if delta else ""

        if program.subprograms:
            raise ValueError("the BK211 listing shows no subprograms; use compensation: none")
        for b in program.blocks:
            if isinstance(b, ArcMove):
                raise ValueError("BK211 programs move in straight increments (Table 11-2); use fit: lines")
            if isinstance(b, CompOn):
                pending = ["G39", "G41" if b.side == "left" else "G42"]
                continue
            if isinstance(b, CompOff):
                pending = ["G40"]
                continue
            if isinstance(b, (Spindle, Coolant, Comment)):
                continue  # the listing carries no spindle, coolant or comment words
            assert isinstance(b, (Rapid, Feed)), b  # the listing has no subprogram calls
            stretched = isinstance(b, StretchedFeed)
            if stretched:
                pending = ["G39", "G41"]
            ux, uy, uz = self.units
            target = [
                pos[0] if b.x is None else round(b.x / ux),
                pos[1] if b.y is None else round(b.y / uy),
                pos[2] if b.z is None else round(b.z / uz),
            ]
            d = [t - p for t, p in zip(target, pos)]
            words_d = list(d)
            if isinstance(b, StretchedFeed) and d[0]:  # the word is the move less the real cutter radius
                short = round(b.short_by / ux)
                words_d[0] = d[0] - short if d[0] > 0 else d[0] + short
            if not any(d):
                continue
            code = self.codes["rapid"] if isinstance(b, (Rapid, StretchedFeed)) else (
                self.codes["plunge"] if d[2] and not (d[0] or d[1]) else self.codes["cut"])
            words = ["G01"] if not out else []
            if d[2] and (d[0] or d[1]):
                raise ValueError("BK211 moves Z on its own (G18 blocks)")
            want = "G18" if d[2] else "G17"
            if want != plane:
                words.append(want)
                plane = want
            words += pending
            pending = []
            words += [word("X", words_d[0]), word("Y", words_d[1]), word("Z", words_d[2])]
            if code != feed_code:
                words.append(f"F{code}")
                feed_code = code
            emit(words)
            pos = target
        emit(["M02"])
        if len(out) > MAX_BLOCKS:  # the program is valid input made too long: a failed requirement
            raise CheckFailed(f"BK211 numbers blocks with three digits; this program needs {len(out)} blocks: "
                              "allow a coarser machining.tolerance_mm")
        return "\n".join(f"N{i + 1:03d} {ln} CR" for i, ln in enumerate(out)) + "\n"
