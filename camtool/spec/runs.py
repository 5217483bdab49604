"""Long point lists of a spec read without YAML's composer.

A contour of 10^5 points is 3 x 10^5 YAML nodes, and composing them is most of the time a spec
takes to load. A run of at least RUN_MIN lines `- [x, y]` (plain numbers, one indent) is read
here instead, straight to numbers by the same rules as YAML 1.1's (an integer as int, "012"
left to YAML as octal, a decimal as float): the YAML parser sees the run's first line and blank
lines in place of the others, so every line after it keeps its number, and the run's points go
back into the list they belong to. A run that is not a whole list by itself is left to YAML.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

#: Shortest run read here; shorter lists are YAML's.
RUN_MIN = 1000

_NUMBER = r"[-+]?(?:[0-9]+\.[0-9]*|0|[1-9][0-9]*)"
_PAIR = re.compile(rf"^( *)- \[ *({_NUMBER}) *, *({_NUMBER}) *\] *$", re.M)


@dataclass(frozen=True)
class Run:
    """Points read from lines first_line .. first_line + len(points) - 1 (0-based)."""

    first_line: int
    points: list[list[float | int]]


def _number(text: str) -> float | int:
    return float(text) if "." in text else int(text)


def take_runs(text: str) -> tuple[str, list[Run]]:
    """The text with each long run but its first line blanked, and the runs."""
    runs: list[Run] = []
    pieces: list[str] = []
    done = 0  # text up to here is in pieces
    line = 0  # the line number at `counted`
    counted = 0
    group: list[re.Match] = []

    def close() -> None:
        nonlocal done, line, counted
        if len(group) >= RUN_MIN:
            line += text.count("\n", counted, group[0].start())
            counted = group[0].start()
            runs.append(Run(line, [[_number(m.group(2)), _number(m.group(3))] for m in group]))
            pieces.append(text[done:group[0].end()])
            pieces.append("\n" * (len(group) - 1))
            done = group[-1].end()
        group.clear()

    for m in _PAIR.finditer(text):
        if group and not (m.start() == group[-1].end() + 1 and m.group(1) == group[-1].group(1)):
            close()
        group.append(m)
    close()
    pieces.append(text[done:])
    return "".join(pieces), runs


def put_back(data: Any, node: Any, runs: list[Run]) -> bool:
    """Put each run's points into the list its first line starts, in the data and (for the
    messages' lines) on its node; False where a run is not a whole list by itself."""
    import yaml

    where: dict[int, tuple[Any, tuple]] = {}
    stack: list[tuple[Any, tuple]] = [(node, ())]
    while stack:  # every sequence node whose first item starts a line, with its path
        n, path = stack.pop()
        if isinstance(n, yaml.MappingNode):
            stack += [(v, (*path, k.value)) for k, v in n.value if isinstance(k, yaml.ScalarNode)]
        elif isinstance(n, yaml.SequenceNode):
            if n.value:
                where.setdefault(n.value[0].start_mark.line, (n, path))
            stack += [(v, (*path, i)) for i, v in enumerate(n.value)]
    for run in runs:
        if run.first_line not in where:
            return False
        seq, path = where[run.first_line]
        target = data
        try:
            for step in path:
                target = target[step]
        except (KeyError, IndexError, TypeError):
            return False
        if len(seq.value) != 1 or not isinstance(target, list) or len(target) != 1:
            return False
        target[:] = run.points
        seq.run_first_line = run.first_line
    return True
