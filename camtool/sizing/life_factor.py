"""The rating basis that sizing and life share: the rated life of a catalogue indexer, the life
exponents of Eq 4-1, and the torque factor Cd of a required life (Table 5-1), which sizing
multiplies into the design torque (Eq 5-13)."""

from __future__ import annotations

import numpy as np

from ..arrays import Floats

#: Rated life of a catalogue indexer (B10), book 3.5: 8000 h at 50 index/min.
RATED_LIFE_H = 8000.0
#: Life exponent of line (roller) contact, Eq 4-1: L10 = (C/P)^p.
ROLLER_EXPONENT = 10.0 / 3.0
BALL_EXPONENT = 3.0


def life_factor(life_h: Floats, rated_life_h: float = RATED_LIFE_H, p: float = ROLLER_EXPONENT) -> Floats:
    """Torque factor Cd for a required life (Table 5-1).

    With L proportional to (C/P)^p (Eq 4-1), carrying a load P for L hours loads the
    follower like a load P (L/L_rated)^(1/p) for the rated life, so
    Cd = (L / 8000 h)^(3/10) for rollers. This reproduces Table 5-1
    (1.00 1.13 1.23 1.32 1.49 1.62 1.83 2.00 for 8000 ... 80000 h).

    Parameters
    ----------
    life_h : required life L [h], scalar or array
    rated_life_h : life at which the catalogue rating holds [h]
    p : life exponent [-], 10/3 for rollers
    """
    life_h = np.asanyarray(life_h, dtype=float)
    return (life_h / rated_life_h) ** (1.0 / p)
