"""Indexer selection (book 5.1-5.11): from a spec to torques, power and a catalogue size.

`size_indexer` chains the plain functions of `inertia`, `timing`, `torques` and `catalogue`;
`book.book_method` repeats the book's arithmetic for the comparison; what they make is in
`results`.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import BadInput, checked
from .life_factor import life_factor
from ..motion.characteristics import characteristics
from ..motion.laws import MotionLaw, law_of
from . import torques as tq
from .book import comparison
from .catalogue import Catalogue, CatalogueSize, Configuration, load_catalogue
from .inertia import body_inertia
from .results import Coefficients, Selection, Sizing, Torques
from .timing import Cycle, indexer_cycle, oscillator_cycle
from ..spec.model import Indexer, MotionSpec, Spec

#: Largest recommended ratio of fixture centre distance to indexer centre distance (Eq 5-15).
FIXTURE_RATIO_LIMIT = 4.0


def coefficients(law: MotionLaw, cycle: Cycle, config: Configuration | None) -> Coefficients:
    """Cv, Ca, k from the motion law and the geometry; a catalogue configuration may override.

    k = max|v a|/Am * tau_h/theta_c (`torques.input_torque_coefficient`), with max|v a| taken
    over both signs so that an asymmetric law is sized on its larger side.
    """
    ch = characteristics(law)
    ratio = ch.power_factor / ch.Ca
    Cv, Ca = ch.Cv, ch.Ca
    k = tq.input_torque_coefficient(ratio, cycle.output_angle_rad, cycle.cam_angle_rad)
    source = "motion law"
    if config is not None and any(v is not None for v in (config.Cv, config.Ca, config.k)):
        Cv = config.Cv if config.Cv is not None else Cv
        Ca = config.Ca if config.Ca is not None else Ca
        k = config.k if config.k is not None else k
        source = "catalogue"
    return Coefficients(law.label(), Cv, Ca, ratio, k, source)


def _inertia_parts(load) -> list[dict]:
    parts = []
    for i, body in enumerate(load.bodies):
        parts.append(
            {
                "name": body.name or f"bodies[{i}]",
                "shape": body.shape,
                "count": body.count,
                "side": body.side,
                "inertia_kgm2": body_inertia(body, load.ratio),
            }
        )
    return parts


def _select(catalogue: Catalogue, M_V: float, M_P: float, rate: float) -> CatalogueSize | None:
    """Smallest size whose rating at `rate` carries M_V and whose static limit carries M_P (Eq 5-14)."""
    M_V, M_P = checked(M_V, "M_V"), checked(M_P, "M_P")
    for s in sorted(catalogue.sizes, key=lambda s: s.center_distance_mm):
        if checked(catalogue.rated_torque(s, rate), f"the rating of {s.size}") >= M_V and s.static_torque_Nm >= M_P:
            return s
    return None


#: The law of a kind no catalogue row gives one for, and the spec names none (book 5.12's default).
_MODIFIED_SINE = MotionSpec(law="modified_sine")


def size_indexer(spec: Spec, base_dir: Path | None = None, *, indexer: Indexer | None = None,
                 turns: float | None = None) -> Sizing:
    """Size the indexer of `spec` (sections indexer, timing, load, life_h; catalogue optional):
    `indexer` for the spec's own section (the one its cam section describes: api.jobs), its cam
    turning `turns` times per index (default Eq 5-4, 5-5 of the parallel indexers). A catalogue
    with no indexers of its kind sizes nothing: the cycle, torques and power are computed, and a
    warning says no size was selected."""
    timing, load = spec.require("timing", "load", command="size")
    if indexer is None:
        indexer = spec.require("indexer", command="size")
    if not load.bodies:
        raise BadInput("load.bodies: empty; list what the output drives (Table 5-2 shapes)")
    catalogue = load_catalogue(spec.catalogue, base_dir)
    warnings: list[str] = []
    config = catalogue.configuration(indexer) if catalogue.offers(indexer.kind) else None
    if config is None:
        warnings.append(f"indexer.kind: catalogue {catalogue.series} has no {indexer.kind} indexers, so no size is "
                        "selected; give a vendor catalogue with catalogue: FILE.yaml (docs/sizing.md, 'Catalogue files')")

    if indexer.oscillates:
        assert indexer.stroke_deg is not None and indexer.rise_angle_deg is not None  # the model requires them
        cycle = oscillator_cycle(indexer.stroke_deg, indexer.rise_angle_deg, timing)
    else:
        assert indexer.stops is not None and indexer.input_angle_deg is not None  # the model requires them
        cycle = indexer_cycle(indexer.stops, indexer.input_angle_deg, timing, turns)
    warnings.extend(cycle.warnings)

    catalogue_law = law_of(config.motion if config is not None else indexer.motion or _MODIFIED_SINE)
    if indexer.motion is not None:
        law = law_of(indexer.motion)
        if law.label() != catalogue_law.label():
            warnings.append(
                f"indexer.motion {law.label()} differs from the catalogue's {catalogue_law.label()} "
                f"for this configuration; the ratings assume the catalogue's cam"
            )
        coeff = coefficients(law, cycle, None)
    else:
        law = catalogue_law
        coeff = coefficients(law, cycle, config)

    t1, tau_h = cycle.index_time_s, cycle.output_angle_rad
    w_max = tq.omega_max(coeff.Cv, tau_h, t1)
    a_max = tq.alpha_max(coeff.Ca, tau_h, t1)
    parts = _inertia_parts(load)
    J_T = sum(p["inertia_kgm2"] for p in parts)
    M_J = tq.inertia_torque(J_T, a_max)
    f = load.friction
    M_F = tq.friction_torque(f.normal_force_N, f.radius_m, f.mu, load.ratio)
    M_L = tq.external_torque(load.external_index.force_N, load.external_index.radius_m, load.ratio)
    M_P = abs(tq.external_torque(load.external_dwell.force_N, load.external_dwell.radius_m, load.ratio))
    M_D = M_J + M_F + abs(M_L)
    life_h = spec.life_h if spec.life_h is not None else catalogue.rating.rated_life_h
    if spec.life_h is None:
        warnings.append(f"life_h not given: sized for the catalogue's rated {life_h:g} h")
    Cd = float(life_factor(life_h, catalogue.rating.rated_life_h))
    M_V = max(M_D, M_P) * Cd  # Eq 5-13, 5-14

    rate = cycle.index_rate_per_min
    chosen: CatalogueSize | None
    if config is None:
        chosen = None
    elif indexer.size:
        chosen = catalogue.size(indexer.size)
    else:
        chosen = _select(catalogue, M_V, M_P, rate)
    selection = None
    M_1 = Ja_chosen = 0.0
    if chosen is not None:
        rated = catalogue.rated_torque(chosen, rate)
        selection = Selection(
            catalogue.designation_of(chosen, indexer), chosen.size, rated, chosen.static_torque_Nm,
            rated / M_V, chosen.center_distance_mm, bool(indexer.size),
        )
        assert config is not None  # a size is chosen only from a configuration of the kind
        Ja_chosen = chosen.output_inertia_kgm2[config.inertia]
        M_1 = tq.inertia_torque(Ja_chosen, a_max)  # Eq 5-16
        if selection.margin < 1.0:
            warnings.append(f"{chosen.size}: rated {rated:.1f} N*m at {rate:.1f}/min is below M_V = {M_V:.1f} N*m")
        if chosen.static_torque_Nm < M_P:
            warnings.append(f"{chosen.size}: static limit {chosen.static_torque_Nm:g} N*m is below M_P = {M_P:.1f} N*m")
        if load.fixture_center_distance_m is not None:
            ratio = load.fixture_center_distance_m / (chosen.center_distance_mm / 1000.0)
            if ratio > FIXTURE_RATIO_LIMIT:
                warnings.append(
                    f"load.fixture_center_distance_m: Ls/L = {ratio:.2f} > {FIXTURE_RATIO_LIMIT:g} (Eq 5-15); "
                    f"indexing accuracy suffers: choose a larger size or move the fixtures in"
                )
    elif config is not None:
        warnings.append(
            f"no size of catalogue {catalogue.series} carries M_V = {M_V:.1f} N*m at {rate:.1f} index/min "
            f"(largest: {catalogue.sizes[-1].size}); lengthen the index time or split the load"
        )
    M_e = tq.input_peak_torque(M_J, M_1, coeff.k, coeff.Cv, tau_h, cycle.cam_angle_rad, M_F, abs(M_L))
    P = tq.power(M_e, cycle.input_speed_rad_s)
    if catalogue.estimated:
        warnings.append(
            f"catalogue {catalogue.series}: ratings are camtool estimates, not vendor data; confirm with the maker"
        )
    torques = Torques(M_J, M_F, M_L, M_D, M_P, M_V, M_1, M_e)
    result = Sizing(
        cycle=cycle, coefficients=coeff, omega_max_rad_s=w_max, alpha_max_rad_s2=a_max, inertia_kgm2=J_T,
        inertia_parts=parts, life_factor=Cd, torques=torques, power_W=P, selection=selection,
        catalogue_series=catalogue.series, warnings=warnings, law=law, output_inertia_kgm2=Ja_chosen,
        catalogue=catalogue, selectable=config is not None,
    )
    # the book's M_1 uses the Ja of the size it chose, when the spec records it
    ref_size = spec.reference.size if spec.reference is not None and spec.reference.size else None
    ja_size = (catalogue.find_size(ref_size) or chosen) if ref_size else chosen
    Ja = ja_size.output_inertia_kgm2[config.inertia] if ja_size is not None and config is not None else None
    result.book_comparison = comparison(spec, result, Ja, indexer)
    return result
