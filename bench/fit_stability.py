"""How much the arc spline's count owes to the last bits of its input (issue: the same results on
every machine).

    python bench/fit_stability.py [--nudges K] [--tolerances 0.001,0.005,0.02] [--contours a,b]

Each contour is fitted as given and with K nudges: every point moved by a random +-1e-12 mm (its
own seed each). For each contour and tolerance it prints the arc counts found, their spread
(largest minus smallest; the issue asks at most 1), the largest deviation from the contour's
polyline (all within the tolerance) and the CPU seconds of the fits. It is also the calibration
set of the fit's give-up thresholds (docs/performance.md): the contours are the benchmark's four
(bench/fitting_tolerances.py) and two that no threshold was tuned on, a cam of random harmonics
and a rounded star.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from camtool.fitting.arcspline import fit_arc_spline
from camtool.fitting.biarc import tangents_of
from camtool.fitting.path import largest_distance_to_polyline


def harmonic_cam(seed: int = 7, n: int = 12001) -> np.ndarray:
    """A closed convex-ish cam r = 45 + sum of five random harmonics (amplitudes 1/k^2 mm)."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 2.0 * math.pi, n)
    r = 45.0 + sum(rng.uniform(-3.0, 3.0) / k**2 * np.cos(k * t + rng.uniform(0, 2 * math.pi)) for k in range(1, 6))
    return np.stack([r * np.cos(t), r * np.sin(t)], -1)


def rounded_star(n: int = 16001) -> np.ndarray:
    """A five-lobed closed curve with concave stretches: r = 40 + 6 cos(5 t)."""
    t = np.linspace(0.0, 2.0 * math.pi, n)
    r = 40.0 + 6.0 * np.cos(5.0 * t)
    return np.stack([r * np.cos(t), r * np.sin(t)], -1)


def contours() -> dict[str, np.ndarray]:
    """Closed polylines whose last point repeats the first, mm."""
    from arcwelder import tool_path
    from fitting import cam_contour, parallel_cam_contour

    W = tool_path()
    t = np.linspace(0.0, 2.0 * math.pi, 8001)
    return {"plate1": parallel_cam_contour()[0], "wavy": np.vstack([W, W[:1]]), "disc": cam_contour(20001)[0],
            "ellipse": np.stack([30.0 * np.cos(t), 12.0 * np.sin(t)], -1), "harmonic": harmonic_cam(),
            "star": rounded_star()}


def nudged(P: np.ndarray, seed: int, size: float = 1e-12) -> np.ndarray:
    """P with every point moved by up to +-size in x and y, the closing point with the first."""
    Q = P + np.random.default_rng(seed).uniform(-size, size, P.shape)
    Q[-1] = Q[0]
    return Q


def survey(P: np.ndarray, tol: float, nudges: int) -> tuple[list[int], float, float]:
    """(counts, largest deviation, CPU s) of the fit of P and of its nudges at tol."""
    counts, worst, cpu = [], 0.0, 0.0
    for seed in range(-1, nudges):
        Q = P if seed < 0 else nudged(P, seed)
        t0 = time.process_time()
        els = fit_arc_spline(Q, tangents_of(Q), tol, closed=True)
        cpu += time.process_time() - t0
        counts.append(len(els))
        worst = max(worst, largest_distance_to_polyline(els, Q[:-1], tol / 4, True))
    return counts, worst, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nudges", type=int, default=6)
    ap.add_argument("--tolerances", default="0.001,0.005,0.02")
    ap.add_argument("--contours", default="")
    args = ap.parse_args()
    tols = [float(x) for x in args.tolerances.split(",")]
    chosen = set(filter(None, args.contours.split(",")))
    total = 0.0
    print(f"{'contour':10s} {'tol':>6s} | counts (as given, then nudged)        spread  dev/tol  CPU s")
    for name, P in contours().items():
        if chosen and name not in chosen:
            continue
        for tol in tols:
            counts, worst, cpu = survey(P, tol, args.nudges)
            total += cpu
            spread = max(counts) - min(counts)
            print(f"{name:10s} {tol:6g} | {' '.join(map(str, counts)):36s} {spread:6d}  {worst / tol:7.3f}  {cpu:5.1f}",
                  flush=True)
    print(f"all fits {total:.1f} s CPU")


if __name__ == "__main__":
    main()
