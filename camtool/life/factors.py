"""Life factors (book 4.3, 4.4): a1 to a4, temperature and hardness (the rating basis and Cd of
Table 5-1 are in camtool/sizing/life_factor.py).

Each function is one factor, vectorised where that makes sense. Tables the book does not
print (temperature, hardness) are given here with their sources; docs/life.md lists them.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from ..arrays import Floats

# a1, reliability (4.4.3) ------------------------------------------------------------------

#: Weibull slope of rolling-contact fatigue behind ISO 281's reliability factor.
WEIBULL_SLOPE = 1.5


def reliability_factor(reliability_pct: Floats, standard: str = "iso281_2007") -> Floats:
    """Life adjustment factor a1 for a reliability of 90 ... 99.95 % (4.4.3).

    Both editions of ISO 281 derive a1 from a Weibull distribution of slope 1.5:
    x = (ln(100/R) / ln(100/90))^(1/1.5);
    ISO 281:1990 (and JIS B 1518, the book's source): a1 = x, giving the book's 0.62 (95 %)
    and 0.21 (99 %); ISO 281:2007: a1 = 0.95 x + 0.05, giving 0.64 and 0.25.

    Parameters
    ----------
    reliability_pct : required reliability R [%], 90 <= R < 100
    standard : "iso281_2007" (default) or "iso281_1990"
    """
    R = np.asanyarray(reliability_pct, dtype=float)
    x = (np.log(100.0 / R) / math.log(100.0 / 90.0)) ** (1.0 / WEIBULL_SLOPE)
    if standard == "iso281_1990":
        return x
    if standard == "iso281_2007":
        return 0.95 * x + 0.05
    raise ValueError(f"unknown reliability standard {standard!r}")


# a2, material (4.4.4) -----------------------------------------------------------------------

MATERIAL_FACTORS = {"air_melted": 1.0, "vacuum_degassed": 3.0, "vacuum_melted": 5.0}


def material_factor(material: str) -> float:
    """a2 = 1 for air-melted, 3 for vacuum-degassed, 5 for vacuum-melted steel (4.4.4)."""
    return MATERIAL_FACTORS[material]


# a3, lubrication (4.4.5) --------------------------------------------------------------------

#: Least kinematic viscosity at operating temperature [cSt] by bearing kind (4.4.5).
#: The book lists cylindrical rollers twice (13 and 20 cSt); the 20 cSt line is read as
#: spherical and tapered rollers, as in the bearing makers' tables it comes from.
MIN_VISCOSITY_CST = {
    "ball": 13.0,
    "roller": 13.0,  # cylindrical and needle rollers, cam followers
    "spherical_roller": 20.0,
    "tapered_roller": 20.0,
    "spherical_thrust_roller": 30.0,
}
A3_MAX = 3.0


def lubrication_factor(viscosity_cSt: Floats, kind: str = "roller") -> Floats:
    """a3 = sqrt(nu_T / nu_O), at most 3 (Eq 4-21).

    nu_T is the oil's viscosity at operating temperature, nu_O the least viscosity for the
    bearing kind. Above 3 thicker oil brings no more life but heat (4.4.5). Below the least
    viscosity the book says a3 <= 1; camtool keeps that value (it is not raised to 1).
    """
    nu = np.asanyarray(viscosity_cSt, dtype=float)
    return np.minimum(np.sqrt(nu / MIN_VISCOSITY_CST[kind]), A3_MAX)


def viscosity_at(temperature_C: Floats, nu40_cSt: float, nu100_cSt: float) -> Floats:
    """Kinematic viscosity [cSt] at `temperature_C` from the values at 40 and 100 deg C.

    ASTM D341 (Walther): log10(log10(nu + 0.7)) = A - B log10(T), T in kelvin.
    """
    T = np.asanyarray(temperature_C, dtype=float) + 273.15
    t1, t2 = math.log10(313.15), math.log10(373.15)
    y1 = math.log10(math.log10(nu40_cSt + 0.7))
    y2 = math.log10(math.log10(nu100_cSt + 0.7))
    B = (y1 - y2) / (t2 - t1)
    A = y1 + B * t1
    return 10.0 ** (10.0 ** (A - B * np.log10(T))) - 0.7


# f_t, f_H (4.3.1, 4.3.2) ------------------------------------------------------------------

#: Temperature factor f_t of the dynamic rating (Eq 4-10). The book prints no table; these
#: are the values rolling-bearing makers publish (e.g. NTN and JTEKT/Koyo catalogues,
#: "temperature factor"): 1.00 up to 150 C, 0.95 at 175, 0.90 at 200, 0.75 at 250, 0.60 at 300.
TEMPERATURE_TABLE_C = (150.0, 175.0, 200.0, 250.0, 300.0)
TEMPERATURE_FACTORS = (1.00, 0.95, 0.90, 0.75, 0.60)


def temperature_factor(temperature_C: Floats) -> Floats:
    """f_t: 1 up to 150 deg C, then linear between the table points (Eq 4-10); the book:
    no effect below 100 deg C. Above 300 deg C bearing steel is not rated (ValueError)."""
    T = np.asanyarray(temperature_C, dtype=float)
    if np.any(T > TEMPERATURE_TABLE_C[-1]):
        raise ValueError(f"no temperature factor above {TEMPERATURE_TABLE_C[-1]:g} C")
    return np.interp(T, TEMPERATURE_TABLE_C, TEMPERATURE_FACTORS)


#: Surface hardness at and above which the rating holds unreduced.
HARDNESS_REFERENCE_HRC = 58.0


def hardness_factor(hardness_HRC: Floats) -> Floats:
    """f_H = (HRC/58)^3.6 below HRC 58, else 1 (Eq 4-11).

    The book takes HRC 60 as its base but prints no table; the reduction used is that of
    Harris and Kotzalas, Rolling Bearing Analysis (2006), for rating hardness 58 HRC.
    """
    H = np.asanyarray(hardness_HRC, dtype=float)
    return np.minimum((H / HARDNESS_REFERENCE_HRC) ** 3.6, 1.0)


# a4, clearance (4.4.6) ----------------------------------------------------------------------


def clearance_factor(measured_accel_ratio: Floats) -> Floats:
    """a4 = 1/3 + 2/3 B/A (Eq 4-25): B the measured peak acceleration of the output,
    A the peak of the cam law. a4 multiplies the inertia torques in Eq 4-16."""
    r = np.asanyarray(measured_accel_ratio, dtype=float)
    return 1.0 / 3.0 + 2.0 / 3.0 * r


#: a4 the book gives for an indexer driven through a backlash-adjusted reducer (4.4.6 (4)).
A4_REDUCER = 1.2


def inertia_load_ratio(T_i: float, T_oi: float, T_f: float, T_s: float) -> float:
    """epsilon = (T_i + T_oi - T_f) / T_s [-] (Eq 4-26; the book prints it in %)."""
    return (T_i + T_oi - T_f) / T_s


def output_backlash_deg(input_backlash_deg: float, Cv: float, stops: int, index_angle_deg: float) -> float:
    """B_a = B_i v_max 360 / (S theta) [deg] (Eq 4-27): input-side play seen at the output."""
    return input_backlash_deg * Cv * 360.0 / (stops * index_angle_deg)


def input_backlash_deg(stages: Iterable[tuple[float, float]], center_distance_mm: float) -> float:
    """B_i, total play of the input train [deg] (Eq 4-28), as printed:

        B_i = cbrt( 100/D * K1 (sum B1 + K2 (sum B2 + ... Kn (sum Bn))) )

    stages: [(sum of the play of stage k [deg], speed ratio K_k)], from the indexer outward;
    D: the indexer's centre distance [mm] (100 mm is the reference).
    """
    acc = 0.0
    for backlash, ratio in reversed(list(stages)):
        acc = ratio * (backlash + acc)
    return float(np.cbrt(100.0 / center_distance_mm * acc))
