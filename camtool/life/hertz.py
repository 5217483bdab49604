"""Contact pressure between a roller and a cam (book 4.2, Eq 4-7).

Two elastic cylinders with parallel axes, pressed together by Q over a length L (Hertz line
contact; K. L. Johnson, Contact Mechanics, 1985, eq. 4.45):

    1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2,   sum_rho = 1/r1 + 1/r2,
    b = sqrt(4 Q / (pi L E* sum_rho)),        p_max = 2 Q / (pi b L) = sqrt(Q E* sum_rho / (pi L)).

Eq 4-7 prints the same relation for equal materials in kgf with a garbled denominator, and
"E = 212 N/mm^2", an OCR error for 212 kN/mm^2.
"""

from __future__ import annotations

import numpy as np

from ..arrays import Floats

def contact_modulus(E1_Pa: float, nu1: float, E2_Pa: float | None = None, nu2: float | None = None) -> float:
    """E* [Pa] of two bodies (the second defaults to the first)."""
    E2_Pa = E1_Pa if E2_Pa is None else E2_Pa
    nu2 = nu1 if nu2 is None else nu2
    return 1.0 / ((1.0 - nu1**2) / E1_Pa + (1.0 - nu2**2) / E2_Pa)


def curvature_sum(r1_m: Floats, r2_m: Floats) -> Floats:
    """sum_rho = 1/r1 + 1/r2 [1/m]; a concave surface has a negative radius, a flat one inf."""
    return 1.0 / np.asanyarray(r1_m, dtype=float) + 1.0 / np.asanyarray(r2_m, dtype=float)


def line_contact_pressure(Q_N: Floats, length_m: float, sum_rho_per_m: Floats, E_star_Pa: float) -> Floats:
    """Peak Hertz pressure p_max [Pa] of a line contact (Eq 4-7)."""
    Q = np.asanyarray(Q_N, dtype=float)
    return np.sqrt(Q * E_star_Pa * sum_rho_per_m / (np.pi * length_m))


def contact_half_width(Q_N: Floats, length_m: float, sum_rho_per_m: Floats, E_star_Pa: float) -> Floats:
    """Half-width b [m] of the contact band."""
    Q = np.asanyarray(Q_N, dtype=float)
    return np.sqrt(4.0 * Q / (np.pi * length_m * E_star_Pa * sum_rho_per_m))
