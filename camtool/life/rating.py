"""Rated life of rolling contacts (book 4.1, 4.3; Eq 4-1..4-6, 4-9), after JIS B 1518 / ISO 281.

Loads in N, speeds in r/min, lives in revolutions or hours. Vectorised over arrays.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..arrays import Floats

from ..sizing.life_factor import BALL_EXPONENT, ROLLER_EXPONENT

#: Speed at which 10^6 revolutions last 500 h (Eq 4-3..4-5).
REFERENCE_SPEED_RPM = 100.0 / 3.0
REFERENCE_LIFE_H = 500.0


def exponent(kind: str) -> float:
    """Life exponent p: 3 for balls, 10/3 for rollers of every kind (Eq 4-1)."""
    return BALL_EXPONENT if kind == "ball" else ROLLER_EXPONENT


def rated_life_rev(C_N: Floats, P_N: Floats, p: float = ROLLER_EXPONENT) -> Floats:
    """L10 = (C/P)^p [10^6 revolutions] at 90 % reliability (Eq 4-1)."""
    return (np.asanyarray(C_N, dtype=float) / np.asanyarray(P_N, dtype=float)) ** p


def life_hours(L_rev_millions: Floats, speed_rpm: Floats) -> Floats:
    """L_h = 10^6 L / (60 n) [h] (Eq 4-2)."""
    return 1e6 * np.asanyarray(L_rev_millions, dtype=float) / (60.0 * np.asanyarray(speed_rpm, dtype=float))


def speed_factor(speed_rpm: Floats, p: float = ROLLER_EXPONENT) -> Floats:
    """f_n = (33.3/n)^(1/p) (Eq 4-5; printed with the exponent p, which Eq 4-3 contradicts)."""
    return (REFERENCE_SPEED_RPM / np.asanyarray(speed_rpm, dtype=float)) ** (1.0 / p)


def life_coefficient(C_N: Floats, P_N: Floats, speed_rpm: Floats, p: float = ROLLER_EXPONENT) -> Floats:
    """f_h = f_n C/P (Eq 4-4); L_h = 500 f_h^p (Eq 4-3) equals Eq 4-2 exactly."""
    return speed_factor(speed_rpm, p) * np.asanyarray(C_N, dtype=float) / np.asanyarray(P_N, dtype=float)


def dynamic_rating(f_c: float, rows: int, effective_length_mm: float, contact_angle_deg: float, rolling_elements: int,
                   diameter_mm: float) -> float:
    """Basic dynamic rating of a roller bearing or cam follower [N] (Eq 4-9, ISO 281):

        C = f_c (i L_a cos alpha)^(7/9) Z^(3/4) D_a^(29/27)

    f_c [-] from ISO 281's table for the geometry, i rows, L_a effective roller length [mm],
    Z rollers per row, D_a roller diameter [mm].
    """
    cos_a = np.cos(np.radians(contact_angle_deg))
    return f_c * (rows * effective_length_mm * cos_a) ** (7.0 / 9.0) * rolling_elements**0.75 * diameter_mm ** (29.0 / 27.0)


def system_life(lives: Sequence[float] | np.ndarray) -> float:
    """1/L = sum 1/L_i (Eq 4-6): the life of parts that all must survive."""
    return float(1.0 / np.sum(1.0 / np.asanyarray(lives, dtype=float)))
