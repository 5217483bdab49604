"""The solid of a roller-gear cam: the globoidal blank less the grooves between its ribs (book
3.3.6), as a closed triangle mesh in the cam frame (SI).

The blank is the body of revolution about the cam axis of the region between its end faces
(|x| <= length / 2) and its globoidal surface, the waist circle of radius r2c = c1 - r_c about the
turret axis (RollerGearGeometry.blank_radius). A groove is what the cutter (the roller's size,
its flat end at the roller's outer end, r2 = r2u) sweeps as a roller runs through the ribs' gaps
Gn, Gn + Gm, ... one index after another, each index followed by its dwell. Its boundary is the
envelope of the cutter:
- the flanks, the envelope of its side: R8 = E^{i(-theta)}(R4 +/- B6) (Eq 3-33), exactly;
- the bottom, the envelope of its end (the book: the concave edge of the rib's foot is the
  envelope of the cutter's outer end, r2 = r2u). A point a k + b w of the end disc, w = k x u2,
  moves against the cam along the roller axis at a theta' cos tau_p - b tau' (from Eq 3-35), so
  the disc touches the envelope along the diameter where that vanishes; across the disc, on each
  chord normal to B6, the bottom is where the chord meets that diameter, or the chord's end
  nearest to it.
The cross-section at each T is a ring (across the bottom, up the pressing flank to beyond the
globoid, across the top, down the releasing flank); the rings make a closed tube per thread,
and manifold3d takes the tubes from the blank, so trimming every flank where Eq 3-37 puts its
outer edge.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from . import roller_gear as rg
from . import solid_mesh
from .indexing import to_cam_frame, vec
from .roller_gear_design import ribs
from .solid_mesh import BodyMesh, FlankMesh, GrooveModel, Section, chord_steps, closed_tube, tube_solid

#: Samples of r2 along each flank (nearly straight lines along the roller).
FLANK_SAMPLES = 17


def turn_samples(g: rg.RollerGearGeometry, tolerance: float) -> np.ndarray:
    """T over one index and its dwell (solid_mesh.turn_samples): the flank turns with the cam
    about its axis at up to its end radius."""
    radius = float(g.blank_radius(g.length_m / 2.0)) + g.roller_radius_m
    return solid_mesh.turn_samples(radius, g.index_angle_rad, g.turn_T, tolerance)


def _top(g: rg.RollerGearGeometry) -> float:
    """r2 of the groove's top: beyond the globoid by two roller radii, so that the tube leaves the
    blank everywhere along the flank."""
    return g.waist_radius_m - 2.0 * g.roller_radius_m


def section(g: rg.RollerGearGeometry, T: np.ndarray, tau_0: float, rim_steps: int,
            flank_samples: int = FLANK_SAMPLES) -> Section:
    """The groove's cross-section at each T of roller tau_0, in the cam frame: across the bottom
    from the releasing flank to the pressing one, up the pressing flank (r2 from the roller's
    outer end to beyond the globoid: `along` = -r2), across the top and down the releasing
    flank."""
    r2u, top = g.roller_span_m[1], _top(g)
    r2 = np.linspace(r2u, top, flank_samples)
    TT = T[:, None]
    centre = rg.roller_point(g, TT, r2[None, :], tau_0)
    B6 = rg.contact_offset(g, TT, r2[None, :], tau_0, rg.PRESSING)
    P, Q = centre + B6, centre - B6  # the pressing and the releasing flank (Eq 3-33)
    f = rg.follower(g, T, tau_0)
    u2 = vec(-np.sin(f.tau_p), np.cos(f.tau_p), 0.0)[:, None, :]
    k = np.array([0.0, 0.0, 1.0])
    w = np.cross(k, u2)
    c, r = _disc_motion(g, f).T[:, :, None, None]
    alpha = c * k + r * w  # v . u2 = alpha . o
    e = B6[:, :1] / g.roller_radius_m  # at the outer end, (n, 1, 3)
    d = np.cross(u2, e)  # across the disc, normal to B6
    rim = np.linspace(0.0, math.pi, rim_steps + 1)
    u = -np.cos(rim)[None, :, None]  # from Q (u = -1) to P (u = 1)
    half = g.roller_radius_m * np.sqrt(np.clip(1.0 - u[..., 0] ** 2, 0.0, None))
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -u[..., 0] * g.roller_radius_m * np.sum(alpha * e, -1) / np.sum(alpha * d, -1)
    t = np.clip(np.where(np.isfinite(t), t, 0.0), -half, half)
    t[:, [0, -1]] = 0.0  # the chord's ends are the flanks' bottom edges
    bottom = centre[:, :1] + u * g.roller_radius_m * e + t[..., None] * d
    e_top = B6[:, -1:] / g.roller_radius_m
    over = centre[:, -1:] - u * g.roller_radius_m * e_top  # P to Q at the top
    over[:, 0], over[:, -1] = P[:, -1], Q[:, -1]
    theta = g.index_angle_rad * TT
    bottom, pressing, top_run, releasing = (to_cam_frame(theta, run) for run in (bottom, P, over, Q[:, ::-1]))
    return Section(bottom=bottom, pressing=pressing, top=top_run, releasing=releasing, rim=rim, along=-r2)


#: A share of a rate (per unit T) or of cos tau_p below which it is taken as nil: rounding's, far
#: below any sample's (a roller's rate vanishes at an index's ends as (1 - T)^2 or slower).
STILL = 1e-9


def _disc_motion(g: rg.RollerGearGeometry, f: Any) -> np.ndarray:
    """The end disc's motion against the cam along the roller axis, alpha = theta_h cos tau_p k
    - tau' w, as its coefficients of k and w per instant (n, 2); alpha . o is the axial speed of
    the disc's point o. Where both vanish (a roller parallel to the cam axis, tau_p = +-90 deg, at
    rest: the disc slides in its own plane and every chord of it is on the envelope) the section
    takes the limit from the index on either side, alpha along w: there tau_end - tau_p, the
    integral of the rate, vanishes faster than the rate. Each term below STILL of its scale is
    rounding and taken as nil, so that an index's last section and the next one's first (the
    same station reached by two sums of angles) are the same chord, not two noises' quotient."""
    cos = np.cos(f.tau_p)
    square, rest = np.abs(cos) <= STILL, np.abs(f.rate) <= STILL * abs(g.tau_h)
    c = np.where(square, 0.0, g.index_angle_rad * cos)
    return np.stack([c, np.where(square & rest, -1.0, np.where(rest, 0.0, -f.rate))], -1)


def ring(g: rg.RollerGearGeometry, T: np.ndarray, tau_0: float, rim_steps: int) -> np.ndarray:
    """The section's ring (`Section.ring`): (n, ring, 3)."""
    return section(g, T, tau_0, rim_steps).ring()


def _clear(g: rg.RollerGearGeometry, points: np.ndarray) -> bool:
    """Whether points lie off the blank by a roller radius at least (a tube may end there)."""
    x, R = points[..., 0], np.hypot(points[..., 1], points[..., 2])
    near = (np.abs(x) <= g.length_m / 2.0 + g.roller_radius_m) & (R <= g.blank_radius(x) + g.roller_radius_m)
    return not bool(np.any(near))


#: Steps round the end ring's rim when testing whether it lies off the blank.
CLEAR_RIM_STEPS = 8


def threads(g: rg.RollerGearGeometry) -> list[list[int]]:
    """The rollers of the ribs chained by thread: a roller in gap Gn goes on to Gn + Gm. Each chain
    runs on at both ends until its end ring (the start of the first index, the station after the
    last) lies off the blank. ValueError where it does not within a turn of the turret."""
    Gn = ribs(g)
    out = []
    for j in range(g.threads):
        chain = [k for k in Gn if (k - Gn[0]) % g.threads == j] or [Gn[0] + j]
        for _ in range(g.stops):
            if _clear(g, ring(g, np.array([0.0]), float(g.start_angle(chain[0])), CLEAR_RIM_STEPS)):
                break
            chain.insert(0, chain[0] - g.threads)
        for _ in range(g.stops):
            if _clear(g, ring(g, np.array([g.turn_T]), float(g.start_angle(chain[-1])), CLEAR_RIM_STEPS)):
                break
            chain.append(chain[-1] + g.threads)
        if len(chain) > g.stops:
            raise ValueError("a groove does not leave the blank within a turn of the turret: the cam is too long "
                             "for its rollers")
        out.append(chain)
    return out


def groove_solid(g: rg.RollerGearGeometry, chain: list[int], T: np.ndarray,
                 tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """The closed tube of one thread's groove: its rings over the turns of the chain, joined, and
    capped at both ends (off the cam)."""
    rim_steps = chord_steps(g.roller_radius_m, math.pi, tolerance)
    rings = [ring(g, T, float(g.start_angle(Gn)), rim_steps) for Gn in chain]
    rings.append(ring(g, np.array([g.turn_T]), float(g.start_angle(chain[-1])), rim_steps))
    return closed_tube(np.concatenate(rings))


def blank_solid(g: rg.RollerGearGeometry, chord: float) -> Any:
    """The globoidal blank (manifold3d), its surface within `chord` of the true one: the profile
    in the (R, x) half-plane, the cam axis and the end faces and the waist circle's arc, revolved
    about the cam axis."""
    import manifold3d as m3

    half, r2c = g.length_m / 2.0, g.waist_radius_m
    end = math.asin(half / r2c)
    x = r2c * np.sin(np.linspace(end, -end, chord_steps(r2c, 2.0 * end, chord) + 1))
    arc = np.stack([g.blank_radius(x), x], -1)
    profile = np.concatenate([[[0.0, -half]], [[0.0, half]], arc])[::-1]  # counter-clockwise
    R_end = float(g.blank_radius(half))
    solid = m3.Manifold.revolve(m3.CrossSection([profile]), chord_steps(R_end, 2.0 * math.pi, chord))
    return solid.rotate([0.0, 90.0, 0.0])  # its axis, z, onto x


def cam_body(g: rg.RollerGearGeometry, tolerance_m: float) -> BodyMesh:
    """The cam: the globoidal blank less the groove of every thread (manifold3d). ValueError where
    a groove does not close as a solid: a flank that folds over (undercut)."""
    chord = solid_mesh.chord_of(tolerance_m)  # each sampling's sag (solid_mesh.CHORD_SHARE)
    T = turn_samples(g, chord)
    grooves = [tube_solid(*groove_solid(g, chain, T, chord)) for chain in threads(g)]
    half = g.length_m / 2.0
    return solid_mesh.carve(blank_solid(g, chord), grooves, tolerance_m, (-half, half))


def flank_mesh(g: rg.RollerGearGeometry, tolerance_m: float) -> FlankMesh:
    """The flanks R8 (Eq 3-33) of the ribs over the whole turn, each over the stretch of the
    roller on the cam: from the roller's outer end, or from where an end face cuts the flank
    (|x7| = length / 2: the deep end of a roller off the line of centres leaves the cam first),
    to its outer edge on the globoid (Eq 3-37) or its inner end; sampled as the solid is, the
    instants where no stretch is on the cam left out."""
    from ..search import bisect_roots

    T = np.append(turn_samples(g, solid_mesh.chord_of(tolerance_m)), g.turn_T)
    r2l, r2u = g.roller_span_m
    share = np.linspace(0.0, 1.0, FLANK_SAMPLES)
    strips = []
    for Gn in ribs(g):
        tau_0 = float(g.start_angle(Gn))
        for flank in (rg.PRESSING, rg.RELEASING):
            edge = rg.outer_edge_r2(g, T, tau_0, flank)
            edge = np.where(np.isfinite(edge), edge, r2l)

            def beyond_end(r2: np.ndarray) -> np.ndarray:
                return np.abs(rg.flank_points(g, T, r2, tau_0, flank)[:, 0]) - g.length_m / 2.0

            cut = bisect_roots(beyond_end, edge, np.full_like(T, r2u), tol=1e-9)
            deep = np.where(np.isfinite(cut), cut, r2u)
            r2 = deep[:, None] + (edge - deep)[:, None] * share[None, :]
            P = rg.flank_points(g, T[:, None], r2, tau_0, flank)
            inward = P * [1.0, 1.0 - 1e-9, 1.0 - 1e-9]
            inward[..., 0] *= 1.0 - 1e-7  # the points on an end face, just inside it
            on = np.all(g.inside_blank(inward), axis=1)
            axis = to_cam_frame(g.index_angle_rad * T[:, None], rg.roller_point(g, T[:, None], r2, tau_0))
            strips.append((P, axis, on))
    return solid_mesh.flank_strips(strips)


def groove_model(g: rg.RollerGearGeometry) -> GrooveModel:
    """The roller-gear cam's grooves as the B-rep fit takes them (fitting.groove_surfaces)."""
    def flank_points(g: rg.RollerGearGeometry, T: np.ndarray, along: np.ndarray, tau_0: float,
                     flank: int) -> np.ndarray:
        return rg.flank_points(g, T, -along, tau_0, flank)  # the fit's `along` is -r2 on this cam

    return GrooveModel.of(g, threads(g), section, flank_points, g.inside_blank, FLANK_SAMPLES)
