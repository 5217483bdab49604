"""Node table of a barrel (cylindrical) cam groove milled on X plus a rotary table (book 11.1.6).

The cutter follows one roller of the turret: along the cam axis (machine X) by the lift S(phi),
while the rotary table turns the cam. Because the roller moves on an arc of radius R0 and not on a
straight line, the developed groove is corrected by Eq 11-1:

    dy = sqrt(R0^2 - (h0/2 - |x|)^2) - R0 cos(180 deg / z).

Positions are rounded to the machine's least increments (0.01 mm, 1/80 deg in the book) as
absolute values, and the program words are their differences. So every segment closes exactly
(the book's 5500 X and 6400 rotary pulses over the cam curve), and no block differs from its
ideal increment by more than one count (11.1.7 item 1).

Lengths in mm and angles in degrees here: this module writes a machine table, at the edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..arrays import Floats

from ..motion.laws import MotionLaw
from ..spec.model import BarrelCam, BarrelGroove, GuideArcs
from .nodes import greedy_nodes

COLUMNS = ("node", "phi_deg", "lift_mm", "dy_mm", "y_lin_mm", "y_corr_mm", "x_mm", "y_mm", "table_deg",
           "x_pulses", "table_pulses", "dx_pulses", "dtable_pulses")


def node_table_csv(rows: list[dict]) -> str:
    """Table 11-1 as CSV: lift, dy, y_lin and y_corr as magnitudes, as the book prints them."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in rows:
        out = []
        for c in COLUMNS:
            v = r[c]
            if v is None:
                out.append("")
            elif c in ("lift_mm", "dy_mm", "y_lin_mm", "y_corr_mm"):
                out.append(f"{abs(v):.4f}")
            elif isinstance(v, float):
                out.append(f"{v:.4f}")
            else:
                out.append(str(v))
        w.writerow(out)
    return buf.getvalue()


def chord_step_deg(radius_mm: float, deviation_mm: float) -> float:
    """Angle step of a chord of an arc with sag `deviation_mm` (11.1.6 (2)): 2 arccos((R - d)/R)."""
    return math.degrees(2.0 * math.acos((radius_mm - deviation_mm) / radius_mm))


def arc_correction(lift_mm: Floats, total_lift_mm: float, pitch_radius_mm: float, stops: int) -> np.ndarray:
    """dy [mm] at lift S (Eq 11-1, the book's z the turret's stations): the roller's arc against
    the straight developed path."""
    S = np.abs(np.asanyarray(lift_mm, dtype=float))
    return np.sqrt(pitch_radius_mm**2 - (total_lift_mm / 2.0 - S) ** 2) - pitch_radius_mm * math.cos(math.pi / stops)


@dataclass(frozen=True, kw_only=True)
class Groove:
    """What the node table of 11.1 reads, in mm and degrees: the barrel cam's geometry (its cam
    section) and the machining section's table settings (machining.barrel)."""

    lift_mm: float  # h0 = 2 R0 sin(180 deg / n): the roller's travel along the cam axis in one index
    lift_angle_deg: float  # phi0 = theta_h, the cam angle of the lift
    stops: int  # n (the book's z in Eq 11-1)
    roller_pitch_radius_mm: float  # R0
    cam_diameter_mm: float  # 2 r_c, where the groove is developed
    groove_width_mm: float  # the roller's diameter
    groove_depth_mm: float
    settings: BarrelGroove

    def __getattr__(self, name: str) -> Any:
        """The table settings (step_deg, linear_unit_mm, guide_arcs ...) read as the groove's own."""
        if name == "settings":
            raise AttributeError(name)
        return getattr(self.settings, name)


def groove_of(cam: BarrelCam, settings: BarrelGroove) -> Groove:
    """The groove of a barrel cam section: h0 = 2 R0 sin(tau_h / 2) (book 11.1: 55 mm =
    2 x 158.366 sin 10 deg), phi0 = theta_h, the diameter of the cam's cylinder, the groove as wide
    as the roller and as deep as the cam's."""
    return Groove(lift_mm=2.0 * cam.roller_pitch_radius_mm * math.sin(math.pi / cam.stops),
                  lift_angle_deg=cam.index_angle_deg, stops=cam.stops, roller_pitch_radius_mm=cam.roller_pitch_radius_mm,
                  cam_diameter_mm=2.0 * cam.outer_radius, groove_width_mm=2.0 * cam.roller_radius_mm,
                  groove_depth_mm=cam.groove_depth, settings=settings)


@dataclass
class NodeTable:
    rows: list[dict]

    @property
    def x_pulses_total(self) -> int:
        return self.rows[-1]["x_pulses"] - self.rows[0]["x_pulses"]

    @property
    def table_pulses_total(self) -> int:
        return self.rows[-1]["table_pulses"] - self.rows[0]["table_pulses"]


def mm_per_deg(diameter_mm: float) -> float:
    """Developed length [mm] of one degree of a cylinder of this diameter."""
    return math.pi * diameter_mm / 360.0


def _corrected(cyl: Groove, law: MotionLaw, phi_deg: Floats) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lift S, arc correction dy (Eq 11-1) and developed length y_lin [mm] at cam angles phi."""
    phi = np.asarray(phi_deg, float)
    S = cyl.lift_mm * law(phi / cyl.lift_angle_deg).S
    dy = arc_correction(S, cyl.lift_mm, cyl.roller_pitch_radius_mm, cyl.stops)
    return S, dy, mm_per_deg(cyl.cam_diameter_mm) * phi


def developed_curve(cyl: Groove, law: MotionLaw, phi_deg: Floats) -> tuple[np.ndarray, np.ndarray]:
    """The corrected cam curve in the developed plane [mm]: (lift S, y_lin + dy)."""
    S, dy, y_lin = _corrected(cyl, law, phi_deg)
    return S, y_lin + dy


def cam_angles_deg(cyl: Groove, law: MotionLaw) -> np.ndarray:
    """Cam angles of the nodes: every step_deg (node_step: angle, the book's 1 deg), or (chord)
    each chord as long as it stays within chord_tolerance_mm of the corrected curve."""
    if cyl.node_step == "angle":
        return np.linspace(0.0, cyl.lift_angle_deg, int(round(cyl.lift_angle_deg / cyl.step_deg)) + 1)
    fine = np.linspace(0.0, cyl.lift_angle_deg, int(math.ceil(cyl.lift_angle_deg / 0.005)) + 1)
    P = np.stack(developed_curve(cyl, law, fine), -1)

    def fits(i: int, j: int) -> bool:  # the chord keeps every sample between within the tolerance
        a, d = P[i], P[j] - P[i]
        sag = np.abs(d[0] * (P[i : j + 1, 1] - a[1]) - d[1] * (P[i : j + 1, 0] - a[0])) / np.hypot(*d)
        return bool(sag.max() <= cyl.chord_tolerance_mm)

    return fine[greedy_nodes(len(fine), fits)]


def cam_curve_nodes(cyl: Groove, law: MotionLaw, x_start_mm: float = 0.0, table_start_deg: float = 0.0,
                    direction: float = -1.0, prefix: str = "D") -> NodeTable:
    """Nodes of the corrected cam curve (Table 11-1, D1 ... F), at `cam_angles_deg`.

    cyl: the groove (`groove_of`: the cam's lift, lift angle, stops, R0 and diameter, and the
    table's step_deg, linear_unit_mm, rotary_pulses_per_deg); law: the cam's MotionLaw.
    direction -1 runs, as the book does, towards negative X and table angle.
    """
    phi = cam_angles_deg(cyl, law)
    n = len(phi) - 1
    S, dy, y_lin = _corrected(cyl, law, phi)
    y_corr = y_lin + dy
    x = x_start_mm + direction * S
    y = direction * y_corr
    table = table_start_deg + y / mm_per_deg(cyl.cam_diameter_mm)
    xp = np.round(x / cyl.linear_unit_mm).astype(int)
    tp = np.round(table * cyl.rotary_pulses_per_deg).astype(int)
    rows = []
    for i in range(n + 1):
        rows.append({
            "node": f"{prefix}{i + 1}",
            "phi_deg": float(direction * phi[i]),
            "lift_mm": float(S[i]), "dy_mm": float(dy[i]), "y_lin_mm": float(y_lin[i]), "y_corr_mm": float(y_corr[i]),
            "x_mm": float(x[i]), "y_mm": float(y[i]), "table_deg": float(table[i]),
            "x_pulses": int(xp[i]), "table_pulses": int(tp[i]),
            "dx_pulses": int(xp[i] - xp[i - 1]) if i else 0,
            "dtable_pulses": int(tp[i] - tp[i - 1]) if i else 0,
        })
    return NodeTable(rows)


def width_gain(phi_deg: Floats, offset_mm: float, cyl: Groove, law: MotionLaw,
               groove_bottom_diameter_mm: float) -> np.ndarray:
    """Groove widening at cam angle phi when the path is shifted by `offset_mm` along X (Eq 11-3,
    11-4): delta cos(alpha), tan(alpha) = (dS/dphi) / (pi D_k / 360).

    For the book's cam (simple harmonic) tan(alpha) = 180 h0/(phi0 D_k) sin(180 phi/phi0)
    = 1.04873 sin(2.25 phi), and the gain at phi = 40 deg is 0.014 mm for 0.02 mm.
    """
    T = np.asanyarray(phi_deg, dtype=float) / cyl.lift_angle_deg
    dS_dphi = cyl.lift_mm * law(T).v / cyl.lift_angle_deg  # mm per degree of cam
    tan_alpha = dS_dphi / mm_per_deg(groove_bottom_diameter_mm)
    return offset_mm * np.cos(np.arctan(tan_alpha))


def arc_width_gain(theta_deg: Floats, offset_mm: float) -> np.ndarray:
    """Widening of an arc groove shifted by `offset_mm` along X: delta |cos(theta)| (11.1.7 item 4)."""
    return offset_mm * np.abs(np.cos(np.radians(theta_deg)))


@dataclass
class GuideNode:
    """A node of an entry guide arc, relative to the start of the first dwell groove (C):
    dx along the cam axis (towards the end face), dy developed (before C), and the node's angle
    seen from its arc's centre (for the width gain, 11.1.7 item 4)."""

    name: str
    dx: float
    dy: float
    theta_deg: float


def _n_left(psi):
    return np.array([-math.sin(psi), math.cos(psi)])


def guide_nodes(ga: GuideArcs, cam_diameter_mm: float,
                chord_tolerance_mm: float) -> tuple[list[GuideNode], tuple[float, float]] | tuple[None, None]:
    """The entry guide nodes A1 ... C of the S curve (11.1.6 (2), Fig 11-9), and its two sweeps
    [deg]; (None, None) if the arcs cannot make it.

    An arc of radius radii_mm[0] turning right, then one of radii_mm[1] turning left onto the dwell
    groove (direction -y at C), the start A1 lying axial_mm along X and angle_deg of developed
    length before C. The nodes come by chord approximation: steps of the whole degrees of
    2 arccos((R - delta)/R), and the remainder as the last step, as the book takes them
    (2 deg on R96 and 3 deg on R44 for delta = 0.02 mm). dx, dy and the angles are in mm and
    degrees, relative to C."""
    from scipy.optimize import least_squares

    R1, R2 = ga.radii_mm
    dy_total = mm_per_deg(cam_diameter_mm) * ga.angle_deg

    def geometry(theta):
        t1, t2 = theta
        psi_c = 1.5 * math.pi  # along -y at C
        c2 = R2 * _n_left(psi_c)
        psi_b = psi_c - t2
        B = c2 - R2 * _n_left(psi_b)
        c1 = B - R1 * _n_left(psi_b)
        return c1 + R1 * _n_left(psi_b + t1), B, c1, c2

    def miss(theta):
        A = geometry(theta)[0]
        return [A[0] - ga.axial_mm, A[1] - dy_total]

    fit = least_squares(miss, [math.radians(40.0)] * 2, bounds=([1e-6] * 2, [math.pi] * 2),
                        xtol=1e-15, ftol=1e-15, gtol=1e-15)
    if max(abs(v) for v in fit.fun) > 1e-7:
        return None, None
    t1, t2 = fit.x
    A, B, c1, c2 = geometry(fit.x)
    nodes = []

    def steps(R, sweep):
        exact = math.radians(chord_step_deg(R, chord_tolerance_mm))
        step = math.radians(math.floor(math.degrees(exact))) if exact >= math.radians(1.0) else exact
        out = [i * step for i in range(int(math.floor(sweep / step + 1e-9)) + 1)]
        if sweep - out[-1] > 1e-9:
            # a remainder that the last whole step can take within the chord tolerance joins it
            # (the book's B14 -> C: 3.18 deg on R44), a longer one is a step of its own (A20 -> B1)
            if len(out) > 1 and sweep - out[-2] <= exact:
                out[-1] = sweep
            else:
                out.append(sweep)
        return out

    a0 = math.atan2(*(A - c1)[::-1])  # angle of A1 seen from the first centre; the arc runs clockwise
    for k, s in enumerate(steps(R1, t1)[:-1]):
        p = c1 + R1 * np.array([math.cos(a0 - s), math.sin(a0 - s)])
        nodes.append(GuideNode(f"A{k + 1}", float(p[0]), float(p[1]), math.degrees(a0 - s)))
    b0 = math.atan2(*(B - c2)[::-1])  # counter-clockwise about the second centre
    for k, s in enumerate(steps(R2, t2)):
        p = c2 + R2 * np.array([math.cos(b0 + s), math.sin(b0 + s)])
        name = f"B{k + 1}" if s < t2 else "C"
        nodes.append(GuideNode(name, float(p[0]), float(p[1]), math.degrees(b0 + s)))
    nodes[-1] = GuideNode("C", 0.0, 0.0, 180.0)
    return nodes, (math.degrees(t1), math.degrees(t2))


def groove_table(cyl: Groove, law: MotionLaw) -> NodeTable:
    """Every node of the groove path (Table 11-1): the entry guide arcs A, B to C, the straight
    dwell groove to D1, the corrected cam curve D1 ... F, the second dwell groove to G1, and the
    exit arcs G, H to I, which mirror the entry through the cam's middle.

    The path starts at A1 (X = track_x_mm + axial_mm, table 0) and turns the table negative, as
    in the book. Each row also carries `section` and `gain`: the share of a shift along X that
    widens the groove there (|cos theta| on an arc, cos alpha on the cam curve at the groove
    bottom, 1 along a dwell groove; 11.1.7 item 4)."""
    per_deg = mm_per_deg(cyl.cam_diameter_mm)
    x0, x1 = cyl.track_x_mm, cyl.track_x_mm - cyl.lift_mm
    ga = cyl.guide_arcs
    entry = [GuideNode("C", 0.0, 0.0, 180.0)]  # without guide arcs the path starts at the dwell groove
    if ga is not None:
        guide, _ = guide_nodes(ga, cyl.cam_diameter_mm, cyl.chord_tolerance_mm)
        if guide is None:
            raise ValueError("the guide arcs cannot reach axial_mm within angle_deg; use larger radii or a larger angle")
        entry = guide
    entry_deg = ga.angle_deg if ga is not None else 0.0
    table_d1 = -entry_deg - cyl.dwell_deg
    rows = []

    def add(name, section, x, table, gain):
        rows.append({"node": name, "phi_deg": None, "lift_mm": None, "dy_mm": None, "y_lin_mm": None,
                     "y_corr_mm": None, "x_mm": float(x), "table_deg": float(table), "section": section,
                     "gain": float(gain)})

    for g in entry:
        add(g.name, "entry", x0 + g.dx, -entry_deg + g.dy / per_deg, abs(math.cos(math.radians(g.theta_deg))))
    cam = cam_curve_nodes(cyl, law, x_start_mm=x0, table_start_deg=table_d1).rows
    bottom = cyl.cam_diameter_mm - 2.0 * cyl.groove_depth_mm  # the slope is steepest at the groove bottom
    gains = width_gain(-np.array([r["phi_deg"] for r in cam]), 1.0, cyl, law, bottom)
    for r, gain in zip(cam, gains):
        rows.append({**{k: r[k] for k in ("node", "phi_deg", "lift_mm", "dy_mm", "y_lin_mm", "y_corr_mm",
                                            "x_mm", "table_deg")}, "section": "cam", "gain": float(gain)})
    table_g1 = rows[-1]["table_deg"] - cyl.dwell_deg
    exit_nodes = list(reversed(entry))  # C, B_n ... B1, A_m ... A1 become G1 ..., H1 ..., I
    n_g = n_h = 0
    for k, e in enumerate(exit_nodes):
        if k == len(exit_nodes) - 1 and len(exit_nodes) > 1:
            name = "I"
        elif e.name == "C" or (e.name.startswith("B") and e.name != "B1"):
            n_g += 1
            name = f"G{n_g}"
        else:
            n_h += 1
            name = f"H{n_h}"
        add(name, "exit", x1 - e.dx, table_g1 - e.dy / per_deg, abs(math.cos(math.radians(e.theta_deg))))
    for i, r in enumerate(rows):
        turn = 360.0 * math.ceil(round(r["table_deg"] / 360.0, 6))
        r["y_mm"] = per_deg * (r["table_deg"] - turn)  # developed, within the current turn
        r["x_pulses"] = int(round(r["x_mm"] / cyl.linear_unit_mm))
        r["table_pulses"] = int(round(r["table_deg"] * cyl.rotary_pulses_per_deg))
        r["dx_pulses"] = r["x_pulses"] - rows[i - 1]["x_pulses"] if i else 0
        r["dtable_pulses"] = r["table_pulses"] - rows[i - 1]["table_pulses"] if i else 0
    return NodeTable(rows)
