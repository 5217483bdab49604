"""The DC servo motor, the velocity and position loops and the whole feed drive (book 6.1,
6.3, 6.4): closed forms with their equation numbers, and the full linear model they
approximate, for responses, poles and frequency response.

Symbols (SI): k_T torque constant [N m/A], k_e back EMF [V s/rad], R_a [ohm], L_a [H], J
inertia at the motor [kg m^2], f viscous damping at the motor [N m s/rad], k_A the velocity
amplifier's gain [V/V], k_V the velocity feedback [V s/rad], k_N the position amplifier's gain
[V/m], p the table's travel per motor radian [m/rad], k the drive's stiffness at the table
[N/m], m the table's mass [kg], C_r the guideways' damping [N s/m].

The full model is the book's block diagram (Fig 6-5) written as five first-order equations:
the position amplifier (Eq 6-1), the velocity amplifier (Eq 6-2), the armature circuit
U = L_a dI/dt + R_a I + k_e omega, the motor shaft with the transmission inertia
(Eq 6-19, 6-20), the spring (Eq 6-16) and the table (Eq 6-15). Its characteristic polynomial
is the fifth-order one of Eq 6-28/6-29, derived here rather than copied: the book's list of
its coefficients is garbled in print (docs/errata.md). The model keeps the two terms in L_a
that Eq 6-21 drops: the closed forms below are the approximations, the model is the reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .drive import FeedDrive


def motor_gain(k_T: float, k_e: float, R_a: float, f: float) -> float:
    """k_M = k_T / (R_a f + k_e k_T) [rad/s per V]: the motor's speed per volt (Eq 6-23)."""
    return k_T / (R_a * f + k_e * k_T)


def mechanical_time_constant(k_T: float, k_e: float, R_a: float, f: float, J: float) -> float:
    """T_M = R_a J / (R_a f + k_e k_T) [s] (Eq 6-23)."""
    return R_a * J / (R_a * f + k_e * k_T)


def electrical_time_constant(L_a: float, R_a: float) -> float:
    """T_E = L_a / R_a [s] (Eq 6-23)."""
    return L_a / R_a


def motor_poles(k_T: float, k_e: float, R_a: float, L_a: float, f: float, J: float) -> np.ndarray:
    """The poles of the motor's speed per volt, Eq 6-22: roots of
    L_a J s^2 + (L_a f + R_a J) s + R_a f + k_e k_T (Eq 6-23 writes them -1/T_M, -1/T_E, which
    holds while T_E << T_M)."""
    return np.roots([L_a * J, L_a * f + R_a * J, R_a * f + k_e * k_T])


def velocity_loop_time_constant(T_M: float, k_A: float, k_M: float, k_V: float) -> float:
    """T_M / (1 + k_A k_M k_V) [s]: the motor's time constant inside the velocity loop
    (Eq 6-42 against Eq 6-41)."""
    return T_M / (1.0 + k_A * k_M * k_V)


def position_amplifier_gain(k_s: float, p: float, k_A: float, k_M: float, k_V: float) -> float:
    """k_N [V/m] that gives the system gain k_s = p k_A k_M k_N / (1 + k_A k_M k_V) (Eq 6-40,
    p = L / 2 pi), solved for k_N."""
    return k_s * (1.0 + k_A * k_M * k_V) / (p * k_A * k_M)


def following_error(F: float, k_s: float) -> float:
    """The steady position lag at a constant feed F [m/s]: x_e = F / k_s [m] (Eq 6-38)."""
    return F / k_s


def start_acceleration(F: float, k_s: float) -> float:
    """The table's acceleration at the start of a feed F commanded at once: F k_s [m/s^2]
    (Eq 6-36 at t = 0)."""
    return F * k_s


def static_compliance(p: float, R_a: float, k_N: float, k_A: float, k_T: float, k: float, closed: bool) -> float:
    """|x_0(0) / F_D(0)| [m/N]: L R_a / (2 pi k_N k_A k_T) in closed loop (Eq 6-48), plus the
    drive's own 1/k in semi-closed loop (Eq 6-49). Its inverse is the servo stiffness."""
    c = p * R_a / (k_N * k_A * k_T)
    return c if closed else c + 1.0 / k


def positioning_error(F_D: float, compliance: float) -> float:
    """The error of a positioning against the solid friction F_D = f_c + 2 pi T_c / L [m]: the
    static compliance times the friction (Eq 6-43 closed, 6-44 semi-closed; Eq 6-24 for F_D)."""
    return compliance * F_D


def circle_radial_error(R: float, F: float, k_s: float) -> float:
    """How much smaller the circle of radius R [m] run at feed F [m/s] comes out when each axis
    follows its command as the first-order loop 1 / (1 + s / k_s) of Eq 6-30 [m]: each axis
    lags its sine by the same phase and is scaled by |G(j omega)| = 1 / sqrt(1 + (omega / k_s)^2),
    omega = F / R, so the tool runs a true circle of radius R |G(j omega)|. For F << R k_s this is
    the known F^2 / (2 R k_s^2) (Y. Koren, Computer Control of Manufacturing Systems, 1983, the
    radial contour error of a type-1 loop). The axes' gains must match, or the circle becomes an
    ellipse."""
    w = F / R
    return R * (1.0 - 1.0 / math.sqrt(1.0 + (w / k_s) ** 2))


@dataclass(frozen=True)
class LoopParameters:
    """The electrical and loop constants of the model, SI."""

    k_T: float
    k_e: float
    R_a: float
    L_a: float
    k_A: float
    k_V: float
    k_N: float
    closed: bool  # the scale on the table closes the position loop; else the motor's encoder


#: The states of the full model, in order.
STATES = ("motor angle [rad]", "motor speed [rad/s]", "armature current [A]", "table position [m]",
          "table speed [m/s]")


def state_space(d: FeedDrive, c: LoopParameters) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A, B, C, D of the whole feed drive: states STATES, inputs (the position command x_c [m],
    the load F_D on the table [N]), outputs (the table's position x_0 [m], the motor's side of
    the spring p theta [m])."""
    p, k, m = d.travel_per_rad_m, d.stiffness_N_per_m, d.table_mass_kg
    J = d.motor_inertia_kgm2 + d.transmission_inertia_kgm2
    f, C_r = d.motor_damping_Nm_s_per_rad, d.guide_damping_N_s_per_m
    feedback = np.array([0.0, 0.0, 0.0, 1.0, 0.0]) if c.closed else np.array([p, 0.0, 0.0, 0.0, 0.0])
    A = np.zeros((5, 5))
    B = np.zeros((5, 2))
    A[0, 1] = 1.0
    # J domega = k_T I - f omega - p F, the spring's force F = k (p theta - x_0) (Eq 6-16, 6-19)
    A[1] = [-p * k * p / J, -f / J, c.k_T / J, p * k / J, 0.0]
    # L_a dI = U - R_a I - k_e omega, U = k_A (k_N (x_c - feedback) - k_V omega) (Eq 6-1, 6-2)
    A[2] = -c.k_A * c.k_N * feedback / c.L_a
    A[2, 1] += -(c.k_A * c.k_V + c.k_e) / c.L_a
    A[2, 2] += -c.R_a / c.L_a
    B[2, 0] = c.k_A * c.k_N / c.L_a
    A[3, 4] = 1.0
    # m dv = F - C_r v - F_D (Eq 6-15)
    A[4] = [k * p / m, 0.0, 0.0, -k / m, -C_r / m]
    B[4, 1] = -1.0 / m
    C = np.array([[0.0, 0.0, 0.0, 1.0, 0.0], [p, 0.0, 0.0, 0.0, 0.0]])
    return A, B, C, np.zeros((2, 2))


def steady_state(A: np.ndarray, B: np.ndarray, C: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The outputs at rest under the constant inputs u (the final value: 0 = A x + B u)."""
    return C @ np.linalg.solve(A, -B @ u)


def frequency_response(A: np.ndarray, B: np.ndarray, C: np.ndarray, w: np.ndarray, inp: int = 0,
                       out: int = 0) -> np.ndarray:
    """G(j w) from input `inp` to output `out`, vectorised over w [rad/s]."""
    n = len(A)
    eye = np.eye(n)
    return np.array([C[out] @ np.linalg.solve(1j * wi * eye - A, B[:, inp]) for wi in np.atleast_1d(w)])


def response(A: np.ndarray, B: np.ndarray, C: np.ndarray, t: np.ndarray, u: np.ndarray, out: int = 0) -> np.ndarray:
    """Output `out` over the times t [s] for the inputs u (len(t) x 2: x_c [m], F_D [N]) from rest,
    by scipy.signal.lsim (exact for inputs linear between the samples)."""
    from scipy import signal

    system = signal.StateSpace(A, B, C[out : out + 1], np.zeros((1, B.shape[1])))
    _, y, _ = signal.lsim(system, u, t)
    return np.asarray(y, dtype=float).reshape(len(t))


def step_response(A: np.ndarray, B: np.ndarray, C: np.ndarray, t: np.ndarray, out: int = 0) -> np.ndarray:
    """The table's position over t after a unit step of the command (x_c = 1 from t = 0)."""
    u = np.zeros((len(t), B.shape[1]))
    u[:, 0] = 1.0
    return response(A, B, C, t, u, out)


def ramp_error(A: np.ndarray, B: np.ndarray, C: np.ndarray, t: np.ndarray, feed: float, out: int = 0) -> np.ndarray:
    """x_c - x_0 over t for the command x_c = F t (Eq 6-31): the following error, which settles at
    Eq 6-38's F / k_s."""
    u = np.zeros((len(t), B.shape[1]))
    u[:, 0] = feed * t
    return feed * t - response(A, B, C, t, u, out)
