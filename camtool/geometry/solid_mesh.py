"""What the solids of the right-angle cams share (book 3.3.4, 3.3.6): a blank less the tubes
that the cutter, playing the roller, sweeps along each thread, as closed triangle meshes in the
cam frame (SI), carved with manifold3d.

A thread's tube is a ring (the groove's cross-section, counter-clockwise seen along the motion)
at each instant of the turns it runs, joined ring to ring and capped by a fan at each end, which
lies off the cam.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class BodyMesh:
    """A closed, consistently wound triangle mesh [m], outward normals."""

    vertices: np.ndarray  # (N, 3)
    faces: np.ndarray  # (M, 3) vertex indices, counter-clockwise seen from outside
    volume_m3: float
    tolerance_m: float  # how far the facets may lie from the true surfaces (shared as CHORD_SHARE, SIMPLIFY_SHARE)
    x_range_m: tuple[float, float]  # the blank's ends along the cam axis


#: How many times as finely as the cam's arc alone asks the index is sampled (for the law and the
#: flanks' curvature).
INDEX_FACTOR = 3
#: The mesh tolerance spent: each of the two samplings (along the motion, across the flank) may
#: sag by CHORD_SHARE of it, and collapsing the boolean's slivers may move a surface by
#: SIMPLIFY_SHARE of it; together, the whole.
CHORD_SHARE = 0.35
SIMPLIFY_SHARE = 0.3


def chord_of(tolerance_m: float) -> float:
    """How far each sampling of a solid may sag from the true surface, for a mesh tolerance."""
    return CHORD_SHARE * tolerance_m


def chord_steps(radius: float, span: float, tolerance: float) -> int:
    """Chords that follow an arc of `radius` over the angle `span` within `tolerance`."""
    step = 2.0 * math.acos(max(-1.0, 1.0 - tolerance / radius))
    return max(2, int(math.ceil(span / step)))


def turn_samples(radius: float, index_angle: float, turn_T: float, tolerance: float) -> np.ndarray:
    """T over one index and its dwell (the last T of the turn left out: it is the next index's
    first), for a flank that turns with the cam about its axis at up to `radius` and along the
    law; the index is sampled INDEX_FACTOR times as finely as the arc alone asks, for the law."""
    n_index = INDEX_FACTOR * chord_steps(radius, index_angle, tolerance)
    n_dwell = chord_steps(radius, 2.0 * math.pi - index_angle, tolerance)
    return np.concatenate([np.linspace(0.0, 1.0, n_index + 1), np.linspace(1.0, turn_T, n_dwell + 1)[1:-1]])


@dataclass(frozen=True)
class Section:
    """The groove's cross-section at each of n instants T, in the cam frame, as four runs that
    make a ring (counter-clockwise seen along the motion), each (n, k, 3) and each starting where
    the one before ends: across the `bottom` from the releasing flank to the pressing one, up the
    `pressing` flank, across the `top`, down the `releasing` flank. `rim` is the angle about the
    roller axis (0 to pi) that parameterises the bottom and the top, `along` the place along the
    roller that parameterises the pressing flank, increasing from the bottom up (l3 on a barrel
    cam, -r2 on a roller-gear one)."""

    bottom: np.ndarray
    pressing: np.ndarray
    top: np.ndarray
    releasing: np.ndarray
    rim: np.ndarray
    along: np.ndarray

    @property
    def runs(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        return self.bottom, self.pressing, self.top, self.releasing

    @property
    def parameters(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Each run's parameter across the section, increasing along it: the rim angle, `along`,
        the rim angle, and -along (the releasing flank runs down from the top)."""
        return self.rim, self.along, self.rim, -self.along[::-1]

    def ring(self) -> np.ndarray:
        """The four runs joined, each run's last point left to the next: (n, ring, 3)."""
        return np.concatenate([run[:, :-1] for run in self.runs], axis=1)


@dataclass(frozen=True)
class GrooveModel:
    """A right-angle cam's grooves as a fit of its faces needs them (fitting.groove_surfaces):
    each thread's chain of rollers, their start angles, the section at instants T (`section(T,
    tau_0, rim_steps, flank_samples)`), the exact flanks over (T, along) (`flank_points(T, along,
    tau_0, flank)`, Eq 3-21 or 3-33), and where a point is on the cam."""

    chains: list[list[int]]
    start_angle: Callable[[int], float]
    section: Callable[[np.ndarray, float, int, int], Section]
    flank_points: Callable[[np.ndarray, np.ndarray, float, int], np.ndarray]
    on_cam: Callable[[np.ndarray], np.ndarray]
    roller_radius_m: float
    index_angle_rad: float
    flank_samples: int

    @classmethod
    def of(cls, g: Any, chains: list[list[int]], section: Callable[..., Section],
           flank_points: Callable[[Any, np.ndarray, np.ndarray, float, int], np.ndarray],
           on_cam: Callable[[np.ndarray], np.ndarray], flank_samples: int) -> GrooveModel:
        """The model of a family's geometry `g` (its start angles, roller radius and index
        angle), its threads' chains, its `section(g, T, tau_0, rim_steps, k)` and
        `flank_points(g, T, along, tau_0, flank)`."""
        return cls(chains=chains, start_angle=lambda Gn: float(g.start_angle(Gn)),
                   section=lambda T, tau_0, rim_steps, k: section(g, T, tau_0, rim_steps, k),
                   flank_points=lambda T, along, tau_0, flank: flank_points(g, T, along, tau_0, flank),
                   on_cam=on_cam, roller_radius_m=g.roller_radius_m, index_angle_rad=g.index_angle_rad,
                   flank_samples=flank_samples)


def closed_tube(rings: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The closed tube through rings (n, k, 3), each joined to the next and both ends capped by a
    fan about the end ring's centroid, wound with outward normals."""
    n, k = rings.shape[:2]
    V = np.concatenate([rings.reshape(-1, 3), rings[0].mean(0)[None], rings[-1].mean(0)[None]])
    idx = np.arange(n * k).reshape(n, k)
    a, b = idx[:-1], idx[1:]
    c, d = np.roll(b, -1, axis=1), np.roll(a, -1, axis=1)
    faces = [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3),
             np.stack([np.full(k, n * k), idx[0], np.roll(idx[0], -1)], -1),
             np.stack([np.full(k, n * k + 1), np.roll(idx[-1], -1), idx[-1]], -1)]
    F = np.concatenate(faces)
    return V, (F if signed_volume(V, F) > 0 else F[:, ::-1])


def signed_volume(V: np.ndarray, F: np.ndarray) -> float:
    """The volume a closed mesh encloses, positive where its normals point out."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.sum(np.einsum("ij,ij->i", a, np.cross(b, c))) / 6.0)


def tube_solid(V: np.ndarray, F: np.ndarray) -> Any:
    """A thread's tube as a manifold3d solid; ValueError where it does not close as one (a flank
    that folds over: undercut)."""
    import manifold3d as m3

    solid = m3.Manifold(m3.Mesh64(vert_properties=np.ascontiguousarray(V, dtype=np.float64),
                                  tri_verts=np.ascontiguousarray(F, dtype=np.uint32)))
    if solid.status() != m3.Error.NoError:
        raise ValueError(f"the groove does not close as a solid ({solid.status().name}): a flank folds over")
    return solid


def carve(blank: Any, tubes: list, tolerance_m: float, x_range_m: tuple[float, float]) -> BodyMesh:
    """The blank (a manifold3d solid) less the tubes. The boolean leaves slivers where the flanks
    meet the blank at a glancing angle; collapsing edges shorter than SIMPLIFY_SHARE of the
    tolerance removes them (FreeCAD then finds the mesh free of self-intersections) and moves no
    surface by more than that."""
    import manifold3d as m3

    body = m3.Manifold.batch_boolean([blank, *tubes], m3.OpType.Subtract).simplify(SIMPLIFY_SHARE * tolerance_m)
    mesh = body.to_mesh64()
    return BodyMesh(vertices=np.asarray(mesh.vert_properties, dtype=float)[:, :3],
                    faces=np.asarray(mesh.tri_verts, dtype=np.int64), volume_m3=float(body.volume()),
                    tolerance_m=tolerance_m, x_range_m=x_range_m)


def facing(faces: np.ndarray, points: np.ndarray, axis: np.ndarray, offset: int) -> np.ndarray:
    """The facets of a flank strip (vertex indices from `offset`) wound so that their normals point
    from the flank towards the roller's axis (the point of it beside each vertex), out of the
    material."""
    local = faces - offset
    p0, p1, p2 = points[local[:, 0]], points[local[:, 1]], points[local[:, 2]]
    normal = np.cross(p1 - p0, p2 - p0)
    inwards = np.einsum("ij,ij->i", normal, axis[local].mean(1) - (p0 + p1 + p2) / 3.0) > 0.0
    return np.where(inwards[:, None], faces, faces[:, ::-1])


@dataclass(frozen=True)
class FlankMesh:
    """Both flanks of every groove on the cam, index and dwell, as an open triangle mesh [m] in
    the cam frame: each facet's normal points out of the material, into the groove (towards the
    roller's axis)."""

    vertices: np.ndarray  # (N, 3)
    faces: np.ndarray  # (M, 3)


def flank_strips(flanks: list[tuple[np.ndarray, np.ndarray, np.ndarray]]) -> FlankMesh:
    """One mesh of flank strips, each given as (P, axis, on): its points (nT, k, 3) over the
    instants and across the flank, the roller axis point beside each, and whether the flank is on
    the cam at each instant (a strip joins two instants both on it; the rest is left out)."""
    V, F, n = [], [], 0
    for P, axis, on in flanks:
        idx = n + np.arange(P.shape[0] * P.shape[1]).reshape(P.shape[:2])
        keep = on[:-1] & on[1:]
        a, c = idx[:-1][keep], idx[1:][keep]
        quads = [np.stack([a[:, :-1], c[:, :-1], c[:, 1:]], -1), np.stack([a[:, :-1], c[:, 1:], a[:, 1:]], -1)]
        faces = np.concatenate([q.reshape(-1, 3) for q in quads])
        V.append(P.reshape(-1, 3))
        F.append(facing(faces, P.reshape(-1, 3), axis.reshape(-1, 3), n))
        n += P.shape[0] * P.shape[1]
    used, faces = np.unique(np.concatenate(F), return_inverse=True)  # the instants off the cam left out
    return FlankMesh(vertices=np.concatenate(V)[used], faces=faces.reshape(-1, 3))
