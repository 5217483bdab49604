"""Where and how the rollers touch the plates: pressure angle and torque sense (book 3.3.1 (3)).

For a contact on a plate piece, the force on the roller acts along the normal from the cam to
the roller centre. Its angle to the roller's direction of travel (perpendicular to the follower
arm) is the pressure angle; the sign of its moment about the follower centre says whether the
flank drives the follower forward (positive torque) or holds it back (negative), Fig 3-10, 3-14.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .parallel import ParallelGeometry, Piece, Plate, offset_points, roller_centre
from .plane import rotations


@dataclass
class Contacts:
    """Samples of every contact of both plates over one index and the dwell that follows."""

    plate: np.ndarray  # plate number
    roller: np.ndarray
    kind: np.ndarray  # "index" or "dwell"
    T: np.ndarray  # index time of the sample (dwell samples: cam angle fraction of the cycle > 1)
    pressure_angle_rad: np.ndarray
    torque_sign: np.ndarray  # +1 drives, -1 holds back
    cam_angle_rad: np.ndarray  # cam angle (cycle-relative) of the sample


def _piece_contacts(g: ParallelGeometry, piece: Piece, n: int):
    p = piece.path
    t = np.linspace(piece.t0, piece.t1, n)
    _, normal, _ = offset_points(g, p, t)
    if p.kind == "dwell":
        alpha = t
        tau = np.full_like(t, p.tau0)
        cyc = (t - p.index * g.cycle_angle_rad) / g.index_angle_rad  # > 1 in the dwell
    else:
        alpha = p.index * g.cycle_angle_rad + g.index_angle_rad * t
        tau = p.tau0 + g.output_angle_rad * g.law(t).S
        cyc = t
    u = np.einsum("...ij,...j->...i", rotations(-alpha), normal)  # to the fixed frame
    B = roller_centre(tau, g.center_distance_m, g.pitch_radius_m)
    arm = B - np.array([g.center_distance_m, 0.0])
    travel = np.stack([np.sin(tau), -np.cos(tau)], -1)  # d B / d tau, unit
    cosphi = np.abs(np.sum(u * travel, axis=-1))
    phi = np.arccos(np.clip(cosphi, 0.0, 1.0))
    moment = arm[..., 0] * u[..., 1] - arm[..., 1] * u[..., 0]
    return phi, np.sign(moment), cyc, alpha - p.index * g.cycle_angle_rad


def contacts(g: ParallelGeometry, plates: tuple[Plate, Plate], samples_per_piece: int = 2001) -> Contacts:
    cols: dict[str, list] = {k: [] for k in ("plate", "roller", "kind", "T", "phi", "sign", "alpha")}
    for plate in plates:
        for piece in plate.pieces:
            if piece.path.index != 0:
                continue  # the other half of a half-turn cam repeats the first
            phi, sign, T, alpha = _piece_contacts(g, piece, samples_per_piece)
            cols["plate"].append(np.full(len(phi), plate.number))
            cols["roller"].append(np.full(len(phi), piece.path.roller))
            cols["kind"].append(np.full(len(phi), piece.path.kind))
            cols["T"].append(T)
            cols["phi"].append(phi)
            cols["sign"].append(sign)
            cols["alpha"].append(alpha)
    cat = {k: np.concatenate(v) for k, v in cols.items()}
    return Contacts(cat["plate"], cat["roller"], cat["kind"], cat["T"], cat["phi"], cat["sign"], cat["alpha"])


def governing_pressure_angle(c: Contacts, grid: int = 1001) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """At each index time, the smallest |pressure angle| among the flanks of each torque sense
    in contact (the follower runs on the flank with the smaller angle, book 3.3.1 (3)).

    Returns T, angle of the positive-torque flank, angle of the negative one (nan: none in contact).
    """
    T = np.linspace(0.0, 1.0, grid)
    out = {+1: np.full(grid, np.nan), -1: np.full(grid, np.nan)}
    idx = c.kind == "index"
    for sign in (+1, -1):
        m = idx & (c.torque_sign == sign)
        for plate in (1, 2):
            for roller in np.unique(c.roller[m & (c.plate == plate)]):
                sel = m & (c.plate == plate) & (c.roller == roller)
                t, ph = c.T[sel], c.pressure_angle_rad[sel]
                order = np.argsort(t)
                t, ph = t[order], ph[order]
                inside = (T >= t[0]) & (T <= t[-1])
                vals = np.interp(T[inside], t, ph)
                cur = out[sign][inside]
                out[sign][inside] = np.where(np.isnan(cur), vals, np.minimum(cur, vals))
    return T, out[+1], out[-1]


def dwell_pressure_angle(stops: int, rollers_per_index: int, c: float, l: float) -> float:
    """psi_0 at the dwell: tan psi_0 = ((l/c) - cos tau_0)/(-sin tau_0), tau_0 of roller 1 (Eq 3-7)."""
    tau0 = 2.0 * math.pi / stops / rollers_per_index * 0.5
    return abs(math.atan(((l / c) - math.cos(tau0)) / (-math.sin(tau0))))
