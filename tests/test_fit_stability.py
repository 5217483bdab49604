"""The same program on every machine (the arc spline's decisions turn on no last bit): a contour
and the same contour nudged by 1e-12 mm give programs whose counts differ by at most one move,
every one within the tolerance of the exact curve, and accepted by LinuxCNC's rs274."""

import json
import math
import shutil

import numpy as np
import pytest

from camtool.fitting.arcspline import fit_arc_spline
from camtool.fitting.biarc import tangents_of
from camtool.fitting.path import (distance_to_polyline, end_tangent, largest_distance_to_polyline, sample_path,
                                  start_tangent)
from camtool.verify.backplot import elements, parse, run_rs274
from conftest import run_job

CUTTER_RADIUS = 5.0


def harmonic_cam(seed: int, n: int):
    """A closed convex cam r = 45 + five harmonics of random amplitude (1/k^2 mm scale) and phase,
    sampled at n angles (the last not repeating the first), with its exact tool-centre curve for
    a 5 mm cutter outside it, 200000 points: (contour, tool centre)."""
    rng = np.random.default_rng(seed)
    amp = rng.uniform(-3.0, 3.0, 5) / np.arange(1, 6) ** 2
    phase = rng.uniform(0.0, 2.0 * math.pi, 5)

    def curve(t):
        k = np.arange(1, 6)[:, None]
        r = 45.0 + np.sum(amp[:, None] * np.cos(k * t + phase[:, None]), axis=0)
        dr = np.sum(-k * amp[:, None] * np.sin(k * t + phase[:, None]), axis=0)
        P = np.stack([r * np.cos(t), r * np.sin(t)], -1)
        T = np.stack([dr * np.cos(t) - r * np.sin(t), dr * np.sin(t) + r * np.cos(t)], -1)
        T /= np.linalg.norm(T, axis=1)[:, None]
        return P, P + CUTTER_RADIUS * np.stack([T[:, 1], -T[:, 0]], -1)

    contour, _ = curve(np.linspace(0.0, 2.0 * math.pi, n, endpoint=False))
    _, centre = curve(np.linspace(0.0, 2.0 * math.pi, 200000, endpoint=False))
    return contour, centre


def nudged(P: np.ndarray, seed: int, size: float = 1e-12) -> np.ndarray:
    """P with every coordinate moved by a random amount within +-size (seed < 0: P itself)."""
    return P if seed < 0 else P + np.random.default_rng(seed).uniform(-size, size, P.shape)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [11, 12, 13])
def test_nudged_contours_fit_to_the_same_count(seed):
    """Property: three random cams (none of the curves the fit's thresholds were calibrated on),
    each as given and nudged by +-1e-12 mm with three seeds, at 0.002 and 0.01 mm: every fit G1,
    closed and within the tolerance of its polyline, and the counts of one cam at one tolerance
    differ by at most one."""
    contour, _ = harmonic_cam(seed, 4000)
    for tol in (0.002, 0.01):
        counts = []
        for k in (-1, 0, 1, 2):
            Q = nudged(contour, 100 * seed + k)
            Q = np.vstack([Q, Q[:1]])
            els = fit_arc_spline(Q, tangents_of(Q), tol, closed=True)
            assert largest_distance_to_polyline(els, Q[:-1], tol / 4, True) <= tol
            for a, b in zip(els, els[1:] + els[:1]):
                assert math.dist(a.end, b.start) < 1e-9 and float(end_tangent(a) @ start_tangent(b)) > 1 - 1e-9
            counts.append(len(els))
        assert max(counts) - min(counts) <= 1, (tol, counts)


def _spec(points: np.ndarray, tol: float, comp: str) -> str:
    return ("name: unseen cam\nmachining:\n"
            f"  tolerance_mm: {tol}\n  cutter_diameter_mm: {2 * CUTTER_RADIUS}\n  compensation: {comp}\n"
            "  cut: outside\n  depth_mm: 4\n"
            f"  contour:\n    points: {json.dumps(points.tolist())}\n")


def _cutter_path(program: str, comp: str, registers: dict, exact: np.ndarray, tol: float):
    """The moves of the tool centre along the contour at the cutting depth as rs274 runs the
    program (compensation applied by the interpreter): those that start and end on the exact
    curve (the lead-in and lead-out leave it on purpose) and all of them, each sampled every
    0.01 mm; and the count of the program's moves."""
    tools = {int(k[1:]): 2.0 * v for k, v in registers.items()} if comp != "none" else {1: 2 * CUTTER_RADIUS}
    ok, msg, moves = run_rs274(program, tools)
    assert ok, msg
    z = min(m.end[2] for m in moves)
    cut = elements([m for m in moves if m.kind != "rapid" and abs(m.start[2] - z) < 1e-9 and abs(m.end[2] - z) < 1e-9])
    ends = distance_to_polyline(np.array([p for e in cut for p in (e.start, e.end)]), exact, closed=True)
    on = [e for e, a, b in zip(cut, ends[::2], ends[1::2]) if max(a, b) <= 2 * tol]
    assert len(on) >= len(cut) - 4  # all but the lead-in and lead-out, a line and an arc each
    return sample_path(on, 0.01), sample_path(cut, 0.01), len(parse(program).moves)


@pytest.mark.slow
@pytest.mark.parametrize("comp, nudges", [("none", 2), ("g41", 6)])
def test_programs_of_a_nudged_unseen_contour_differ_by_at_most_one_move(comp, nudges):
    """The issue's acceptance: a cam none of the thresholds were tuned on, given as 2880 points,
    fitted at three tolerances exactly and with 1e-12 mm nudges (six for the program whose
    compensation rs274 applies, two for the tool-centre path): rs274 accepts every program,
    the tool centre it runs lies within the tolerance of the exact offset curve (computed from
    the cam's equation, not from the path the fit was made to) and follows all of it, and the
    programs' move counts at one tolerance differ by at most one."""
    if shutil.which("rs274") is None:
        pytest.skip("rs274 (linuxcnc-uspace) not installed")
    contour, exact = harmonic_cam(21, 2880)
    sag = (2.0 * math.pi * 50.0 / 2880) ** 2 / (8.0 * 30.0)  # a bound of the contour polyline's chord sag
    for tol in (0.002, 0.005, 0.02):
        moves = []
        for k in range(-1, nudges):
            job = run_job("gcode", _spec(nudged(contour, k), tol, comp))
            assert not job.failures, job.failures
            d = job.to_dict()
            assert d["rs274"]["accepted"]
            P, everything, count = _cutter_path(job.program, comp, d["registers"], exact, tol)
            # on the exact tool-centre curve within the tolerance
            assert distance_to_polyline(P, exact, closed=True).max() <= tol + sag, (tol, k)
            # and every point of it cut: within the tolerance of the cutter's path
            assert distance_to_polyline(exact[::20], everything, closed=False).max() <= tol + sag
            moves.append(count)
        assert max(moves) - min(moves) <= 1, (tol, moves)
