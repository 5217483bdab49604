"""Nodes of a sampled path: as few as keep every stretch between two of them acceptable."""

from __future__ import annotations

from collections.abc import Callable


def greedy_nodes(count: int, fits: Callable[[int, int], bool]) -> list[int]:
    """Indices of nodes among `count` fine samples, from the first to the last: from each node,
    the farthest sample j whose stretch i..j `fits(i, j)` (found by bisection, so `fits` should
    hold for every shorter stretch where it holds for a longer one), one sample at least."""
    out, i = [0], 0
    while i < count - 1:
        lo, hi = i + 1, count - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            lo, hi = (mid, hi) if fits(i, mid) else (lo, mid - 1)
        i = lo
        out.append(i)
    return out
