"""What the indexer's selection makes (book 5.1-5.11): the cam's coefficients, the torques, the
catalogue size chosen, and the whole sizing with its verdict (`selection.size_indexer`)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

from ..errors import checked
from ..motion.laws import MotionLaw
from .catalogue import Catalogue
from .timing import Cycle


@dataclass(frozen=True)
class Coefficients:
    """Cv, Ca and k of the cam (Table 3-1; docs/errata.md)."""

    law: str
    Cv: float
    Ca: float
    power_ratio: float  # max(v a)/Am
    k: float
    source: str  # "motion law" or "catalogue"


@dataclass(frozen=True)
class Torques:
    """Output-side and input-side torques [N*m] (Eq 5-8..5-17)."""

    inertia: float  # M_J
    friction: float  # M_F
    external: float  # M_L
    dynamic: float  # M_D = M_J + M_F + M_L
    dwell: float  # M_P
    design: float  # M_V = max(M_D, M_P) Cd
    internal_inertia: float  # M_1 = Ja alpha_max
    input_peak: float  # M_e


@dataclass(frozen=True)
class Selection:
    designation: str
    size: str
    rated_torque_Nm: float
    static_torque_Nm: float
    margin: float  # rated / M_V
    center_distance_mm: float
    fixed: bool  # the spec fixed the size


@dataclass(kw_only=True)
class Sizing:
    cycle: Cycle
    coefficients: Coefficients
    omega_max_rad_s: float
    alpha_max_rad_s2: float
    inertia_kgm2: float
    inertia_parts: list[dict]
    life_factor: float
    torques: Torques
    power_W: float
    selection: Selection | None
    catalogue_series: str  # the catalogue's name
    warnings: list[str] = field(default_factory=list)
    book_comparison: dict | None = None
    law: MotionLaw  # the law used (not serialised)
    output_inertia_kgm2: float = 0.0  # Ja of the chosen size (Table 5-3), 0 without a size
    catalogue: Catalogue  # what it was sized from (not serialised)
    selectable: bool = True  # the catalogue has indexers of the kind (else nothing is selected, and that is no failure)

    @property
    def failures(self) -> list[str]:
        """The required checks that fail: a size that carries M_V at the index rate and whose
        static limit carries M_P (Eq 5-13, 5-14); none where the catalogue offers no size of the kind."""
        s, t = self.selection, self.torques
        if s is None and not self.selectable:
            return []
        if s is None:
            return [f"no size of catalogue {self.catalogue_series} carries M_V = {t.design:.1f} N*m at "
                    f"{self.cycle.index_rate_per_min:.1f} index/min; lengthen the index time or split the load"]
        out = []
        if checked(s.margin, "the size's margin") < 1.0:
            out.append(f"{s.size}: rated {s.rated_torque_Nm:.1f} N*m at {self.cycle.index_rate_per_min:.1f}/min is "
                       f"below M_V = {t.design:.1f} N*m; choose a larger size or lengthen the index time")
        if s.static_torque_Nm < checked(t.dwell, "M_P"):
            out.append(f"{s.size}: static limit {s.static_torque_Nm:g} N*m is below M_P = {t.dwell:.1f} N*m; "
                       "choose a larger size")
        return out

    @property
    def feasible(self) -> bool:
        return not self.failures

    def as_dict(self) -> dict:
        import math

        c = self.cycle
        return {
            "input_angle_deg": math.degrees(c.index_angle_rad),
            "cam_angle_per_index_deg": math.degrees(c.cam_angle_rad),
            "output_angle_per_index_deg": math.degrees(c.output_angle_rad),
            "index_time_s": c.index_time_s,
            "dwell_time_s": c.dwell_time_s,
            "index_rate_per_min": c.index_rate_per_min,
            "input_speed_rpm": c.input_speed_rpm,
            "motion_law": self.coefficients.law,
            "Cv": self.coefficients.Cv,
            "Ca": self.coefficients.Ca,
            "k": self.coefficients.k,
            "coefficients_from": self.coefficients.source,
            "omega_max_rad_s": self.omega_max_rad_s,
            "alpha_max_rad_s2": self.alpha_max_rad_s2,
            "inertia_kgm2": self.inertia_kgm2,
            "inertia_parts": self.inertia_parts,
            "life_factor": self.life_factor,
            "torque_Nm": asdict(self.torques),
            "power_W": self.power_W,
            "catalogue": self.catalogue_series,
            "selection": asdict(self.selection) if self.selection else None,
            "feasible": self.feasible,
            "failures": self.failures,
            "book_comparison": self.book_comparison,
            "warnings": self.warnings,
        }
