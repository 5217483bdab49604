"""`camtool servo`: a feed drive's models, errors and the matching checks of book 6.5, from the
spec's servo section, and the contour error it leaves on the tightest arc of a cam's program."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from . import drive as dr
from . import loop as lp

if TYPE_CHECKING:
    from ..spec.model import Servo

#: Book 6.5 (2): a DC servo's load inertia at most J_M/4 to J_M/3; the check takes the upper end.
INERTIA_RATIO_LIMIT = 1.0 / 3.0
#: Book 6.5 (3): the mechanical natural frequency 2-3 times the servo's; the check takes 2.
FREQUENCY_RATIO_LIMIT = 2.0
#: Table 6-1, a DC servo motor system: position-loop gain 17 1/s, crossover 17 rad/s, lowest
#: mechanical natural frequency 500 rad/s, the others 900 rad/s.
TABLE_6_1 = {"position_gain_1_s": 17.0, "crossover_rad_s": 17.0, "lowest_mechanical_rad_s": 500.0,
             "other_mechanical_rad_s": 900.0}
#: Book 6.4.2: a soft servo with a DC motor has k_s = 8-20 1/s.
POSITION_GAIN_RANGE = (8.0, 20.0)


@dataclass(frozen=True)
class Check:
    name: str
    passed: bool | None  # None: not evaluated (its inputs are missing)
    value: float | None
    limit: str
    reference: str
    message: str

    def as_dict(self) -> dict[str, Any]:
        return {"name": self.name, "passed": self.passed, "value": self.value, "limit": self.limit,
                "reference": self.reference, "message": self.message}


@dataclass(frozen=True)
class ContourArc:
    """The tightest arc the axes run (the tool centre's) and the fit's tolerance, SI."""

    radius_m: float
    tolerance_m: float
    where: str  # which wall and block, for the report


@dataclass(kw_only=True)
class ServoAnalysis:
    drive: dr.FeedDrive
    loop: lp.LoopParameters
    feed_m_s: float
    omega_n_rad_s: float  # Eq 6-18
    damping_ratio: float  # Eq 6-18
    k_M: float  # Eq 6-23, with every viscous damping at the motor
    T_M_motor_s: float  # Eq 6-23, the motor alone
    T_M_loaded_s: float  # the motor with its load
    T_E_s: float  # Eq 6-23
    motor_poles: np.ndarray  # Eq 6-22, loaded
    velocity_time_constant_s: float  # Eq 6-42
    system_gain_1_s: float  # Eq 6-40
    following_error_m: float  # Eq 6-38 (+ the spring's lag in semi-closed loop)
    start_acceleration_m_s2: float  # Eq 6-36
    friction_N: float  # F_D, Eq 6-24
    compliance_m_per_N: float  # Eq 6-48 / 6-49
    positioning_error_m: float  # Eq 6-43 / 6-44
    resolution_m: float
    bandwidth_rad_s: float  # the closed position loop's -3 dB frequency, full model
    poles: np.ndarray  # full model
    motor_speed_rpm: float
    motor_torque_Nm: float
    contour: dict[str, Any] | None
    checks: list[Check] = field(default_factory=list)
    failures: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        return lp.state_space(self.drive, self.loop)

    def as_dict(self) -> dict[str, Any]:
        d, c = self.drive, self.loop
        return {
            "loop": "closed" if c.closed else "semi_closed",
            "feed_mm_min": self.feed_m_s * 60_000.0,
            "drive": {
                "motor_inertia_kgm2": d.motor_inertia_kgm2, "transmission_inertia_kgm2": d.transmission_inertia_kgm2,
                "table_inertia_kgm2": d.table_inertia_kgm2, "load_inertia_kgm2": d.load_inertia_kgm2,
                "load_to_motor_inertia": d.load_inertia_kgm2 / d.motor_inertia_kgm2,
                "motor_GD2_kgf_m2": dr.flywheel_effect(d.motor_inertia_kgm2),
                "load_GD2_kgf_m2": dr.flywheel_effect(d.load_inertia_kgm2),
                "damping_at_motor_Nm_s_per_rad": d.total_damping_Nm_s_per_rad,
                "torsional_stiffness_Nm_per_rad": d.torsional_stiffness_Nm_per_rad,
                "stiffness_N_per_um": d.stiffness_N_per_m * 1e-6, "travel_per_motor_rev_mm": d.travel_per_rad_m
                * 2.0 * math.pi * 1000.0, "gear_ratio": d.gear_ratio},
            "omega_n_rad_s": self.omega_n_rad_s, "damping_ratio": self.damping_ratio,
            "motor": {"k_M_rad_s_per_V": self.k_M, "T_M_s": self.T_M_motor_s, "T_M_loaded_s": self.T_M_loaded_s,
                      "T_E_s": self.T_E_s, "poles_1_s": [_complex(z) for z in self.motor_poles]},
            "velocity_loop_time_constant_s": self.velocity_time_constant_s,
            "position_amplifier_gain_V_per_mm": c.k_N / 1000.0,
            "system_gain_1_s": self.system_gain_1_s, "following_error_mm": self.following_error_m * 1000.0,
            "start_acceleration_m_s2": self.start_acceleration_m_s2,
            "friction_at_table_N": self.friction_N,
            "positioning_error_mm": self.positioning_error_m * 1000.0,
            "encoder_resolution_mm": self.resolution_m * 1000.0,
            "static_compliance_um_per_N": self.compliance_m_per_N * 1e6,
            "servo_stiffness_N_per_um": 1e-6 / self.compliance_m_per_N,
            "bandwidth_rad_s": self.bandwidth_rad_s,
            "poles_1_s": [_complex(z) for z in self.poles],
            "motor_speed_rpm": self.motor_speed_rpm, "motor_torque_Nm": self.motor_torque_Nm,
            "contour_error_mm": None if self.contour is None else self.contour["error_mm"],
            "contour": self.contour,
            "checks": [ch.as_dict() for ch in self.checks],
            "failures": list(self.failures), "warnings": list(self.warnings),
        }


def _complex(z: complex) -> list[float]:
    return [float(np.real(z)), float(np.imag(z))]


def bandwidth(A: np.ndarray, B: np.ndarray, C: np.ndarray, out: int, w_low: float, w_high: float) -> float:
    """The first frequency [rad/s] at which |x_out / x_c| falls below 1/sqrt 2, searched on a
    logarithmic grid and refined by bisection in log w (search.bisect_roots)."""
    from ..search import bisect_roots

    half_power = 1.0 / math.sqrt(2.0)
    w = np.geomspace(w_low, w_high, 400)
    g = np.abs(lp.frequency_response(A, B, C, w, out=out))
    below = np.nonzero(g < half_power)[0]
    if len(below) == 0:
        return math.inf
    j = int(below[0])
    if j == 0:
        return float(w[0])
    root = bisect_roots(lambda x: np.abs(lp.frequency_response(A, B, C, np.exp(x), out=out)) - half_power,
                        np.array([math.log(w[j - 1])]), np.array([math.log(w[j])]), tol=1e-15)
    return math.exp(float(root[0]))


def servo_analysis(servo: Servo, feed_m_s: float, arc: ContourArc | None = None) -> ServoAnalysis:
    """Every figure and check of chapter 6 for the drive `servo` at the feed `feed_m_s`; with
    `arc`, the contour error on it against its tolerance (6.4.1 and the first-order loop's circle
    error, `loop.circle_radial_error`)."""
    d = dr.feed_drive(servo)
    mo, vl = servo.motor, servo.velocity_loop
    k_T, R_a, L_a = mo.torque_constant_Nm_per_A, mo.resistance_ohm, mo.inductance_H
    k_e = mo.back_emf_V_s_per_rad if mo.back_emf_V_s_per_rad is not None else k_T
    k_A, k_V, k_s = vl.amplifier_gain, vl.tacho_V_s_per_rad, servo.position_gain_1_s
    p, k, m = d.travel_per_rad_m, d.stiffness_N_per_m, d.table_mass_kg
    closed = servo.loop == "closed"
    f = d.total_damping_Nm_s_per_rad
    J = d.motor_inertia_kgm2 + d.load_inertia_kgm2
    k_M = lp.motor_gain(k_T, k_e, R_a, f)
    T_M = lp.mechanical_time_constant(k_T, k_e, R_a, mo.damping_Nm_s_per_rad, d.motor_inertia_kgm2)
    T_M_loaded = lp.mechanical_time_constant(k_T, k_e, R_a, f, J)
    k_N = lp.position_amplifier_gain(k_s, p, k_A, k_M, k_V)
    c = lp.LoopParameters(k_T=k_T, k_e=k_e, R_a=R_a, L_a=L_a, k_A=k_A, k_V=k_V, k_N=k_N, closed=closed)
    A, B, C, _ = lp.state_space(d, c)
    out = 0  # the table's position
    F = feed_m_s
    e = lp.following_error(F, k_s)
    if not closed:
        e += d.guide_damping_N_s_per_m * F / k  # the spring carries the guideways' drag; the encoder does not see it
    F_D = servo.friction_N + servo.friction_torque_Nm / p  # Eq 6-24 (T_c at the motor shaft)
    compliance = lp.static_compliance(p, R_a, k_N, k_A, k_T, k, closed)
    omega_n = dr.natural_frequency(k, m)
    poles = np.linalg.eigvals(A)
    band = bandwidth(A, B, C, out, 1e-3 * k_s, 1e3 * max(k_s, omega_n))
    speed_rpm = F / p * 60.0 / (2.0 * math.pi)
    accel = lp.start_acceleration(F, k_s)
    torque = J * accel / p + p * F_D + f * F / p
    a = ServoAnalysis(
        drive=d, loop=c, feed_m_s=F, omega_n_rad_s=omega_n, damping_ratio=dr.damping_ratio(d.guide_damping_N_s_per_m, k, m),
        k_M=k_M, T_M_motor_s=T_M, T_M_loaded_s=T_M_loaded, T_E_s=lp.electrical_time_constant(L_a, R_a),
        motor_poles=lp.motor_poles(k_T, k_e, R_a, L_a, f, J),
        velocity_time_constant_s=lp.velocity_loop_time_constant(T_M_loaded, k_A, k_M, k_V), system_gain_1_s=k_s,
        following_error_m=e, start_acceleration_m_s2=accel, friction_N=F_D, compliance_m_per_N=compliance,
        positioning_error_m=lp.positioning_error(F_D, compliance), resolution_m=servo.encoder_resolution_um * 1e-6,
        bandwidth_rad_s=band, poles=poles, motor_speed_rpm=speed_rpm, motor_torque_Nm=torque,
        contour=None if arc is None else _contour(arc, F, k_s, A, B, C, out))
    a.checks = _checks(a, servo)
    for ch in a.checks:
        if ch.passed is False:
            (a.failures if ch.name == "stable" or ch.name in servo.required else a.warnings).append(ch.message)
    return a


def _contour(arc: ContourArc, F: float, k_s: float, A, B, C, out: int) -> dict[str, Any]:
    """The radial error of the tightest arc: the first-order loop's closed form and the full
    model's R (1 - |G(j F/R)|), against the fit's tolerance."""
    R = arc.radius_m
    w = F / R
    full = R * (1.0 - abs(lp.frequency_response(A, B, C, np.array([w]), out=out)[0]))
    return {"radius_mm": R * 1000.0, "where": arc.where, "angular_speed_rad_s": w,
            "error_mm": full * 1000.0, "first_order_error_mm": lp.circle_radial_error(R, F, k_s) * 1000.0,
            "tolerance_mm": arc.tolerance_m * 1000.0}


def _checks(a: ServoAnalysis, servo: Servo) -> list[Check]:
    d = a.drive
    ratio = d.load_inertia_kgm2 / d.motor_inertia_kgm2
    out = []

    def add(name, passed, value, limit, reference, message):
        out.append(Check(name, passed, value, limit, reference, message))

    unstable = [z for z in a.poles if np.real(z) >= 0.0]
    add("stable", not unstable, float(max(np.real(a.poles))), "every pole in the left half plane",
        "6.3, Eq 6-28/6-29",
        f"servo: the feed drive is unstable (a pole at {unstable[0]:.4g} 1/s): lower servo.velocity_loop or "
        "servo.position_gain_1_s" if unstable else "stable")
    add("inertia_match", ratio <= INERTIA_RATIO_LIMIT, ratio, "J_L / J_M <= 1/3", "6.5 (2)",
        f"servo: the load inertia at the motor is {ratio:.3g} x the motor's; the book asks J_L <= J_M/4 to J_M/3 "
        "for a DC servo: a larger motor, a higher gear ratio or a lighter table")
    fr = a.omega_n_rad_s / a.bandwidth_rad_s
    add("frequency_ratio", fr >= FREQUENCY_RATIO_LIMIT, fr, "omega_n / servo bandwidth >= 2 (2-3)", "6.5 (3)",
        f"servo: the mechanical natural frequency {a.omega_n_rad_s:.4g} rad/s is {fr:.3g} x the position loop's "
        f"bandwidth {a.bandwidth_rad_s:.4g} rad/s; the book asks 2-3 x: stiffen the drive or lower the gain")
    band = servo.working_band_rad_s
    natural = [a.omega_n_rad_s] + sorted({round(float(abs(z)), 6) for z in a.poles if abs(np.imag(z)) > 1e-9})
    inside = [w for w in natural if band is not None and band[0] <= w <= band[1]]
    add("working_band", None if band is None else not inside, inside[0] if inside else None,
        "no natural frequency in servo.working_band_rad_s", "6.5 (3)",
        "servo: no working band given (servo.working_band_rad_s)" if band is None else
        f"servo: a natural frequency {inside[0]:.4g} rad/s lies in the working band {band[0]:g}-{band[1]:g} rad/s"
        if inside else "no natural frequency in the band")
    low = TABLE_6_1["lowest_mechanical_rad_s"]
    add("mechanical_frequency", a.omega_n_rad_s >= low, a.omega_n_rad_s, f">= {low:g} rad/s", "Table 6-1",
        f"servo: the mechanical natural frequency {a.omega_n_rad_s:.4g} rad/s is below Table 6-1's {low:g} rad/s "
        "for a DC servo system")
    lo, hi = POSITION_GAIN_RANGE
    add("position_gain", lo <= a.system_gain_1_s <= hi, a.system_gain_1_s, f"{lo:g}-{hi:g} 1/s", "6.4.2, Table 6-1",
        f"servo: position_gain_1_s {a.system_gain_1_s:g} 1/s is outside the book's {lo:g}-{hi:g} 1/s for a DC "
        f"servo (Table 6-1: {TABLE_6_1['position_gain_1_s']:g} 1/s)")
    rated = servo.motor.rated_speed_rpm
    add("motor_speed", a.motor_speed_rpm <= rated, a.motor_speed_rpm, f"<= {rated:g} r/min", "servo.motor",
        f"servo: the feed needs {a.motor_speed_rpm:.4g} r/min of the motor, above its rated {rated:g} r/min")
    torque = servo.motor.rated_torque_Nm
    add("motor_torque", a.motor_torque_Nm <= torque, a.motor_torque_Nm, f"<= {torque:g} N m", "Eq 6-36",
        f"servo: starting the feed at once (acceleration F k_s, Eq 6-36) takes {a.motor_torque_Nm:.4g} N·m, above "
        f"the motor's rated {torque:g} N·m")
    ct = a.contour
    add("contour_error", None if ct is None else ct["error_mm"] <= ct["tolerance_mm"],
        None if ct is None else ct["error_mm"], "<= machining.tolerance_mm", "6.4.1",
        "servo: no plate program to measure (a machining section with a contour)" if ct is None else
        f"servo: the following error makes the tightest arc (r = {ct['radius_mm']:.4g} mm) "
        f"{ct['error_mm']:.4g} mm small at {a.feed_m_s * 60_000:g} mm/min, beyond the fit's tolerance "
        f"{ct['tolerance_mm']:g} mm: a lower feed or a higher gain")
    return out
