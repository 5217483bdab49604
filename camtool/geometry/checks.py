"""Design checks of a parallel indexing cam (book 3.2, 3.3.1, 3.5).

Closed-form limits (Eq 3-5, 3-6, 3-7, Table 3-3, the body rules of 3.5) and the measured
properties of a synthesised pair of plates: pressure angles, curvature, undercut and continuous
transmission.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import progress
from ..errors import checked
from ..search import last_true
from ..motion.characteristics import time_at_displacement
from ..motion.laws import MotionLaw
from .contact import contacts, dwell_pressure_angle, governing_pressure_angle
from .parallel import TOUCH_M, ParallelGeometry, Plate, RollerPath, path_points, synthesise

#: Table 3-3: recommended l/c by stops n, for the cycloid and the modified sine; one-turn type
#: (Gm = 2, theta_h,min = 150 deg) and half-turn type (Gm = 1, theta_h,min = 75 deg).
TABLE_3_3 = {
    2: {"cycloid": (0.25, 0.32), "modified_sine": (0.25, 0.34)},
    3: {"cycloid": (0.35, 0.41), "modified_sine": (0.35, 0.44)},
    4: {"cycloid": (0.40, 0.48), "modified_sine": (0.40, 0.51)},
    5: {"cycloid": (0.45, 0.54), "modified_sine": (0.45, 0.56)},
    6: {"cycloid": (0.52, 0.58), "modified_sine": (0.52, 0.61)},
    7: {"cycloid": (0.58, 0.62), "modified_sine": (0.58, 0.62)},
    8: {"cycloid": (0.63, 0.63), "modified_sine": (0.63, 0.63)},
}
TABLE_3_3_HALF_TURN = {
    6: {"cycloid": (0.30, 0.37), "modified_sine": (0.30, 0.40)},
    8: {"cycloid": (0.35, 0.44), "modified_sine": (0.35, 0.47)},
    10: {"cycloid": (0.42, 0.50), "modified_sine": (0.42, 0.53)},
    12: {"cycloid": (0.52, 0.54), "modified_sine": (0.52, 0.57)},
    14: {"cycloid": (0.59, 0.59), "modified_sine": (0.59, 0.61)},
    16: {"modified_sine": (0.63, 0.64)},
}
#: Largest step [m] allowed between two consecutive pieces of a contour (their crossing solved:
#: the offsets meet there to parallel.TOUCH_M).
CONTOUR_STEP_M = TOUCH_M
#: The rule of thumb of 3.2.2: the pitch curve's radius of curvature at least 3 roller radii.
CURVATURE_RULE = 3.0


def recommended_l_over_c(stops: int, rollers_per_index: int, law_name: str) -> tuple[float, float] | None:
    """The band of Table 3-3, or None where the table has no entry."""
    table = TABLE_3_3_HALF_TURN if rollers_per_index == 1 else TABLE_3_3 if rollers_per_index == 2 else {}
    return table.get(stops, {}).get(law_name)


def theta_h_min_outer(law: MotionLaw, stops: int, rollers_per_index: int, l_over_c: float) -> float:
    """Outer-diameter condition (Eq 3-5) [rad]: the paths of the leaving and the arriving roller
    of a plate must cross,

        theta_h,min = (2/T50) atan(l sin b / (c - l cos b)),   b = 0.75 tau_h   (Gm = 2).

    In the limit the arriving roller's path starts on the crossing; the leaving roller is then at
    the same distance from the cam centre. For any Gm, with pitch p = tau_h/Gm and the arriving
    roller G* (the next of the same plane: Gm + 1, or Gm + 2 for odd Gm), that happens at
    S1 = (G* - 2)/Gm with the leaving roller at b = p (G* - 1.5), and theta_h,min = 2 atan(...)/T(S1).
    For Gm = 2 this is the book's formula.
    """
    Gm = rollers_per_index
    tau_h = 2.0 * math.pi / stops
    partner = Gm + 1 + Gm % 2
    S1 = (partner - 2) / Gm
    b = tau_h / Gm * (partner - 1.5)
    T1 = time_at_displacement(law, S1) if S1 < 1.0 else 1.0
    return 2.0 / T1 * math.atan(l_over_c * math.sin(b) / (1.0 - l_over_c * math.cos(b)))


def theta_h_min_undercut(law: MotionLaw, stops: int, rollers_per_index: int, l_over_c: float) -> float:
    """Anti-undercut condition (Eq 3-6) [rad]: theta_h,min = l/(c - l) tau_h v.

    v is taken where the roller that passes the line of centres (closest to the cam centre,
    r = c - l) is there: at S = 1/(2 Gm), the book's v25 for Gm = 2.
    """
    tau_h = 2.0 * math.pi / stops
    T = time_at_displacement(law, 1.0 / (2 * rollers_per_index))
    v = float(law(np.array([T])).v[0])
    return l_over_c / (1.0 - l_over_c) * tau_h * v


def largest_feasible_l_over_c(law: MotionLaw, stops: int, rollers_per_index: int,
                              index_angle_rad: float) -> float | None:
    """The largest l/c for which both Eq 3-5 and Eq 3-6 admit the index angle."""
    from scipy.optimize import brentq

    def margin(x):
        return index_angle_rad - max(theta_h_min_outer(law, stops, rollers_per_index, x),
                                     theta_h_min_undercut(law, stops, rollers_per_index, x))

    lo, hi = 1e-3, 0.999
    if margin(lo) < 0:
        return None
    if margin(hi) > 0:
        return hi
    return brentq(margin, lo, hi, xtol=1e-6)


@dataclass(kw_only=True)
class Report:
    """The design checks of one parallel cam, in SI (the CLI converts to mm and degrees)."""

    l_over_c: float
    recommended_l_over_c: tuple[float, float] | None
    theta_h_min_outer_rad: float
    theta_h_min_undercut_rad: float
    dwell_pressure_angle_rad: float
    max_pressure_angle_rad: float
    max_pressure_angle_T: float
    flank_pressure_angles: list[dict]
    min_pitch_curvature_radius_m: float  # convex towards the cam body
    min_pitch_curvature_at: dict
    min_profile_curvature_radius_m: float
    undercut: bool
    continuous: bool
    outer_radius_m: float
    root_radius_m: float
    body: dict
    problems: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    nearest_feasible: dict = field(default_factory=dict)
    governing: tuple | None = None  # (T, positive-flank angle, negative-flank angle) over the index


def _closure_problems(g: ParallelGeometry, plates: tuple[Plate, Plate], outer: float) -> list[str]:
    """Why a plate has no closed working contour, as the geometry shows it."""
    out = []
    for plate in plates:
        if plate.covers_centre:
            out.append(
                f"plate {plate.number}: the rollers sweep over the cam centre (c - l = "
                f"{(g.center_distance_m - g.pitch_radius_m) * 1000:.3f} mm is not more than r = "
                f"{g.roller_radius_m * 1000:g} mm), so there is no cam body; use a larger centre distance"
            )
        elif plate.open_body:
            out.append(
                f"plate {plate.number}: its roller paths do not meet, so the cam body is open (the outer-diameter "
                f"condition, Eq 3-5, estimates theta_h >= {math.degrees(outer):.1f} deg)"
            )
        if plate.closed and not plate.self_crossings and plate.largest_step_m > CONTOUR_STEP_M:
            out.append(
                f"plate {plate.number}: its contour steps by {plate.largest_step_m * 1000:.4f} mm where two roller "
                "paths meet (a crossing that could not be solved exactly)"
            )
    return out


#: Samples of a roller path for its largest curvature: a dwell arc is a circle, an index path is not.
DWELL_CURVATURE_POINTS = 801
INDEX_CURVATURE_POINTS = 4001


def _pitch_curvature(g: ParallelGeometry, plates: tuple[Plate, Plate]) -> tuple[float, dict]:
    """Largest convex curvature [1/m] of the pitch curves over the contour, with where it is.

    Consecutive pieces of one path (its offset crosses itself between them) are measured over
    their whole span, the loop that the crossing cuts off included: that is where an undercut
    roller path turns tighter than the roller.
    """
    kmax, at = 0.0, {}
    for plate in plates:
        spans: list[list] = []
        for piece in plate.pieces:
            if spans and spans[-1][0] is piece.path:
                spans[-1][2] = piece.t1
            else:
                spans.append([piece.path, piece.t0, piece.t1])
        for span in spans:
            path: RollerPath = span[0]
            t0, t1 = span[1], span[2]
            t = np.linspace(t0, t1, DWELL_CURVATURE_POINTS if path.kind == "dwell" else INDEX_CURVATURE_POINTS)
            X, dX, d2X = path_points(g, path, t)
            kappa = (dX[:, 0] * d2X[:, 1] - dX[:, 1] * d2X[:, 0]) / np.linalg.norm(dX, axis=1) ** 3
            i = int(np.argmax(kappa))
            if kappa[i] > kmax:
                kmax = float(kappa[i])
                at = {"plate": plate.number, "roller": path.roller, "kind": path.kind,
                      "parameter": float(t[i]), "x_m": float(X[i, 0]), "y_m": float(X[i, 1])}
    return kmax, at


def problems(g: ParallelGeometry, plates: tuple[Plate, Plate], first_only: bool = False) -> tuple[list[str], dict]:
    """What makes the synthesised design infeasible, from its geometry alone: an open or missing
    body, an undercut (the pitch curve turning tighter than the roller, or an offset crossing
    itself on the contour), and a break in the transmission. Returns the problems and the
    measured values they come from (curvature, contacts). With `first_only` it returns as soon
    as one problem is found, without the contacts."""
    r = g.roller_radius_m
    law, n, Gm, lc = g.law, g.stops, g.rollers_per_index, g.pitch_radius_m / g.center_distance_m
    found = _closure_problems(g, plates, theta_h_min_outer(law, n, Gm, lc))
    kmax, at = _pitch_curvature(g, plates)
    rho_min = 1.0 / kmax if kmax > 0 else math.inf
    undercut = checked(rho_min, "the pitch curve's smallest radius", allow_inf=True) <= r
    under = theta_h_min_undercut(law, n, Gm, lc)
    if undercut:
        found.append(
            f"undercut: the pitch curve's radius of curvature falls to {rho_min * 1000:.3f} mm on plate "
            f"{at['plate']} (roller {at['roller']}), below the roller radius {r * 1000:g} mm (the anti-undercut "
            f"condition, Eq 3-6, estimates theta_h >= {math.degrees(under):.1f} deg)"
        )
    for plate in plates:
        for roller, t in plate.self_crossings:
            if not undercut:
                found.append(f"undercut: the offset of roller {roller}'s path crosses itself on plate {plate.number}")
                undercut = True
    closed = all(p.closed for p in plates)
    measured = {"rho_min": rho_min, "at": at, "undercut": undercut, "contacts": None, "continuous": False}
    if first_only and found:
        return found, measured
    cts = contacts(g, plates) if closed else None
    continuous = False
    if cts is not None:
        _, pos, neg = governing_pressure_angle(cts)
        continuous = bool(np.all(np.isfinite(pos)) and np.all(np.isfinite(neg)))
        if not continuous and not undercut:  # an undercut plate does not carry its roller anyway
            found.append("transmission is not continuous: at some T no flank of one torque sense is in contact")
    measured.update(contacts=cts, continuous=continuous)
    return found, measured


def is_feasible(g: ParallelGeometry) -> bool:
    """True when the synthesised plates of `g` have no problem (`problems`)."""
    return not problems(g, synthesise(g), first_only=True)[0]


def check(g: ParallelGeometry, plates: tuple[Plate, Plate], contours: list[np.ndarray], search: bool = True) -> Report:
    """Run every check on the synthesised plates; `contours` are their sampled points. With
    `search`, an infeasible design gets the nearest feasible index angle and pitch radius."""
    law, n, Gm = g.law, g.stops, g.rollers_per_index
    c, l, r = g.center_distance_m, g.pitch_radius_m, g.roller_radius_m
    lc = l / c
    warnings = []
    outer = theta_h_min_outer(law, n, Gm, lc)
    under = theta_h_min_undercut(law, n, Gm, lc)
    dwell = dwell_pressure_angle(n, Gm, c, l)

    found, measured = problems(g, plates)
    cts, continuous = measured["contacts"], measured["continuous"]
    flank_rows, gov_max, gov_T, governing = [], math.nan, math.nan, None
    if cts is not None:
        T, pos, neg = governing = governing_pressure_angle(cts)
        both = np.fmax(pos, neg)
        if np.any(np.isfinite(both)):  # no flank in contact at all: nothing governs
            gov_max = float(np.nanmax(both))
            gov_T = float(T[int(np.nanargmax(both))])
        for plate in (1, 2):
            for roller in np.unique(cts.roller[cts.plate == plate]):
                for sign in (+1, -1):
                    m = (cts.plate == plate) & (cts.roller == roller) & (cts.torque_sign == sign) & (cts.kind == "index")
                    if np.any(m):
                        flank_rows.append({
                            "plate": plate, "roller": int(roller), "torque": "positive" if sign > 0 else "negative",
                            "T_from": float(cts.T[m].min()), "T_to": float(cts.T[m].max()),
                            "max_pressure_angle_deg": float(np.degrees(cts.pressure_angle_rad[m].max())),
                        })

    rho_min = measured["rho_min"]
    if not measured["undercut"] and rho_min < CURVATURE_RULE * r:
        warnings.append(
            f"the pitch curve's smallest convex radius {rho_min * 1000:.2f} mm is below {CURVATURE_RULE:g} roller "
            f"radii ({CURVATURE_RULE * r * 1000:g} mm, 3.2.2)"
        )
    if not found and max(outer, under) > g.index_angle_rad:
        limiting = "outer-diameter condition (Eq 3-5)" if outer >= under else "anti-undercut condition (Eq 3-6)"
        warnings.append(
            f"the {limiting} estimates theta_h >= {math.degrees(max(outer, under)):.1f} deg, but the synthesised "
            f"plates are closed and free of undercut at {math.degrees(g.index_angle_rad):g} deg"
        )

    radii = np.concatenate([np.hypot(p[:, 0], p[:, 1]) for p in contours])
    Z = n * Gm
    H = 2.0 * l * math.sin(math.pi / Z)  # largest lift (3.5)
    b = H - 2.0 * r
    body = {
        "rollers": Z,
        "largest_lift_m": H,
        "width_m": b,
        "width_limit_m": 2.0 * (l - r),
        "max_outer_radius_m": c - math.sqrt(max(l**2 - b**2 / 4.0, 0.0)),
        "min_outer_radius_m": c - l,
    }
    if not b < 2.0 * (l - r):
        warnings.append("cam body: b = H - d is not below 2(l - r) (3.5)")

    band = recommended_l_over_c(n, Gm, law.name)
    if band and not (band[0] - 1e-9 <= lc <= band[1] + 1e-9):
        warnings.append(f"l/c = {lc:.3f} is outside the recommended {band[0]:g}..{band[1]:g} of Table 3-3")
    nearest = nearest_feasible(g) if found and search else {}
    return Report(
        l_over_c=lc, recommended_l_over_c=band, theta_h_min_outer_rad=outer, theta_h_min_undercut_rad=under,
        dwell_pressure_angle_rad=dwell, max_pressure_angle_rad=gov_max, max_pressure_angle_T=gov_T,
        flank_pressure_angles=flank_rows, min_pitch_curvature_radius_m=rho_min,
        min_pitch_curvature_at=measured["at"], min_profile_curvature_radius_m=rho_min - r,
        undercut=measured["undercut"], continuous=continuous, outer_radius_m=float(radii.max()),
        root_radius_m=float(radii.min()), body=body, problems=found, warnings=warnings, nearest_feasible=nearest,
        governing=governing,
    )


def _first_feasible(feasible, guess: int, count: int) -> int | None:
    """The smallest i in 1..count with feasible(i), where i = 0 (the design itself) fails, or
    None: the last infeasible step, searched from 0 in steps of the guess and doubling, then by
    bisection (`search.last_true`). Each call of `feasible` synthesises a design, so the guess
    matters."""
    last_bad = last_true(lambda i: not feasible(i), 0, count, first_step=guess)
    return last_bad + 1 if last_bad < count else None


#: Resolution of the nearest feasible design, that of a spec: index angle 0.1 deg, pitch radius 0.1 mm.
NEAREST_ANGLE_STEP_DEG = 0.1
NEAREST_PITCH_STEP_MM = 0.1


def nearest_feasible(g: ParallelGeometry) -> dict:
    """The smallest index angle at this pitch radius, and the largest pitch radius at this index
    angle, at which the synthesised design has no problem (`problems`), each verified by
    synthesising it.

    The closed forms (Eq 3-5, 3-6) give the first guesses. The answers are on the grid a spec is
    written in (0.1 deg up, 0.1 mm down) and are None where no such design exists: the index
    angle must leave at least 1 deg of dwell, and neighbouring rollers must not overlap.
    """
    with progress.task("searching the nearest feasible design") as bar:
        return _nearest(g, bar)


def _nearest(g: ParallelGeometry, bar) -> dict:
    from dataclasses import replace

    def is_feasible_(candidate):
        bar.advance()
        return is_feasible(candidate)

    law, n, Gm = g.law, g.stops, g.rollers_per_index
    c_mm, l_mm = g.center_distance_m * 1000.0, g.pitch_radius_m * 1000.0
    da, dl = NEAREST_ANGLE_STEP_DEG, NEAREST_PITCH_STEP_MM

    # index angle: candidates theta_0 + i da, theta_0 the grid value at or below the design's
    theta_0 = math.floor(math.degrees(g.index_angle_rad) / da + 1e-9) * da
    count = int(math.floor((math.degrees(g.cycle_angle_rad) - 1.0 - theta_0) / da + 1e-9))
    guess = math.degrees(max(theta_h_min_outer(law, n, Gm, l_mm / c_mm), theta_h_min_undercut(law, n, Gm, l_mm / c_mm)))
    i = _first_feasible(
        lambda i: is_feasible_(replace(g, index_angle_rad=math.radians(theta_0 + i * da))),
        int(math.ceil((guess - theta_0) / da)), count,
    ) if count >= 1 else None
    angle = round(theta_0 + i * da, 6) if i is not None else None

    # pitch radius: candidates l_0 - i dl, l_0 the grid value at or above the design's
    l_0 = math.ceil(l_mm / dl - 1e-9) * dl
    l_floor = g.roller_radius_m * 1000.0 / math.sin(math.pi / (n * Gm))  # rollers overlap below it
    count = int(math.floor((l_0 - l_floor) / dl - 1e-9))
    lc_guess = largest_feasible_l_over_c(law, n, Gm, g.index_angle_rad)
    guess_l = lc_guess * c_mm if lc_guess else l_0 - dl
    j = _first_feasible(
        lambda j: is_feasible_(replace(g, pitch_radius_m=(l_0 - j * dl) / 1000.0)),
        int(math.ceil((l_0 - guess_l) / dl)), count,
    ) if count >= 1 else None
    pitch = round(l_0 - j * dl, 6) if j is not None else None
    return {
        "index_angle_deg": angle,
        "roller_pitch_radius_mm": pitch,
        "l_over_c": round(pitch / c_mm, 6) if pitch is not None else None,
    }
