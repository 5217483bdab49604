"""Life of a catalogue indexer from its rated dynamic torque (book 4.4.2, Eq 4-16..4-19).

Eq 4-16: L_h = L_s [T_op / (a4 (T_i + T_oi) + T_f + T_w)]^p, with the rated dynamic torque T_op
(Eq 4-17, 4-18) of the size at the actual index rate, adjusted by a1 a2 a3 (Eq 4-18), and
T_oi the internal inertia torque (Eq 4-19; in SI J_a alpha_max, the M_1 of Eq 5-16).
Eq 4-19's 5.77 A_m GD^2 N^2 / (S theta^2) is the same torque in kgf*m with GD^2 in kgf*m^2.
"""

from __future__ import annotations

from ..sizing.life_factor import RATED_LIFE_H, ROLLER_EXPONENT


def load_torque(T_i: float, T_oi: float, T_f: float, T_w: float, a4: float = 1.0) -> float:
    """Denominator of Eq 4-16 [N*m]: a4 (T_i + T_oi) + T_f + |T_w|."""
    return a4 * (T_i + T_oi) + T_f + abs(T_w)


def indexer_life_h(rated_torque_Nm: float, load_torque_Nm: float, adjust: float = 1.0,
                   rated_life_h: float = RATED_LIFE_H, p: float = ROLLER_EXPONENT) -> float:
    """L_h = L_s a (T_op / T)^p (Eq 4-16, with a = a1 a2 a3 of Eq 4-18)."""
    return rated_life_h * adjust * (rated_torque_Nm / load_torque_Nm) ** p


def required_rated_torque(load_torque_Nm: float, life_h: float, adjust: float = 1.0,
                          rated_life_h: float = RATED_LIFE_H, p: float = ROLLER_EXPONENT) -> float:
    """The inverse of Eq 4-16: the rated torque a size needs for `life_h` [N*m]."""
    return load_torque_Nm * (life_h / (rated_life_h * adjust)) ** (1.0 / p)
