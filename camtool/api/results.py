"""What the library's jobs return: a verdict (`failures`, empty when every required check
passes), `warnings`, the document `to_dict()` (the command's `--json`), the numbers as the core
computed them, and the artefacts (program text, drawing, tables) as attributes that nothing
writes to a file. The results of `profile` and `gcode` are each kind's (camtool/kinds/), on the
bases of kinds/results.py; this module holds those of the jobs that know no kind."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..kinds.results import GcodeResult, JobResult, ProfileResult

if TYPE_CHECKING:
    from ..accuracy.analysis import AccuracyAnalysis
    from ..life.analysis import LifeAnalysis
    from ..servo.analysis import ServoAnalysis
    from ..sizing.results import Sizing

__all__ = ["AnalyzeResult", "GcodeResult", "JobResult", "LifeResult", "ProfileResult", "ServoResult",
           "SizeResult"]


@dataclass(frozen=True, kw_only=True)
class SizeResult(JobResult):
    """`size`: torques, power and catalogue size (chapter 5)."""

    sizing: Sizing


@dataclass(frozen=True, kw_only=True)
class LifeResult(JobResult):
    """`life`: component, system and indexer life (chapter 4)."""

    analysis: LifeAnalysis


@dataclass(frozen=True, kw_only=True)
class ServoResult(JobResult):
    """`servo`: the feed drive's models, errors and matching checks (chapter 6)."""

    analysis: ServoAnalysis

    def figure(self, fmt: str = "png") -> bytes:
        """Step response, following error of a ramp and the Bode plot of the full model (png, jpg,
        svg or pdf; needs matplotlib)."""
        from ..plots.servo import plot_servo

        return plot_servo(self.analysis, fmt)


@dataclass(frozen=True, kw_only=True)
class AnalyzeResult(JobResult):
    """`analyze`: a test rig's measurements against the theory, and their error analysis
    (chapters 9-10)."""

    analysis: AccuracyAnalysis

    def figure(self, fmt: str = "png") -> bytes:
        """Measured against theoretical output, the error curve and the histogram of the dwell
        errors with the fitted normal (png, jpg, svg or pdf; needs matplotlib)."""
        from ..plots.accuracy import plot_accuracy

        return plot_accuracy(self.analysis, fmt)
