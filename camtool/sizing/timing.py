"""The indexing cycle: index angle, times, index rate and input speed (book 5.2, Eq 5-1..5-5).

Symbols: beta index angle (the share of the cycle spent indexing, in degrees of the 360 deg
cycle), t1 index time, t2 dwell time, n_u index rate [1/min], n_e input speed [r/min],
theta_c cam angle turned during one index, tau_h output angle of one index.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import BadInput
from ..spec.model import Timing

#: Relative disagreement between the timing and the index angle that is refused (issue: 2 %).
TIMING_TOLERANCE = 0.02
#: Disagreement below which nothing is said (the book's t2 of example 1 is off by 0.8 %).
TIMING_QUIET = 1e-3


@dataclass(frozen=True)
class Cycle:
    """One resolved indexing cycle, in SI."""

    index_angle_rad: float  # beta
    cam_angle_rad: float  # theta_c, cam angle of one index
    output_angle_rad: float  # tau_h
    index_time_s: float  # t1
    dwell_time_s: float | None  # t2
    index_rate_per_min: float  # n_u
    input_speed_rpm: float  # n_e
    warnings: tuple[str, ...] = field(default=())

    @property
    def input_speed_rad_s(self) -> float:
        return self.input_speed_rpm * 2.0 * math.pi / 60.0


def cam_turns_per_index(stops: int) -> float:
    """Cam revolutions per index: 1 for 1-4 stops, 1/2 for 6 and 8 stops (Eq 5-4, 5-5).

    Other stop counts take a whole revolution, as the book's rule covers only these.
    """
    return 0.5 if stops in (6, 8) else 1.0


def _check(name: str, given: float, implied: float, what: str, warnings: list[str]) -> None:
    err = abs(given - implied) / implied
    if err > TIMING_TOLERANCE:
        raise BadInput(
            f"timing.{name}: {given:g} contradicts {what} (implies {implied:.4g}, {err:.1%} off, "
            f"limit {TIMING_TOLERANCE:.0%}); correct one of them"
        )
    if err > TIMING_QUIET:
        warnings.append(f"timing.{name} = {given:g} is {err:.1%} off the {implied:.4g} implied by {what}; using the latter")


def _index_speed(angle_deg: float, turns: float, timing: Timing, angle_name: str, index_rate: float | None,
                 warnings: list[str]) -> tuple[float, float]:
    """(t1 [s], n_u [1/min]): the index time and the index rate from the angle of one index and
    one of t1 or the index rate `index_rate` (None: the kind has none to give; an oscillator's is
    its input speed) or the input speed n_e = n_u * turns (Eq 5-3..5-5: n_u = angle / (6 t1));
    any further value checked against them."""
    if timing.index_time_s is not None:
        t1 = timing.index_time_s
        n_u = angle_deg / (6.0 * t1)
        if index_rate is not None:
            _check("index_rate_per_min", index_rate, n_u, f"index_time_s and {angle_name}", warnings)
        if timing.input_speed_rpm is not None:
            _check("input_speed_rpm", timing.input_speed_rpm, n_u * turns, f"index_time_s and {angle_name}", warnings)
    elif index_rate is not None:
        n_u = index_rate
        t1 = angle_deg / (6.0 * n_u)
        if timing.input_speed_rpm is not None:
            _check("input_speed_rpm", timing.input_speed_rpm, n_u * turns, "index_rate_per_min", warnings)
    elif timing.input_speed_rpm is not None:
        n_u = timing.input_speed_rpm / turns
        t1 = angle_deg / (6.0 * n_u)
    else:  # an oscillator given its index rate only (the model holds one of t1, n_e and n_u)
        raise BadInput("timing: an oscillator needs index_time_s (stroke time) or input_speed_rpm")
    return t1, n_u


def indexer_cycle(stops: int, index_angle_deg: float, timing: Timing, turns: float | None = None) -> Cycle:
    """Resolve the cycle of an indexer with `stops` stations (Eq 5-1..5-5), its cam turning
    `turns` times per index (default the parallel indexers' Eq 5-4, 5-5: `cam_turns_per_index`).

    The index angle and one of t1, n_u or n_e fix the cycle; any further timing value is
    checked against them (exit 2 beyond 2 %, a warning beyond 0.1 %).
    """
    warnings: list[str] = []
    beta = index_angle_deg
    turns = cam_turns_per_index(stops) if turns is None else turns
    t1, n_u = _index_speed(beta, turns, timing, "the index angle", timing.index_rate_per_min, warnings)
    t2 = timing.dwell_time_s
    if t2 is not None:
        # Eq 5-2: the time the cam takes over its dwell arc at index speed
        arc_time = (360.0 - beta) * t1 / beta
        if timing.input == "continuous":
            _check("dwell_time_s", t2, arc_time, f"the index angle {beta:g} deg (Eq 5-2)", warnings)
        else:
            # start-stop: the dwell is free, but the cam must still pass its dwell arc
            if t2 < arc_time:
                raise BadInput(
                    f"timing.dwell_time_s: {t2:g} s is shorter than the {arc_time:.3g} s the cam needs to pass "
                    f"its dwell arc; use input: continuous or a larger index angle"
                )
    return Cycle(
        math.radians(beta), math.radians(beta) * turns, 2.0 * math.pi / stops, t1, t2, n_u, n_u * turns,
        tuple(warnings),
    )


def oscillator_cycle(stroke_deg: float, rise_angle_deg: float, timing: Timing) -> Cycle:
    """Cycle of an oscillator: a stroke H over `rise_angle_deg` of cam (5.12 example 6).

    The rise angle and one of t1 or n_e fix the cycle (t1 = rise / (6 n_e)); the rating
    rate of an oscillator is its input speed (cycles per minute), as in example 6.
    """
    warnings: list[str] = []
    rise = rise_angle_deg
    t1, n_e = _index_speed(rise, 1.0, timing, "rise_angle_deg", None, warnings)
    return Cycle(
        math.radians(rise), math.radians(rise), math.radians(stroke_deg), t1, timing.dwell_time_s, n_e, n_e,
        tuple(warnings),
    )
