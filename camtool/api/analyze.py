"""The `analyze` job: a test rig's measurements of an indexer (book chapter 9) against the
theory of the spec's law, index angle and stops, with the error analysis of chapter 10."""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import BadInput
from ..jsondoc import jsonable
from .results import AnalyzeResult
from .source import SpecLike, about, noted, open_spec

if TYPE_CHECKING:
    from ..accuracy.analysis import IndexTheory
    from ..spec.model import Spec

#: Grubbs' risks the book names (10.2.1): 0.05 or 0.01.
ALPHAS = (0.05, 0.01)


def analyze(data: str | os.PathLike[str], spec: SpecLike, *, phase_deg: float | None = None, alpha: float = 0.05,
            dwell_margin: float = 0.1, window_deg: float | None = None, tolerance_arcsec: float | None = None,
            base_dir: str | os.PathLike[str] | None = None) -> AnalyzeResult:
    """Read the rig file `data` (input_deg,output_deg; camtool.accuracy.rig) and analyse it
    against the indexer of `spec`: its cam section (stops, index_angle_deg, motion), or else its
    indexer section (stops, input_angle_deg, and motion or the catalogue's law).

    phase_deg: the input angle where an index starts (default: fitted); alpha: 0.05 or 0.01;
    dwell_margin: the share of each dwell left out at either end; window_deg: the
    Savitzky-Golay window of the derivatives; tolerance_arcsec: fail (exit 3) when the indexing
    accuracy exceeds it."""
    from ..accuracy.analysis import analyse
    from ..accuracy.rig import read_rig

    if alpha not in ALPHAS:
        raise BadInput(f"alpha: Grubbs' risk is 0.05 or 0.01 (10.2.1), not {alpha:g}")
    if not (math.isfinite(dwell_margin) and 0.0 <= dwell_margin <= 0.45):
        raise BadInput(f"dwell_margin: a share of the dwell from 0 to 0.45, not {dwell_margin:g}")
    if window_deg is not None and not (math.isfinite(window_deg) and 0.0 < window_deg <= 180.0):
        raise BadInput(f"window_deg: the derivatives' window from above 0 to 180 deg, not {window_deg:g}")
    if phase_deg is not None and not (math.isfinite(phase_deg) and abs(phase_deg) <= 3600.0):
        raise BadInput(f"phase_deg: the input angle where an index starts, within ±3600 deg, not {phase_deg:g}")
    if tolerance_arcsec is not None and not (math.isfinite(tolerance_arcsec) and tolerance_arcsec > 0.0):
        raise BadInput(f"tolerance_arcsec: a positive number of arc-seconds, not {tolerance_arcsec:g}")
    src = open_spec(spec, base_dir)
    with about(src.label):
        theory = index_theory(src.spec, src.base_dir)
    rig = read_rig(Path(data))
    a = analyse(rig, theory, None if phase_deg is None else math.radians(phase_deg), alpha, dwell_margin,
                None if window_deg is None else math.radians(window_deg))
    if tolerance_arcsec is not None:
        acc = a.document["indexing_accuracy_arcsec"]
        a.document["tolerance_arcsec"] = tolerance_arcsec
        if acc > tolerance_arcsec:
            a.failures.append(f"the indexing accuracy ±{acc:.3g}\" exceeds the tolerance ±{tolerance_arcsec:g}\"")
    return noted(AnalyzeResult(failures=tuple(a.failures), warnings=tuple(a.warnings), document=jsonable(a.as_dict()),
                               analysis=a), src.spec.deprecations)


def index_theory(spec: Spec, base_dir: Path | None) -> IndexTheory:
    """The stops, index angle and law of the spec's cam section, else of its indexer section."""
    from ..accuracy.analysis import IndexTheory
    from ..motion.laws import law_of
    from ..spec.model import IndexingCam

    c = spec.cam
    if isinstance(c, IndexingCam):  # the stations of an indexing cam (a plain cam has none)
        return IndexTheory(c.stops, math.radians(c.index_angle_deg), law_of(c.motion))
    ix = spec.indexer
    if ix is None:
        raise BadInput("cam: missing section; `camtool analyze` needs the cam (stops, index_angle_deg, motion) or "
                       "the indexer section (stops, input_angle_deg) the rig measured")
    if ix.oscillates:
        raise BadInput("indexer.kind: an oscillator swings out and back; `camtool analyze` compares the stations "
                       "of an indexer (parallel, barrel or roller_gear)")
    if ix.motion is not None:
        law = law_of(ix.motion)
    else:
        from ..sizing.catalogue import load_catalogue

        law = law_of(load_catalogue(spec.catalogue, base_dir).configuration(ix).motion)
    # an indexer that is not an oscillator has both (spec.model.Indexer._kind_fields)
    assert ix.stops is not None and ix.input_angle_deg is not None
    return IndexTheory(ix.stops, math.radians(ix.input_angle_deg), law)
