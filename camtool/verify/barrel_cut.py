"""A barrel cam's groove program measured against the exact flanks (book 3.3.4, Eq 3-15..3-21):
the cutter carried along the program as read back, and, for points on both exact flanks of the
main groove over the index and along the roller, the distance to the surface the cutter sweeps.

The cutter is a cylinder of radius R_f whose axis is parallel to the machine's Z, at (X, Y) with
the cam turned by its table angle. In the cam frame at theta = 0 (`geometry.indexing.to_cam_frame`)
that axis is the line through E^{i(-theta)} (x, Y, 0) along E^{i(-theta)} k, where x is the
program's X carried to the cam frame and theta the cam angle of the table (`ProgramFrame`). A
point P of an exact flank is cut exactly when the nearest of the swept axes passes at R_f from
it: e(P) = min over the path of |P - axis| - R_f is the material left on the flank (e > 0) or
cut from behind it (a gouge, e < 0), and the flank error is the largest |e|.

A program of X and the table (the book's method, 11.1) has its cutter on the cam's radius,
Y = 0; the roller's axis passes the cam axis at y4 = b2 cos tau_p - c (Eq 3-15), so no such
program meets both flanks along the roller's length. The exact program moves Y = y4 with X and
A (nc.barrel, axes: xya)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..geometry import barrel as b
from ..geometry.barrel_design import contacts_on_cam
from ..geometry.indexing import to_cam_frame

if TYPE_CHECKING:
    from ..nc.barrel import BarrelJob

#: Flank points measured: instants over the index, and places along the roller's contact band.
INDEX_POINTS = 241
ALONG_POINTS = 9
#: Longest step [mm] of the cutter between two of the poses it is carried through (along X and Y,
#: and of the table at the cam's radius): the envelope of poses this far apart lies within
#: step^2 / (8 R_f) of the swept surface (0.0001 mm for an 11 mm cutter).
POSE_STEP_MM = 0.1
#: Flank points handled at once (memory: points x poses doubles).
CHUNK = 128


@dataclass(frozen=True)
class ProgramFrame:
    """Where a program's axes put the cutter against the cam (mm and degrees at the edge, as the
    program words are): the cam frame's x [m] = x_start + x_sense (X - X_start) / 1000, the cam
    angle theta [rad] = radians(angle_sense (A - A_start)) + angle_offset; Y [mm] is the cam
    frame's y at theta."""

    X_start_mm: float
    A_start_deg: float
    x_start_m: float
    x_sense: float = 1.0
    angle_sense: float = -1.0
    angle_offset_rad: float = 0.0

    def poses(self, X_mm: np.ndarray, Y_mm: np.ndarray, A_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Q, d): points (n, 3) [m] and unit directions (n, 3) of the cutter's axis in the cam frame."""
        x = self.x_start_m + self.x_sense * (np.asarray(X_mm, float) - self.X_start_mm) / 1000.0
        theta = np.radians(self.angle_sense * (np.asarray(A_deg, float) - self.A_start_deg)) + self.angle_offset_rad
        Q = to_cam_frame(theta, np.stack([x, np.asarray(Y_mm, float) / 1000.0, np.zeros_like(x)], -1))
        d = to_cam_frame(theta, np.stack([np.zeros_like(x), np.zeros_like(x), np.ones_like(x)], -1))
        return Q, d


def densify(path: np.ndarray, radius_mm: float, step_mm: float = POSE_STEP_MM) -> np.ndarray:
    """The poses (X, Y, A) of a path of straight blocks (n, 3), each block split so that no axis
    moves more than `step_mm` between poses (the table at `radius_mm`)."""
    P = np.asarray(path, float)
    if len(P) < 2:
        return P
    d = np.diff(P, axis=0)
    reach = np.max(np.abs(d * [1.0, 1.0, math.radians(radius_mm)]), axis=1)
    counts = np.maximum(1, np.ceil(reach / step_mm).astype(int))
    pieces = [P[i] + np.outer(np.arange(n) / n, d[i]) for i, n in enumerate(counts)]
    return np.vstack(pieces + [P[-1:]])


def flank_targets(g: b.BarrelGeometry, Gn: int) -> tuple[np.ndarray, np.ndarray]:
    """(points (m, 3) [m] in the cam frame, and their (flank, T, l3) labels) of both exact flanks
    of groove Gn over the index and along the roller's contact band, where they lie on the cam
    (Eq 3-21) and no roller of the turret passes through them over the cam's turn: a point
    another roller's groove takes away (where a roller enters or leaves the dwell beside the
    index) is not on the finished cam."""
    tau_0 = float(g.start_angle(Gn))
    T = np.linspace(0.0, 1.0, INDEX_POINTS)[:, None]
    # along the band, and at the effective radius R_c (the book's reference radius, Eq 3-10)
    l3 = np.union1d(np.linspace(*g.contact_band_m, ALONG_POINTS), [g.effective_radius_m])[None, :]
    on = contacts_on_cam(g, T, l3, tau_0)
    points, labels = [], []
    for flank in (b.PRESSING, b.RELEASING):
        P = b.flank_points(g, T, l3, tau_0, flank)
        mask = on[flank]
        TT, LL = np.broadcast_to(T, mask.shape), np.broadcast_to(l3, mask.shape)
        points.append(P[mask])
        labels.append(np.stack([np.full(int(mask.sum()), float(flank)), TT[mask], LL[mask]], -1))
    every, labelled = np.vstack(points), np.vstack(labels)
    Q, d = roller_axes(g)
    # a point of the envelope is at the roller's radius from its own roller, and farther from every
    # other (sampled poses only lengthen the least distance): nearer is inside another's groove
    keep = least_distances(every, Q, d) - g.roller_radius_m > -INSIDE_M
    return every[keep], labelled[keep]


#: How far inside another roller's sweep [m] a flank point is taken as cut away by it.
INSIDE_M = 1e-7


def roller_axes(g: b.BarrelGeometry) -> tuple[np.ndarray, np.ndarray]:
    """(Q, d): the axes of every roller that meets the cam (`BarrelGeometry.grooves`) over the
    cam's turn, index and dwell, in the cam frame, every POSE_STEP_MM at the cam's radius."""
    n = int(math.ceil(2.0 * math.pi * g.outer_radius_m * 1000.0 / POSE_STEP_MM))
    T = np.linspace(0.0, g.turn_T, n + 1)
    Qs, ds = [], []
    for Gn in g.grooves:
        R4 = b.roller_centre(g, T, 0.0, float(g.start_angle(int(Gn))))
        theta = g.index_angle_rad * T
        Qs.append(to_cam_frame(theta, R4))
        ds.append(to_cam_frame(theta, np.broadcast_to([0.0, 0.0, 1.0], R4.shape)))
    return np.vstack(Qs), np.vstack(ds)


def least_distances(points: np.ndarray, Q: np.ndarray, d: np.ndarray) -> np.ndarray:
    """The least distance (m,) from each point to the lines (Q, d), every d normal to the cam
    axis x: a line farther along x than the nearest found cannot be nearer, so each chunk of
    points (taken in the order of x) is measured against the lines within that reach only."""
    order = np.argsort(points[:, 0], kind="stable")
    out = np.full(len(points), np.inf)
    Qx = Q[:, 0]
    for i in range(0, len(order), CHUNK):
        idx = order[i:i + CHUNK]
        P = points[idx]
        # the reach: the least distance from the chunk's middle point, plus the chunk's spread
        mid = P[len(P) // 2]
        w0 = mid - Q
        first = np.sqrt(np.maximum(np.einsum("kj,kj->k", w0, w0) - np.einsum("kj,kj->k", w0, d) ** 2, 0.0)).min()
        reach = first + float(np.ptp(P[:, 0])) + float(np.max(np.linalg.norm(P - mid, axis=1)))
        near = np.abs(Qx - mid[0]) <= reach
        w = P[:, None, :] - Q[near][None, :, :]
        along = np.einsum("pkj,kj->pk", w, d[near])
        dist2 = np.einsum("pkj,pkj->pk", w, w) - along**2
        out[idx] = np.sqrt(np.maximum(dist2.min(axis=1), 0.0))
    return out


def measure(g: b.BarrelGeometry, Gn: int, frame: ProgramFrame, path: np.ndarray, cutter_radius_mm: float) -> dict:
    """The flank error of the cut `path` (X mm, Y mm, A deg) at depth, read back from a program in
    `frame`, against groove Gn's exact flanks: the largest material left and gouge [mm] and where,
    and the largest at the effective radius R_c alone (half the whole length's for an X-A cut,
    whose error grows from the radius it is developed at to the groove bottom)."""
    from .. import progress

    with progress.task("measuring the cut against the exact flanks", total=2) as bar:
        poses = densify(path, g.outer_radius_m * 1000.0)
        Q, d = frame.poses(poses[:, 0], poses[:, 1], poses[:, 2])
        points, labels = flank_targets(g, Gn)
        bar.advance()
        e = least_distances(points, Q, d) - cutter_radius_mm / 1000.0
        bar.advance()
    k = int(np.argmax(np.abs(e)))
    flank, T, l3 = labels[k]
    at_R_c = labels[:, 2] == g.effective_radius_m
    return {
        "flank_error_mm": float(abs(e[k]) * 1000.0),
        "flank_error_at_effective_radius_mm": float(np.abs(e[at_R_c]).max() * 1000.0) if np.any(at_R_c) else None,
        "flank_stock_mm": float(max(e.max(), 0.0) * 1000.0),
        "flank_gouge_mm": float(max(-e.min(), 0.0) * 1000.0),
        "flank_error_at": {"flank": "pressing" if flank == b.PRESSING else "releasing", "T": float(T),
                           "l3_mm": float(l3 * 1000.0)},
        "flank_points": int(len(points)),
    }


def program_frame(g: b.BarrelGeometry, Gn: int, cam_rows: list[dict], table_key: str, radial: bool) -> ProgramFrame:
    """The frame of a program whose cam curve is `cam_rows` (D1 ... F of the node table: X and the
    table angle `table_key`) for groove Gn: D1 is the roller's place at the index's start, X runs
    as the roller's x4 does over the index and the table as the cam angle does. A `radial` cutter
    (the X-A program, on the cam's radius) stands where the roller's axis meets the cam's
    cylinder, atan2(y4, r_c) ahead of the cam angle (where the book's arc correction puts it, Eq
    11-1); the exact program's stands on the roller's axis."""
    tau_0 = float(g.start_angle(Gn))
    start, end = (b.roller_centre(g, T, 0.0, tau_0) for T in (0.0, 1.0))
    first, last = cam_rows[0], cam_rows[-1]
    return ProgramFrame(
        X_start_mm=first["x_mm"], A_start_deg=first[table_key], x_start_m=float(start[0]),
        x_sense=float(end[0] - start[0]) * 1000.0 / (last["x_mm"] - first["x_mm"]),
        angle_sense=math.degrees(g.index_angle_rad) / (last[table_key] - first[table_key]),
        angle_offset_rad=math.atan2(float(start[1]), g.outer_radius_m) if radial else 0.0)


#: How far [mm] a position at depth read back may lie from its node (the words' last digit).
NODE_MM = 1e-3


def verify_exact(text: str, job: BarrelJob, g: b.BarrelGeometry, tool_diameter_mm: float) -> dict:
    """The exact (X-Y-A) program read back (`backplot.axis_positions`): the cut passes through
    every node, its blocks stay within the tolerance of the roller's axis, its flanks (`measure`),
    and LinuxCNC's rs274's reading where it is installed."""
    from .backplot import axis_positions, rs274_positions, rs274_skip_reason

    assert job.exact is not None  # an xya job holds its rows
    rows = job.exact
    want = _distinct([(r["x_mm"], r["y_axis_mm"], r["a_deg"]) for r in rows])
    got = _distinct([(p["X"], p["Y"], p["A"]) for motion, p in axis_positions(text) if p["Z"] < 0])
    radius = g.outer_radius_m * 1000.0
    scale = np.array([1.0, 1.0, math.radians(radius)])  # A developed at the cam's radius
    reached = got.shape == want.shape and bool(np.all(np.abs(got - want) * scale <= NODE_MM))
    Gn = int(g.main_grooves[0])
    frame = program_frame(g, Gn, [r for r in rows if r["section"] == "cam"], "a_deg", radial=False)
    report = {"nodes_reached": reached, "axis_deviation_mm": _axis_deviation(g, Gn, frame, got) if reached else math.inf,
              **measure(g, Gn, frame, got, tool_diameter_mm / 2.0), "rs274": None}
    skipped = rs274_skip_reason("fanuc", False)
    if skipped:
        report["rs274"] = {"skipped": skipped}
    else:
        ok, message, ends = rs274_positions(text, tool_diameter_mm)
        cut = _distinct([(e[0], e[1], e[3]) for e in ends if e[2] < 0])
        same = ok and cut.shape == got.shape and bool(np.all(np.abs(cut - got) * scale <= NODE_MM))
        report["rs274"] = {"accepted": ok, "message": message, "nodes_reached": same}
    return report


def _distinct(points: list[tuple[float, float, float]]) -> np.ndarray:
    """The points (n, 3) without those that repeat the one before (a block of no length)."""
    P = np.array(points, float).reshape(-1, 3)
    keep = np.ones(len(P), bool)
    keep[1:] = np.any(np.abs(np.diff(P, axis=0)) > 1e-9, axis=1)
    return P[keep]


def _axis_deviation(g: b.BarrelGeometry, Gn: int, frame: ProgramFrame, path: np.ndarray) -> float:
    """The largest distance [mm] between the cutter's axis on the program's straight blocks and
    the roller's axis at the same cam angle, over the cam curve (the tolerance's share of
    nc.barrel_exact), in the plane normal to both."""
    from ..nc.barrel_exact import roller_axis_mm

    poses = densify(path, g.outer_radius_m * 1000.0, step_mm=0.01)
    theta = np.radians(frame.angle_sense * (poses[:, 2] - frame.A_start_deg))
    T = theta / g.index_angle_rad
    index = (T >= 0.0) & (T <= 1.0)
    x4, y4 = roller_axis_mm(g, Gn, T[index])
    x = frame.x_start_m * 1000.0 + frame.x_sense * (poses[index, 0] - frame.X_start_mm)
    return float(np.max(np.hypot(x - x4, poses[index, 1] - y4))) if np.any(index) else 0.0


def flank_problem(report: dict, tolerance_mm: float, axes: str, cutter_mm: float, roller_mm: float) -> str | None:
    """Why the cut's flanks fail (None: within `tolerance_mm` of the exact flanks), with the fix."""
    error = report["flank_error_mm"]
    if error <= tolerance_mm:
        return None
    at = report["flank_error_at"]
    what = "material left" if report["flank_stock_mm"] >= report["flank_gouge_mm"] else "a gouge"
    where = f"{at['flank']} flank, T = {at['T']:.3f}, l3 = {at['l3_mm']:.1f} mm"
    at_R_c = report.get("flank_error_at_effective_radius_mm")
    middle = f"; {at_R_c:.3f} mm at the effective radius" if at_R_c is not None else ""
    head = (f"the cut lies {error:.3f} mm off the exact flanks ({what}, {where}{middle}), beyond the groove's "
            f"{tolerance_mm:g} mm")
    if axes == "xa":
        return (head + "; an X-A program cannot follow both flanks where the roller does not stand radial to the cam "
                "(its axis passes the cam axis at b2 cos tau - c): use machining.barrel.axes: xya on a control with a "
                "Y axis (dialect fanuc)")
    if abs(cutter_mm - roller_mm) * 0.5 > tolerance_mm:
        return head + f"; the cutter is {cutter_mm:g} mm against the roller's {roller_mm:g} mm: use the roller's diameter"
    return head + "; use a smaller machining.tolerance_mm"
