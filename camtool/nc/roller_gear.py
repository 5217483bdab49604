"""The generating program of a roller-gear cam on a 4-axis machine (beyond the book; it follows
the cylindrical cam of 11.1): the cutter plays the roller.

The blank turns on A, the cam axis; the cutter's axis, radial from the turret axis like the
roller's, swings on B about the turret axis; the cutter's tip stands where the roller's outer end
does (r2 = r2u from the turret axis, Z = 0 along the cutter axis). So A = theta and
B = tau(theta): the program runs each thread's chain of rollers (geometry.roller_gear_body.threads)
one index and one dwell after another, from off the blank to off the blank, as its groove's
rollers run. The machine and its offsets are in docs/roller-gear.md.

- **Nodes.** Over each index, either every `step_deg` of A or (`node_step: chord`) as few as keep
  the linear A-B interpolation within the tolerance on the pitch surface: l |B_lin(A) - B(A)|,
  the deviation along the turret's pitch circle at the same cam angle, less what the rounding of
  both axes may add. A dwell is one block of A alone (B stands still: exact).
- **Pulses.** Positions are rounded to each axis's pulses as absolute values, so the residue is
  spread over the blocks and every index closes on its exact pulse total.
- **Backlash take-up.** Before a pass, A and B go back against the cut's direction by their
  take-up angles and come forward onto the first node.
- **Passes.** A cutter of the roller's diameter cuts both flanks in one pass. A smaller one cuts
  each flank in a pass of its own with B offset by -/+delta(T), delta chosen at each node so
  that the cutter's side reaches the flank (its normal offset r2 sin(delta) sin(phi) equals
  b6 - r_f, Eq 3-36's phi) with the error balanced between the ends of the flank on the cam.
- **Feed.** Inverse time (G93): each block lasts the pitch point's path over the feed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import BadInput
from ..geometry import roller_gear as rg
from ..geometry.roller_gear_body import threads
from ..spec.model import RollerGearMachining
from .blocks import Block, Comment, Coolant, Feed, Program, Rapid, RotaryMove, Spindle
from .nodes import greedy_nodes

#: Samples of T over an index from which the nodes are chosen, and at which the deviation of
#: the linear interpolation between them is measured.
FINE_T = 4001
#: The flank's stretch on the cam over which the offset of a smaller cutter is balanced: samples.
BALANCE_SAMPLES = 9


@dataclass(frozen=True)
class Pass:
    """One pass of the cutter over every thread: which flank it cuts, "both" for a cutter of the
    roller's diameter, "pressing" or "releasing" for a smaller one (B offset by delta, -delta)."""

    flank: str
    cutter_radius_m: float

    def offset(self, g: rg.RollerGearGeometry, T: np.ndarray, tau_0: float) -> np.ndarray:
        """B's offset [rad] over the roller's index (and its dwell, T > 1: that of T = 1)."""
        T = np.minimum(np.asarray(T, dtype=float), 1.0)
        if self.flank == "both":
            return np.zeros_like(T)
        delta = offsets(g, T, tau_0, self.cutter_radius_m)
        return delta if self.flank == "pressing" else -delta


@dataclass
class RollerGearJob:
    program: Program
    node_T: np.ndarray  # the nodes of every index, T in [0, 1]
    chains: list[list[int]]  # each thread's rollers, in the order cut
    passes: list[Pass]
    a_pulses_per_deg: float
    b_pulses_per_deg: float
    cutter_radius_mm: float
    tolerance_mm: float
    rounding_mm: float  # what the rounding of A and B may add on the pitch surface


def cut_B(g: rg.RollerGearGeometry, tau_0: float, T: np.ndarray) -> np.ndarray:
    """The ideal B [rad] of a roller starting at tau_0 over its turn (index, then dwell)."""
    return rg.follower(g, np.minimum(T, 1.0), tau_0).tau_p


def _normal_reach(g: rg.RollerGearGeometry, T: np.ndarray, tau_0: float) -> tuple[np.ndarray, np.ndarray]:
    """(a, phi) over the flank's stretch on the cam, from the waist circle to the roller's outer
    end (BALANCE_SAMPLES along r2), each (..., BALANCE_SAMPLES): Eq 3-36's phi, and a =
    r2 |sin phi|, how far a B offset of one radian moves the cutter's side along the contact
    normal."""
    r2 = np.linspace(max(g.waist_radius_m, g.roller_span_m[0]), g.roller_span_m[1], BALANCE_SAMPLES)
    phi = rg.contact_angle(g, np.asarray(T, dtype=float)[..., None], r2, tau_0)
    return r2 * np.abs(np.sin(phi)), phi


def offsets(g: rg.RollerGearGeometry, T: np.ndarray, tau_0: float, cutter_radius_m: float) -> np.ndarray:
    """delta(T) [rad] of the pressing flank's pass (the releasing one takes -delta): the B offset
    that carries the side of a cutter of radius r_f onto the flank, sin(delta) = 2 (b6 - r_f) /
    (a_in + a_out) with a = r2 |sin phi| at the two ends of the flank's stretch on the cam
    (`_normal_reach`), signed so that the cutter's axis moves towards the pressing flank
    (r2 w . B6 > 0, w = k x u2)."""
    a, phi = _normal_reach(g, T, tau_0)
    s = np.clip(2.0 * (g.roller_radius_m - cutter_radius_m) / (a[..., 0] + a[..., -1]), -1.0, 1.0)
    sign = -np.sign(np.sin(phi[..., BALANCE_SAMPLES // 2]))  # w . B6 = -b6 sin(phi)
    return sign * np.arcsin(s)


def offset_error_mm(g: rg.RollerGearGeometry, cutter_radius_m: float, rollers: list[int]) -> float:
    """What a B offset leaves on a flank, to first order [mm]: the normal offset r2 sin(delta)
    |sin phi| against b6 - r_f along the flank's stretch on the cam, over the index and the
    dwell of every roller cut (nil for a cutter of the roller's diameter)."""
    excess = g.roller_radius_m - cutter_radius_m
    if excess <= 0.0:
        return 0.0
    T = np.linspace(0.0, 1.0, 201)
    worst = 0.0
    for Gn in rollers:
        tau_0 = float(g.start_angle(Gn))
        a, _ = _normal_reach(g, T, tau_0)
        s = np.abs(np.sin(offsets(g, T, tau_0, cutter_radius_m)))[:, None]
        worst = max(worst, float(np.max(np.abs(a * s - excess))))
    return worst * 1000.0


def _deviation_mm(g: rg.RollerGearGeometry, T: np.ndarray, B: np.ndarray, i: int, j: int) -> float:
    """The largest l |B_lin - B| [mm] between fine samples i and j (A is linear in T)."""
    s = (T[i : j + 1] - T[i]) / (T[j] - T[i])
    lin = B[i] + s * (B[j] - B[i])
    return float(np.max(np.abs(lin - B[i : j + 1]))) * g.pitch_radius_m * 1000.0


def node_T(g: rg.RollerGearGeometry, m: RollerGearMachining, passes: list[Pass], rollers: list[int],
           budget_mm: float) -> np.ndarray:
    """The nodes T of an index: every step_deg of A, or as few as keep every pass's B, for every
    roller cut, within `budget_mm` of its linear interpolation on the pitch surface."""
    st = m.roller_gear
    theta_h = math.degrees(g.index_angle_rad)
    if st.node_step == "angle":
        return np.linspace(0.0, 1.0, max(1, int(round(theta_h / st.step_deg))) + 1)
    T = np.linspace(0.0, 1.0, FINE_T)
    curves = [cut_B(g, float(g.start_angle(Gn)), T) + p.offset(g, T, float(g.start_angle(Gn)))
              for p in passes for Gn in rollers]
    picked = greedy_nodes(len(T), lambda i, j: all(_deviation_mm(g, T, B, i, j) <= budget_mm for B in curves))
    return T[picked]


def rounding_mm(g: rg.RollerGearGeometry, m: RollerGearMachining) -> float:
    """What rounding A and B to their pulses may add to the deviation on the pitch surface: half
    a pulse of B, and half a pulse of A times B's steepest slope, along the pitch circle."""
    st = m.roller_gear
    slope = abs(g.tau_h) * float(np.max(np.abs(g.law(np.linspace(0.0, 1.0, 2001)).v))) / g.index_angle_rad
    return g.pitch_radius_m * 1000.0 * math.radians(0.5 / st.b_pulses_per_deg + 0.5 * slope / st.a_pulses_per_deg)


def build_roller_gear_job(name: str, m: RollerGearMachining, g: rg.RollerGearGeometry) -> RollerGearJob:
    """The generating program of the cam `g` with the machining section `m`."""
    st = m.roller_gear
    r_f = m.cutter_diameter_mm / 2000.0
    flanks = ["both"] if r_f >= g.roller_radius_m - 1e-12 else ["pressing", "releasing"]
    passes = [Pass(f, r_f) for f in flanks]
    allowance = rounding_mm(g, m)
    if allowance >= m.tolerance_mm / 2.0:
        raise BadInput(f"machining.roller_gear: the axes' pulses ({st.a_pulses_per_deg:g} and {st.b_pulses_per_deg:g} "
                       f"per degree) may put the cut {allowance:.4f} mm off on the pitch surface, half of "
                       f"machining.tolerance_mm = {m.tolerance_mm:g} or more; use finer pulses or a larger tolerance")
    try:
        chains = threads(g)
    except ValueError as exc:
        raise BadInput(f"cam.length_mm: {exc}; use a shorter cam") from None
    rollers = sorted({Gn for chain in chains for Gn in chain})
    # what is left of the tolerance for the interpolation, on the flank at the roller's outer end
    # (r2u / l times the pitch surface's) beside the rounding and a smaller cutter's offset; at
    # least a fifth of it, so that a cutter whose offset takes it all still gets its program, and
    # its verdict
    spare = m.tolerance_mm - allowance - offset_error_mm(g, r_f, rollers)
    budget = max(spare, 0.2 * (m.tolerance_mm - allowance)) * g.pitch_radius_m / g.roller_span_m[1]
    T = node_T(g, m, passes, rollers, budget)
    prog = Program(m.program_number, name)
    prog.blocks = _blocks(name, m, g, T, chains, passes)
    return RollerGearJob(prog, T, chains, passes, st.a_pulses_per_deg, st.b_pulses_per_deg, r_f * 1000.0,
                         m.tolerance_mm, allowance)


def pass_positions(g: rg.RollerGearGeometry, node_T: np.ndarray, pulses_per_deg: tuple[float, float],
                   chain: list[int], p: Pass) -> list[tuple[int, int]]:
    """The pass's nodes over a chain as (A, B) pulses: each roller's index nodes, then its dwell
    (to the next roller's first node), and the station after the last."""
    out = []
    per_a, per_b = pulses_per_deg
    for k, Gn in enumerate(chain):
        tau_0 = float(g.start_angle(Gn))
        A = math.degrees(g.index_angle_rad) * node_T + 360.0 * k
        B = np.degrees(cut_B(g, tau_0, node_T) + p.offset(g, node_T, tau_0))
        out += list(zip(np.round(A * per_a).astype(int).tolist(), np.round(B * per_b).astype(int).tolist()))
    tau_0 = float(g.start_angle(chain[-1]))
    last_B = math.degrees(tau_0 + g.tau_h + float(p.offset(g, np.array([1.0]), tau_0)[0]))
    out.append((int(round(360.0 * len(chain) * per_a)), int(round(last_B * per_b))))
    return out


def _minutes(g: rg.RollerGearGeometry, a0: float, b0: float, a1: float, b1: float, feed_mm_min: float) -> float:
    """How long a block takes [min]: the pitch point's path against the cam (A over its radius
    c1 - l cos B, B over l), at the feed."""
    b_mid = math.radians((b0 + b1) / 2.0)
    radius = g.center_distance_m - g.pitch_radius_m * math.cos(b_mid)
    length = math.hypot(math.radians(a1 - a0) * radius, math.radians(b1 - b0) * g.pitch_radius_m) * 1000.0
    return max(length, 1e-6) / feed_mm_min


def _blocks(name: str, m: RollerGearMachining, g: rg.RollerGearGeometry, T: np.ndarray, chains: list[list[int]],
            passes: list[Pass]) -> list[Block]:
    st = m.roller_gear
    ta = (m.backlash_takeup_mm.rotary_deg or 0.0) if m.backlash_takeup_mm else 0.0
    tb = m.takeup_b_deg or 0.0
    b_sense = 1.0 if g.tau_h > 0 else -1.0
    blocks: list[Block] = [Comment(f"roller-gear cam, threads {len(chains)}, passes {len(passes)}"),
                           Comment("A cam axis, B about the turret axis"),
                           Comment("Z0: cutter tip at the rollers' outer end"),
                           Spindle(m.spindle_rpm), Coolant(True), Rapid(z=st.retract_mm)]
    for p in passes:
        for j, chain in enumerate(chains):
            blocks.append(Comment(f"thread {j + 1}, rollers {chain[0]} to {chain[-1]}, flank: {p.flank}"))
            pulses = pass_positions(g, T, (st.a_pulses_per_deg, st.b_pulses_per_deg), chain, p)
            nodes = [(a / st.a_pulses_per_deg, b / st.b_pulses_per_deg) for a, b in pulses]
            a0, b0 = nodes[0]
            if ta or tb:  # approach the first node in the cut's sense on both axes
                blocks.append(RotaryMove(a=a0 - ta, b=b0 - b_sense * tb))
            blocks += [RotaryMove(a=a0, b=b0), Feed(z=0.0, feed=st.plunge_feed_mm_min)]
            for (a_prev, b_prev), (a, b) in zip(nodes[:-1], nodes[1:]):
                blocks.append(RotaryMove(a=a, b=b if b != b_prev else None,
                                         minutes=_minutes(g, a_prev, b_prev, a, b, m.feed_mm_min)))
            blocks.append(Rapid(z=st.retract_mm))
    blocks += [RotaryMove(a=0.0, b=0.0), Coolant(False)]
    return blocks
