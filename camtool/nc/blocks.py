"""A dialect-neutral NC program: a list of blocks that a dialect writer turns into text.

The job builders (plate.py, barrel.py) produce these; dialects (camtool/dialects/) only format
them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union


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
class RotaryMove:
    """A move of the rotary axes A and B [deg] (a roller-gear cam: the cam's axis and the swivel
    about the turret axis; a barrel cam's exact groove: A with X and Y [mm]): rapid, or in
    `minutes` at an inverse-time feed (G93, F = 1/minutes)."""

    a: float | None = None
    b: float | None = None
    minutes: float | None = None
    x: float | None = None
    y: float | None = None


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


#: Any block of a program.
Block = Union[Rapid, Feed, StretchedFeed, RotaryMove, ArcMove, CompOn, CompOff, Spindle, Coolant, Comment, CallSub]


@dataclass
class Program:
    number: int
    title: str
    work_offset: str = "G54"
    blocks: list[Block] = field(default_factory=list)
    subprograms: list[Program] = field(default_factory=list)  # Programs that CallSub blocks run
