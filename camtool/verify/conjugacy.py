"""Conjugacy of a pair of plate cams, checked by simulating the mechanism.

This module does not use the synthesis code. It takes only what a drawing gives: each plate's
closed contour as points, the turret (stops n, rollers per index Gm, pitch radius l, roller
radius r, centre distance c) and the motion the cams are meant to produce. It turns the cams
through a whole revolution and, at each cam angle, finds the follower angles at which every
roller near a plate just touches it: rollers whose clearance grows as the follower advances
bound the follower from below, the others from above. For conjugate cams both bounds meet the
motion law; the largest distance of either bound from the law is `conjugacy_error_deg`.

Distances to a contour are measured to the circle through the three nearest contour points, so
a contour sampled to a chord tolerance is measured to far better than that tolerance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..geometry.design import ParallelDesign
from ..geometry.plane import spikes, turn_angles_deg
from ..motion.laws import MotionLaw


@dataclass
class ConjugacyReport:
    conjugacy_error_deg: float
    min_clearance: float | None  # closest approach of a roller that does not touch (None: no near miss)
    locked: bool  # at every cam angle the follower was held from both sides
    worst_cam_angle_deg: float

    @property
    def problems(self) -> list[str]:
        """Why the simulated mechanism fails: it loses the output during a dwell (the conjugacy
        check)."""
        if self.locked:
            return []
        return ["the simulated mechanism does not hold the output from both sides at every cam angle "
                "(a roller leaves its flank): the plates are not conjugate"]


class _Contour:
    """Signed distance from points to a closed, counter-clockwise contour (outside > 0)."""

    def __init__(self, pts):
        from scipy.spatial import cKDTree

        self.p = np.asarray(pts, dtype=float)
        # boxes left to their split planes (compact_nodes=False): a point a roller radius from a
        # dense contour finds its nearest point five times as fast (the same point), since the
        # search then prunes whole stretches of the curve by their planes
        self.tree = cKDTree(self.p, compact_nodes=False)
        self.n = len(self.p)
        # corners: vertices where the contour turns much more than at both neighbours (the
        # tips where two rollers' paths meet); no circle is fitted across them
        self.corner = spikes(turn_angles_deg(self.p))

    def _segment_distance(self, q, j):
        """Distance from q to the contour between points j and j+1, the contour taken as the
        cubic through points j-1 .. j+2 (chord-length parameter), or the quadratic on the
        smooth side when j or j+1 is a corner; and whether the nearest point lies inside."""
        n = self.n
        P = [self.p[(j + k) % n] for k in (-1, 0, 1, 2)]
        corner_a, corner_b = self.corner[j % n], self.corner[(j + 1) % n]
        # a corner at an end of the segment: do not reach across it
        P[0] = np.where(corner_a[:, None], 2 * P[1] - P[2], P[0])
        P[3] = np.where(corner_b[:, None], 2 * P[2] - P[1], P[3])
        u = [np.zeros(len(q))]
        for k in range(3):
            u.append(u[-1] + np.linalg.norm(P[k + 1] - P[k], axis=1))
        u = np.stack(u, -1)
        P = np.stack(P, 1)  # (m, 4, 2)

        def curve(x):
            # Lagrange cubic through (u_k, P_k) and its first two derivatives at x
            val = np.zeros((len(x), 2))
            d1 = np.zeros((len(x), 2))
            d2 = np.zeros((len(x), 2))
            for k in range(4):
                others = [m for m in range(4) if m != k]
                den = np.prod([u[:, k] - u[:, m] for m in others], axis=0)
                f = [x - u[:, m] for m in others]
                L = f[0] * f[1] * f[2] / den
                L1 = (f[1] * f[2] + f[0] * f[2] + f[0] * f[1]) / den
                L2 = 2.0 * (f[0] + f[1] + f[2]) / den
                val += L[:, None] * P[:, k]
                d1 += L1[:, None] * P[:, k]
                d2 += L2[:, None] * P[:, k]
            return val, d1, d2

        a, b = u[:, 1], u[:, 2]
        chord = P[:, 2] - P[:, 1]
        x = a + (b - a) * np.clip(np.sum((q - P[:, 1]) * chord, axis=1) / np.sum(chord * chord, axis=1), 0, 1)
        for _ in range(8):
            C, C1, C2 = curve(x)
            r = C - q
            f = np.sum(r * C1, axis=1)
            fp = np.sum(C1 * C1, axis=1) + np.sum(r * C2, axis=1)
            x = x - f / np.where(fp == 0, 1.0, fp)
        within = (x >= a - 1e-12 * (b - a)) & (x <= b + 1e-12 * (b - a))
        x = np.clip(x, a, b)
        C, C1, _ = curve(x)
        return np.linalg.norm(C - q, axis=1), within, C, C1

    def signed_distance(self, q, gradient: bool = False):
        """Signed distances of the points q (outside > 0); with `gradient`, also each one's
        derivative in q: the unit vector from the nearest point found to q, signed as the
        distance (the distance to a smooth curve or to a corner point grows along it)."""
        q = np.atleast_2d(q)
        _, i = self.tree.query(q)
        best = np.linalg.norm(q - self.p[i], axis=1)  # the nearest point itself (a corner)
        foot, tangent = self.p[i].copy(), self.p[(i + 1) % self.n] - self.p[(i - 1) % self.n]
        for j in (i - 1, i):
            dist, within, C, C1 = self._segment_distance(q, j)
            take = within & (dist < best)
            best = np.where(take, dist, best)
            foot = np.where(take[:, None], C, foot)
            tangent = np.where(take[:, None], C1, tangent)
        w = q - foot
        side = tangent[:, 0] * w[:, 1] - tangent[:, 1] * w[:, 0]  # > 0: left of the contour, inside
        sign = np.where(side > 0, -1.0, 1.0)
        if not gradient:
            return sign * best
        return sign * best, (sign / np.where(best > 0, best, 1.0))[:, None] * w


def _turret(stops: int, rollers_per_index: int):
    """Angles (at the start of an index) and planes of all Gm*n rollers of the turret.

    The rollers alternate between the two planes at a pitch of tau_h/Gm; at the start of an
    index the first plane's roller stands tau_h/(2 Gm) ahead of the line of centres.
    """
    pitch = 2.0 * math.pi / stops / rollers_per_index
    z = stops * rollers_per_index
    j = np.arange(z)
    return pitch * (0.5 - j), np.where(j % 2 == 0, 1, 2)


def simulate(contour1: ArrayLike, contour2: ArrayLike, stops: int, rollers_per_index: int, center_distance: float,
             pitch_radius: float, roller_radius: float, law: MotionLaw, index_angle_rad: float, steps_per_index: int = 721, dwell_steps: int = 181,
             contact_tol: float | None = None) -> ConjugacyReport:
    """Turn the cams one revolution and measure conjugacy and clearance (lengths in one unit)."""
    c, l, r = center_distance, pitch_radius, roller_radius
    contact_tol = contact_tol if contact_tol is not None else 0.02 * r
    plates = {1: _Contour(contour1), 2: _Contour(contour2)}
    tau_start, plane = _turret(stops, rollers_per_index)
    tau_h = 2.0 * math.pi / stops
    per_turn = 2 if rollers_per_index == 1 else 1
    cycle = 2.0 * math.pi / per_turn
    # cam angles and the follower angle the law asks for
    T = np.linspace(0.0, 1.0, steps_per_index)
    dwell = np.linspace(index_angle_rad, cycle, dwell_steps + 2)[1:-1]
    alphas, taus = [], []
    for k in range(per_turn):
        alphas.append(k * cycle + index_angle_rad * T)
        taus.append(k * tau_h + tau_h * law(T).S)
        alphas.append(k * cycle + dwell)
        taus.append(np.full(dwell.shape, (k + 1) * tau_h))
    alpha, tau_law = np.concatenate(alphas), np.concatenate(taus)

    def clearance(tau_follower):
        """Clearance [n_alpha, n_rollers] of every roller to its plane's plate, and its
        derivative in the follower angle (the distance's gradient along the roller centre's
        velocity l (sin tau, -cos tau), turned into the cam frame)."""
        tau = tau_start[None, :] + tau_follower[:, None]
        bx, by = c - l * np.cos(tau), -l * np.sin(tau)
        vx, vy = l * np.sin(tau), -l * np.cos(tau)
        ca, sa = np.cos(alpha)[:, None], np.sin(alpha)[:, None]
        x, y = ca * bx - sa * by, sa * bx + ca * by  # into the cam frame
        u, v = ca * vx - sa * vy, sa * vx + ca * vy
        out, rate = np.empty(tau.shape), np.empty(tau.shape)
        for p in (1, 2):
            m = plane == p
            q = np.stack([x[:, m].ravel(), y[:, m].ravel()], -1)
            d, grad = plates[p].signed_distance(q, gradient=True)
            out[:, m] = (d - r).reshape(len(alpha), -1)
            rate[:, m] = (grad[:, 0] * u[:, m].ravel() + grad[:, 1] * v[:, m].ravel()).reshape(len(alpha), -1)
        return out, rate

    g0, slope = clearance(tau_law)
    # a flank whose normal nearly passes through the follower centre (pressure angle near 90 deg)
    # does not hold the follower; it is not counted as a bound
    holds = np.abs(slope) > math.cos(math.radians(88.0)) * l
    near = (np.abs(g0) < contact_tol) & holds
    root = tau_law[:, None] - g0 / np.where(holds, slope, 1.0)
    below = near & (slope > 0)
    above = near & (slope < 0)
    lo = np.where(below, root, -np.inf).max(axis=1)
    hi = np.where(above, root, np.inf).min(axis=1)
    locked = bool(np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)))
    err = np.maximum(np.abs(lo - tau_law), np.abs(hi - tau_law))
    worst = int(np.argmax(np.where(np.isfinite(err), err, np.inf)))
    # near misses: local minima of a roller's clearance that stay above the contact tolerance
    gm = g0
    local = (gm[1:-1] < gm[:-2]) & (gm[1:-1] < gm[2:]) & (gm[1:-1] > contact_tol)
    misses = gm[1:-1][local]
    return ConjugacyReport(
        float(np.degrees(err.max())) if locked else math.inf,
        float(misses.min()) if misses.size else None,
        locked,
        float(np.degrees(alpha[worst])),
    )


def simulate_design(design: ParallelDesign) -> ConjugacyReport | None:
    """`simulate` over a designed pair of plates (geometry.design.ParallelDesign) from their
    contours; None when a plate is not closed, so that there is no mechanism to run."""
    if not all(p.closed for p in design.plates):
        return None
    g, mm = design.geometry, 1000.0
    return simulate(
        design.contours[1] * mm, design.contours[2] * mm, g.stops, g.rollers_per_index, g.center_distance_m * mm,
        g.pitch_radius_m * mm, g.roller_radius_m * mm, g.law, g.index_angle_rad,
    )
