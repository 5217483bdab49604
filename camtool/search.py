"""The searches: for the end of a run, how far a monotone test keeps passing (the longest span a
fit holds, the first design that is feasible), by galloping then bisection; and the roots of a
function over many brackets at once, by bisection."""

from __future__ import annotations

from typing import Callable

import numpy as np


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


def bisect_roots(f: Callable[[np.ndarray], np.ndarray], lo: np.ndarray, hi: np.ndarray,
                 tol: float) -> np.ndarray:
    """Roots of f in [lo, hi], elementwise, by bisection of all the brackets at once (f takes and
    gives arrays of lo's shape): nan where f(lo) and f(hi) have the same sign (no root there)."""
    lo, hi = np.array(lo, dtype=float), np.array(hi, dtype=float)
    f_lo = f(lo)
    ok = np.sign(f_lo) * np.sign(f(hi)) <= 0
    steps = int(np.ceil(np.log2(max(float(np.max(hi - lo, initial=0.0)), tol) / tol)))
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        f_mid = f(mid)
        left = np.sign(f_mid) == np.sign(f_lo)
        lo, f_lo = np.where(left, mid, lo), np.where(left, f_mid, f_lo)
        hi = np.where(left, hi, mid)
    return np.where(ok, 0.5 * (lo + hi), np.nan)


def monotone_roots(f: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], lo: np.ndarray, hi: np.ndarray,
                   tol: float, max_steps: int = 200) -> np.ndarray:
    """Roots of an increasing f in [lo, hi], elementwise (f gives values and derivatives):
    Newton's steps where they stay inside the bracket that the values keep, bisection where they
    do not, until every bracket or step is within `tol` (f(lo) <= 0 <= f(hi) assumed)."""
    lo, hi = np.array(lo, dtype=float), np.array(hi, dtype=float)
    x = 0.5 * (lo + hi)
    for _ in range(max_steps):
        y, dy = f(x)
        lo, hi = np.where(y <= 0.0, x, lo), np.where(y >= 0.0, x, hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = x - y / dy
        inside = np.isfinite(newton) & (newton > lo) & (newton < hi)
        step = np.where(inside, newton, 0.5 * (lo + hi))
        done = (np.abs(step - x) <= tol) | (hi - lo <= tol) | (y == 0.0)
        x = np.where(y == 0.0, x, step)
        if np.all(done):
            return x
    return x
