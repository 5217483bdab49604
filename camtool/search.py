"""The one search for the end of a run: how far a monotone test keeps passing (the longest span
a fit holds, the first design that is feasible), by galloping then bisection."""

from __future__ import annotations

from typing import Callable


def last_true(ok: Callable[[int], bool], lo: int, hi: int, first_step: int = 1) -> int:
    """The largest j in [lo, hi] with ok(j), for a test that passes up to some j and fails after
    it, ok(lo) taken as passing (it is not called): steps of first_step, twice that, four times
    ... from the last pass until a failure or hi, then bisection between the last pass and the
    first failure. O(log) calls of `ok`, each of which may be expensive."""
    good, step = lo, max(1, first_step)
    while good < hi:
        j = min(good + step, hi)
        if not ok(j):
            bad = j
            break
        good, step = j, 2 * step
    else:
        return good
    while bad - good > 1:
        mid = (good + bad) // 2
        if ok(mid):
            good = mid
        else:
            bad = mid
    return good
