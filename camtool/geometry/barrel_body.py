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
import numpy as np

from . import barrel as b
from . import solid_mesh
from .solid_mesh import BodyMesh, FlankMesh, GrooveModel, Section, chord_steps, closed_tube, tube_solid


#: Samples of l3 along each flank (nearly straight lines along the roller).
FLANK_SAMPLES = 17


def turn_samples(g: b.BarrelGeometry, tolerance: float) -> np.ndarray:
    """T over one index and its dwell (solid_mesh.turn_samples): the flank turns with the cam
    about its axis at up to r_c + b6."""
    return solid_mesh.turn_samples(g.outer_radius_m + g.roller_radius_m, g.index_angle_rad, g.turn_T, tolerance)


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


def section(g: b.BarrelGeometry, T: np.ndarray, tau_0: float, rim_steps: int,
            flank_samples: int = FLANK_SAMPLES, top: float | None = None) -> Section:
    """The groove's cross-section at each T of roller tau_0 (moving frame, then turned into the
    cam frame), parameterised across the flanks by l3. The flanks run from the tip's l3 to a roller radius beyond the cylinder (the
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
    return Section(bottom=bottom, pressing=pressing, top=top_run, releasing=releasing, rim=rim, along=l3)


def groove_solid(g: b.BarrelGeometry, chain: list[int], T: np.ndarray,
                 tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """The closed tube of one thread's groove: its rings over the turns of the chain, joined, and
    capped at both ends by a fan about each end ring's centroid (the ends lie off the cam)."""
    rim_steps = chord_steps(g.roller_radius_m, math.pi, tolerance)  # the tip's rim, half round
    rings = [section(g, T, float(g.start_angle(Gn)), rim_steps).ring() for Gn in chain]
    # the last station reached
    rings.append(section(g, np.array([g.turn_T]), float(g.start_angle(chain[-1])), rim_steps).ring())
    return closed_tube(np.concatenate(rings))


def cam_body(g: b.BarrelGeometry, tolerance_m: float) -> BodyMesh:
    """The cam: a cylinder of radius r_c along x, a roller radius beyond the groove at each end,
    less the groove of every thread (manifold3d). ValueError where a groove does not close as a
    solid: a flank that folds over (undercut)."""
    import manifold3d as m3

    chord = solid_mesh.chord_of(tolerance_m)  # each sampling's sag (solid_mesh.CHORD_SHARE)
    T = turn_samples(g, chord)
    grooves, xs = [], []
    for chain in threads(g):
        V, F = groove_solid(g, chain, T, chord)
        grooves.append(tube_solid(V, F))
        xs.append(V[np.hypot(V[:, 1], V[:, 2]) <= g.outer_radius_m, 0])
    x = np.concatenate(xs)
    x_lo, x_hi = float(x.min()) - g.roller_radius_m, float(x.max()) + g.roller_radius_m
    segments = chord_steps(g.outer_radius_m, 2.0 * math.pi, chord)
    blank = m3.Manifold.cylinder(x_hi - x_lo, g.outer_radius_m, g.outer_radius_m, segments).rotate([0.0, 90.0, 0.0])
    return solid_mesh.carve(blank.translate([x_lo, 0.0, 0.0]), grooves, tolerance_m, (x_lo, x_hi))


def flank_mesh(g: b.BarrelGeometry, tolerance_m: float) -> FlankMesh:
    """The flanks R8 (Eq 3-21) of the grooves that meet the cam, over the whole turn, each from the
    groove bottom's l3 up to its outer edge on the cylinder (Eq 3-22), sampled as the solid is
    (`turn_samples`, FLANK_SAMPLES along l3). Instants where a flank is not on the cam are left
    out, so each flank is one or more strips."""
    chord = solid_mesh.chord_of(tolerance_m)
    T = np.append(turn_samples(g, chord), g.turn_T)
    tip = g.outer_radius_m - g.groove_depth_m
    share = np.linspace(0.0, 1.0, FLANK_SAMPLES)
    strips = []
    for Gn in (int(k) for k in g.grooves):
        tau_0 = float(g.start_angle(Gn))
        for flank in (b.PRESSING, b.RELEASING):
            edge = b.outer_edge_l3(g, T, tau_0, flank)
            on = np.isfinite(edge) & (edge > tip)
            l3 = tip + (np.where(on, edge, tip) - tip)[:, None] * share[None, :]
            P = b.flank_points(g, T[:, None], l3, tau_0, flank)  # (nT, k, 3)
            axis = b.to_cam_frame(g.index_angle_rad * T[:, None],
                                  b.roller_centre(g, T[:, None], l3, tau_0))  # the roller axis beside each point
            strips.append((P, axis, on))
    return solid_mesh.flank_strips(strips)


def groove_model(g: b.BarrelGeometry) -> GrooveModel:
    """The barrel cam's grooves as the B-rep fit takes them (fitting.groove_surfaces)."""
    return GrooveModel.of(g, threads(g), section, b.flank_points,
                          lambda P: np.hypot(P[..., 1], P[..., 2]) <= g.outer_radius_m, FLANK_SAMPLES)
