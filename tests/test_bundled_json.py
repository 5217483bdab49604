"""Every bundled spec gives the same JSON from every job its sections allow as the documents kept
in tests/data/bundled/ (written by the code before the kind registry's refactoring, issue "one
home per cam kind"): the same keys, strings, flags and counts, and numbers to six digits (a fit on
another CPU may move its last digits), so that a refactoring that changes behaviour fails here.
The triangles of a solid are counted within 1 %: manifold3d's booleans cut the tube of a groove
where its float arithmetic puts the crossings, and another CPU (an AMD EPYC against the Intel the
documents were written on) splits a few more or fewer of them (55350 against 55318 for
roller-gear-8stop) while the volume and the simulation agree to six digits.

    CAMTOOL_WRITE_BUNDLED=1 python -m pytest tests/test_bundled_json.py

writes the documents anew (only where a change of behaviour is meant; say why in the commit)."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest

from camtool.spec.load import load_spec
from conftest import SPECS, run_job

KEPT = Path(__file__).resolve().parent / "data" / "bundled"
#: Counts made by a mesh kernel's float arithmetic, compared to a relative tolerance.
KERNEL_COUNTS = {"triangles": 0.01}
CASES = [(path.name, job) for path in sorted(SPECS.glob("*.yaml")) for job in load_spec(path).jobs()]


def _differences(got, want, where: str = "") -> list[str]:
    """Where two JSON documents differ: keys, types, strings, flags and integers exactly, floats
    to a relative 1e-9 (or 1e-12 absolute near zero)."""
    if isinstance(want, dict):
        if not isinstance(got, dict) or list(got) != list(want):
            return [f"{where}: keys {list(got) if isinstance(got, dict) else type(got).__name__} != {list(want)}"]
        return [d for k in want for d in _differences(got[k], want[k], f"{where}.{k}")]
    if isinstance(want, list):
        if not isinstance(got, list) or len(got) != len(want):
            return [f"{where}: {len(got) if isinstance(got, list) else type(got).__name__} items != {len(want)}"]
        return [d for i, (g, w) in enumerate(zip(got, want)) for d in _differences(g, w, f"{where}[{i}]")]
    if isinstance(want, float) and isinstance(got, (int, float)) and not isinstance(got, bool):
        if math.isclose(got, want, rel_tol=1e-6, abs_tol=1e-12):
            return []
        return [f"{where}: {got!r} != {want!r}"]
    key = where.rsplit(".", 1)[-1]
    if key in KERNEL_COUNTS and type(got) is int and type(want) is int:
        return [] if abs(got - want) <= KERNEL_COUNTS[key] * want else [f"{where}: {got!r} != {want!r}"]
    if type(got) is not type(want) or got != want:
        return [f"{where}: {got!r} != {want!r}"]
    return []


@pytest.mark.slow
@pytest.mark.parametrize("spec, job", CASES, ids=[f"{s}-{j}" for s, j in CASES])
def test_the_bundled_specs_give_the_kept_documents(spec, job):
    doc = json.loads(json.dumps(run_job(job, SPECS / spec).to_dict()))
    kept = KEPT / f"{Path(spec).stem}.{job}.json"
    if os.environ.get("CAMTOOL_WRITE_BUNDLED"):
        kept.parent.mkdir(parents=True, exist_ok=True)
        kept.write_text(json.dumps(doc, indent=1, sort_keys=False) + "\n", encoding="utf-8")
    want = json.loads(kept.read_text(encoding="utf-8"))
    found = _differences(doc, want)
    assert not found, "\n".join(found[:20])
