"""A roller-gear cam's generating program measured as read back (nc.roller_gear): the nodes it
passes through, its closure, the linear A-B interpolation against the law on the pitch surface,
and the flanks its cutter leaves.

The flanks are measured by carrying the cutter through the program's own moves (A and B
linear between the blocks' ends) against points of the true flanks (Eq 3-33): at each point the
clearance is the least distance, over the moves, from the point to the cutter's axis, less the
cutter's radius. On a flank the cut has reached, it is nil; positive, the cutter left stock
there; negative, it cut into the flank (a gouge).
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import roller_gear as rg
from ..geometry.indexing import to_cam_frame, vec
from ..nc.roller_gear import Pass, RollerGearJob, pass_positions
from .backplot import axis_positions, rs274_positions, rs274_skip_reason

#: Flank points per flank and roller measured, and how far [deg of A] either side of a point's
#: own contact the cutter's moves are searched, at what step.
FLANK_POINTS = 150
WINDOW_DEG, WINDOW_STEP_DEG = 6.0, 0.02
#: Samples of A along each block when the pitch-surface deviation is measured.
BLOCK_SAMPLES = 24


#: The cut's stretches at depth, (A, B) in order, and the pass and chain each belongs to.
Segments = list[list[tuple[float, float]]]
Order = list[tuple[Pass, list[int]]]


def cut_segments(moves: list[tuple[str, dict[str, float]]]) -> Segments:
    """The (A, B) positions of each stretch the cutter runs at its depth (Z = 0), in order."""
    out: Segments = []
    at_depth = False
    for motion, p in moves:
        if abs(p["Z"]) < 1e-9:
            if not at_depth:
                out.append([])
            out[-1].append((p["A"], p["B"]))
            at_depth = True
        else:
            at_depth = False
    return out


def _true_B(g: rg.RollerGearGeometry, job: RollerGearJob, chain: list[int], p: Pass, A_deg: np.ndarray) -> np.ndarray:
    """B [deg] of the law (with the pass's offset) at cam angles A of a chain: the k-th roller's
    index over 360 k .. 360 k + theta_h, then its dwell (Eq 3-31, 3-32)."""
    theta_h = math.degrees(g.index_angle_rad)
    k = np.clip(np.floor(A_deg / 360.0 + 1e-12), 0, len(chain) - 1).astype(int)
    T = np.clip((A_deg - 360.0 * k) / theta_h, 0.0, 1.0)
    B = np.empty_like(T)
    for i in np.unique(k):  # each roller of the chain over its turn, all its samples at once
        on, tau_0 = k == i, float(g.start_angle(chain[i]))
        B[on] = tau_0 + g.tau_h * g.law(T[on]).S + p.offset(g, T[on], tau_0)
    return np.degrees(B)


def pitch_deviation_mm(g: rg.RollerGearGeometry, job: RollerGearJob, segments: Segments, order: Order) -> float:
    """The largest l |B_lin(A) - B(A)| [mm] over every block of the cut, on the pitch circle."""
    worst = 0.0
    for seg, (p, chain) in zip(segments, order):
        pts = np.array(seg)
        if len(pts) < 2:
            continue
        s = np.linspace(0.0, 1.0, BLOCK_SAMPLES)[None, :]
        A = pts[:-1, :1] + s * (pts[1:, :1] - pts[:-1, :1])
        B = pts[:-1, 1:] + s * (pts[1:, 1:] - pts[:-1, 1:])
        worst = max(worst, float(np.max(np.abs(B - _true_B(g, job, chain, p, A)))))
    return math.radians(worst) * g.pitch_radius_m * 1000.0


def _axis(g: rg.RollerGearGeometry, A_deg: np.ndarray, B_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The cutter's axis in the cam frame at theta = 0: the turret centre and the radial
    direction at B, both turned back by the cam's angle A."""
    theta, tau = np.radians(A_deg), np.radians(B_deg)
    centre = to_cam_frame(theta, vec(0.0, -g.center_distance_m, 0.0 * theta))
    u = to_cam_frame(theta, vec(-np.sin(tau), np.cos(tau), 0.0))
    return centre, u


def flank_clearance(g: rg.RollerGearGeometry, job: RollerGearJob, segments: Segments, order: Order,
                    seed: int = 5) -> dict:
    """The clearance the cutter leaves at points of the true flanks of every roller cut, on the
    cam a millimetre clear of its edges: its largest stock and gouge [mm]."""
    rng = np.random.default_rng(seed)
    theta_h = math.degrees(g.index_angle_rad)
    r_f = job.cutter_radius_mm / 1000.0
    by_chain: dict[int, list[np.ndarray]] = {}
    for seg, (p, chain) in zip(segments, order):
        by_chain.setdefault(id(chain), []).append(np.array(seg))
    stock = gouge = 0.0
    points = 0
    offsets = np.arange(-WINDOW_DEG, WINDOW_DEG + 1e-9, WINDOW_STEP_DEG)
    for chain in {id(c): c for _, c in order}.values():
        paths = by_chain[id(chain)]
        for k, Gn in enumerate(chain):
            tau_0 = float(g.start_angle(Gn))
            T = rng.uniform(0.0, g.turn_T, FLANK_POINTS)
            r2 = rng.uniform(g.roller_span_m[0], g.roller_span_m[1] - 1e-3, FLANK_POINTS)
            for flank in (rg.PRESSING, rg.RELEASING):
                P = rg.flank_points(g, T, r2, tau_0, flank)
                x, R = np.abs(P[:, 0]), np.hypot(P[:, 1], P[:, 2])
                on = (x < g.length_m / 2 - 1e-3) & (np.hypot(P[:, 0], g.center_distance_m - R) > g.waist_radius_m + 1e-3)
                if not np.any(on):
                    continue
                A_star = 360.0 * k + theta_h * T[on]
                clearance = np.full(int(on.sum()), np.inf)
                for path in paths:
                    A = A_star[:, None] + offsets[None, :]
                    B = np.interp(A, path[:, 0], path[:, 1], left=np.nan, right=np.nan)
                    C, u = _axis(g, A, B)
                    d = np.linalg.norm(np.cross(P[on][:, None, :] - C, u), axis=-1)
                    d = np.where(np.isfinite(d), d, np.inf)
                    clearance = np.minimum(clearance, _refined_min(d) - r_f)
                clearance = clearance[np.isfinite(clearance)]
                points += len(clearance)
                if len(clearance):
                    stock, gouge = max(stock, float(clearance.max())), max(gouge, float(-clearance.min()))
    return {"points": points, "max_stock_mm": stock * 1000.0, "max_gouge_mm": gouge * 1000.0,
            "flank_error_mm": max(stock, gouge) * 1000.0}


def _refined_min(d: np.ndarray) -> np.ndarray:
    """The least of each row of samples, refined by the parabola through the least and its two
    neighbours (the distance is smooth in A about its least)."""
    i = np.clip(np.argmin(d, axis=1), 1, d.shape[1] - 2)
    rows = np.arange(len(d))
    a, b, c = d[rows, i - 1], d[rows, i], d[rows, i + 1]
    with np.errstate(invalid="ignore", divide="ignore"):
        curve = a - 2.0 * b + c
        refined = b - (c - a) ** 2 / (8.0 * curve)
    ok = np.isfinite(refined) & (curve > 0) & np.isfinite(a) & np.isfinite(c)
    return np.where(ok, np.minimum(refined, b), np.min(d, axis=1))


def verify_roller_gear(text: str, job: RollerGearJob, g: rg.RollerGearGeometry) -> dict:
    """The program read back (nodes, closure, the pitch-surface deviation, the flanks left) and,
    where it is installed, LinuxCNC's rs274's reading of it."""
    moves = axis_positions(text)
    segments = cut_segments(moves)
    order = [(p, chain) for p in job.passes for chain in job.chains]
    units = (job.a_pulses_per_deg, job.b_pulses_per_deg)
    want = [pass_positions(g, job.node_T, units, chain, p) for p, chain in order]
    got = [[(int(round(a * units[0])), int(round(b * units[1]))) for a, b in seg] for seg in segments]
    theta_h, tau_h = math.degrees(g.index_angle_rad), math.degrees(g.tau_h)
    home = bool(moves) and abs(moves[-1][1]["A"]) < 0.5 / units[0] and abs(moves[-1][1]["B"]) < 0.5 / units[1]
    from .. import progress

    with progress.task("measuring the flanks the cutter leaves"):
        flanks = flank_clearance(g, job, segments, order) if got == want else None
    report: dict = {
        "nodes_reached": got == want,
        "nodes_per_index": int(len(job.node_T)),
        "index_pulses": {"A": round(theta_h * units[0]), "B": round(tau_h * units[1])},
        "closes": all(seg[len(job.node_T) - 1][0] - seg[0][0] == round(theta_h * units[0]) for seg in got if seg),
        "returns_home": home,
        "pitch_deviation_mm": pitch_deviation_mm(g, job, segments, order) if got == want else math.inf,
        "flanks": flanks,
        # the cut against the exact flanks (Eq 3-33), as a barrel cam's program is measured
        "flank_error_mm": flanks["flank_error_mm"] if flanks else math.inf,
    }
    skipped = rs274_skip_reason("fanuc", False)
    if skipped:
        report["rs274"] = {"skipped": skipped}
    else:
        ok, message, ends = rs274_positions(text, job.cutter_radius_mm * 2.0)
        cut = [(int(round(e[3] * units[0])), int(round(e[4] * units[1]))) for e in ends if abs(e[2]) < 1e-6]
        flat = [p for seg in want for p in seg]
        report["rs274"] = {"accepted": ok, "message": message, "nodes_reached": ok and cut == flat}
    return report


def roller_gear_failures(report: dict, tolerance_mm: float, cutter_mm: float, roller_mm: float) -> list[str]:
    """What fails in a `verify_roller_gear` report."""
    out = []
    if not report["nodes_reached"]:
        out.append("the program's cut does not pass through its nodes")
    if not report["closes"]:
        out.append("an index of the program does not close on its exact A pulses")
    if not report["returns_home"]:
        out.append("the program does not return A and B to zero")
    dev = report["pitch_deviation_mm"]
    if report["nodes_reached"] and not dev <= tolerance_mm:
        out.append(f"the linear A-B interpolation leaves the law by {dev:.4f} mm on the pitch surface, beyond "
                   f"machining.tolerance_mm = {tolerance_mm:g}; use node_step: chord or a smaller step_deg")
    fl = report["flanks"]
    if fl is not None:
        worst = max(fl["max_stock_mm"], fl["max_gouge_mm"])
        if not worst <= tolerance_mm:
            hint = ("; a cutter smaller than the roller, offset on B, cannot play the roller along its whole length: "
                    f"use a cutter of the rollers' diameter ({roller_mm:g} mm) or nearer it"
                    if cutter_mm < roller_mm else "")
            out.append(f"the cutter leaves the flanks up to {fl['max_stock_mm']:.4f} mm of stock and cuts "
                       f"{fl['max_gouge_mm']:.4f} mm into them, beyond machining.tolerance_mm = {tolerance_mm:g}"
                       + hint)
    rs = report["rs274"]
    if rs.get("accepted") is False:
        out.append(f"rs274 rejects the program: {rs['message']}")
    elif rs.get("accepted") and not rs["nodes_reached"]:
        out.append("rs274 reads the program differently: its cut misses nodes")
    return out
