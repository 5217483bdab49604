"""search.last_true: the end of a run of passes, for every threshold, in O(log) calls."""

import math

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
