"""`camtool life`: from the spec's life section (and its sizing sections) to component and
system lives, the Hertz check and the indexer life (book chapter 4)."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..errors import BadInput, checked
from . import factors as fx
from . import hertz, indexer, rating
from .load import LoadHistory, PressureAngle, book_two_level, cycle_history, equivalent_load

if TYPE_CHECKING:
    from ..sizing.results import Sizing
    from ..spec.model import Spec


@dataclass(kw_only=True)
class ComponentLife:
    name: str
    kind: str
    dynamic_rating_N: float  # C after f_t and f_H
    equivalent_load_N: float
    load_source: str
    speed_rpm: float
    L10_rev: float  # 10^6 revolutions
    L10_h: float
    a3: float
    adjusted_life_h: float
    fn: float
    fh: float
    rating_factor: float  # f_t f_H, by which the data-sheet rating is reduced
    exponent: float  # p
    equivalent_load_book: dict | None = None  # the book's two-level forms, for a load from the history


@dataclass(kw_only=True)
class LifeAnalysis:
    components: list[ComponentLife]
    factors: dict
    system_life_h: float
    limiting_component: str
    required_life_h: float | None = None
    hertz: dict | None = None
    indexer: dict | None = None
    warnings: list[str] = field(default_factory=list)
    taken_from: dict[str, str] | None = None  # where the load history's pressure angle and radius came from

    @property
    def failures(self) -> list[str]:
        """The required checks that fail: the system life against life_h, the Hertz pressure."""
        out = []
        if self.required_life_h is not None and checked(self.system_life_h, "the system life") < self.required_life_h:
            out.append(self._life_shortfall())
        if self.hertz is not None and checked(self.hertz["pressure_MPa"], "the Hertz pressure") > self.hertz["allowable_MPa"]:
            out.append(f"life.contact: Hertz pressure {self.hertz['pressure_MPa']:.0f} MPa exceeds the allowable "
                       f"{self.hertz['allowable_MPa']:.0f} MPa: a larger roller, a wider cam or a larger size")
        return out

    @property
    def feasible(self) -> bool:
        return not self.failures

    def _life_shortfall(self) -> str:
        """Why the system life falls short, and the dynamic rating the limiting part would need
        (as its data sheet states it) for the system to reach the required life (Eq 4-6)."""
        lim = next(c for c in self.components if c.name == self.limiting_component)
        head = (f"life_h: the system life (Eq 4-6) is {self.system_life_h:,.0f} h, below the required "
                f"{self.required_life_h:,.0f} h; it is limited by {lim.name} ({lim.adjusted_life_h:,.0f} h)")
        assert self.required_life_h is not None  # only called when the system falls short of it
        need = required_rating_N(lim, [c.adjusted_life_h for c in self.components if c is not lim],
                                 self.required_life_h)
        if need is None:
            return head + "; the other components alone fall short of it too, so each needs a larger rating"
        return head + (f", which needs a dynamic rating of at least {need:,.0f} N (now "
                       f"{lim.dynamic_rating_N / lim.rating_factor:,.0f} N on its data sheet)")

    def as_dict(self) -> dict:
        limiting = next(c for c in self.components if c.name == self.limiting_component)
        return {
            "components": [
                {
                    "name": c.name, "kind": c.kind, "dynamic_rating_N": c.dynamic_rating_N,
                    "equivalent_load_N": c.equivalent_load_N, "load_source": c.load_source,
                    "equivalent_load_book": c.equivalent_load_book,
                    "speed_rpm": c.speed_rpm, "L10_rev": c.L10_rev * 1e6, "L10_h": c.L10_h,
                    "a3": c.a3, "fn": c.fn, "fh": c.fh, "adjusted_life_h": c.adjusted_life_h,
                }
                for c in self.components
            ],
            "factors": {**self.factors, "a3": limiting.a3, "fn": limiting.fn, "fh": limiting.fh},
            "hertz_pressure_MPa": self.hertz["pressure_MPa"] if self.hertz else None,
            "hertz": self.hertz,
            "system_life_h": self.system_life_h,
            "required_life_h": self.required_life_h,
            "limiting_component": self.limiting_component,
            "indexer": self.indexer,
            **({"load_history_from": self.taken_from} if self.taken_from else {}),
            "feasible": self.feasible,
            "failures": self.failures,
            "warnings": self.warnings,
        }


def required_rating_N(component: ComponentLife, other_lives_h: Iterable[float], required_life_h: float) -> float | None:
    """The data-sheet dynamic rating [N] at which `component` brings the system life (Eq 4-6,
    1/L = sum 1/L_i) to `required_life_h` with the other parts as they are, or None when the
    others alone already fall short. Its life scales as C^p (Eq 4-1)."""
    spare = 1.0 / required_life_h - float(np.sum(1.0 / np.asarray(list(other_lives_h) or [np.inf])))
    if spare <= 0:
        return None
    life_needed = 1.0 / spare
    C = component.dynamic_rating_N * (life_needed / component.adjusted_life_h) ** (1.0 / component.exponent)
    return C / component.rating_factor


def _viscosity(life) -> float | None:
    if life.oil_viscosity_cSt is not None:
        return life.oil_viscosity_cSt
    if life.oil is not None:
        return float(fx.viscosity_at(life.operating_temperature_C, life.oil.viscosity_40C_cSt, life.oil.viscosity_100C_cSt))
    return None


def _clearance(life, warnings) -> float:
    c = life.clearance
    if c.a4 is not None:
        return c.a4
    if c.measured_accel_ratio is not None:
        return float(fx.clearance_factor(c.measured_accel_ratio))
    warnings.append(f"clearance: no a4 or measured_accel_ratio; using the book's a4 = {fx.A4_REDUCER:g} (4.4.6)")
    return fx.A4_REDUCER


def follower_load_history(spec: Spec, sizing: Sizing, a4: float,
                          pressure_history: Callable[[], PressureAngle | None] | None) -> LoadHistory:
    """The follower load over one cycle from the sizing result (needs life.follower), with the
    pressure angle given, or over the cycle from `pressure_history()` (the synthesised cam)."""
    life = spec.require("life", command="life")
    oscillates = spec.indexer is not None and spec.indexer.oscillates  # else the cam section is the indexer
    if life.follower is None:
        raise BadInput("life.follower: needed to derive follower loads; give pressure_angle_deg and pitch_radius_mm, "
                       "or add a cam section")
    l_mm = life.follower.pitch_radius_mm or getattr(spec.cam, "roller_pitch_radius_mm", None)
    if l_mm is None:
        raise BadInput("life.follower.pitch_radius_mm: required without a cam section (roller pitch radius l)")
    phi: float | PressureAngle | None
    if life.follower.pressure_angle_deg is not None:
        phi = math.radians(life.follower.pressure_angle_deg)
    else:
        if spec.cam is None or pressure_history is None:
            raise BadInput("life.follower.pressure_angle_deg: required without a cam section whose design gives the "
                           "follower's pressure angle (parallel, barrel, roller_gear)")
        phi = pressure_history()
        if phi is None:
            raise BadInput("cam: the cam is infeasible (camtool profile says why); give "
                           "life.follower.pressure_angle_deg")
    cyc, t = sizing.cycle, sizing.torques
    # an oscillator strokes out and back in one turn: two equal halves (example 6's t2 = t4)
    halves = 2.0 if oscillates else 1.0
    index_fraction = cyc.index_angle_rad * halves / (2.0 * math.pi)
    return cycle_history(
        sizing.law, index_fraction, cyc.output_angle_rad, cyc.index_time_s,
        sizing.inertia_kgm2 + sizing.output_inertia_kgm2,
        t.friction, t.external, t.dwell, l_mm / 1000.0, phi,
        life.follower.rollers_in_contact, a4, cycle_angle_rad=cyc.cam_angle_rad / index_fraction,
    )


def life_analysis(spec: Spec, base_dir: Path | None = None,
                  pressure_history: Callable[[], PressureAngle | None] | None = None,
                  sizing_of: Callable[[], Sizing] | None = None) -> LifeAnalysis:
    """Lives of the spec's components, their system life, Hertz pressure and indexer life.
    `pressure_history()`, when given, returns the follower's pressure angle phi(T, torque,
    indexing) over the cycle from the spec's cam (geometry.design.pressure_history), or None for
    a cam that cannot be made; it is called only when a load history needs it. `sizing_of()`
    sizes the spec's indexer as the size job does (default `size_indexer` of its sections)."""
    life = spec.require("life", command="life")
    warnings: list[str] = []
    a1 = float(fx.reliability_factor(life.reliability_pct, life.reliability_standard))
    a2 = fx.material_factor(life.material)
    try:
        f_t = float(fx.temperature_factor(life.operating_temperature_C))
    except ValueError as exc:
        raise BadInput(f"life.operating_temperature_C: {exc}") from None
    f_H = float(fx.hardness_factor(life.hardness_HRC))
    a4 = _clearance(life, warnings)
    nu = _viscosity(life)
    if nu is None:
        warnings.append("life: no oil given; a3 = 1")

    sizing = None
    if not spec.missing_sections("size"):
        from ..sizing.selection import size_indexer

        sizing = sizing_of() if sizing_of is not None else size_indexer(spec, base_dir)
    needs_history = any(c.equivalent_load_N is None for c in life.components) or (
        life.contact is not None and life.contact.load_N is None
    )
    history = None
    taken: dict[str, str] | None = None
    if needs_history:
        if sizing is None:
            raise BadInput(
                "life.components: equivalent_load_N omitted, but the spec has no indexer, timing and load "
                "sections to derive it from; give equivalent_load_N"
            )
        history = follower_load_history(spec, sizing, a4, pressure_history)
        follower = life.follower
        assert follower is not None  # the history needs it (follower_load_history)
        taken = {
            "pressure_angle": ("life.follower.pressure_angle_deg" if follower.pressure_angle_deg is not None
                               else f"the designed {spec.cam.kind if spec.cam else ''} cam, over the cycle"),
            "pitch_radius": ("life.follower.pitch_radius_mm" if follower.pitch_radius_mm is not None
                             else "cam.roller_pitch_radius_mm"),
        }

    comps = []
    for c in life.components:
        p = rating.exponent(c.kind)
        C = c.dynamic_rating_N
        if C is None:
            g = c.rating
            C = float(rating.dynamic_rating(g.f_c, g.rows, g.effective_length_mm, g.contact_angle_deg,
                                            g.rolling_elements, g.diameter_mm))
        C *= f_t * f_H  # Eq 4-10, 4-11
        book = None
        if c.equivalent_load_N is not None:
            P, source = c.equivalent_load_N, "given"
        else:
            assert history is not None  # made above whenever a load is omitted
            P, source = equivalent_load(history, p), "load history (Eq 4-12)"
            P1 = history.peak_index_load_N
            b413, b415 = book_two_level(P1, history.index_fraction, p)
            book = {"peak_index_load_N": P1, "eq_4_13_N": b413, "eq_4_15_N": b415}
        a3 = 1.0 if nu is None else float(fx.lubrication_factor(nu, c.kind))
        L10 = float(rating.rated_life_rev(C, P, p))
        L10_h = float(rating.life_hours(L10, c.speed_rpm))
        comps.append(
            ComponentLife(
                name=c.name, kind=c.kind, dynamic_rating_N=C, equivalent_load_N=P, load_source=source,
                speed_rpm=c.speed_rpm, L10_rev=L10, L10_h=L10_h, a3=a3, adjusted_life_h=a1 * a2 * a3 * L10_h,
                fn=float(rating.speed_factor(c.speed_rpm, p)), fh=float(rating.life_coefficient(C, P, c.speed_rpm, p)),
                rating_factor=f_t * f_H, exponent=p, equivalent_load_book=book,
            )
        )
        if a3 < 1.0:
            warnings.append(f"{c.name}: oil viscosity {nu:.3g} cSt is below the {fx.MIN_VISCOSITY_CST[c.kind]:g} cSt "
                            f"a {c.kind} bearing needs: a3 = {a3:.2f} < 1 (4.4.5)")

    lives = [c.adjusted_life_h for c in comps]
    system = float(rating.system_life(lives))
    limiting = comps[int(np.argmin(lives))].name
    result = LifeAnalysis(
        components=comps, factors={"a1": a1, "a2": a2, "a4": a4, "f_t": f_t, "f_H": f_H, "viscosity_cSt": nu},
        system_life_h=system, limiting_component=limiting, required_life_h=spec.life_h, warnings=warnings,
        taken_from=taken,
    )
    if life.contact is not None:
        result.hertz = _hertz(spec, history)
    if sizing is not None and sizing.selection is not None and life.clearance.input_stages:
        result.factors["clearance"] = _backlash(spec, sizing)
    if sizing is not None and sizing.selection is not None:
        result.indexer = _indexer_life(spec, sizing, a1 * a2 * (1.0 if nu is None else float(fx.lubrication_factor(nu))),
                                       a4, f_t * f_H)
    if sizing is not None:
        warnings.extend(w for w in sizing.warnings if "estimates" in w)
    return result


def _backlash(spec, sizing) -> dict:
    """B_i, B_a and the inertia load ratio (Eq 4-26..4-28). The chart that maps them to a4 is
    not in the book, so a4 itself stays as given (or the book's 1.2)."""
    t, sel = sizing.torques, sizing.selection
    stages = [(s.backlash_deg, s.speed_ratio) for s in spec.life.clearance.input_stages]
    B_i = fx.input_backlash_deg(stages, sel.center_distance_mm)
    ix = spec.indexer
    stops = 1 if ix.oscillates else ix.stops
    angle = ix.rise_angle_deg if ix.oscillates else ix.input_angle_deg
    B_a = fx.output_backlash_deg(B_i, sizing.coefficients.Cv, stops, angle)
    eps = fx.inertia_load_ratio(t.inertia, t.internal_inertia, t.friction, sel.static_torque_Nm)
    return {"input_backlash_deg": B_i, "output_backlash_deg": B_a, "inertia_load_ratio_pct": 100.0 * eps}


def _hertz(spec, history) -> dict:
    c = spec.life.contact
    cam = spec.cam
    # a parallel cam section has the rollers; the other kinds do not (yet)
    r_mm = c.roller_radius_mm or getattr(cam, "roller_radius_mm", None)
    L_mm = c.length_mm or getattr(cam, "roller_width_mm", None)
    if r_mm is None or L_mm is None:
        raise BadInput("life.contact: give roller_radius_mm and length_mm (or a cam section with them)")
    Q = c.load_N if c.load_N is not None else history.peak_index_load_N
    rho = float(hertz.curvature_sum(r_mm / 1000.0, (c.cam_radius_mm / 1000.0) if c.cam_radius_mm else np.inf))
    if rho <= 0:
        raise BadInput("life.contact.cam_radius_mm: a concave cam must be larger than the roller")
    E = hertz.contact_modulus(c.E_GPa * 1e9, c.poisson)
    p = float(hertz.line_contact_pressure(Q, L_mm / 1000.0, rho, E))
    b = float(hertz.contact_half_width(Q, L_mm / 1000.0, rho, E))
    return {"load_N": Q, "pressure_MPa": p / 1e6, "half_width_mm": b * 1000.0, "allowable_MPa": c.allowable_MPa,
            "margin": c.allowable_MPa / (p / 1e6)}


def _indexer_life(spec, sizing, adjust, a4, rating_factor) -> dict:
    """Eq 4-16 for the sized indexer, and the smallest size for the spec's life_h."""
    catalogue = sizing.catalogue
    t, cyc = sizing.torques, sizing.cycle
    T_load = indexer.load_torque(t.inertia, t.internal_inertia, t.friction, t.external, a4)
    rate = cyc.index_rate_per_min
    size = catalogue.size(sizing.selection.size)
    T_op = catalogue.rated_torque(size, rate) * rating_factor
    L_h = float(indexer.indexer_life_h(T_op, T_load, adjust, catalogue.rating.rated_life_h))
    out = {"size": size.size, "rated_torque_Nm": T_op, "load_torque_Nm": T_load, "life_h": L_h,
           "required_life_h": spec.life_h, "size_for_required_life": None, "required_rated_torque_Nm": None}
    if spec.life_h is not None:
        need = float(indexer.required_rated_torque(T_load, spec.life_h, adjust, catalogue.rating.rated_life_h))
        out["required_rated_torque_Nm"] = need
        for s in sorted(catalogue.sizes, key=lambda s: s.center_distance_mm):
            if catalogue.rated_torque(s, rate) * rating_factor >= need:
                out["size_for_required_life"] = s.size
                break
    return out
