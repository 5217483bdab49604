"""search.last_true: the end of a run of passes, for every threshold, in O(log) calls."""

import math

import numpy as np
import pytest

from hypothesis import given, settings
from hypothesis import strategies as st

from camtool.search import last_true


@settings(max_examples=200, deadline=None)
@given(lo=st.integers(0, 50), length=st.integers(0, 5000), cut=st.floats(0, 1), first=st.integers(1, 300))
def test_finds_the_last_pass(lo, length, cut, first):
    hi = lo + length
    end = lo + int(cut * length)  # ok(j) for j <= end
    calls = []

    def ok(j):
        assert lo < j <= hi  # never asked about lo itself, nor beyond hi
        calls.append(j)
        return j <= end

    assert last_true(ok, lo, hi, first) == end
    assert len(calls) <= 2 * math.log2(length + 2) + math.log2(first + 1) + 2


@pytest.mark.slow
@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 10_000), within=st.floats(0.05, 5.0))
def test_distance_to_polylines(seed, within):
    """Distances to the nearest of two closed polylines: those of the nearer one wherever they are
    below `within`, inf only beyond it; and close to shapely's exact distances (the polyline
    rule takes the two segments at the nearest vertex, which holds for dense sampling)."""
    import numpy as np
    import shapely

    from camtool.fitting.path import distance_to_polyline, distance_to_polylines

    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, 4000, endpoint=False)
    inner = np.stack([3 * np.cos(t), 2 * np.sin(t)], -1)
    outer = np.stack([6 * np.cos(t), 5 * np.sin(t)], -1) + rng.normal(0, 0.0005, (4000, 2))
    q = rng.uniform(-12, 12, (300, 2))
    each = np.minimum(distance_to_polyline(q, inner), distance_to_polyline(q, outer))
    d = distance_to_polylines(q, [inner, outer], within=within)
    near = each <= within
    assert np.array_equal(d[near], each[near])
    assert np.all((d[~near] == np.inf) | (d[~near] == each[~near]))
    rings = shapely.MultiLineString([np.vstack([inner, inner[:1]]), np.vstack([outer, outer[:1]])])
    assert np.allclose(distance_to_polylines(q, [inner, outer]), shapely.distance(rings, shapely.points(q)), atol=1e-3)


def test_monotone_roots_agree_with_bisection_where_the_slope_vanishes():
    """S^-1 of every registered law at S = 0.01, 0.25, 0.5, 0.75 and 0.99: Newton inside the
    bracket (search.monotone_roots) and plain bisection agree to 1e-14, though v = dS/dT is nil
    at the ends of the index and, for some laws, on flats inside it."""
    from camtool.motion.laws import get_law
    from camtool.search import bisect_roots, monotone_roots
    from camtool.spec.laws import law_names

    s = np.array([0.01, 0.25, 0.5, 0.75, 0.99])
    for name in law_names():
        law = get_law(name)
        newton = monotone_roots(lambda t: (law(t).S - s, law(t).v), np.zeros(5), np.ones(5), tol=1e-15)
        plain = bisect_roots(lambda t: law(t).S - s, np.zeros(5), np.ones(5), tol=1e-15)
        assert np.max(np.abs(newton - plain)) < 1e-14, name
