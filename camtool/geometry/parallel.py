"""Synthesis of the conjugate plate cams of a parallel indexer (book 3.3.1, chapter 8).

Frame: cam centre O = (0, 0), follower (turret) centre at (c, 0). A roller at follower angle tau
(measured at the follower centre from the line towards the cam, counter-clockwise) sits at
B = (c - l cos tau, -l sin tau). The follower turns counter-clockwise, the cam clockwise
(Eq 3-2..3-4: with the follower counter-clockwise the cam angle is negative). A point fixed in
space appears in the cam's own frame rotated counter-clockwise by the cam angle alpha:
X = R(alpha) B.

Rollers: Eq 3-1 gives the start angles tau_0 = tau_h/Gm (1.5 - Gn), Gn = 1 .. Gm + 2; odd rollers
run on plate 1 ("outer cam"), even ones on plate 2. During an index each roller moves
tau = tau_0 + tau_h S(T) while the cam turns theta_h T (Eq 3-2); during the dwell the rollers
rest in their slots and trace circles in the cam frame.

Profile: every roller centre path is offset by the roller radius towards the cam body, along
the left normal of its path (Eq 8-10..8-15; the path runs counter-clockwise about the cam
centre, so its left normal points into the body). A plate's working contour is the inner
(polar lower) envelope of its offset paths: where two paths cross, each is trimmed at the
crossing, the "relay" of rollers of Fig 3-9 and 8-4. Everything is vectorised over T.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..arrays import Floats

from ..errors import BadInput
from ..motion.laws import MotionLaw
from .plane import is_ccw, three_point_curvature


def start_angles(stops: int, rollers_per_index: int) -> np.ndarray:
    """tau_0 of rollers Gn = 1 .. Gm + 2 [rad] (Eq 3-1, Eq 3-3: tau_h = 2 pi / n)."""
    tau_h = 2.0 * math.pi / stops
    Gn = np.arange(1, rollers_per_index + 3)
    return tau_h / rollers_per_index * (1.5 - Gn)


def roller_centre(tau: Floats, c: float, l: float) -> np.ndarray:
    """Roller centre in the fixed frame for follower angles tau: (c - l cos tau, -l sin tau)."""
    tau = np.asanyarray(tau, dtype=float)
    return np.stack([c - l * np.cos(tau), -l * np.sin(tau)], -1)


@dataclass(frozen=True)
class ParallelGeometry:
    """The data of one parallel indexer, SI units."""

    stops: int  # n
    rollers_per_index: int  # Gm
    index_angle_rad: float  # theta_h, cam angle of one index
    center_distance_m: float  # c
    pitch_radius_m: float  # l
    roller_radius_m: float  # r
    law: MotionLaw

    @property
    def output_angle_rad(self) -> float:
        return 2.0 * math.pi / self.stops  # tau_h (Eq 3-3)

    @property
    def indexes_per_turn(self) -> int:
        """2 for the half-turn type (Gm = 1), else 1 (book 3.3.1 (1))."""
        return 2 if self.rollers_per_index == 1 else 1

    @property
    def cycle_angle_rad(self) -> float:
        return 2.0 * math.pi / self.indexes_per_turn


@dataclass
class RollerPath:
    """One roller's centre path in the cam frame over a parameter interval.

    kind "index": parameter T in [0, 1] of index k; kind "dwell": parameter is the cam angle.
    """

    plate: int
    roller: int  # global roller number (Gn + k Gm)
    kind: str
    index: int  # k, which index of the turn
    tau0: float  # follower angle at the start (index) or of the slot (dwell)
    t0: float
    t1: float


def path_points(g: ParallelGeometry, p: RollerPath, t: Floats) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Roller centre X, dX/dt, d2X/dt2 in the cam frame at parameters t (vectorised)."""
    Xx, Xy, dXx, dXy, d2Xx, d2Xy = _path_components(g, p, t)
    return np.stack([Xx, Xy], -1), np.stack([dXx, dXy], -1), np.stack([d2Xx, d2Xy], -1)


def _path_components(g: ParallelGeometry, p: RollerPath, t: Floats) -> tuple[np.ndarray, ...]:
    """`path_points` by components: X_x, X_y, dX_x, dX_y, d2X_x, d2X_y."""
    t = np.asanyarray(t, dtype=float)
    c, l = g.center_distance_m, g.pitch_radius_m
    base = p.index * g.cycle_angle_rad
    if p.kind == "dwell":  # the centre B held, turned by alpha = t: a circle about the cam centre
        held = np.full(1, p.tau0)
        Bx, By = (c - l * np.cos(held))[0], (-l * np.sin(held))[0]
        ca, sa = np.cos(t), np.sin(t)
        Xx, Xy = ca * Bx - sa * By, sa * Bx + ca * By
        return Xx, Xy, -Xy, Xx, -Xx, -Xy
    k = g.law(np.clip(t, 0.0, 1.0))
    alpha = base + g.index_angle_rad * t
    tau = p.tau0 + g.output_angle_rad * k.S
    dtau = g.output_angle_rad * k.v
    d2tau = g.output_angle_rad * k.a
    dalpha = g.index_angle_rad
    # B = roller_centre(tau) = (c - l cos tau, -l sin tau), its derivatives in tau, and each
    # turned by alpha, written out by components (2 x 2 matrices per sample cost more)
    cos_t, sin_t = np.cos(tau), np.sin(tau)
    Bx, By = c - l * cos_t, -l * sin_t
    Btx, Bty = l * sin_t, -l * cos_t  # dB/dtau
    dBx, dBy = Btx * dtau, Bty * dtau
    d2Bx = l * cos_t * dtau**2 + Btx * d2tau
    d2By = l * sin_t * dtau**2 + Bty * d2tau
    ca, sa = np.cos(alpha), np.sin(alpha)
    Xx, Xy = ca * Bx - sa * By, sa * Bx + ca * By
    Rx, Ry = ca * dBx - sa * dBy, sa * dBx + ca * dBy  # R dB
    return (Xx, Xy, dalpha * -Xy + Rx, dalpha * Xx + Ry,  # dX = dalpha X turned by +90 deg + R dB
            -(dalpha**2) * Xx + 2.0 * dalpha * -Ry + (ca * d2Bx - sa * d2By),
            -(dalpha**2) * Xy + 2.0 * dalpha * Rx + (sa * d2Bx + ca * d2By))


def offset_points(g: ParallelGeometry, p: RollerPath, t: Floats) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Contact point on the cam (the roller centre moved by r along the left normal),
    the unit normal pointing from the cam into the roller, and the path's signed curvature
    (positive when it turns towards the cam body)."""
    _, P, normal, kappa, _ = _offset(g, p, t)
    return P, normal, kappa


def _offset(g: ParallelGeometry, p: RollerPath, t):
    """The roller centre X, `offset_points` and dP/dt = dX/dt (1 - r kappa), the contact curve's
    own derivative."""
    Xx, Xy, dXx, dXy, d2Xx, d2Xy = _path_components(g, p, t)
    speed = np.sqrt(dXx * dXx + dXy * dXy)
    ux, uy = dXx / speed, dXy / speed  # the left normal: u turned by +90 deg, (-u_y, u_x)
    kappa = (dXx * d2Xy - dXy * d2Xx) / speed**3
    r = g.roller_radius_m
    shrink = 1.0 - r * kappa
    return (np.stack([Xx, Xy], -1), np.stack([Xx - r * uy, Xy + r * ux], -1), np.stack([uy, -ux], -1), kappa,
            np.stack([dXx * shrink, dXy * shrink], -1))


def paths(g: ParallelGeometry) -> list[RollerPath]:
    """Every roller path of one cam turn: index paths and dwell arcs, with their plate."""
    tau0 = start_angles(g.stops, g.rollers_per_index)
    Gm = g.rollers_per_index
    z = g.stops * Gm  # rollers on the turret
    out = []
    for k in range(g.indexes_per_turn):
        base = k * g.cycle_angle_rad
        for i, t0 in enumerate(tau0):
            if i >= z:  # with few stops Eq 3-1 counts a roller twice (n = 1: Gn = 5 is Gn = 1)
                break
            m = i + 1 + k * Gm  # global roller number
            plate = 1 if m % 2 == 1 else 2
            out.append(RollerPath(plate, m, "index", k, float(t0), 0.0, 1.0))
            out.append(
                RollerPath(plate, m, "dwell", k, float(t0 + g.output_angle_rad),
                     base + g.index_angle_rad, base + g.cycle_angle_rad)
            )
    return out


# The cam body ----------------------------------------------------------------------------------


@dataclass
class Piece:
    """A trimmed part of one path that belongs to a plate's working contour."""

    path: RollerPath
    t0: float
    t1: float


@dataclass
class Plate:
    """One plate's working contour, counter-clockwise about the cam centre, as trimmed path pieces.

    open_body : the swept paths of the plate do not enclose the cam centre (they do not meet).
    self_crossings : (roller, parameter) where one roller's offset crosses itself on the
        contour, so that the contour has a corner inside one path (an undercut, 3.2.2).
    covers_centre : the rollers sweep over the cam centre, so there is no body at all.
    largest_step_m : the largest distance from the end of a piece to the start of the next;
        zero but for rounding where every crossing was solved.
    """

    number: int
    pieces: list[Piece]
    open_body: bool = False
    self_crossings: list[tuple[int, float]] = field(default_factory=list)
    covers_centre: bool = False
    largest_step_m: float = 0.0  # largest distance between the end of a piece and the start of the next

    @property
    def closed(self) -> bool:
        return bool(self.pieces) and not self.open_body and not self.covers_centre


_MAX_STEP_M = 0.5e-3  # longest chord of a sampled contour, whatever its curvature
#: Most points a sampled piece of a plate contour may have (the spec's `points` allows as many).
MAX_CONTOUR_POINTS = 200_000
_PATH_SAMPLES = 4001  # samples of each roller path for the topology of the body (docs/performance.md)
_MEET_M = 1e-14  # Newton's method stops when two offsets are this close
#: Two offsets this close [m] meet: where they touch tangentially (a path's end on another's
#: offset, or on the circle of the dwell arcs) Newton's method converges slowly and stalls, by
#: rounding, some 1e-9 m apart. No more than the finest chord tolerance a spec may ask (1e-5 mm),
#: a hundredth of the default 0.001 mm.
TOUCH_M = 1e-8
_JOINT_M = 1e-9  # two paths whose ends are this close continue each other (a dwell into an index)


def _offset_and_tangent(g: ParallelGeometry, p: RollerPath, t):
    """Contact point P and dP/dt of the offset of a path."""
    _, P, _, _, dP = _offset(g, p, t)
    return P, dP


def _crossings(g: ParallelGeometry, pairs) -> list[tuple[float, float, bool]]:
    """For each (pa, ta, pb, tb): the parameters where the offsets of paths pa and pb (or of one
    path at two parameters) meet, by Newton's method from the nearby start (ta, tb), vectorised
    over the pairs of the same two paths, and whether they were found (else the start is kept). A
    path that continues into the next one (the end of a dwell is the start of the next index)
    meets it at the joint."""
    out: list = [None] * len(pairs)
    groups: dict = {}
    for m, (pa, _, pb, _) in enumerate(pairs):
        groups.setdefault((id(pa), id(pb)), []).append(m)
    for members in groups.values():
        pa, pb = pairs[members[0]][0], pairs[members[0]][2]
        start = np.array([[pairs[m][1], pairs[m][3]] for m in members], dtype=float)
        lo, hi = np.array([pa.t0, pb.t0]), np.array([pa.t1, pb.t1])
        joint = np.zeros(len(members), bool)
        continues = False  # pa's end is pb's start
        if pa is not pb:
            Pa_end, _ = _offset_and_tangent(g, pa, np.array([pa.t1]))
            Pb_start, _ = _offset_and_tangent(g, pb, np.array([pb.t0]))
            continues = bool(np.linalg.norm(Pa_end[0] - Pb_start[0]) < _JOINT_M)
            if continues:
                # the offsets touch there tangentially, where Newton's method only halves its
                # error at each step: the joint is taken as it is
                joint = (hi[0] - start[:, 0] < 0.01 * (hi[0] - lo[0])) & (start[:, 1] - lo[1] < 0.01 * (hi[1] - lo[1]))
        x = start.copy()
        for _ in range(40 if not joint.all() else 0):
            Pa, dPa = _offset_and_tangent(g, pa, x[:, 0])
            Pb, dPb = _offset_and_tangent(g, pb, x[:, 1])
            F = Pa - Pb
            if np.all(np.linalg.norm(F, axis=1) < _MEET_M):
                break
            det = -dPa[:, 0] * dPb[:, 1] + dPb[:, 0] * dPa[:, 1]
            ok = np.abs(det) > 1e-300
            safe = np.where(ok, det, 1.0)
            # solve [dPa, -dPb] (da, db) = F by Cramer's rule
            da = (-F[:, 0] * dPb[:, 1] + dPb[:, 0] * F[:, 1]) / safe
            db = (dPa[:, 0] * F[:, 1] - dPa[:, 1] * F[:, 0]) / safe
            x = np.clip(x - np.where(ok[:, None], np.stack([da, db], -1), 0.0), lo, hi)
        Pa, _ = _offset_and_tangent(g, pa, x[:, 0])
        Pb, _ = _offset_and_tangent(g, pb, x[:, 1])
        met = np.linalg.norm(Pa - Pb, axis=1) < TOUCH_M
        if pa is pb:  # one offset meets itself trivially at ta = tb: that is no crossing
            met &= np.abs(x[:, 0] - x[:, 1]) > 1e-6 * (pa.t1 - pa.t0)
        if continues:
            # Newton's method heading for the joint, where the offsets touch tangentially, stalls
            # short of it (its error halves until rounding stops it, some 1e-9 m off): what it
            # heads for is the joint, wherever in the paths' parameters the sampled start lay
            span = hi - lo
            before = np.linalg.norm((start - [pa.t1, pb.t0]) / span, axis=1)
            after = np.linalg.norm((x - [pa.t1, pb.t0]) / span, axis=1)
            joint |= after < 1e-3 * before
        x = np.where(met[:, None], x, start)  # no crossing found near the start: keep the sampled one
        x[joint] = [pa.t1, pb.t0]
        for m, xy, found in zip(members, x, met | joint):
            out[m] = (float(xy[0]), float(xy[1]), bool(found))
    return out


def _unswept(g: ParallelGeometry, p: RollerPath, ta: float, tb: float, plate_paths, centres, ts) -> bool:
    """Whether the offset of path p between ta and tb lies on the body's boundary: no roller of
    the plate reaches into it by more than TOUCH_M (inside a loop of a self-crossing offset its
    own roller does)."""
    _, q, _, _, _ = _offset(g, p, np.linspace(ta, tb, 9)[1:-1])
    path, t = _nearest_parameter(q, centres, ts)
    X = np.array([path_points(g, plate_paths[i], np.array([ti]))[0][0] for i, ti in zip(path, t)])
    return bool(np.all(np.linalg.norm(q - X, axis=1) >= g.roller_radius_m - TOUCH_M))


def _nearest_parameter(q, centres, ts):
    """For points q, the index of the sampled centre path X(t) nearest to each and the parameter of
    the nearest point on it, projected onto the two segments at the nearest sample."""
    from scipy.spatial import cKDTree

    n = len(ts[0])
    X, T = np.concatenate(centres), np.concatenate(ts)
    # the boundary's points lie a roller radius from the centre paths: a tree left to its split
    # planes (compact_nodes=False) prunes stretches of a path by them, and finds the same sample
    # several times as fast (as in verify.conjugacy)
    _, k = cKDTree(X, compact_nodes=False).query(q)
    path = k // n
    best, t_best = np.full(len(q), np.inf), T[k]
    for lo in (k - 1, k):
        ok = (lo >= path * n) & (lo + 1 < (path + 1) * n)
        a = np.where(ok, lo, k)
        b = np.where(ok, lo + 1, k)
        d = X[b] - X[a]
        u = np.clip(np.sum((q - X[a]) * d, axis=1) / np.maximum(np.sum(d * d, axis=1), 1e-300), 0.0, 1.0)
        dist = np.linalg.norm(X[a] + u[:, None] * d - q, axis=1)
        take = ok & (dist < best)
        best = np.where(take, dist, best)
        t_best = np.where(take, T[a] + u * (T[b] - T[a]), t_best)
    return path, t_best


def envelope(g: ParallelGeometry, plate: int) -> Plate:
    """The working contour of `plate`: the boundary of its cam body, the region about the cam
    centre that no roller of the plate sweeps (each roller a disc of radius r moving along its
    path, Eq 3-1..3-4).

    The body's topology comes from the union of the swept bands (shapely), each path sampled
    densely; every point of its boundary is then assigned to the offset of one path, and the
    pieces are trimmed exactly where two offsets, or two parts of one offset, cross. Nothing
    assumes that the contour is star-shaped about the centre, so a hook (a stretch whose polar
    angle runs backwards) is contour like any other stretch.
    """
    import shapely

    mm = 1000.0
    r = g.roller_radius_m
    plate_paths = [p for p in paths(g) if p.plate == plate]
    ts, centres, offsets, bands = [], [], [], []
    for p in plate_paths:
        t = np.linspace(p.t0, p.t1, _PATH_SAMPLES)
        X, P, _, _, _ = _offset(g, p, t)
        ts.append(t)
        centres.append(X)
        offsets.append(P)
        bands.append(shapely.buffer(shapely.LineString(X * mm), r * mm, quad_segs=16))
    swept = shapely.union_all(bands)
    centre = shapely.Point(0.0, 0.0)
    result = Plate(plate, [])
    if swept.intersects(centre):
        result.covers_centre = True
        return result
    ring = None
    for poly in getattr(swept, "geoms", [swept]):
        for hole in poly.interiors:
            if shapely.Polygon(hole).contains(centre):
                ring = np.asarray(hole.coords)[:-1] / mm
    if ring is None:
        result.open_body = True
        return result
    if not is_ccw(ring):  # counter-clockwise about the centre
        ring = ring[::-1]

    # each ring vertex lies at r from the centre path that makes it and farther from the others:
    # the nearest centre sample names the path, a projection onto its two segments the parameter
    path_of, t_of = _nearest_parameter(ring, centres, ts)
    # arc length along each offset, to tell a smooth run from a jump across a loop of the offset
    arc = [np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))]) for P in offsets]
    s_of = np.empty(len(ring))
    spacing = np.empty(len(ring))
    for i in range(len(plate_paths)):
        m = path_of == i
        s_of[m] = np.interp(t_of[m], ts[i], arc[i])
        spacing[m] = np.interp(t_of[m], ts[i][1:], np.diff(arc[i]))
    nxt = np.roll(np.arange(len(ring)), -1)
    chord = np.linalg.norm(ring[nxt] - ring, axis=1)
    path_step = np.array([(p.t1 - p.t0) / (_PATH_SAMPLES - 1) for p in plate_paths])
    same = path_of == path_of[nxt]
    dt = (t_of[nxt] - t_of) / path_step[path_of]
    along = np.abs(s_of[nxt] - s_of) <= 3.0 * chord + 2.0 * np.maximum(spacing, spacing[nxt])
    smooth = same & (dt > -0.5) & along
    # runs: chains of smooth steps, each (first vertex, last vertex); a run that does not advance
    # (a lone vertex at a crossing, or a stretch where the ring follows a roller's path backwards
    # past a cusp of its pitch curve, an undercut) is no piece of the contour
    back = same & (dt <= -0.5)
    back_starts = np.nonzero(back & np.roll(back, -1) & np.roll(back, -2) & ~np.roll(back, 1))[0]
    result.self_crossings.extend((plate_paths[path_of[a]].roller, float(t_of[a])) for a in back_starts)
    ends = np.nonzero(~smooth)[0]
    if len(ends) == 0:
        raise ValueError(f"plate {plate}: the contour follows one offset all round")
    n = len(ring)
    runs = [((ends[m - 1] + 1) % n, e) for m, e in enumerate(ends)]
    runs = [(a, e) for a, e in runs if t_of[e] - t_of[a] > 0.5 * path_step[path_of[a]]]
    if not runs:
        raise ValueError(f"plate {plate}: no stretch of the contour follows a roller path forwards")
    pairs = [(plate_paths[path_of[e]], t_of[e], plate_paths[path_of[runs[(m + 1) % len(runs)][0]]],
              t_of[runs[(m + 1) % len(runs)][0]]) for m, (_, e) in enumerate(runs)]
    cuts = _crossings(g, pairs)  # (t where run m ends, t where run m + 1 starts, solved)
    for m, (pa, ta, pb, tb) in enumerate(pairs):
        # two runs of one offset, the second later along it, with no crossing between them: one
        # run that vertices of other offsets broke, offsets that lie on it to rounding (the start
        # of an index leaves the circle of the dwell arcs tangentially); where no roller sweeps
        # the stretch between them, the piece goes on through it
        if pa is pb and not cuts[m][2] and tb > ta and _unswept(g, pa, ta, tb, plate_paths, centres, ts):
            cuts[m] = (ta, ta, True)
    pieces = [[path_of[runs[(m + 1) % len(runs)][0]], cuts[m][1], cuts[(m + 1) % len(runs)][0]]
              for m in range(len(runs))]
    # drop the empty pieces that two nearly coincident crossings leave, and join what they split
    tiny = 1e-9 * path_step
    pieces = [pc for pc in pieces if pc[2] - pc[1] > tiny[pc[0]]]
    merged: list[list] = []
    for pc in pieces:
        if merged and merged[-1][0] == pc[0] and abs(merged[-1][2] - pc[1]) <= tiny[pc[0]]:
            merged[-1][2] = pc[2]
        else:
            merged.append(pc)
    if len(merged) > 1 and merged[0][0] == merged[-1][0] and abs(merged[-1][2] - merged[0][1]) <= tiny[merged[0][0]]:
        merged[0][1] = merged.pop()[1]
    for m, (i, t0, t1) in enumerate(merged):
        following = merged[(m + 1) % len(merged)]
        if following[0] == i and len(merged) > 1:
            result.self_crossings.append((plate_paths[i].roller, t1))
        result.pieces.append(Piece(plate_paths[i], t0, t1))
        end, _ = _offset_and_tangent(g, plate_paths[i], np.array([t1]))
        start, _ = _offset_and_tangent(g, plate_paths[following[0]], np.array([following[1]]))
        result.largest_step_m = max(result.largest_step_m, float(np.linalg.norm(end[0] - start[0])))
    return result


def synthesise(g: ParallelGeometry) -> tuple[Plate, Plate]:
    """Both plates' working contours."""
    return envelope(g, 1), envelope(g, 2)


#: Points along a piece for its length and curvature, before it is sampled to a tolerance.
PIECE_SURVEY_POINTS = 2001


def _survey(g: ParallelGeometry, piece: Piece) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A piece's parameters at PIECE_SURVEY_POINTS, its contact points there and their chords."""
    t = np.linspace(piece.t0, piece.t1, PIECE_SURVEY_POINTS)
    P, _, _ = offset_points(g, piece.path, t)
    return t, P, np.linalg.norm(np.diff(P, axis=0), axis=1)


def sample_piece(g: ParallelGeometry, piece: Piece, chord_tolerance_m: float, min_points: int = 8) -> np.ndarray:
    """Parameters along a piece such that the chord sag stays below the tolerance.

    The sag of a chord of length s on a curve of radius rho is s^2 / (8 rho); the step is set
    from the largest curvature of the piece (sampled densely first).
    """
    t, P, seg = _survey(g, piece)
    length = float(seg.sum())
    # curvature of the contact curve from three-point circles
    kappa = float(np.max(np.abs(three_point_curvature(P[:-2], P[1:-1], P[2:])))) if len(P) > 2 else 0.0
    step = math.sqrt(8.0 * chord_tolerance_m / kappa) if kappa > 0 else length
    step = min(step, _MAX_STEP_M)
    n = max(min_points, int(math.ceil(length / step)) + 1)
    if n > MAX_CONTOUR_POINTS:
        raise BadInput(
            f"cam.chord_tolerance_mm: a piece of the contour would need {n} points at chords of "
            f"{chord_tolerance_m * 1000:.3g} mm (at most {MAX_CONTOUR_POINTS}); allow at least "
            f"{chord_tolerance_m * 1000 * (n / MAX_CONTOUR_POINTS) ** 2:.2g} mm, or give cam.points"
        )
    return _even_params(t, seg, n)


def _even_params(t: np.ndarray, seg: np.ndarray, n: int) -> np.ndarray:
    """n parameters spread evenly by arc length over a piece's survey (`_survey`)."""
    s = np.concatenate([[0.0], np.cumsum(seg)])
    return np.interp(np.linspace(0.0, s[-1], n), s, t)


def contour_points(g: ParallelGeometry, plate: Plate, chord_tolerance_m: float | None,
                   count: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The closed working contour of a plate as points (counter-clockwise, not repeated at the
    end), with the piece index of each point: sampled to a chord tolerance, or `count` points
    spread evenly by arc length."""
    pts, which = [], []
    pieces = [p for p in plate.pieces if p.t1 - p.t0 > 1e-15]
    surveys = [_survey(g, p) for p in pieces] if count else []
    lengths = [float(seg.sum()) for _, _, seg in surveys]
    for i, piece in enumerate(pieces):
        if count:
            t = _even_params(surveys[i][0], surveys[i][2], max(3, int(round(count * lengths[i] / sum(lengths)))) + 1)
        else:
            assert chord_tolerance_m is not None  # a chord tolerance or a count
            t = sample_piece(g, piece, chord_tolerance_m)
        P, _, _ = offset_points(g, piece.path, t[:-1])
        pts.append(P)
        which.append(np.full(len(P), i))
    return np.concatenate(pts), np.concatenate(which)
