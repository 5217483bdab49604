"""Moments of inertia of the bodies an indexer drives (book Table 5-2), in kg*m^2.

Each function is one formula; `body_inertia` selects it by the spec's `shape` and
applies count and the reflection i^2 of bodies on the driven side.
Where Table 5-2 is not exact, the exact formula is used and the difference is in
docs/errata.md (hollow plate).
"""

from __future__ import annotations

from ..spec import model as m


def disc(mass_kg: float, diameter_m: float) -> float:
    """Solid disc or cylinder about its own axis: J = m R^2 / 2 = m D^2 / 8 (Table 5-2)."""
    return mass_kg * diameter_m**2 / 8.0


def hollow_disc(mass_kg: float, outer_diameter_m: float, inner_diameter_m: float) -> float:
    """Hollow disc or ring about its own axis: J = m (R^2 + r^2) / 2 = m (D^2 + d^2) / 8 (Table 5-2)."""
    return mass_kg * (outer_diameter_m**2 + inner_diameter_m**2) / 8.0


def cylinder_transverse(mass_kg: float, diameter_m: float, length_m: float, offset_m: float = 0.0) -> float:
    """Solid cylinder about a transverse axis: J = m/4 (R^2 + C^2/3) + m f^2 (Table 5-2)."""
    return mass_kg * ((diameter_m / 2) ** 2 / 4.0 + length_m**2 / 12.0 + offset_m**2)


def hollow_cylinder_transverse(
    mass_kg: float, outer_diameter_m: float, inner_diameter_m: float, length_m: float, offset_m: float = 0.0
) -> float:
    """Hollow cylinder about a transverse axis: J = m/4 (R^2 + r^2 + C^2/3 + 4 f^2) (Table 5-2)."""
    R, r = outer_diameter_m / 2, inner_diameter_m / 2
    return mass_kg / 4.0 * (R**2 + r**2 + length_m**2 / 3.0 + 4.0 * offset_m**2)


def plate(mass_kg: float, length_m: float, width_m: float, offset_m: float = 0.0) -> float:
    """Rectangular plate about the normal axis: J = m/12 (a^2 + b^2 + 12 f^2) (Table 5-2)."""
    return mass_kg / 12.0 * (length_m**2 + width_m**2 + 12.0 * offset_m**2)


def hollow_plate(
    mass_kg: float, length_m: float, width_m: float, inner_length_m: float, inner_width_m: float,
    offset_m: float = 0.0,
) -> float:
    """Rectangular frame a x b with a centred a1 x b1 hole, about the normal axis; m is the net mass.

    Exact: J = m [a b (a^2 + b^2) - a1 b1 (a1^2 + b1^2)] / [12 (a b - a1 b1)] + m f^2.
    Table 5-2 prints m (a^2 + b^2 + a1^2 + b1^2)/12, exact only for a hole similar to the
    plate (docs/errata.md).
    """
    a, b, a1, b1 = length_m, width_m, inner_length_m, inner_width_m
    return mass_kg * ((a * b * (a**2 + b**2) - a1 * b1 * (a1**2 + b1**2)) / (12.0 * (a * b - a1 * b1)) + offset_m**2)


def point(mass_kg: float, radius_m: float) -> float:
    """A mass small against its radius: J = m l^2 (Table 5-2)."""
    return mass_kg * radius_m**2


def thin_ring(mass_kg: float, radius_m: float) -> float:
    """Mass spread on a circle of radius R: J = m R^2 (Table 5-2)."""
    return mass_kg * radius_m**2


def _single(body) -> float:
    """Inertia of one body of the spec about its own rotation axis."""
    if isinstance(body, m.GivenInertia):
        return body.inertia_kgm2
    if isinstance(body, m.Disc):
        return disc(body.mass_kg, body.diameter_m)
    if isinstance(body, m.HollowDisc):
        return hollow_disc(body.mass_kg, body.outer_diameter_m, body.inner_diameter_m)
    if isinstance(body, m.CylinderTransverse):
        return cylinder_transverse(body.mass_kg, body.diameter_m, body.length_m, body.offset_m)
    if isinstance(body, m.HollowCylinderTransverse):
        return hollow_cylinder_transverse(
            body.mass_kg, body.outer_diameter_m, body.inner_diameter_m, body.length_m, body.offset_m
        )
    if isinstance(body, m.RectangularPlate):
        return plate(body.mass_kg, body.length_m, body.width_m, body.offset_m)
    if isinstance(body, m.RectangularFrame):
        return hollow_plate(
            body.mass_kg, body.length_m, body.width_m, body.inner_length_m, body.inner_width_m, body.offset_m
        )
    if isinstance(body, m.PointMass):
        return point(body.mass_kg, body.radius_m)
    if isinstance(body, m.ThinRing):
        return thin_ring(body.mass_kg, body.radius_m)
    raise TypeError(f"no inertia formula for {type(body).__name__}")


def body_inertia(body: m.Body, ratio: float) -> float:
    """Inertia of `body` (times its count) referred to the indexer output [kg*m^2].

    A body on the driven side turns i times as fast as the output, so its inertia is
    reflected by i^2 (5.12 example 2: J = m R^2 i^2).
    """
    reflect = ratio**2 if body.side == "driven" else 1.0
    return body.count * _single(body) * reflect
