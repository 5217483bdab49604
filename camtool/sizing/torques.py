"""Torques and power of an indexer drive, in SI (book 5.3-5.11, Eq 5-6..5-18).

The book prints several of these with unit mix-ups (docs/sizing.md, docs/errata.md);
the functions here are the physical relations, and each docstring says where the book differs.
Inputs accept scalars or numpy arrays.
"""

from __future__ import annotations

def omega_max(Cv: float, output_angle_rad: float, index_time_s: float) -> float:
    """Peak output speed [rad/s]: omega_max = Cv tau_h / t1 (Eq 5-6).

    Eq 5-6 writes it as Cv 12 pi n_u / (S beta) with n_u = beta/(6 t1): the same value.
    """
    return Cv * output_angle_rad / index_time_s


def alpha_max(Ca: float, output_angle_rad: float, index_time_s: float) -> float:
    """Peak output acceleration [rad/s^2]: alpha_max = Ca tau_h / t1^2 (Eq 5-7)."""
    return Ca * output_angle_rad / index_time_s**2


def inertia_torque(inertia_kgm2: float, alpha_rad_s2: float) -> float:
    """M_J = J alpha_max [N*m] (Eq 5-8; also M_1 of Eq 5-16 with the output-shaft inertia Ja).

    The book's J_T Ca 0.628/(S t1^2) is this divided by 10 (0.628 = 2 pi/10): daN*m.
    """
    return inertia_kgm2 * alpha_rad_s2


def friction_torque(normal_force_N: float, radius_m: float, mu: float, ratio: float) -> float:
    """M_F = G_F r_F mu i [N*m] (Eq 5-9): friction on the driven member, referred to the output."""
    return normal_force_N * radius_m * mu * ratio


def external_torque(force_N: float, radius_m: float, ratio: float) -> float:
    """M_L = F_L r_L i during the index (Eq 5-10), M_P = F_P r_P i during the dwell (Eq 5-12) [N*m]."""
    return force_N * radius_m * ratio


def input_torque_coefficient(power_ratio: float, output_angle_rad: float, cam_angle_rad: float) -> float:
    """k = max|v a|/Am * tau_h/theta_c [-]: peak cam torque per unit of inertia torque.

    The cam torque of an inertia load is M_J (a/Am) (tau_h/theta_c) v; its peak is M_J k.
    theta_c is the cam angle of one index (beta for 1-4 stops, beta/2 for 6 and 8 stops),
    which reproduces the catalogue's k of every example (docs/sizing.md).
    """
    return power_ratio * output_angle_rad / cam_angle_rad


def input_peak_torque(M_J: float, M_1: float, k: float, Cv: float, output_angle_rad: float, cam_angle_rad: float,
                      M_F: float, M_L: float) -> float:
    """Peak input (cam-shaft) torque [N*m] (Eq 5-17):

        M_e = (M_J + M_1) k + Cv (tau_h/theta_c) (M_F + M_L).

    The book's second term uses 360/(S beta), which equals tau_h/theta_c only for 1-4 stops;
    6- and 8-stop cams turn half a revolution per index, doubling the factor.
    """
    return (M_J + M_1) * k + Cv * output_angle_rad / cam_angle_rad * (M_F + M_L)


def power(M_e: float, input_speed_rad_s: float) -> float:
    """Peak input power [W]: P = M_e omega_in (Eq 5-18).

    The book's M_e n_e / 974 gives kW only for M_e in kgf*m; in SI P[kW] = M_e[N*m] n_e/9549.
    """
    return M_e * input_speed_rad_s
