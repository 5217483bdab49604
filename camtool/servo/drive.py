"""The feed drive's mechanics referred to the motor shaft (book 6.2): inertias, viscous
dampings and stiffnesses of the gear, worm and screw stages, and the table on its spring.

The model is the book's spring-mass form (Fig 6-2b, Eq 6-13..6-18): everything that turns,
the motor's side of the drive, is rigid and carries the transmission inertia I = J_c + J_s;
all the compliance of the stages is one spring k between the screw's nut and the table of mass
m. The stages' compliances add in series once each is referred to one shaft (Eq 6-7).

Nomenclature: i_k, the speed ratio from the motor to the output shaft of stage k (z2/z1 of
every stage up to it, multiplied); p = L / (2 pi i), the table's travel per radian of the
motor [m/rad], L the screw's lead and i the ratio of all the gear stages.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..spec.model import Servo


def reflected_inertia(J_kgm2: float, ratio: float) -> float:
    """Inertia J on a shaft turning `ratio` times slower than the motor, referred to the motor
    shaft [kg m^2]: J (z1/z2)^2 (6.2.2 (1), J_L = J_1 + J_2 (z1/z2)^2). Viscous damping refers
    the same way (B_L = B_1 + B_2 (z1/z2)^2)."""
    return J_kgm2 / ratio**2


def reflected_stiffness(k_Nm_per_rad: float, ratio: float) -> float:
    """Torsional stiffness k of a shaft turning `ratio` times slower than the motor, referred to
    the motor shaft [N m/rad]: k (z1/z2)^2 (Eq 6-7)."""
    return k_Nm_per_rad / ratio**2


def series_stiffness(stiffnesses: list[float]) -> float:
    """Springs in series on one shaft: 1/k_L = sum 1/k_i (Eq 6-7); a rigid one (inf) adds nothing."""
    compliance = sum(1.0 / k for k in stiffnesses if math.isfinite(k))
    return math.inf if compliance == 0.0 else 1.0 / compliance


def table_inertia(mass_kg: float, travel_per_rad_m: float) -> float:
    """The table's mass referred to a shaft whose radian moves it `travel_per_rad_m` [kg m^2]:
    m (v / (2 pi n))^2 (Eq 6-3, with v/n the travel per turn; the book writes it with the weight
    in gram-force and v in cm/min, and Eq 6-4 its GD^2 = 4 g J: in SI only J is needed)."""
    return mass_kg * travel_per_rad_m**2


def flywheel_effect(J_kgm2: float) -> float:
    """GD^2 [kgf m^2] of an inertia J [kg m^2]: G D^2 = 4 g J in N m^2, so 4 J in kgf m^2, the
    unit of the catalogues the book's Eq 6-4 writes for (GD^2 with G the weight, D the diameter
    of gyration)."""
    return 4.0 * J_kgm2


@dataclass(frozen=True)
class FeedDrive:
    """The drive referred to the motor shaft, SI units."""

    motor_inertia_kgm2: float  # J_M
    transmission_inertia_kgm2: float  # I = J_c + J_s (Eq 6-13): gears and screw at the motor
    table_inertia_kgm2: float  # m p^2 (Eq 6-3)
    motor_damping_Nm_s_per_rad: float  # f_a plus the stages' damping at the motor (6.2.2)
    torsional_stiffness_Nm_per_rad: float  # k_L at the motor shaft, every stage in series (Eq 6-7)
    table_mass_kg: float  # m
    guide_damping_N_s_per_m: float  # C_r (Eq 6-15)
    travel_per_rad_m: float  # p = L / (2 pi i)
    gear_ratio: float  # i, every gear and worm stage

    @property
    def load_inertia_kgm2(self) -> float:
        """J_L: everything the motor drives, referred to its shaft (6.5 (2))."""
        return self.transmission_inertia_kgm2 + self.table_inertia_kgm2

    @property
    def stiffness_N_per_m(self) -> float:
        """k: the drive's stiffness as one spring at the table (Fig 6-2b)."""
        return self.torsional_stiffness_Nm_per_rad / self.travel_per_rad_m**2

    @property
    def total_damping_Nm_s_per_rad(self) -> float:
        """Every viscous damping at the motor shaft, the guideways' C_r p^2 with it: what the
        motor works against at a steady speed."""
        return self.motor_damping_Nm_s_per_rad + self.guide_damping_N_s_per_m * self.travel_per_rad_m**2


def feed_drive(servo: Servo) -> FeedDrive:
    """Refer the stages of `servo` (spec section) to the motor shaft."""
    ratio = 1.0  # from the motor to the current stage's output shaft
    inertia = damping = 0.0
    springs: list[float] = []
    for stage in servo.stages:
        if stage.kind == "screw":
            lead = stage.lead_mm / 1000.0
            screw_per_rad = lead / (2.0 * math.pi)  # table travel per radian of the screw
            inertia += reflected_inertia(stage.inertia_kgm2, ratio)
            damping += reflected_inertia(stage.damping_Nm_s_per_rad, ratio)
            # the axial stiffness as torsion of the screw's shaft: k (L / 2 pi)^2
            springs.append(reflected_stiffness(stage.stiffness_N_per_um * 1e6 * screw_per_rad**2, ratio))
            p = screw_per_rad / ratio
        else:
            ratio *= stage.ratio
            inertia += reflected_inertia(stage.inertia_kgm2, ratio)
            damping += reflected_inertia(stage.damping_Nm_s_per_rad, ratio)
            springs.append(math.inf if stage.stiffness_Nm_per_rad is None
                           else reflected_stiffness(stage.stiffness_Nm_per_rad, ratio))
    return FeedDrive(
        motor_inertia_kgm2=servo.motor.inertia_kgm2, transmission_inertia_kgm2=inertia,
        table_inertia_kgm2=table_inertia(servo.table_mass_kg, p),
        motor_damping_Nm_s_per_rad=servo.motor.damping_Nm_s_per_rad + damping,
        torsional_stiffness_Nm_per_rad=series_stiffness(springs), table_mass_kg=servo.table_mass_kg,
        guide_damping_N_s_per_m=servo.guide_damping_N_s_per_m, travel_per_rad_m=p, gear_ratio=ratio)


def natural_frequency(stiffness_N_per_m: float, mass_kg: float) -> float:
    """omega_n = sqrt(k / m) [rad/s] of the table on the drive's spring (Eq 6-18; Eq 6-12's
    sqrt(k_L / J_L) is the same referred to the motor shaft)."""
    return math.sqrt(stiffness_N_per_m / mass_kg)


def damping_ratio(damping_N_s_per_m: float, stiffness_N_per_m: float, mass_kg: float) -> float:
    """xi = C_r / (2 sqrt(m k)) of the table on the drive's spring (Eq 6-18; Eq 6-12's
    B_L / (2 sqrt(J_L k_L)) referred to the motor shaft)."""
    return damping_N_s_per_m / (2.0 * math.sqrt(mass_kg * stiffness_N_per_m))
