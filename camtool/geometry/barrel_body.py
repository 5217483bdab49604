"""The solid of a barrel cam: the cylinder blank less its groove (book 3.3.4), as a closed
triangle mesh in the cam frame (SI).

The groove is what the cutter (the roller's size, its flat tip at the groove bottom's
l3 = r_c - depth, 3.3.4 (2)) sweeps as a roller runs through the grooves Gn, Gn + Gm, ... one index
after another, each index followed by its dwell. Its boundary is the envelope of the cutter:
- the flanks, the envelope of its side: R8 = E^{i(-theta)}(R4 +/- B6) (Eq 3-21), exactly;
- the bottom, the envelope of its tip. A point of the tip moves against the cam along the
  roller axis at -theta' y (Eq 3-17: only the cam's turn has a component along k), so across the
  tip, on each chord along the motion, the envelope is where y = 0, or the chord's end nearest to
  it: where the roller axis passes beside the cam axis (y4 != 0) the bottom dips below the line
  between the two bottom edges, towards the cam axis.
The cross-section at each T is a ring (across the bottom, up the pressing flank to beyond the
cylinder, across the top, down the releasing flank); the rings make a closed tube per thread,
and manifold3d takes the tubes from the blank, so trimming every flank at the cylinder where
Eq 3-22 puts its outer edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import barrel as b


@dataclass(frozen=True)
class BodyMesh:
    """A closed, consistently wound triangle mesh [m], outward normals."""

    vertices: np.ndarray  # (N, 3)
    faces: np.ndarray  # (M, 3) vertex indices, counter-clockwise seen from outside
    volume_m3: float
    tolerance_m: float  # how far the facets may lie from the true surfaces (each sampling takes half)
    x_range_m: tuple[float, float]  # the blank's ends along the cam axis


#: How many times as finely as the cam's arc alone asks the index is sampled (for the law and the
#: flanks' curvature).
INDEX_FACTOR = 3
#: Samples of l3 along each flank (nearly straight lines along the roller).
FLANK_SAMPLES = 17
#: The share of the mesh tolerance within which the boolean's slivers are collapsed.
SIMPLIFY_SHARE = 20


def chord_steps(radius: float, span: float, tolerance: float) -> int:
    """Chords that follow an arc of `radius` over the angle `span` within `tolerance`."""
    step = 2.0 * math.acos(max(-1.0, 1.0 - tolerance / radius))
    return max(2, int(math.ceil(span / step)))


def turn_samples(g: b.BarrelGeometry, tolerance: float) -> np.ndarray:
    """T over one index and its dwell (the last T of the turn left out: it is the next index's
    first). The flank turns with the cam about its axis (radius up to r_c + b6) and along the
    law; the index is sampled three times as finely as the arc alone asks, for the law."""
    r = g.outer_radius_m + g.roller_radius_m
    n_index = INDEX_FACTOR * chord_steps(r, g.index_angle_rad, tolerance)
    n_dwell = chord_steps(r, 2.0 * math.pi - g.index_angle_rad, tolerance)
    return np.concatenate([np.linspace(0.0, 1.0, n_index + 1), np.linspace(1.0, g.turn_T, n_dwell + 1)[1:-1]])


def threads(g: b.BarrelGeometry) -> list[list[int]]:
    """The grooves that meet the cam (`BarrelGeometry.grooves`) chained by thread: a roller in
    groove Gn goes on to Gn + Gm. Each chain has one groove more at each end, off the cam, so that
    the tube's ends lie outside the blank."""
    Gn = [int(k) for k in g.grooves]
    out = []
    for j in range(g.threads):
        chain = [k for k in Gn if (k - Gn[0]) % g.threads == j]
        out.append([chain[0] - g.threads, *chain, chain[-1] + g.threads])
    return out


@dataclass(frozen=True)
class Section:
    """The groove's cross-section at each of n instants T, in the cam frame, as four runs that
    make a ring (counter-clockwise seen along the motion), each (n, k, 3) and each starting where
    the one before ends: across the `bottom` from the releasing flank to the pressing one, up the
    `pressing` flank, across the `top`, down the `releasing` flank. `rim` is the angle about the
    roller axis (0 to pi) that parameterises the bottom and the top, `l3` the flanks' (Eq 3-21)."""

    bottom: np.ndarray
    pressing: np.ndarray
    top: np.ndarray
    releasing: np.ndarray
    rim: np.ndarray
    l3: np.ndarray

    @property
    def runs(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        return self.bottom, self.pressing, self.top, self.releasing

    @property
    def parameters(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Each run's parameter across the section, increasing along it: the rim angle, l3, the
        rim angle, and -l3 (the releasing flank runs down from the top)."""
        return self.rim, self.l3, self.rim, -self.l3[::-1]

    def ring(self) -> np.ndarray:
        """The four runs joined, each run's last point left to the next: (n, ring, 3)."""
        return np.concatenate([run[:, :-1] for run in self.runs], axis=1)


def section(g: b.BarrelGeometry, T: np.ndarray, tau_0: float, rim_steps: int,
            flank_samples: int = FLANK_SAMPLES, top: float | None = None) -> Section:
    """The groove's cross-section at each T of roller tau_0 (moving frame, then turned into the
    cam frame). The flanks run from the tip's l3 to a roller radius beyond the cylinder (the
    boolean trims them where Eq 3-22 puts the outer edge); the bottom is the tip's envelope."""
    tip = g.outer_radius_m - g.groove_depth_m
    top = g.outer_radius_m + 2.0 * g.roller_radius_m if top is None else top
    l3 = np.linspace(tip, top, flank_samples)
    TT = T[:, None]
    centre = b.roller_centre(g, TT, l3[None, :], tau_0)
    B6 = b.contact_offset(g, TT, l3[None, :], tau_0, b.PRESSING)
    P, Q = centre + B6, centre - B6  # the pressing and the releasing flank (Eq 3-21)
    # across the tip from Q (u = -1) to P (u = 1), evenly in the angle about the roller axis
    rim = np.linspace(0.0, math.pi, rim_steps + 1)
    u = -np.cos(rim)[None, :, None]
    e = b.contact_offset(g, TT, tip, tau_0, b.PRESSING) / g.roller_radius_m  # B6 / b6 at the tip, (n, 1, 3)
    v = b.path_velocity(g, TT, tip, tau_0)
    v[..., 2] = 0.0
    v = v / np.linalg.norm(v, axis=-1, keepdims=True)  # the motion in the roller's section
    centre_line = b.roller_centre(g, TT, tip, tau_0) + u * g.roller_radius_m * e
    w = g.roller_radius_m * np.sqrt(np.clip(1.0 - u[..., 0] ** 2, 0.0, None))  # half the chord along v
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -centre_line[..., 1] / v[..., 1]  # where the chord crosses y = 0
    t = np.clip(np.where(np.isfinite(t), t, 0.0), -w, w)
    t[:, [0, -1]] = 0.0  # the chord's ends are the flanks' bottom edges
    across = centre_line + t[..., None] * v
    C_top = b.roller_centre(g, TT, top, tau_0)
    e_top = b.contact_offset(g, TT, top, tau_0, b.PRESSING) / g.roller_radius_m
    over = C_top + u[:, ::-1] * g.roller_radius_m * e_top  # P to Q at the top
    over[:, 0], over[:, -1] = P[:, -1], Q[:, -1]
    theta = g.index_angle_rad * TT
    bottom, pressing, top_run, releasing = (b.to_cam_frame(theta, run) for run in (across, P, over, Q[:, ::-1]))
    return Section(bottom=bottom, pressing=pressing, top=top_run, releasing=releasing, rim=rim, l3=l3)


def groove_solid(g: b.BarrelGeometry, chain: list[int], T: np.ndarray,
                 tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """The closed tube of one thread's groove: its rings over the turns of the chain, joined, and
    capped at both ends by a fan about each end ring's centroid (the ends lie off the cam)."""
    rim_steps = chord_steps(g.roller_radius_m, math.pi, tolerance)  # the tip's rim, half round
    rings = [section(g, T, float(g.start_angle(Gn)), rim_steps).ring() for Gn in chain]
    # the last station reached
    rings.append(section(g, np.array([g.turn_T]), float(g.start_angle(chain[-1])), rim_steps).ring())
    R = np.concatenate(rings)  # (n, k, 3)
    n, k = R.shape[:2]
    V = np.concatenate([R.reshape(-1, 3), R[0].mean(0)[None], R[-1].mean(0)[None]])
    idx = np.arange(n * k).reshape(n, k)
    a, b_ = idx[:-1], idx[1:]
    c, d = np.roll(b_, -1, axis=1), np.roll(a, -1, axis=1)
    faces = [np.stack([a, b_, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3),
             np.stack([np.full(k, n * k), idx[0], np.roll(idx[0], -1)], -1),
             np.stack([np.full(k, n * k + 1), np.roll(idx[-1], -1), idx[-1]], -1)]
    F = np.concatenate(faces)
    return V, (F if _signed_volume(V, F) > 0 else F[:, ::-1])


def _signed_volume(V: np.ndarray, F: np.ndarray) -> float:
    a, b_, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.sum(np.einsum("ij,ij->i", a, np.cross(b_, c))) / 6.0)


def cam_body(g: b.BarrelGeometry, tolerance_m: float) -> BodyMesh:
    """The cam: a cylinder of radius r_c along x, a roller radius beyond the groove at each end,
    less the groove of every thread (manifold3d). ValueError where a groove does not close as a
    solid: a flank that folds over (undercut)."""
    import manifold3d as m3

    chord = tolerance_m / 2.0  # each sampling's sag; where two meet, their sum stays within the tolerance
    T = turn_samples(g, chord)
    grooves, xs = [], []
    for chain in threads(g):
        V, F = groove_solid(g, chain, T, chord)
        solid = m3.Manifold(m3.Mesh64(vert_properties=np.ascontiguousarray(V, dtype=np.float64),
                                      tri_verts=np.ascontiguousarray(F, dtype=np.uint32)))
        if solid.status() != m3.Error.NoError:
            raise ValueError(f"the groove does not close as a solid ({solid.status().name}): a flank folds over")
        grooves.append(solid)
        xs.append(V[np.hypot(V[:, 1], V[:, 2]) <= g.outer_radius_m, 0])
    x = np.concatenate(xs)
    x_lo, x_hi = float(x.min()) - g.roller_radius_m, float(x.max()) + g.roller_radius_m
    segments = chord_steps(g.outer_radius_m, 2.0 * math.pi, chord)
    blank = m3.Manifold.cylinder(x_hi - x_lo, g.outer_radius_m, g.outer_radius_m, segments).rotate([0.0, 90.0, 0.0])
    body = m3.Manifold.batch_boolean([blank.translate([x_lo, 0.0, 0.0]), *grooves], m3.OpType.Subtract)
    # the boolean leaves slivers where the flanks meet the cylinder at a glancing angle; collapsing
    # edges shorter than a twentieth of the tolerance removes them (FreeCAD then finds the mesh free
    # of self-intersections) and moves no surface by more than that
    body = body.simplify(tolerance_m / SIMPLIFY_SHARE)
    mesh = body.to_mesh64()
    return BodyMesh(vertices=np.asarray(mesh.vert_properties, dtype=float)[:, :3],
                    faces=np.asarray(mesh.tri_verts, dtype=np.int64), volume_m3=float(body.volume()),
                    tolerance_m=tolerance_m, x_range_m=(x_lo, x_hi))


@dataclass(frozen=True)
class FlankMesh:
    """Both flanks of every groove on the cam, index and dwell, as an open triangle mesh [m] in
    the cam frame: each facet's normal points out of the material, into the groove (towards the
    roller's axis)."""

    vertices: np.ndarray  # (N, 3)
    faces: np.ndarray  # (M, 3)


def flank_mesh(g: b.BarrelGeometry, tolerance_m: float) -> FlankMesh:
    """The flanks R8 (Eq 3-21) of the grooves that meet the cam, over the whole turn, each from the
    groove bottom's l3 up to its outer edge on the cylinder (Eq 3-22), sampled as the solid is
    (`turn_samples`, FLANK_SAMPLES along l3). Instants where a flank is not on the cam are left
    out, so each flank is one or more strips."""
    chord = tolerance_m / 2.0
    T = np.append(turn_samples(g, chord), g.turn_T)
    tip = g.outer_radius_m - g.groove_depth_m
    share = np.linspace(0.0, 1.0, FLANK_SAMPLES)
    V, F, n = [], [], 0
    for Gn in (int(k) for k in g.grooves):
        tau_0 = float(g.start_angle(Gn))
        for flank in (b.PRESSING, b.RELEASING):
            edge = b.outer_edge_l3(g, T, tau_0, flank)
            on = np.isfinite(edge) & (edge > tip)
            l3 = tip + (np.where(on, edge, tip) - tip)[:, None] * share[None, :]
            P = b.flank_points(g, T[:, None], l3, tau_0, flank)  # (nT, k, 3)
            axis = b.to_cam_frame(g.index_angle_rad * T[:, None],
                                  b.roller_centre(g, T[:, None], l3, tau_0))  # the roller axis beside each point
            idx = n + np.arange(P.shape[0] * P.shape[1]).reshape(P.shape[:2])
            keep = on[:-1] & on[1:]  # a strip between two instants both on the cam
            a, c = idx[:-1][keep], idx[1:][keep]
            quads = [np.stack([a[:, :-1], c[:, :-1], c[:, 1:]], -1), np.stack([a[:, :-1], c[:, 1:], a[:, 1:]], -1)]
            faces = np.concatenate([q.reshape(-1, 3) for q in quads])
            V.append(P.reshape(-1, 3))
            F.append(_towards(faces, P.reshape(-1, 3), axis.reshape(-1, 3), n))
            n += P.shape[0] * P.shape[1]
    faces = np.concatenate(F)
    used, faces = np.unique(faces, return_inverse=True)  # the instants off the cam left out
    return FlankMesh(vertices=np.concatenate(V)[used], faces=faces.reshape(-1, 3))


def _towards(faces: np.ndarray, points: np.ndarray, axis: np.ndarray, offset: int) -> np.ndarray:
    """The facets wound so that their normals point from the flank towards the roller's axis."""
    local = faces - offset
    p0, p1, p2 = points[local[:, 0]], points[local[:, 1]], points[local[:, 2]]
    normal = np.cross(p1 - p0, p2 - p0)
    inwards = np.einsum("ij,ij->i", normal, axis[local].mean(1) - (p0 + p1 + p2) / 3.0) > 0.0
    return np.where(inwards[:, None], faces, faces[:, ::-1])
