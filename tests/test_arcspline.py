"""The fewest-arc G1 arc spline and the arc welder it starts from (camtool/fitting/arcspline.py, weld.py)."""

import math

import numpy as np
import pytest

from camtool.fitting.arcspline import ArcChain, equidistributed, Stretch, fit_arc_spline
from camtool.fitting.biarc import SampledCurve, tangents_of
from camtool.fitting.path import end_tangent, sample_path, start_tangent
from camtool.fitting.weld import weld_arcs
from camtool.fitting.path import distance_to_polyline


def disc_cam_tool_centre(n, cutter_radius=8.0):
    """Base radius 40 mm, 12 mm harmonic rise and return, offset outwards by the cutter radius:
    a closed ccw curve whose last sample repeats the first."""
    t = np.linspace(0.0, 2.0 * math.pi, n)
    r, dr = 40.0 + 6.0 * (1.0 - np.cos(t)), 6.0 * np.sin(t)
    P = np.stack([r * np.cos(t), r * np.sin(t)], -1)
    T = np.stack([dr * np.cos(t) - r * np.sin(t), dr * np.sin(t) + r * np.cos(t)], -1)
    T /= np.linalg.norm(T, axis=1)[:, None]
    return P + cutter_radius * np.stack([T[:, 1], -T[:, 0]], -1)


def resample(P, step):
    S = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    s = np.linspace(0.0, S[-1], int(S[-1] / step) + 1)
    return np.stack([np.interp(s, S, P[:, 0]), np.interp(s, S, P[:, 1])], -1)


def _stretch(n_samples=20001, grid=400, nudge=None):
    """The closed disc-cam stretch and its grid; with nudge (a seed), every point moved by a
    random amount within +-1e-14 mm."""
    P = disc_cam_tool_centre(n_samples)
    if nudge is not None:
        P = P + np.random.default_rng(nudge).uniform(-1e-14, 1e-14, P.shape)
        P[-1] = P[0]
    S = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    st = Stretch(SampledCurve(P, tangents_of(P)), S, 0, len(P) - 1)
    st.grid(grid)
    return st


def test_chain_deviations_are_distances_to_the_arcs():
    """The chain's signed deviations against the distance of each grid point from its arc's
    circle, computed from the centres (positive outside a left-turning arc)."""
    from camtool.fitting.biarc import arc_from_tangent

    st, n = _stretch(), 6
    ch = ArcChain(st, n, None, None)
    z = np.array([*equidistributed(st, n)[1:-1], 1.2, 0.0])
    d, _, th, _ = ch.evaluate(z)
    s, _ = ch.unpack(z)
    J, _ = st.joints(s)
    arc_of = np.clip(np.searchsorted(s, st.SQ, side="right") - 1, 0, n - 1)
    for i in range(n):
        e = arc_from_tangent(J[i], (math.cos(th[i]), math.sin(th[i])), J[i + 1], 1e9)
        q = st.Q[arc_of == i]
        exact = (np.linalg.norm(q - np.asarray(e.center), axis=1) - e.radius) * (1 if e.ccw else -1)
        assert d[arc_of == i] == pytest.approx(exact, abs=1e-9)
        # the arc leaves the next joint along the tangent the chain carries on
        assert end_tangent(e) == pytest.approx((math.cos(th[i + 1]), math.sin(th[i + 1])), abs=1e-9)


@pytest.mark.parametrize("free_start", [True, False])
def test_chain_jacobian_matches_finite_differences(free_start):
    """The analytic derivatives of the deviations and joint tangents (carried through the chain
    of reflections) against central differences."""
    st, n = _stretch(), 5
    ch = ArcChain(st, n, None if free_start else 0.3, "closure")
    z = np.array([*equidistributed(st, n)[1:-1], *([1.5] if free_start else []), 0.01])
    d, D, th, Th = ch.evaluate(z)
    h = 1e-6
    for j in range(len(z)):
        up, down = z.copy(), z.copy()
        up[j] += h
        down[j] -= h
        a, b = ch.evaluate(up), ch.evaluate(down)
        assert D[:, j] == pytest.approx((a[0] - b[0]) / (2 * h), abs=1e-6 * max(1.0, np.abs(D[:, j]).max()))
        assert Th[:, j] == pytest.approx((a[2] - b[2]) / (2 * h), abs=1e-7)


def test_values_alone_are_those_evaluated_with_the_jacobian():
    """ArcChain.values (deviations and joint angles, no Jacobian) gives the very numbers that
    evaluate gives, asked first or after it."""
    st, n = _stretch(), 6
    z = np.array([*equidistributed(st, n)[1:-1], 1.5, 0.0])
    first = ArcChain(st, n, None, "closure")
    d, th = first.values(z)
    full = first.evaluate(z)
    assert np.array_equal(d, full[0]) and np.array_equal(th, full[2]) and full[1].shape == (len(d), n + 1)
    other = ArcChain(st, n, None, "closure")
    D = other.evaluate(z)
    assert np.array_equal(other.values(z)[0], d) and np.array_equal(D[1], full[1])


@pytest.mark.slow
@pytest.mark.parametrize("tol", [0.01, 0.002])
def test_closed_arc_spline_is_g1_within_tolerance_and_beats_welding(tol):
    P = disc_cam_tool_centre(40001)
    truth = disc_cam_tool_centre(160001)[:-1]
    els = fit_arc_spline(P, tangents_of(P), tol, closed=True)
    assert distance_to_polyline(sample_path(els, tol / 10), truth).max() <= tol
    # every joint tangent, the closing one too
    for a, b in zip(els, els[1:] + els[:1]):
        assert math.dist(a.end, b.start) < 1e-9
        assert float(end_tangent(a) @ start_tangent(b)) > 1 - 1e-10
    welded = weld_arcs(resample(P, 0.05), tol)
    assert distance_to_polyline(sample_path(welded, tol / 10), truth).max() <= tol * 1.01
    assert len(els) <= len(welded)
    # half the biarcs' count or better (10 against 5 at 0.01 mm)
    from camtool.fitting.biarc import fit_biarcs

    assert len(els) <= 0.6 * len(fit_biarcs(P, tangents_of(P), tol))


def test_arc_spline_keeps_corners():
    """A D shape: a half circle and its diameter. The fit has a corner at each end of the
    diameter and the half circle comes out as one arc of the true radius."""
    t = np.linspace(0.0, math.pi, 2001)
    arc = np.stack([30 * np.cos(t), 30 * np.sin(t)], -1)
    line = np.stack([np.linspace(-30, 30, 1001)[1:], np.zeros(1000)], -1)
    P = np.vstack([arc, line])
    els = fit_arc_spline(P, tangents_of(P), 0.005, breaks=[0, 2000], closed=True)
    assert len(els) == 2
    assert els[0].radius == pytest.approx(30.0, abs=0.005) and els[0].ccw
    assert els[1].start == pytest.approx((-30, 0), abs=1e-9) and els[1].end == pytest.approx((30, 0), abs=1e-9)


def test_welding_a_closed_curve_warns_nothing():
    """A closed curve whose last point repeats its first: the welder's first try spans the whole
    curve, a run with no chord to measure from, and measures it from its point without dividing
    by the zero chord (it had printed numpy's "invalid value encountered in divide")."""
    import warnings

    from camtool.fitting.weld import weld_joints

    t = np.linspace(0.0, 2.0 * math.pi, 200)
    P = np.stack([10.0 * np.cos(t), 10.0 * np.sin(t)], -1)
    P[-1] = P[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        joints = weld_joints(P, 0.01)
    assert joints[0] == 0 and joints[-1] == len(P) - 1 and len(joints) >= 3


def test_welder_on_a_circle_and_a_wave():
    t = np.linspace(0.0, 1.5 * math.pi, 3001)
    circle = np.stack([20 * np.cos(t), 20 * np.sin(t)], -1)
    (one,) = weld_arcs(circle, 1e-4)
    assert one.radius == pytest.approx(20.0, rel=1e-9) and one.ccw
    x = np.linspace(0.0, 100.0, 5001)
    wave = np.stack([x, 5 * np.sin(x / 8)], -1)
    els = weld_arcs(wave, 0.01)
    assert distance_to_polyline(sample_path(els, 0.001), wave, closed=False).max() <= 0.0101
    assert 3 < len(els) < 60


@pytest.mark.slow
def test_parallel_cam_plate_needs_no_more_blocks_than_welding():
    """The issue's criterion on a real plate-cam contour: plate 1 of specs/parallel-4stop.yaml,
    tool-centre path of a 16 mm cutter, at 0.01 mm, against the welder on a 0.05 mm polyline."""
    from camtool.kinds.plate import spec_contour
    from camtool.fitting.contour import offset_contour
    from camtool.spec.load import load_spec
    from camtool.spec.model import PlateMachining
    from conftest import SPECS

    spec = SPECS / "parallel-4stop.yaml"
    c = offset_contour(spec_contour(load_spec(spec), PlateMachining(cutter_diameter_mm=16, contour={"source": "cam1"}), SPECS), 8.0)
    Q = np.vstack([c.points, c.points[:1]])
    T = np.vstack([c.tangents, c.tangents[:1]])
    els = fit_arc_spline(Q, T, 0.01, breaks=c.corners, closed=True)
    welded = weld_arcs(resample(Q, 0.05), 0.01)
    truth = c.points
    assert distance_to_polyline(sample_path(els, 0.001), truth).max() <= 0.01
    assert distance_to_polyline(sample_path(welded, 0.001), truth).max() <= 0.0101
    assert len(els) <= len(welded)


def _wavy_tool_path():
    """The speed issue's contour as bench/arcwelder.py ships it (the tool path of
    r = 50 + 6 sin(phi) + 2 cos(2 phi) offset by 5 mm, 6945 points 0.05 mm apart), closed by its
    first point again as the fitters take a closed curve (6946 points), with its tangents."""
    import importlib.util
    from pathlib import Path

    where = Path(__file__).resolve().parent.parent / "bench" / "arcwelder.py"
    spec = importlib.util.spec_from_file_location("bench_arcwelder", where)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    Q = module.tool_path()
    Q = np.vstack([Q, Q[:1]])
    return Q, tangents_of(Q, closed=True)


@pytest.mark.slow
def test_the_fit_is_the_same_whatever_blas_threads_the_machine_runs():
    """The arc spline at 0.002 mm of a 6946-point tool path: the same arcs to the last bit with
    BLAS allowed 1 and 4 threads around it in this process, and in fresh processes started with
    OPENBLAS_NUM_THREADS=1 and 4 (the fit pins BLAS, SciPy's too, to one thread; unpinned, two
    threads found 22 arcs where one found 23)."""
    import os
    import subprocess
    import sys

    from threadpoolctl import threadpool_limits

    Q, T = _wavy_tool_path()
    fits = []
    for threads in (1, 4):
        with threadpool_limits(limits=threads, user_api="blas"):
            fits.append(fit_arc_spline(Q, T, 0.002, closed=True))
    assert fits[0] == fits[1] and len(fits[0]) > 15
    script = ("import sys; sys.path.insert(0, 'tests')\n"
              "from test_arcspline import _wavy_tool_path\n"
              "from camtool.fitting.arcspline import fit_arc_spline\n"
              "Q, T = _wavy_tool_path()\n"
              "print(repr([(e.start, e.end) for e in fit_arc_spline(Q, T, 0.002, closed=True)]))\n")
    here = repr([(e.start, e.end) for e in fits[0]])
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for threads in ("1", "4"):
        out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=root, timeout=300,
                             env={**os.environ, "OPENBLAS_NUM_THREADS": threads, "OMP_NUM_THREADS": threads})
        assert out.returncode == 0, out.stderr
        assert out.stdout.strip() == here


@pytest.mark.slow
@pytest.mark.parametrize("tol", [0.01, 0.002])
def test_the_two_pass_deviation_finds_what_sampling_everywhere_finds(tol):
    """fitting.path.largest_distance_to_polyline (a sixteenth of the samples, then all of them
    about each peak and at the elements' ends) against the distance of every sample at the
    step: the same largest value within 1e-6 mm, for the arc spline, biarcs, and a chord polygon
    whose corners make the peaks."""
    from camtool.fitting.biarc import fit_biarcs
    from camtool.fitting.path import Line, largest_distance_to_polyline

    Q, T = _wavy_tool_path()
    polygon = [Line(tuple(a), tuple(b)) for a, b in zip(Q[::40], np.roll(Q[::40], -1, axis=0))]
    for path in (fit_arc_spline(Q, T, tol, closed=True), fit_biarcs(Q, T, tol), polygon):
        step = max(tol / 4, 1e-4)
        everywhere = distance_to_polyline(sample_path(path, step), Q, True).max()
        assert largest_distance_to_polyline(path, Q, step, True) == pytest.approx(everywhere, abs=1e-6)


@pytest.mark.slow
def test_the_second_pass_searches_only_the_peaks_that_may_hold_the_largest(monkeypatch):
    """Coarse peaks lower than the largest by more than the distance can rise between coarse
    samples are not searched again (fitting.path._rise_between): on the wavy tool path at
    0.002 mm the second pass takes under 3 % of the samples the first pass stands for (every
    peak searched, it took some 19 %), and finds the very value that searching every peak
    finds. A polyline with a sharp corner makes the bound large: every peak is searched."""
    import camtool.fitting.path as P

    Q, T = _wavy_tool_path()
    path = fit_arc_spline(Q, T, 0.002, closed=True)
    step = 0.002 / 4
    asked = []
    measure = P.distance_to_polyline
    monkeypatch.setattr(P, "distance_to_polyline", lambda q, *a: asked.append(len(q)) or measure(q, *a))
    found = P.largest_distance_to_polyline(path, Q, step, True)
    first, second = asked
    assert second < 0.03 * first * P.COARSE_STRIDE
    bound = P._rise_between
    monkeypatch.setattr(P, "_rise_between", lambda *a: math.inf)
    assert P.largest_distance_to_polyline(path, Q, step, True) == found
    square = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    dense = np.concatenate([a + np.linspace(0.0, 1.0, 200, endpoint=False)[:, None] * (b - a)
                            for a, b in zip(square, np.roll(square, -1, axis=0))])
    assert bound(path, Q, True, P.COARSE_STRIDE * step) < 1e-4  # the wavy path: under 0.1 um
    assert bound([], dense, True, P.COARSE_STRIDE * step) > 5 * 0.002  # the square's corners: every peak


@pytest.mark.parametrize("seed", range(6))
def test_deviation_from_polyline_is_the_hausdorff_distance(seed):
    """fitting.path.deviation_from_polyline (closed form from the centre's distances) against
    the largest distance both ways, densely sampled: the polyline's points (200 to a segment)
    from the element, and the element's points from the polyline (shapely's distance): an arc of random radius, sweep and sense, or a line, and a polyline from its start to its
    end whose vertices wander off it on both sides, some 0.5-3 mm apart so that the chords'
    dips count."""
    import shapely

    from camtool.fitting.path import Arc, Line, deviation_from_polyline

    rng = np.random.default_rng(seed)
    centre, radius = rng.uniform(-50, 50, 2), rng.uniform(2.0, 80.0)
    a0, sweep, ccw = rng.uniform(0, 2 * math.pi), rng.uniform(0.2, 3.0), bool(seed % 2)
    if seed == 5:
        e = Line((1.0, 2.0), (31.0, -7.0))
        along = np.linspace(0.0, 1.0, 25)[:, None]
        base = (1 - along) * np.array(e.start) + along * np.array(e.end)
        normal = np.array([9.0, 30.0]) / math.hypot(9.0, 30.0)
        pts = base + rng.uniform(-0.02, 0.02, (25, 1)) * normal
    else:
        a1 = a0 + (sweep if ccw else -sweep)
        e = Arc(tuple(centre + radius * np.array([math.cos(a0), math.sin(a0)])),
                tuple(centre + radius * np.array([math.cos(a1), math.sin(a1)])), tuple(centre), ccw)
        k = int(rng.integers(8, 40))
        ang = np.linspace(a0, a1, k)
        r = radius + rng.uniform(-0.02, 0.02, k)
        pts = centre + r[:, None] * np.stack([np.cos(ang), np.sin(ang)], -1)
    pts[0], pts[-1] = e.start, e.end
    u = np.linspace(0.0, 1.0, 201)[:-1, None]
    fine = np.concatenate([(1 - u) * a + u * b for a, b in zip(pts[:-1], pts[1:])])
    there = e.distance(fine).max()
    back = shapely.distance(shapely.LineString(pts), shapely.points(e.sample(20001))).max()
    exact = max(there, back)
    assert deviation_from_polyline(e, pts) == pytest.approx(exact, abs=2e-6)


def test_distance_to_a_closed_polyline_that_repeats_its_first_point():
    """A closed polyline given with its first point again at the end: every segment is still
    measured, the first and the closing one too (the k-d tree may find either copy of the seam's
    vertex; given the copy at the end for a point by the first segment, it had measured the
    distance to the vertex, half a segment)."""
    Q = _wavy_tool_path()[0]
    assert np.array_equal(Q[0], Q[-1])
    mid = 0.5 * (Q[1:] + Q[:-1])
    assert distance_to_polyline(mid, Q, True).max() < 1e-9
    assert distance_to_polyline(mid, Q[:-1], True).max() < 1e-9


def test_biarc_deviation_in_closed_form_against_dense_sampling(monkeypatch):
    """biarc._deviation splits the stretch where it crosses the normal at the joint and measures
    each part against its arc in closed form: against sampling both ways densely (the elements
    every 0.1 um against the stretch, the stretch against the elements), it is never below and
    exceeds it by no more than the sampling's ripple, for biarcs of many spans on the wavy path."""
    from camtool.fitting import biarc as module
    from camtool.fitting.biarc import SampledCurve, _deviation, biarc

    closed_forms = []
    real = module.deviation_from_polyline
    monkeypatch.setattr(module, "deviation_from_polyline", lambda e, p: closed_forms.append(e) or real(e, p))
    Q, T = _wavy_tool_path()
    curve = SampledCurve(Q, T)
    checked = 0
    for i, span in [(0, 7), (100, 40), (900, 120), (2500, 300), (4000, 25), (6000, 600)]:
        j = i + span
        els = biarc(Q[i], T[i], Q[j], T[j], 1e4)
        closed = _deviation(curve, els, i, j, 1e-4)
        pts = Q[i : j + 1]
        there = min(e.distance(pts) for e in els) if len(els) == 1 else np.minimum(*(e.distance(pts) for e in els))
        back = curve.distance(np.concatenate([e.sample(int(e.length / 1e-4) + 2) for e in els]), i, j)
        sampled = max(float(np.max(there)), float(back.max()))
        assert sampled - 1e-9 <= closed <= sampled + 1e-6
        checked += len(els) == 2
    assert checked >= 4 and len(closed_forms) >= 10  # the closed form measured them, not the sampling


def _band_problem(n, end="closure", nudge=None):
    """A chain of n arcs over the closed disc-cam stretch (nudged by 1e-14 mm with a seed), its
    joints spread by the error model, the first tangent free, with the optimiser's constraint
    functions."""
    from camtool.fitting import arcspline as A

    st = _stretch(nudge=nudge)
    ch = ArcChain(st, n, None, end)
    z0 = np.array([*equidistributed(st, n)[1:-1], math.atan2(*st.curve.t[st.a][::-1]), 0.0])
    gap = 1e-3 * (st.SQ[-1] - st.SQ[0]) / n

    def tangent(z):
        th = ch.evaluate(z)[2]
        return np.array([math.sin(th[-1] - th[0])])

    def tangent_jac(z):
        _, _, th, Th = ch.evaluate(z)
        return (math.cos(th[-1] - th[0]) * (Th[-1] - Th[0]))[None, :]

    def order(z):
        s, _ = ch.unpack(z)
        return np.diff(s) - gap

    return A, ch, z0, tangent, tangent_jac, order


def test_the_band_step_brings_a_chain_inside_the_aim():
    """Levenberg-Marquardt on the samples' excess over the band (arcspline._into_band): from the
    error model's joints (6.5 um off), a closed chain of 10 arcs over the disc cam comes inside
    0.97 of 0.002 mm, back on its own first tangent, its joints in order."""
    A, ch, z0, tangent, tangent_jac, order = _band_problem(10)
    aim = 0.97 * 0.002
    assert np.abs(ch.evaluate(z0)[0]).max() > aim  # the start is outside the band
    z, last = A._into_band(ch, z0, aim, tangent, tangent_jac, order)
    assert z is not None and last is z
    assert np.abs(ch.evaluate(z)[0]).max() <= aim and z[-1] == pytest.approx(np.abs(ch.evaluate(z)[0]).max())
    assert abs(tangent(z)[0]) <= 1e-7 and np.all(order(z) > 0)


def test_the_band_step_gives_up_where_no_chain_is_near():
    """Too few arcs for the band: it stops, and returns the point it reached, nearer the band
    than the start (SLSQP goes on from there)."""
    A, ch, z0, tangent, tangent_jac, order = _band_problem(8)
    aim = 0.97 * 0.002
    z, last = A._into_band(ch, z0, aim, tangent, tangent_jac, order)

    def excess(zz):
        d = ch.evaluate(zz)[0]
        return float(np.sum(np.maximum(np.abs(d) - 0.98 * aim, 0.0) ** 2))

    assert z is None
    assert excess(last) < excess(z0)


def test_the_band_step_turns_on_no_last_bit():
    """The band step of the chain above from contours nudged by 1e-14 mm (ten seeds): inside the
    aim every time, at joints within 1e-6 mm of one another. (Its damping had given up after six
    refusals and its run after 40 iterations, on joints that followed the polyline's kinks: it
    came inside in 13 of 30 such nudges.)"""
    found = []
    for seed in range(10):
        A, ch, z0, tangent, tangent_jac, order = _band_problem(10, nudge=seed)
        z, _ = A._into_band(ch, z0, 0.97 * 0.002, tangent, tangent_jac, order)
        assert z is not None, seed
        found.append(z[:-1])
    assert np.ptp(np.array(found), axis=0).max() < 1e-6


def test_the_band_step_stops_where_its_progress_stalls(monkeypatch):
    """Too few arcs for the band: the run ends because its merit has stopped falling (by 1 % over
    ten steps), or no step lowers it, well before the guard against a run that never ends."""
    A, ch, z0, tangent, tangent_jac, order = _band_problem(8)
    steps = []
    real = A._Damped
    monkeypatch.setattr(A, "_Damped", lambda *a: steps.append(1) or real(*a))
    z, _ = A._into_band(ch, z0, 0.97 * 0.002, tangent, tangent_jac, order)
    assert z is None and A._STALL_WINDOW < len(steps) < A._BAND_GUARD / 10


def test_joints_to_drop_turn_on_no_last_bit():
    """The joints dropped first are those between the best-fitting pairs of arcs; deviations in
    one step of a fiftieth of the tolerance count as equal and the earlier joint goes first, so
    that a 1e-12 mm change of two deviations that the band step left side by side at the band's
    edge picks the same joints."""
    from camtool.fitting.arcspline import _joints_to_drop

    tol = 0.01
    edge = 0.98 * 0.97 * tol
    per_arc = np.array([edge, 0.5 * tol, edge, 0.2 * tol, 0.2 * tol, edge, 0.9 * edge, 0.9 * edge])
    # pairs (larger deviation): 1:edge 2:edge 3:edge 4:0.2 5:edge 6:edge 7:0.9 edge
    assert list(_joints_to_drop(per_arc, tol, 3)) == [4, 7, 1]
    for seed in range(5):
        wobble = per_arc + np.random.default_rng(seed).uniform(-1e-12, 1e-12, per_arc.shape)
        assert list(_joints_to_drop(wobble, tol, 3)) == [4, 7, 1]


@pytest.mark.slow
@pytest.mark.parametrize("tol, before", [(0.01, 20), (0.002, 33)])
def test_an_ellipse_needs_no_more_arcs_than_before_the_band_step(tol, before):
    """The 30 x 12 mm ellipse of bench/fitting_tolerances.py: G1 within the tolerance, in no more
    arcs than SLSQP alone found (20 at 0.01 mm, 33 at 0.002 mm)."""
    t = np.linspace(0.0, 2.0 * math.pi, 8001)
    E = np.stack([30.0 * np.cos(t), 12.0 * np.sin(t)], -1)
    els = fit_arc_spline(E, tangents_of(E), tol, closed=True)
    assert len(els) <= before
    assert distance_to_polyline(sample_path(els, tol / 4), E[:-1]).max() <= tol
