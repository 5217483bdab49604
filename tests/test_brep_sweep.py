"""The B-rep solid (`--step`) across the design space of each right-angle family (issue
'products': solids on every feasible design): random designs drawn as bench/brep_survey.py draws
them, with a fixed seed, each one that passes the design's checks made with its B-rep (those the
simulated rollers then fault, rightly, are left out). The invariant: a
B-rep never changes the design's verdict, and is either one valid solid whose volume is the
mesh's within 0.5 % or refused as the builder's fault, naming the design. The rate (docs/
roller-gear.md, "The B-rep") is held too: at most one refusal per family here."""

from __future__ import annotations

import random
import sys

import pytest

from conftest import ROOT
from camtool.api import profile
from camtool.errors import BadInput

pytestmark = [pytest.mark.slow, pytest.mark.skipif(
    not __import__("camtool.drawing.step", fromlist=["available"]).available(),
    reason="the CAD kernel OCP (camtool[cad]) is not installed")]

#: Designs per family and the seed they are drawn with.
DESIGNS, SEED = 2, 20261225


def _designs(family: str) -> list[dict]:
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        import brep_survey
    finally:
        sys.path.remove(str(ROOT / "bench"))
    draw = brep_survey.roller_gear_design if family == "roller_gear" else brep_survey.barrel_design
    rng = random.Random(f"{SEED} {family}")
    out = []
    while len(out) < DESIGNS:
        cam = draw(rng)
        if cam is None:
            continue
        try:
            if profile({"name": "sweep", "cam": cam}, solid=False).passed:
                out.append(cam)
        except BadInput:
            continue
    return out


@pytest.mark.parametrize("family", ["barrel", "roller_gear"])
def test_every_feasible_design_gets_its_b_rep_or_the_builders_refusal(family):
    refused = []
    for cam in _designs(family):
        r = profile({"name": "sweep", "cam": cam}, step=True)
        assert not any("B-rep" in f or "--step" in f for f in r.failures), (cam, r.failures)  # no part in the verdict
        if not r.passed:
            continue  # the simulated rollers fault the design itself (docs/barrel.md): not this test's
        step = r.document["solid"]["step"]
        if r.brep is not None:
            assert r.brep.valid and r.brep.solids == 1 and abs(step["volume_against_mesh"]) <= 0.005, (cam, step)
        else:
            fault = r.fault("step")
            assert fault and f"stops {cam['stops']}" in fault and "not of the design" in fault, (cam, fault)
            refused.append(cam)
    assert len(refused) <= 1, refused
