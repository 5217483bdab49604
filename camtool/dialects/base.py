"""What every dialect shares: the registry of writers, safe comment text and block counting.
A writer formats the dialect-neutral Program of camtool/nc/blocks.py, so a new control needs a
new small writer and nothing else.
"""

from __future__ import annotations

from typing import Any, TypeVar

from ..nc.blocks import Program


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
    unit: float = 1e-4  # the finest step [mm] its words state

    def render(self, program: Program) -> str:  # pragma: no cover - interface
        raise NotImplementedError


DIALECTS: dict[str, type[Dialect]] = {}
D = TypeVar("D", bound=Dialect)


def register(cls: type[D]) -> type[D]:
    """Class decorator: make the dialect available to `get_dialect` under its name."""
    DIALECTS[cls.name] = cls
    return cls


def render(writer: Dialect, program: Program) -> str:
    """The program in the writer's dialect; a block the control cannot run (the writer's
    ValueError) is bad input of the machining section."""
    from ..errors import BadInput

    try:
        return writer.render(program)
    except ValueError as exc:
        raise BadInput(f"machining.dialect: {exc}") from None


def get_dialect(name: str, **options: Any) -> Dialect:
    """A writer of the named dialect, made with `options` (its unit, arc format...)."""
    if name not in DIALECTS:
        raise ValueError(f"unknown dialect {name!r}; use one of: {', '.join(sorted(DIALECTS))}")
    return DIALECTS[name](**options)
