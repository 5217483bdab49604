"""A dialect-neutral NC program: a list of blocks that a dialect writer turns into text.

The job builder (camtool/nc/plate.py) produces these; dialects (fanuc.py, ...) only format them,
so a new control needs a new small writer and nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Rapid:
    x: float | None = None
    y: float | None = None
    z: float | None = None


@dataclass(frozen=True)
class Feed:
    x: float | None = None
    y: float | None = None
    z: float | None = None
    feed: float | None = None


@dataclass(frozen=True)
class StretchedFeed(Feed):
    """A straight feed along X whose programmed length is `short_by` less than the move: the
    control lengthens it by the radius offset it holds (BK211 G39 with G41, the "micro
    compensation" of 11.1.7 item 4), so the tool lands `offset - short_by` beyond x and every
    later position is shifted by that much. Dialects without it program the whole move."""

    short_by: float = 0.0


@dataclass(frozen=True)
class ArcMove:
    """Circular move in the XY plane to (x, y) about the centre offset (i, j) from the start."""

    x: float
    y: float
    i: float
    j: float
    cw: bool
    radius: float
    sweep_deg: float
    feed: float | None = None


@dataclass(frozen=True)
class CompOn:
    side: str  # "left" (G41) or "right" (G42)
    offset_number: int


@dataclass(frozen=True)
class CompOff:
    pass


@dataclass(frozen=True)
class Spindle:
    rpm: float
    cw: bool = True


@dataclass(frozen=True)
class Coolant:
    on: bool


@dataclass(frozen=True)
class Comment:
    text: str


@dataclass(frozen=True)
class CallSub:
    """Run subprogram `number` (FANUC M98 P..); it returns with M99."""

    number: int


@dataclass
class Program:
    number: int
    title: str
    work_offset: str = "G54"
    blocks: list = field(default_factory=list)
    subprograms: list = field(default_factory=list)  # Programs that CallSub blocks run


def comment_text(text: str, limit: int = 60) -> str:
    """Free text made safe inside an NC comment of any control: printable ASCII only (accents and
    other characters dropped), no parentheses, brackets, '%' or ';' (which would end the comment,
    nest one, or mark the tape), no line breaks; upper case, at most `limit` characters."""
    import unicodedata

    ascii_text = unicodedata.normalize("NFKD", str(text)).encode("ascii", "ignore").decode("ascii")
    kept = "".join(ch if (ch.isprintable() and ch not in "()[]%;") else " " for ch in ascii_text)
    return " ".join(kept.split()).upper()[:limit].strip()


def count_blocks(program: str) -> int:
    """Blocks of an NC program's text: its lines less the tape marks and comment lines."""
    return sum(1 for ln in program.splitlines() if ln and ln != "%" and not ln.startswith("("))


class Dialect:
    """Formats a Program. Subclasses implement `render`."""

    name = "base"

    def render(self, program: Program) -> str:  # pragma: no cover - interface
        raise NotImplementedError


DIALECTS: dict[str, type[Dialect]] = {}


def register(cls):
    DIALECTS[cls.name] = cls
    return cls


def get_dialect(name: str, **options) -> Dialect:
    if name not in DIALECTS:
        raise ValueError(f"unknown dialect {name!r}; use one of: {', '.join(sorted(DIALECTS))}")
    return DIALECTS[name](**options)
