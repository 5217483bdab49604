"""The book's own arithmetic of chapter 5, kept to compare with camtool's SI results.

`book_method` applies the formulas as printed (Eq 5-8, 5-16, 5-17, 5-18, example 6) with
the book's constants and the catalogue coefficients rounded as a catalogue prints them.
This reproduces the numbers the book prints, unit mix-ups included, and so explains each
difference from camtool (docs/errata.md, docs/sizing.md).
"""

from __future__ import annotations

from typing import Any

from ..spec import model as m
from .inertia import body_inertia
from .results import Sizing

_REASONS = {
    "M_J": "the book's constant 0.628 = 2*pi/10 gives daN*m, printed as N*m (Eq 5-8)",
    "M_D": "the book adds its daN*m inertia torque to friction and external torques in N*m (Eq 5-11)",
    "M_V": "as M_D, times Cd (Eq 5-13, 5-14)",
    "M_e": "daN*m inertia terms added to N*m friction and external terms (Eq 5-16, 5-17)",
    "P_kW": "the divisor 974 assumes M_e in kgf*m; camtool uses P = M_e * omega_in (Eq 5-18)",
}
_HALF_TURN = (
    "; its factor 360/(S*beta) ignores that 6- and 8-stop cams turn half a revolution per index "
    "(camtool: Cv*tau_h/theta_c)"
)
_RING = "; the book computes a ring with (D^2 - d^2)/8 (5.12 example 2), Table 5-2 gives (D^2 + d^2)/8"


def book_inertia(load: m.Load) -> tuple[float, bool]:
    """J_T as the book's example 2 computes it: a ring with m (D^2 - d^2)/8."""
    total, ring = 0.0, False
    for body in load.bodies:
        if isinstance(body, m.HollowDisc):
            ring = True
            reflect = load.ratio**2 if body.side == "driven" else 1.0
            total += int(body.count) * body.mass_kg * (body.outer_diameter_m**2 - body.inner_diameter_m**2) / 8 * reflect
        else:
            total += body_inertia(body, load.ratio)
    return total, ring


def book_method(spec: m.Spec, result: Sizing, Ja: float | None, indexer: m.Indexer | None = None) -> dict:
    """The book's printed-style M_J, M_D, M_V, M_e [book units] and P [kW] for this spec.

    Cv, Ca and k are those the spec's reference prints, else camtool's rounded to 2 decimals;
    J_T is the printed one when the reference gives it (the book rounds it before use), else
    the book's way of computing it.
    """
    load = spec.require("load", command="size")
    ix: Any = indexer or spec.require("indexer", command="size")  # the fields of its kind (Indexer._kind_fields)
    cyc, co, tqs = result.cycle, result.coefficients, result.torques
    given = spec.reference.coefficients if spec.reference is not None else None
    Cv, Ca, k = (
        getattr(given, name, None) or round(value, 2) for name, value in (("Cv", co.Cv), ("Ca", co.Ca), ("k", co.k))
    )
    Cd = round(result.life_factor, 2)
    J_computed, ring = book_inertia(load)
    J_printed = spec.reference.printed.J_T if spec.reference is not None else None
    J_T = J_printed or J_computed
    t1 = cyc.index_time_s
    if ix.oscillates:
        H = ix.stroke_deg
        # example 6: M_J = J_T Ca H / (572.9 t1^2); M_e = (M_J + M_1) k + Cv (M_F + M_L) H / T_A
        M_J = J_T * Ca * H / (572.9 * t1**2)
        M_1 = (Ja or 0.0) * Ca * H / (573.0 * t1**2)
        lever = H / ix.rise_angle_deg
    else:
        S = ix.stops
        M_J = J_T * Ca * 0.628 / (S * t1**2)  # Eq 5-8
        M_1 = (Ja or 0.0) * Ca * 0.628 / (S * t1**2)  # Eq 5-16
        lever = 360.0 / (S * ix.input_angle_deg)  # Eq 5-17
    M_F, M_L, M_P = tqs.friction, abs(tqs.external), tqs.dwell
    M_D = M_J + M_F + M_L
    M_V = max(M_D, M_P) * Cd
    M_e = (M_J + M_1) * k + Cv * lever * (M_F + M_L)
    P_kW = M_e * cyc.input_speed_rpm / 974.0  # Eq 5-18
    return {
        "coefficients": {"Cv": Cv, "Ca": Ca, "k": k, "Cd": Cd},
        "values": {"M_J": M_J, "M_D": M_D, "M_V": M_V, "M_e": M_e, "P_kW": P_kW},
        "J_T": J_computed,
        "ring_variant": ring,
    }


def comparison(spec: m.Spec, result: Sizing, Ja: float | None, indexer: m.Indexer | None = None) -> dict:
    """The `book_comparison` block: camtool's value, the book method's, the printed one, why."""
    book = book_method(spec, result, Ja, indexer)
    ref = spec.reference
    printed = ref.printed.model_dump() if ref is not None else {}
    t = result.torques
    ours = {"M_J": t.inertia, "M_D": t.dynamic, "M_V": t.design, "M_e": t.input_peak, "P_kW": result.power_W / 1000}
    indexer = indexer or spec.require("indexer", command="size")
    half_turn = not indexer.oscillates and result.cycle.cam_angle_rad < result.cycle.index_angle_rad
    quantities = {}
    for key, value in ours.items():
        reason = _REASONS[key]
        if key == "M_e" and half_turn:
            reason += _HALF_TURN
        if key in ("M_J", "M_D", "M_V", "M_e") and book["ring_variant"]:
            reason += _RING
        quantities[key] = {
            "camtool": value,
            "camtool_unit": "kW" if key == "P_kW" else "N*m",
            "book_method": book["values"][key],
            "book_unit": "kW (from kgf*m)" if key == "P_kW" else "mixed daN*m and N*m",
            "printed": printed.get(key),
            "reason": reason,
        }
    return {
        "method": "the book's formulas and constants (5.4-5.11) with the coefficients it prints "
        "(else camtool's, rounded to 2 decimals)",
        "source": ref.source if ref is not None else None,
        "book_coefficients": book["coefficients"],
        "book_inertia_kgm2": {"computed": book["J_T"], "printed": printed.get("J_T")},
        "quantities": quantities,
        "book_size": ref.size if ref is not None else None,
        "camtool_size": result.selection.size if result.selection else None,
        "size_reason": _size_reason(ref.size if ref is not None else None, result),
        "notes": list(ref.notes) if ref is not None else [],
    }


def _size_reason(book_size: str | None, result: Sizing) -> str | None:
    """Why camtool selects another size than the book (None where they agree or the book names
    none): the book's size's rating at the index rate against camtool's M_V, and its static limit
    against M_P (Eq 5-13, 5-14), with the book's own M_V beside."""
    chosen = result.selection.size if result.selection else None
    if not book_size or book_size == chosen:
        return None
    catalogue, t, rate = result.catalogue, result.torques, result.cycle.index_rate_per_min
    size = catalogue.find_size(book_size)
    if size is None:
        return f"the book's {book_size} is not in catalogue {catalogue.series}"
    rated = catalogue.rated_torque(size, rate)
    if rated < t.design:
        why = (f"the book's {book_size} is rated {rated:.4g} N*m at {rate:.1f} index/min, below camtool's "
               f"M_V = {t.design:.4g} N*m")
    elif size.static_torque_Nm < t.dwell:
        why = f"the book's {book_size} holds {size.static_torque_Nm:.4g} N*m static, below M_P = {t.dwell:.4g} N*m"
    else:
        why = (f"the book's {book_size} carries M_V = {t.design:.4g} N*m (rated {rated:.4g} N*m at {rate:.1f} "
               f"index/min), but {chosen} is the smallest that does")
    return why
