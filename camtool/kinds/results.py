"""What the jobs return, the part every kind shares: a verdict (`failures`, empty when every
required check passes), `warnings`, the document `to_dict()` (the command's `--json`); for
`profile` the artefacts by name and the report for people, for `gcode` the program and its
summary. Each kind's module derives its own results from these (camtool/kinds/)."""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

from ..artefacts import ARTEFACTS, option
from ..errors import BadInput

if TYPE_CHECKING:
    from ..report import Report


@dataclass(frozen=True, kw_only=True)
class JobResult:
    failures: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    document: dict[str, Any] = field(default_factory=dict, repr=False)

    @property
    def passed(self) -> bool:
        """Every required check passed (the command exits 0)."""
        return not self.failures

    def to_dict(self) -> dict[str, Any]:
        """The command's `--json` document (a copy: the result stays as it was)."""
        return copy.deepcopy(self.document)


@dataclass(frozen=True, kw_only=True)
class ProfileResult(JobResult):
    """`profile`: a cam designed, checked and verified. A kind's result names the artefacts it
    makes (`MAKES`, a subset of ARTEFACTS, each a method or property of that name) and why it
    makes none of the others (`refusal`), and the files `camtool batch` keeps (`BATCH_FILES`)."""

    MAKES: ClassVar[tuple[str, ...]] = ()
    BATCH_FILES: ClassVar[Mapping[str, str]] = {}  # file name in the spec's folder -> artefact

    @classmethod
    def refusal(cls, artefact: str) -> str | None:
        """Why this kind makes no `artefact` (None: it makes it), naming the option."""
        if artefact not in ARTEFACTS:
            return f"{artefact!r} is not an artefact of `profile`; use one of {', '.join(ARTEFACTS)}"
        if artefact in cls.MAKES:
            return None
        return f"{option(artefact)}: {cls.not_made(artefact)}"

    @classmethod
    def not_made(cls, artefact: str) -> str:
        """The reason (without the option) a kind gives for an artefact it does not make."""
        return f"not made for this cam kind, which makes {', '.join(map(option, cls.MAKES)) or 'no file'}"

    @classmethod
    def check_artefacts(cls, artefacts: tuple[str, ...]) -> None:
        """BadInput for the first artefact of `artefacts` this kind does not make."""
        for a in artefacts:
            why = cls.refusal(a)
            if why:
                raise BadInput(why)

    def artefact(self, name: str, fmt: str = "png") -> bytes | str:
        """The artefact `name` (a figure in `fmt`); BadInput when this kind makes none."""
        self.check_artefacts((name,))
        if name == "plot":
            return self.figure(fmt)
        value = getattr(self, name)
        return value() if callable(value) else value

    def problem(self, artefact: str) -> str | None:
        """Why the artefact, though made, is not to be written (None: it may be); a command
        that writes it fails the check with this (exit 3)."""
        return None

    def fault(self, artefact: str) -> str | None:
        """Why an artefact of a sound design could not be made (the builder's limit, not the
        design's): a command that writes it fails with this (exit 1); None when it can be made."""
        return None

    def batch_files(self) -> dict[str, bytes | str]:
        """The artefacts `camtool batch` writes for this result, by their fixed file names."""
        return {file: self.artefact(name) for file, name in self.BATCH_FILES.items()
                if self.problem(name) is None and self.fault(name) is None}

    def figure(self, fmt: str = "png") -> bytes:
        """The cam and its pressure angles as a figure (png, jpg, svg or pdf; needs matplotlib)."""
        raise BadInput(f"--plot: {self.not_made('plot')}")

    def report(self) -> Report:
        """The design's report for people (camtool.report: headline, tables, advice)."""
        from ..report import Report

        return Report(headline=str(self.document.get("name", "cam")))


@dataclass(frozen=True, kw_only=True)
class GcodeResult(JobResult):
    """`gcode`: an NC program read back and measured; a program with failures must not go to a
    machine. Each machining kind's result says its summary for people."""

    program: str
    node_table_csv: str | None = None  # a node table (Table 11-1), where the kind makes one

    def summary(self, headline: str) -> list[str]:
        """Lines for people after `headline` (where the program went)."""
        return [headline]
