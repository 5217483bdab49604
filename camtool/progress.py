"""Progress of long work, on stderr: a rich progress bar that appears once a task has run for a
second, only when stderr is a terminal, never with --json and never in CI (the `CI` variable).

Library code reports what it does; whether anything is shown is the CLI's decision
(`enable`). With progress off, `task` costs a function call per step.
"""

from __future__ import annotations

import os
import time
from typing import Any
from collections.abc import Iterator
from contextlib import contextmanager

#: A task shows its bar only after running this long [s].
SHOW_AFTER_S = 1.0

_enabled = False


def wanted(as_json: bool) -> bool:
    """Whether a command should show progress: stderr is a terminal, no --json, not in CI."""
    return os.isatty(2) and not as_json and not os.environ.get("CI")


def enable(on: bool) -> None:
    global _enabled
    _enabled = bool(on)


class _Task:
    def __init__(self, description: str, total: float | None):
        self.description, self.total = description, total
        self.start = time.monotonic()
        self.done = 0.0
        self.bar: Any = None  # a rich Progress, once shown
        self.id: Any = None

    def advance(self, amount: float = 1.0, description: str | None = None) -> None:
        self.done += amount
        if description:
            self.description = description
        if _enabled:
            self.show()

    def show(self) -> None:
        """Start the bar once the task has run SHOW_AFTER_S, and bring it up to date."""
        if self.bar is None and time.monotonic() - self.start >= SHOW_AFTER_S:
            from rich.console import Console
            from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

            count = "{task.completed:g}/{task.total:g}" if self.total else "{task.completed:g}"
            self.bar = Progress(TextColumn("{task.description}"), BarColumn(), TextColumn(count), TimeElapsedColumn(),
                                console=Console(stderr=True), transient=True)
            self.bar.start()
            self.id = self.bar.add_task(self.description, total=self.total)
        if self.bar is not None:
            self.bar.update(self.id, completed=self.done, description=self.description)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.stop()


_active: list[_Task] = []


@contextmanager
def task(description: str, total: float | None = None) -> Iterator[_Task]:
    """A unit of work with `total` steps; call `.advance()` as steps finish."""
    t = _Task(description, total)
    _active.append(t)
    try:
        yield t
    finally:
        _active.remove(t)
        t.close()


def tick() -> None:
    """Work goes on inside the innermost task (an optimiser's iteration): let its bar appear
    and its clock run. Cheap when progress is off."""
    if _enabled and _active:
        _active[-1].show()
