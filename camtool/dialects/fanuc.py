"""FANUC-style ISO programs (book 11.2, Table 11-3): %, O number, G90 G17, G54, G00/G01/G02/G03,
G41/G42 with a D offset, feed, spindle and coolant, M30, %.

Words are decimal-point by default (X12.5); `integer_unit` writes integer least-increment
words instead (X12500 for 0.001 mm), as on the book's FANUC 3MA and BESK-5M listings. Arcs
use I/J by default; with `arc_format="r"`, R, negative beyond 180 deg, and I/J for arcs within
1 deg of a half circle, where R is ill-conditioned.

With `incremental=True` the program runs in G91: every word is the difference of two absolute
positions rounded to the words' step (0.0001 for decimal words, or `integer_unit`), so the words
of a program add up to its closure exactly. `rotary="A"` writes the second axis as a rotary axis A in degrees
(a cylindrical cam on an NC rotary table, book 11.1). A stretched approach (BK211's G39 micro
compensation, a Feed) is programmed at its whole length: on FANUC the shift of the two flank passes is
the work offset's.
"""

from __future__ import annotations

import math

from ..nc.blocks import ArcMove, CallSub, Comment, CompOff, CompOn, Coolant, Feed, Program, Rapid, RotaryMove, Spindle
from .base import Dialect, comment_text, register

HALF_CIRCLE_GUARD_DEG = 1.0
#: Digits of least increments a FANUC dimension word holds (X, Y, Z, A, I, J, R): 8, so
#: 99999.999 mm at 0.001 mm and 9999.9999 mm at 0.0001 mm.
MAX_WORD_DIGITS = 8


@register
class Fanuc(Dialect):
    name = "fanuc"

    def __init__(self, arc_format: str = "ij", integer_unit: float | None = None, decimals: int = 4,
                 incremental: bool = False, rotary: str | None = None):
        if arc_format not in ("ij", "r"):
            raise ValueError("arc_format must be 'ij' or 'r'")
        self.arc_format = arc_format
        self.integer_unit = integer_unit
        self.decimals = decimals
        self.incremental = incremental
        self.second = rotary or "Y"
        self.unit = integer_unit or 10.0**-decimals  # the finest step the words can state

    def num(self, value: float) -> str:
        """A dimension word's number: integer least increments, or a decimal with `decimals`
        places and its point kept ("12."); at most MAX_WORD_DIGITS digits of increments, else
        ValueError."""
        if self.integer_unit:
            text = str(int(round(value / self.integer_unit)))
        else:
            text = f"{value:.{self.decimals}f}".rstrip("0")
            text = "0." if text in ("-0.", "0.", "-0") else text
        if round(abs(value) / self.unit) >= 10**MAX_WORD_DIGITS:  # the control counts in increments
            raise ValueError(f"the coordinate {value:.4f} mm needs more than {MAX_WORD_DIGITS} digits at "
                             f"{self.unit:g} mm per increment; FANUC words hold {MAX_WORD_DIGITS}")
        return text

    @staticmethod
    def feed_word(feed: float) -> str:
        """F in mm/min: a whole number, or one decimal below 100 (never an exponent)."""
        return f"F{feed:.0f}" if feed >= 100 or float(feed).is_integer() else f"F{feed:.1f}".rstrip("0").rstrip(".")

    @staticmethod
    def inverse_time_word(minutes: float) -> str:
        """F of an inverse-time block (G93): 1 / minutes, to six significant digits (never an
        exponent)."""
        value = 1.0 / minutes
        decimals = max(0, 5 - math.floor(math.log10(value)))
        return f"F{value:.{decimals}f}".rstrip("0").rstrip(".")

    @staticmethod
    def speed_word(rpm: float) -> str:
        """S in r/min, a whole number."""
        return f"S{round(rpm):d}"

    def word(self, letter: str, value: float | None) -> str:
        return "" if value is None else f"{letter}{self.num(value)}"

    def render(self, program: Program) -> str:
        mode = "G91" if self.incremental else "G90"
        if program.subprograms and self.incremental:
            raise ValueError("incremental FANUC programs here have no subprograms")
        lines = ["%", f"O{program.number:04d}", f"({comment_text(program.title)})",
                 f"G21 {mode} G17 G40 G49 G80", program.work_offset]
        self._blocks(program.blocks, lines)
        lines += ["M05", "M30"]
        for sub in program.subprograms:
            lines += [f"O{sub.number:04d}", f"({comment_text(sub.title)})"]
            self._blocks(sub.blocks, lines)
            lines.append("M99")
        lines.append("%")
        return "\n".join(self._join_comp(lines)) + "\n"

    def _blocks(self, blocks, lines) -> None:
        """Append the text of `blocks` to `lines`."""
        pos = [0, 0, 0]  # counts, for incremental words
        Y = self.second

        def axes(b):
            xyz = [b.x, b.y, b.z]
            if not self.incremental:
                return [self.word(a, v) for a, v in zip(("X", Y, "Z"), xyz)]
            out = []
            for k, (a, v) in enumerate(zip(("X", Y, "Z"), xyz)):
                if v is None:
                    continue
                t = round(v / self.unit)
                if t != pos[k]:
                    out.append(self.word(a, (t - pos[k]) * self.unit))
                pos[k] = t
            return out

        inverse_time = False
        for b in blocks:
            if inverse_time and not (isinstance(b, RotaryMove) and b.minutes):
                lines.append("G94")  # feeds per minute again
                inverse_time = False
            if isinstance(b, RotaryMove):
                if self.incremental:
                    raise ValueError("incremental FANUC programs here have no A-B moves")
                words = [self.word("X", b.x), self.word("Y", b.y), self.word("A", b.a), self.word("B", b.b)]
                if b.minutes:
                    mode = "" if inverse_time else "G93 "
                    inverse_time = True
                    lines.append(f"{mode}G01 {' '.join(w for w in words if w)} {self.inverse_time_word(b.minutes)}")
                else:
                    lines.append(" ".join(w for w in ("G00", *words) if w))
            elif isinstance(b, (Rapid, Feed)):
                words = [w for w in axes(b) if w]
                if words or not self.incremental:
                    feed = self.feed_word(b.feed) if not isinstance(b, Rapid) and b.feed else ""
                    lines.append(" ".join(w for w in ("G00" if isinstance(b, Rapid) else "G01", *words, feed) if w))
            elif isinstance(b, ArcMove):
                if self.incremental:
                    raise ValueError("incremental FANUC programs here move in straight lines only")
                g = "G02" if b.cw else "G03"
                if self.arc_format == "r" and abs(b.sweep_deg - 180.0) > HALF_CIRCLE_GUARD_DEG:
                    r = b.radius if b.sweep_deg < 180.0 else -b.radius
                    words = [g, self.word("X", b.x), self.word("Y", b.y), self.word("R", r)]
                else:
                    words = [g, self.word("X", b.x), self.word("Y", b.y), self.word("I", b.i), self.word("J", b.j)]
                if b.feed:
                    words.append(self.feed_word(b.feed))
                lines.append(" ".join(words))
            elif isinstance(b, CompOn):
                lines.append(f"{'G41' if b.side == 'left' else 'G42'} D{b.offset_number}")
            elif isinstance(b, CompOff):
                lines.append("G40")
            elif isinstance(b, Spindle):
                lines.append(f"{self.speed_word(b.rpm)} {'M03' if b.cw else 'M04'}")
            elif isinstance(b, Coolant):
                lines.append("M08" if b.on else "M09")
            elif isinstance(b, Comment):
                lines.append(f"({comment_text(b.text)})")
            elif isinstance(b, CallSub):
                lines.append(f"M98 P{b.number:04d}")
        if inverse_time:
            lines.append("G94")

    @staticmethod
    def _join_comp(lines):
        """Put G41/G42 D.. and G40 on the move that follows them, as FANUC and LinuxCNC expect."""
        out, pending = [], None
        for ln in lines:
            if ln.startswith(("G41", "G42", "G40")) and len(ln.split()) <= 2:
                pending = ln
                continue
            if pending and ln.startswith(("G00", "G01")):
                out.append(f"{pending} {ln}")
                pending = None
            else:
                out.append(ln)
        return out
