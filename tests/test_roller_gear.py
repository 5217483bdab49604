"""The roller-gear (globoidal) cam: the approximation of 3.3.5 and the exact solution of 3.3.6
(Eq 3-29..3-38), against finite differences, the book's own identities and hand arithmetic."""

from __future__ import annotations

import math

import numpy as np
import pytest

from camtool.geometry import roller_gear as rg
from camtool.motion.characteristics import characteristics
from camtool.motion.laws import get_law

#: The issue's example: 8 stops, theta_h 120 deg, c1 130 mm, l 65 mm, b6 12 mm, rollers 14 mm long.
BASE = dict(stops=8, threads=1, index_angle_rad=math.radians(120.0), center_distance_m=0.130, pitch_radius_m=0.065,
            roller_radius_m=0.012, roller_length_m=0.014, outer_radius_m=0.130 - 0.058,
            length_m=2 * 0.058 * math.sin(math.pi / 4), law=get_law("modified_sine"))


def geometry(**changes) -> rg.RollerGearGeometry:
    return rg.RollerGearGeometry(**{**BASE, **changes})


def test_eq_3_30_by_hand_for_the_issue_example():
    """Eq 3-30 for n = 8, theta_h = 120 deg, l / c = 0.5, modified sine (v_m = Cv = 1.76):
    tan psi_m = 65 / (130 - 65) x 45 / 120 x 1.76 = 0.66, psi_m = 33.4 deg; the largest psi of Eq
    3-29 over the main rib's index (Gn = 2, tau_0 = -tau_h / 2) is it, at T = 0.5."""
    g = geometry()
    v_m = characteristics(g.law).Cv
    assert v_m == pytest.approx(1.76, abs=0.005)
    by_hand = math.atan(0.065 / (0.130 - 0.065) * (45.0 / 120.0) * v_m)
    T = np.linspace(0.0, 1.0, 2001)
    psi = rg.approximate_pressure_angle(g, T, float(g.start_angle(2)))
    assert float(np.max(psi)) == pytest.approx(by_hand, abs=1e-12)
    assert T[np.argmax(psi)] == 0.5
    assert math.degrees(by_hand) == pytest.approx(33.4, abs=0.05)


@pytest.mark.parametrize("law", ["modified_sine", "cycloid", "modified_trapezoid"])
@pytest.mark.parametrize("limit_deg", [30.0, 40.0, 50.0])
def test_sizing_by_eq_3_30_meets_the_limit(law, limit_deg):
    """l / c from Eq 3-30 for a limit: the main rib of a single-thread cam of that l and c1
    reaches the limit, at T = 0.5 (symmetric laws); size_for gives (l, c1) from either."""
    g0 = geometry(law=get_law(law))
    v_m = characteristics(g0.law).Cv
    ratio = rg.l_over_c_for(math.radians(limit_deg), abs(g0.tau_h), g0.index_angle_rad, v_m)
    l, c1 = rg.size_for(math.radians(limit_deg), 8, g0.index_angle_rad, v_m, center_distance_m=0.130)
    assert (l / c1, c1) == pytest.approx((ratio, 0.130), rel=1e-12)
    assert rg.size_for(math.radians(limit_deg), 8, g0.index_angle_rad, v_m, pitch_radius_m=l) == pytest.approx((l, c1))
    g = geometry(law=g0.law, pitch_radius_m=l)
    psi = rg.approximate_pressure_angle(g, np.linspace(0.0, 1.0, 2001), float(g.start_angle(2)))
    assert math.degrees(float(np.max(psi))) == pytest.approx(limit_deg, abs=1e-9)
    with pytest.raises(ValueError):
        rg.size_for(math.radians(limit_deg), 8, g0.index_angle_rad, v_m)


@pytest.mark.parametrize("hand", ["right", "left"])
@pytest.mark.parametrize("law,threads", [("modified_sine", 1), ("cycloid", 2), ("modified_trapezoid", 1)])
def test_exact_pressure_angle_is_eq_3_29_with_r2_for_l(hand, law, threads):
    """The book's remark after Eq 3-38: the exact psi at r2 along the roller is Eq 3-29 with r2
    in place of l, over the index, on every rib (Eq 3-32's Gn); a left-hand cam is the mirror."""
    g = geometry(hand=hand, law=get_law(law), threads=threads)
    T = np.linspace(0.0, 1.0, 401)[:, None]
    lo, hi = g.roller_span_m
    for Gn in range(1, threads + 3):
        tau_0 = float(g.start_angle(Gn))
        for r2 in np.linspace(lo, hi, 5):
            exact = rg.pressure_angle(g, T, r2, tau_0)
            approx = rg.approximate_pressure_angle(geometry(hand=hand, law=g.law, threads=threads, pitch_radius_m=r2),
                                                   T, tau_0)
            assert np.max(np.abs(exact - approx)) < 1e-12
    right = geometry(law=g.law, threads=threads)
    mirrored = rg.pressure_angle(right, T, 0.065, float(right.start_angle(2)))
    assert np.allclose(rg.pressure_angle(g, T, 0.065, float(g.start_angle(2))), mirrored * (1 if hand == "right" else -1),
                       atol=1e-12)


@pytest.mark.parametrize("hand", ["right", "left"])
def test_kinematics_against_finite_differences_and_the_contact_normal(hand):
    """Eq 3-35 is the T-derivative of R5 = E^{i(-theta)} R4 turned back by theta (central
    differences); B6 is b6 long, normal to the roller axis (in the roller's section) and to that
    velocity (Eq 3-36), and phi keeps to the quadrant of its hand over the index."""
    g = geometry(hand=hand, law=get_law("cycloid"))
    tau_0 = float(g.start_angle(2))
    T = np.linspace(0.01, 0.99, 99)
    r2 = 0.068
    h = 1e-6

    def R5(t):
        return rg.to_cam_frame(g.index_angle_rad * t, rg.roller_point(g, t, r2, tau_0))

    dR5 = (R5(T + h) - R5(T - h)) / (2 * h)
    back = rg.to_cam_frame(-g.index_angle_rad * T, dR5)  # E^{i theta}
    assert np.max(np.abs(back - rg.path_velocity(g, T, r2, tau_0))) < 1e-6
    B6 = rg.contact_offset(g, T, r2, tau_0, rg.PRESSING)
    tau_p = rg.follower(g, T, tau_0).tau_p
    u2 = np.stack([-np.sin(tau_p), np.cos(tau_p), 0 * tau_p], -1)
    assert np.allclose(np.linalg.norm(B6, axis=-1), g.roller_radius_m, rtol=1e-12)
    assert np.max(np.abs(np.sum(B6 * u2, -1))) < 1e-15
    assert np.max(np.abs(np.sum(B6 * rg.path_velocity(g, T, r2, tau_0), -1))) < 1e-15
    phi = rg.contact_angle(g, T, r2, tau_0)
    lo, hi = (0.0, math.pi / 2) if hand == "right" else (-math.pi / 2, 0.0)
    assert np.all((phi >= lo) & (phi <= hi))
    # the two flanks lie either side of the roller axis, b6 away
    gap = rg.flank_points(g, T, r2, tau_0, rg.PRESSING) - rg.flank_points(g, T, r2, tau_0, rg.RELEASING)
    assert np.allclose(np.linalg.norm(gap, axis=-1), 2 * g.roller_radius_m, rtol=1e-12)


def test_outer_edge_lies_on_the_globoid():
    """Eq 3-37: where the contact line leaves the cam, the contact point lies on the globoid, the
    waist circle of radius c1 - r_c about the turret axis turned about the cam axis (so r_c from
    the cam axis only on the turret's plane); where it stays inside over the roller's length there
    is no edge. The waist circle at the middle of the rollers (62 mm), so that the edge crosses
    them."""
    g = geometry(outer_radius_m=0.130 - 0.062)
    T = np.linspace(0.0, 1.0, 101)
    found = 0
    for Gn in (1, 2, 3):
        tau_0 = float(g.start_angle(Gn))
        for f in (rg.PRESSING, rg.RELEASING):
            r2 = rg.outer_edge_r2(g, T, tau_0, f)
            ok = np.isfinite(r2)
            found += int(ok.sum())
            R7 = rg.roller_point(g, T[ok], r2[ok], tau_0) + rg.contact_offset(g, T[ok], r2[ok], tau_0, f)
            R = np.hypot(R7[:, 1], R7[:, 2])
            assert np.hypot(R7[:, 0], g.center_distance_m - R) == pytest.approx(0.062, abs=1e-10)
            on = np.abs(R7[:, 0]) <= g.length_m / 2
            nearer, further = R7 * [1, 1 - 1e-9, 1 - 1e-9], R7 * [1, 1 + 1e-9, 1 + 1e-9]  # towards, from the cam axis
            assert np.all(g.inside_blank(nearer[on])) and not np.any(g.inside_blank(further))
            assert not np.any(g.inside_blank(nearer[~on]))
    assert found > 100


def test_path_acceleration_and_the_flank_radius():
    """Eq 3-39 against central differences of Eq 3-35 turned into the cam frame and back; the
    flank's radius in the roller's section (the normal curvature of the surface) against the
    circle through three points of the exact flank in that plane, 0.2 mm apart, found by solving
    for their (T, r2): in the index and in the dwell."""
    g = geometry(law=get_law("cycloid"))
    tau_0 = float(g.start_angle(2))
    T = np.linspace(0.05, 0.95, 19)
    r2 = 0.066
    h = 1e-6

    def R5_dot_cam(t):  # R5' in the cam frame
        return rg.to_cam_frame(g.index_angle_rad * t, rg.path_velocity(g, t, r2, tau_0))

    a_cam = (R5_dot_cam(T + h) - R5_dot_cam(T - h)) / (2 * h)
    a = rg.to_cam_frame(-g.index_angle_rad * T, a_cam)
    assert np.max(np.abs(a - rg.path_acceleration(g, T, r2, tau_0))) < 1e-5 * np.max(np.abs(a))
    # the flank's section radius against a circle through three nearby points of the section
    for T0 in (0.3, 0.5, 0.7, 1.5):
        got = float(rg.flank_section_radius(g, np.array(T0), r2, tau_0, rg.PRESSING).radius_m)
        P0 = rg.flank_points(g, np.array(T0), r2, tau_0, rg.PRESSING)
        d = rg.to_cam_frame(g.index_angle_rad * T0, rg.contact_offset(g, np.array(T0), r2, tau_0, rg.PRESSING))
        tau_p = float(rg.follower(g, np.array(T0), tau_0).tau_p)
        u = rg.to_cam_frame(g.index_angle_rad * T0, np.array([-math.sin(tau_p), math.cos(tau_p), 0.0]))
        w = np.cross(d / np.linalg.norm(d), u)
        # points of the flank in the plane through P0 normal to u: solve for (T, r2) near the contact
        from scipy.optimize import least_squares

        pts = []
        for step in (-2e-4, 0.0, 2e-4):
            target = P0 + step * w

            def miss(p):
                q = rg.flank_points(g, np.array(p[0]), p[1], tau_0, rg.PRESSING)
                return [np.dot(q - P0, u), np.dot(q - target, w), 0.0]

            sol = least_squares(lambda p: miss(p)[:2], x0=[T0, r2], xtol=1e-15, ftol=1e-15, gtol=1e-15)
            pts.append(rg.flank_points(g, np.array(sol.x[0]), sol.x[1], tau_0, rg.PRESSING))
        A, B, C = pts
        a_, b_, c_ = np.linalg.norm(B - C), np.linalg.norm(A - C), np.linalg.norm(A - B)
        area = np.linalg.norm(np.cross(B - A, C - A)) / 2
        circle = a_ * b_ * c_ / (4 * area)
        assert abs(got) == pytest.approx(circle, rel=2e-3), T0


# the spec and the command -------------------------------------------------------------------------

import json  # noqa: E402

from conftest import SPECS, needs_matplotlib  # noqa: E402

SPEC = SPECS / "roller-gear-8stop.yaml"


@pytest.mark.slow
def test_profile_checks_the_ribs_with_the_numbers_by_hand(runner, cli):
    """specs/roller-gear-8stop.yaml: l/c1 = 0.5, Eq 3-29 and 3-30 at the pitch point 33.42 deg;
    exactly (Eq 3-38) the largest is at the roller's outer end (r2 = 72 mm, r = 130 - 72 = 58 mm
    from the cam axis on the line of centres, T = 0.5): atan(72/58 x 45/120 x 1.76) = 39.32 deg."""
    r = runner.invoke(cli, ["profile", str(SPEC), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    v_m = characteristics(get_law("modified_sine")).Cv
    psi = d["max_pressure_angle_deg"]
    assert psi["approximate"] == pytest.approx(math.degrees(math.atan(45 / 120 * v_m)), abs=1e-9)
    assert psi["eq_3_30"] == pytest.approx(psi["approximate"], abs=1e-9)
    assert psi["exact"] == pytest.approx(math.degrees(math.atan(72 / 58 * 45 / 120 * v_m)), abs=1e-9)
    assert round(psi["exact"], 2) == 39.32
    assert d["l_over_c"] == 0.5 and d["outer_radius_mm"] == 72.0 and d["undercut"] is False
    assert d["failures"] == [] and d["warnings"] == [] and d["feasible"]
    assert d["min_flank_curvature_radius_mm"] > 12.0  # the flank's radius in the roller's section, beyond b6
    assert [rib["rib"] for rib in d["ribs"]] == [1, 2, 3] and [rib["main"] for rib in d["ribs"]] == [False, True, False]
    table = runner.invoke(cli, ["profile", str(SPEC)])
    assert table.exit_code == 0 and "39.32°" in table.output and "33.42° / 33.42°" in table.output


@pytest.mark.slow
def test_a_rib_beyond_the_limit_is_infeasible_with_eq_3_30s_way_out(runner, cli, tmp_path):
    spec = tmp_path / "steep.yaml"
    spec.write_text(SPEC.read_text().replace("roller_pitch_radius_mm: 65", "roller_pitch_radius_mm: 95"))
    r = runner.invoke(cli, ["profile", str(spec)])
    assert r.exit_code == 3 and "main rib" in r.output and "l / c1 = 0.6436" in r.output, r.output


@pytest.mark.parametrize("old, new, field", [
    ("roller_radius_mm: 12", "roller_radius_mm: 30", "roller_radius_mm"),
    ("roller_length_mm: 14", "roller_length_mm: 140", "roller_length_mm"),
    ("center_distance_mm: 130", "center_distance_mm: 70", "center_distance_mm"),
    ("hand: right", "hand: right\n  outer_radius_mm: 90", "outer_radius_mm"),
    ("hand: right", "hand: right\n  length_mm: 120", "length_mm"),
    ("hand: right", "hand: right\n  length_mm: -5", "length_mm"),
    ("cutter_diameter_mm: 24 ", "cutter_diameter_mm: 30 ", "machining.cutter_diameter_mm"),
])
def test_impossible_roller_gear_cams_are_bad_input(runner, cli, tmp_path, old, new, field):
    """Rollers overlapping on the turret, reaching past its axis or the cam's, an outer radius the
    rollers do not reach: one line naming the field, exit 2."""
    spec = tmp_path / "bad.yaml"
    spec.write_text(SPEC.read_text().replace(old, new))
    r = runner.invoke(cli, ["profile", str(spec)])
    name = field if field.startswith("machining.") else f"cam.{field}"
    assert r.exit_code == 2 and name in r.output and len(r.output.strip().splitlines()) == 1, r.output


def test_roller_gear_table_is_refused_until_built_and_before_the_work(runner, cli, tmp_path):
    import time

    out = tmp_path / "out"
    start = time.perf_counter()
    r = runner.invoke(cli, ["profile", str(SPEC), "--csv", str(out)])
    assert r.exit_code == 2 and "not built yet" in r.output and not out.exists(), r.output
    assert time.perf_counter() - start < 2.0  # refused before the ribs are checked (issue 'products')


def test_the_roller_gear_drawing(tmp_path):
    """The roller-gear cam's DXF (issue 'products'): the cam's section in the turret's plane with
    the turret's pitch circle and its Gm n rollers, the ribs developed on the pitch surface
    (each rising by l tau_h = 65 mm x 45 deg over the index), a data block and an A3 layout;
    ezdxf's audit finds nothing and LibreCAD prints it."""
    import math

    import ezdxf

    from camtool import api
    from conftest import librecad_renders

    r = api.profile(SPEC, solid=False)
    path = tmp_path / "rg.dxf"
    path.write_bytes(r.dxf)
    doc = ezdxf.readfile(path)
    assert not doc.audit().has_errors and "Roller-gear cam" in [layout.name for layout in doc.layouts]
    msp = doc.modelspace()
    rollers = [e for e in msp if e.dxf.layer == "ROLLERS1"]
    assert len(rollers) == 8
    for e in rollers:  # each roller's inner and outer ends 58 and 72 mm from the turret axis
        pts = [(p[0], p[1] + 130.0) for p in e.get_points()]
        reach = sorted(math.hypot(*q) for q in pts)
        assert reach[0] == pytest.approx(math.hypot(58, 12), abs=1e-6) and reach[-1] == pytest.approx(math.hypot(72, 12), abs=1e-6)
    ribs = [e for e in msp if e.dxf.layer == "CENTRE"]
    assert len(ribs) == len(r.design.ribs)
    index_u = 2 * math.pi / 3 * (130 - 65)  # theta_h (c1 - l)
    for e in ribs:
        pts = [(p[0], p[1]) for p in e.get_points()]
        u0 = pts[0][0]
        rise = min(pts, key=lambda q: abs(q[0] - u0 - index_u))[1] - pts[0][1]
        assert rise == pytest.approx(65 * math.pi / 4, rel=2e-3)
    text = " ".join(e.text for e in msp if e.dxftype() == "MTEXT")
    assert "roller-gear cam, 8 stops" in text and "l/c1 = 0.5000" in text
    librecad_renders(path)


@pytest.mark.slow
@needs_matplotlib
def test_plot_shows_the_ribs(runner, cli, tmp_path):
    """--plot: the pressure angle of each rib over T (Eq 3-29, and Eq 3-38 at both ends of the
    roller) and the main rib's largest along the roller: a PNG, written only by a passing run."""
    png = tmp_path / "ribs.png"
    r = runner.invoke(cli, ["profile", str(SPEC), "--plot", str(png)])
    assert r.exit_code == 0, r.output
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
    steep = tmp_path / "steep.yaml"
    steep.write_text(SPEC.read_text().replace("roller_pitch_radius_mm: 65", "roller_pitch_radius_mm: 95"))
    r = runner.invoke(cli, ["profile", str(steep), "--plot", str(tmp_path / "no.png")])
    assert r.exit_code == 3 and not (tmp_path / "no.png").exists()
