"""The solid of a right-angle cam (barrel or roller gear) checked by simulation, sharing no code
with its synthesis: the turret's roller cylinders are carried through a whole cam turn (from
Eq 3-8, 3-9 and 3-13, or 3-32, and the motion law alone) and measured against the triangle mesh
of the cam by casting rays (manifold3d). Each kind says where its rollers stand and where its
cam has flanks (verify.barrel_sim, verify.roller_gear_sim).

At each cam angle every roller is put where the turret holds it, in the cam's frame. From points
of its axis along the stretch in the groove, rays go out all round: a surface of the cam closer
than the roller's radius is a penetration (its depth), and an axis point inside the material is
one of a whole radius. A roller in the groove must touch a flank on each side (the groove is the
roller's width): the gap is how far the flank lies beyond the roller's surface along the two
directions normal to the roller's motion, where the flank is on the cam. The roller nearest the
line of centres, which carries the load, must find a flank on both sides at every cam angle;
another may find none within reach on one side, where on a turret of several threads the groove
of the roller beside it has taken that flank away, and is not in contact there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..motion.laws import MotionLaw

#: How far beyond the roller's surface the rays look for a flank, in tolerances: a flank not
#: found within it is reported as a gap of that much.
REACH_TOLERANCES = 10.0
#: Rays round the roller at each point of its axis, and points along the axis.
RAYS = 24
AXIS_POINTS = 7


@dataclass(frozen=True, kw_only=True)
class Turret:
    """What a simulation knows of the mechanism (SI): the turret and the cam's motion. A kind
    adds where its rollers' axes stand (`axes`), the stretch of the axis in the groove (`along`)
    and where its cam has flanks (`away`, `flank_here`)."""

    stops: int
    threads: int
    index_angle_rad: float
    center_distance_m: float
    pitch_radius_m: float
    roller_radius_m: float
    law: MotionLaw
    hand: str

    def roller_numbers(self) -> np.ndarray:
        """Every roller's number Gn (Eq 3-9, 3-32), all round the turret about the line of centres."""
        rollers = self.threads * self.stops
        return np.arange(1, rollers + 1) - rollers // 2

    def roller_angles(self, theta: float) -> np.ndarray:
        """Every roller's turret angle tau [rad] from the line of centres at cam angle theta (one
        index over theta_h from theta = 0, then the dwell): Eq 3-9 and 3-13 (3-32, 3-31)."""
        tau_h = 2.0 * math.pi / self.stops * (1.0 if self.hand == "right" else -1.0)
        T = min(theta / self.index_angle_rad, 1.0)
        return tau_h / self.threads * (self.roller_numbers() - 2.5) + tau_h * float(self.law(np.array([T])).S[0])

    def axes(self, theta: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every roller's axis, cam frame, at cam angle theta: a point of it (N, 3) and its
        direction (N, 3) or (3,), the place s along it measured from that point, and the rollers'
        turret angles."""
        raise NotImplementedError

    def along(self, tolerance: float) -> np.ndarray:
        """The places s along the axis from which the rays go out: the roller's stretch in the
        groove, a tolerance clear of the groove's bottom."""
        raise NotImplementedError

    def away(self, origins: np.ndarray) -> bool:
        """Whether a roller whose axis points are `origins` is away from the cam (not simulated)."""
        raise NotImplementedError

    def flank_here(self, touch: np.ndarray, tolerance: float) -> bool:
        """Whether the cam has a flank at a point of the roller's surface: on the cam, a tolerance
        clear of its edges."""
        raise NotImplementedError


@dataclass(frozen=True)
class SimulationReport:
    max_gap_m: float  # the largest gap between a flank and a roller in the groove
    max_penetration_m: float  # the deepest the cam's surface reaches into a roller
    positions: int  # cam angles simulated
    contacts: int  # roller positions that met a flank on both sides

    def as_dict(self) -> dict:
        return {"max_gap_mm": self.max_gap_m * 1000.0, "max_penetration_mm": self.max_penetration_m * 1000.0,
                "positions": self.positions, "contacts": self.contacts}


def simulate(vertices: np.ndarray, faces: np.ndarray, turret: Turret, tolerance: float,
             positions: int = 360) -> SimulationReport:
    """Carry every roller through one cam turn (`positions` cam angles) against the mesh."""
    import manifold3d as m3

    t = turret
    cam = m3.Manifold(m3.Mesh64(vert_properties=np.ascontiguousarray(vertices, dtype=np.float64),
                                tri_verts=np.ascontiguousarray(faces, dtype=np.uint32)))
    b6 = t.roller_radius_m
    reach = b6 + REACH_TOLERANCES * tolerance
    along = t.along(tolerance)
    beta = np.linspace(0.0, 2.0 * math.pi, RAYS, endpoint=False)
    gap = depth = 0.0
    contacts = 0
    step = 1e-4  # of cam angle, for the roller's direction of motion
    for theta in np.linspace(0.0, 2.0 * math.pi, positions, endpoint=False):
        C, D, tau = t.axes(theta)
        carrier = int(np.argmin(np.abs(np.remainder(tau + math.pi, 2.0 * math.pi) - math.pi)))
        ahead, D_ahead, _ = t.axes(theta + step)
        D, D_ahead = np.broadcast_to(D, C.shape), np.broadcast_to(D_ahead, C.shape)
        for k in range(len(C)):
            d = D[k]
            origins = C[k] + along[:, None] * d
            if t.away(origins):
                continue
            a = np.cross(d, [1.0, 0.0, 0.0])
            if np.linalg.norm(a) < 1e-6:  # an axis along the cam's
                a = np.cross(d, [0.0, 1.0, 0.0])
            a /= np.linalg.norm(a)
            b = np.cross(d, a)
            met = [False, False]
            for s, O in zip(along, origins):
                motion = ahead[k] + s * D_ahead[k] - O  # of this point of the axis, against the cam
                motion -= (motion @ d) * d
                n = np.cross(d, motion / np.linalg.norm(motion))  # the flanks are met along +/- n
                for e in np.cos(beta)[:, None] * a + np.sin(beta)[:, None] * b:
                    hit = _first_hit(cam, O, e, reach)
                    if hit is not None and hit[1] < 0:  # the ray leaves material: the axis is inside it
                        depth = max(depth, b6)
                    elif hit is not None and hit[0] < b6:
                        depth = max(depth, b6 - hit[0])
                for side, e in enumerate((n, -n)):
                    if not t.flank_here(O + b6 * e, tolerance):
                        continue  # no flank there: off the cam, or below the groove
                    hit = _first_hit(cam, O, e, reach)
                    if hit is None and k != carrier:
                        continue  # no flank on this side: the groove beside it took it away
                    gap = max(gap, (hit[0] if hit is not None else reach) - b6)
                    met[side] = met[side] or hit is not None
            contacts += all(met)
    return SimulationReport(gap, depth, positions, contacts)


#: Hits along a ray this close together [m] are one: a ray grazing an edge of the mesh meets it as
#: an entry and an exit at the same point, which cancel.
GRAZE_M = 1e-9


def _first_hit(cam, origin: np.ndarray, direction: np.ndarray, reach: float) -> tuple[float, int] | None:
    """(distance, crossing) of the first surface a ray from `origin` meets within `reach`: +1 where
    it enters the material, -1 where it leaves it; a graze (an entry and an exit at one point) is
    no surface."""
    hits = sorted((float(np.linalg.norm(np.asarray(h.position) - origin)), int(h.crossing))
                  for h in cam.ray_cast(origin.tolist(), (origin + reach * direction).tolist()))
    i = 0
    while i < len(hits):
        j = i
        while j + 1 < len(hits) and hits[j + 1][0] - hits[i][0] <= GRAZE_M:
            j += 1
        crossing = sum(c for _, c in hits[i:j + 1])
        if crossing:
            return hits[i][0], (1 if crossing > 0 else -1)
        i = j + 1
    return None
