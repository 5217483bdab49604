"""Parallel indexing cams (book 3.3.1, ch. 8): golden values, checks, conjugacy by simulation."""

import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from camtool.geometry import checks
from camtool.geometry.contact import contacts, dwell_pressure_angle, governing_pressure_angle
from camtool.geometry.parallel import ParallelGeometry, contour_points, synthesise
from camtool.motion import get_law
from camtool.verify.conjugacy import simulate
from conftest import SPECS, librecad_renders, printed, needs_matplotlib

SPEC = SPECS / "parallel-4stop.yaml"


def design(n=4, Gm=2, theta_deg=180.0, c=0.1, lc=0.45, r=0.008, law="cycloid"):
    return ParallelGeometry(n, Gm, math.radians(theta_deg), c, lc * c, r, get_law(law))


def test_eq_3_6_golden():
    """Eq 3-6, cycloid, Gm = 2, n = 4, l/c = 0.6: theta_h,min = l/(c-l) tau_h v25 = 225.9 deg."""
    assert printed(math.degrees(checks.theta_h_min_undercut(get_law("cycloid"), 4, 2, 0.6)), "225.9")


def test_fig_3_14_pressure_angle():
    """Fig 3-14: cycloid, Gm = 2, n = 4, theta_h = 180 deg, l/c = 0.45: the largest |pressure angle|
    of the governing flanks, at the start, the end and the dwell, is 51.1 deg."""
    g = design()
    T, pos, neg = governing_pressure_angle(contacts(g, synthesise(g)))
    largest = math.degrees(max(np.nanmax(pos), np.nanmax(neg)))
    assert printed(largest, "51.1")
    assert np.all(np.isfinite(pos)) and np.all(np.isfinite(neg))  # continuous transmission
    assert math.degrees(pos[0]) == pytest.approx(largest, abs=1e-6)  # at the start
    assert printed(math.degrees(dwell_pressure_angle(4, 2, 0.1, 0.045)), "51.08")  # Eq 3-7


def test_dwell_angle_matches_simulated_contact():
    g = design()
    c = contacts(g, synthesise(g))
    dwell = c.kind == "dwell"
    np.testing.assert_allclose(c.pressure_angle_rad[dwell], dwell_pressure_angle(4, 2, 0.1, 0.045), atol=1e-9)
    assert set(c.torque_sign[dwell]) == {-1.0, 1.0}  # locked by both plates


ONE_TURN_UPPER = {2: 0.34, 3: 0.44, 4: 0.51, 5: 0.56, 6: 0.61}
HALF_TURN_UPPER = {6: 0.40, 8: 0.47, 10: 0.53, 12: 0.57, 14: 0.61, 16: 0.64}


@pytest.mark.parametrize("n,upper", ONE_TURN_UPPER.items())
def test_table_3_3_one_turn_upper_bounds(n, upper):
    """Table 3-3's upper l/c for the modified sine at theta_h,min = 150 deg (the book's values,
    `upper`, and camtool's table both) lies just below the undercut limit that Eq 3-6 computes
    (the table keeps a margin of 0.01-0.02)."""
    limit = checks.largest_feasible_l_over_c(get_law("modified_sine"), n, 2, math.radians(150))
    for value in (upper, checks.recommended_l_over_c(n, 2, "modified_sine")[1]):
        assert 0 < limit - value <= 0.025


@pytest.mark.parametrize("n,upper", HALF_TURN_UPPER.items())
def test_table_3_3_half_turn_upper_bounds(n, upper):
    """The same for the half-turn type at 75 deg, where Eq 3-6 takes v at S = 1/(2 Gm) = 0.5."""
    limit = checks.largest_feasible_l_over_c(get_law("modified_sine"), n, 1, math.radians(75))
    for value in (upper, checks.recommended_l_over_c(n, 1, "modified_sine")[1]):
        assert 0 < limit - value <= 0.025


def test_section_8_3_base_radius():
    """8.3, 4-stop one-turn cam: the rise of roller 1 starts on the circle of radius
    R1 = sqrt((L - R cos(pi/2N))^2 + (R sin(pi/2N))^2) (the dwell circle of the pitch curve)."""
    g = design(law="modified_sine")
    plate1, _ = synthesise(g)
    from camtool.geometry.parallel import path_points

    first = next(p for p in plate1.pieces if p.path.kind == "index" and p.path.roller == 1)
    X = path_points(g, first.path, np.array([first.t0]))[0][0]
    L, R, N = 0.1, 0.045, 4
    R1 = math.hypot(L - R * math.cos(math.pi / (2 * N)), R * math.sin(math.pi / (2 * N)))
    assert math.hypot(*X) == pytest.approx(R1, rel=1e-12)


def _self_intersects(P):
    a, b = P, np.roll(P, -1, axis=0)
    n = len(P)
    # pairwise proper crossings of non-adjacent segments
    i, j = np.triu_indices(n, 2)
    keep = ~((i == 0) & (j == n - 1))
    i, j = i[keep], j[keep]

    def orient(p, q, r):
        return np.sign((q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1]) - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0]))

    o1 = orient(a[i], b[i], a[j])
    o2 = orient(a[i], b[i], b[j])
    o3 = orient(a[j], b[j], a[i])
    o4 = orient(a[j], b[j], b[i])
    return bool(np.any((o1 * o2 < 0) & (o3 * o4 < 0)))


def test_self_intersection_check_works():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    bow = np.array([[0, 0], [1, 1], [1, 0], [0, 1]], float)
    assert not _self_intersects(square) and _self_intersects(bow)


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(
    st.sampled_from([2, 3, 4, 5, 6]),
    st.floats(150.0, 270.0),
    st.sampled_from(["modified_sine", "cycloid", "poly345"]),
    st.floats(0.55, 0.95),
    st.floats(0.15, 0.45),
)
@pytest.mark.slow
def test_random_designs_are_conjugate(n, theta_deg, law_name, lc_share, r_share):
    law = get_law(law_name)
    lc_max = checks.largest_feasible_l_over_c(law, n, 2, math.radians(theta_deg))
    assume(lc_max is not None)
    lc = max(0.2, lc_share * min(lc_max, 0.7))
    c = 0.1
    r = r_share * lc * c * math.sin(math.pi / (2 * n))  # well clear of the neighbouring rollers
    g = ParallelGeometry(n, 2, math.radians(theta_deg), c, lc * c, r, law)
    plates = synthesise(g)
    assume(plates[0].closed and plates[1].closed)
    pts = [contour_points(g, p, 1e-6)[0] for p in plates]
    rep = checks.check(g, plates, pts)
    assume(not rep.undercut)
    sim = simulate(pts[0], pts[1], n, 2, c, lc * c, r, law, g.index_angle_rad)
    assert sim.locked
    assert sim.conjugacy_error_deg < 1e-4
    for P in pts:
        assert not _self_intersects(P)


@pytest.mark.parametrize("n,Gm,theta", [(8, 1, 90), (2, 4, 270), (1, 4, 270)])
def test_other_types_conjugate(n, Gm, theta):
    """Half-turn (Gm = 1) and multiple-roller (Gm = 4) cams verify too."""
    c, lc = 0.1, 0.3 if Gm == 4 else 0.45
    r = 0.3 * lc * c * math.sin(math.pi / (n * Gm))
    g = ParallelGeometry(n, Gm, math.radians(theta), c, lc * c, r, get_law("modified_sine"))
    plates = synthesise(g)
    assert plates[0].closed and plates[1].closed
    pts = [contour_points(g, p, 1e-6)[0] for p in plates]
    sim = simulate(pts[0], pts[1], n, Gm, c, lc * c, r, g.law, g.index_angle_rad)
    assert sim.locked and sim.conjugacy_error_deg < 1e-4


def test_simulation_detects_a_bad_profile():
    """The check is not vacuous: a plate shrunk by 0.01 mm shows backlash in the simulation."""
    g = design(law="modified_sine")
    plates = synthesise(g)
    p1, p2 = (contour_points(g, p, 1e-6)[0] for p in plates)
    shrunk = p1 * (1 - 1e-5 / np.hypot(p1[:, 0], p1[:, 1]))[:, None]
    sim = simulate(shrunk, p2, 4, 2, 0.1, 0.045, 0.008, g.law, g.index_angle_rad)
    assert sim.conjugacy_error_deg > 1e-3


def test_contour_distance_gradient_against_central_differences():
    """The simulation's clearance rate comes from the signed distance's gradient (the unit vector
    from the nearest contour point); against central differences of the signed distance, at
    points inside and outside a plate, near it and a roller radius away."""
    from camtool.verify.conjugacy import _Contour

    g = design(law="modified_sine")
    contour = _Contour(contour_points(g, synthesise(g)[0], 1e-6)[0])
    rng = np.random.default_rng(3)
    k = rng.integers(0, len(contour.p), 200)
    outward = np.roll(contour.p, -1, axis=0)[k] - np.roll(contour.p, 1, axis=0)[k]
    outward = np.stack([outward[:, 1], -outward[:, 0]], -1) / np.linalg.norm(outward, axis=1)[:, None]
    q = contour.p[k] + rng.choice([-0.008, -1e-4, 1e-4, 0.008], 200)[:, None] * outward
    d, grad = contour.signed_distance(q, gradient=True)
    assert np.allclose(np.linalg.norm(grad, axis=1), 1.0)
    h = 1e-7
    for axis in (0, 1):
        step = np.zeros(2)
        step[axis] = h
        numeric = (contour.signed_distance(q + step) - contour.signed_distance(q - step)) / (2 * h)
        assert grad[:, axis] == pytest.approx(numeric, abs=1e-5)
    assert np.allclose(d, contour.signed_distance(q))


# the command --------------------------------------------------------------------------------

JSON_KEYS = {"max_pressure_angle_deg", "dwell_pressure_angle_deg", "min_curvature_radius_mm", "undercut",
             "theta_h_min_outer_deg", "theta_h_min_undercut_deg", "outer_radius_mm", "conjugacy_error_deg",
             "min_clearance_mm", "warnings"}


@needs_matplotlib
@pytest.mark.slow
def test_cli_outputs(runner, cli, tmp_path):
    dxf, csv, png = tmp_path / "c.dxf", tmp_path / "c.csv", tmp_path / "c.png"
    r = runner.invoke(cli, ["profile", str(SPEC), "--json", "--dxf", str(dxf), "--dxf-points", "--csv", str(csv),
                            "--plot", str(png)])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert JSON_KEYS <= set(d)
    assert d["conjugacy_error_deg"] < 1e-4 and d["undercut"] is False and d["feasible"] is True
    assert printed(d["dwell_pressure_angle_deg"], "51.08")

    import ezdxf

    from camtool.drawing.dxf import audit

    assert audit(dxf) == (0, 0)
    doc = ezdxf.readfile(dxf)
    assert doc.dxfversion == "AC1024" and doc.header["$INSUNITS"] == 4
    msp = doc.modelspace()
    cams = {e.dxf.layer: e for e in msp.query("LWPOLYLINE") if e.dxf.layer.startswith("CAM")}
    assert set(cams) == {"CAM1", "CAM2"} and all(e.closed for e in cams.values())
    rows = np.loadtxt(csv, delimiter=",", skiprows=1)
    for plate in (1, 2):
        pts = np.array([p[:2] for p in cams[f"CAM{plate}"].get_points()])
        np.testing.assert_allclose(pts, rows[rows[:, 0] == plate][:, 1:], atol=1e-6)  # the point form, read back
    assert len(msp.query("CIRCLE")) == 8
    assert {e.dxf.layer for e in msp.query("CIRCLE")} == {"ROLLERS1", "ROLLERS2"}
    assert {e.dxf.layer for e in msp.query("LWPOLYLINE")} >= {"PITCH1", "PITCH2"}
    assert png.read_bytes()[:4] == b"\x89PNG"
    librecad_renders(dxf)


@needs_matplotlib
@pytest.mark.slow
def test_cli_infeasible_exit_3_and_no_files(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text(SPEC.read_text().replace("index_angle_deg: 180 ", "index_angle_deg: 100 "))
    dxf = tmp_path / "c.dxf"
    r = runner.invoke(cli, ["profile", str(spec), "--dxf", str(dxf)])
    assert r.exit_code == 3
    assert "undercut" in r.output and "nearest feasible" in r.output
    assert not dxf.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]
    png = tmp_path / "c.png"
    r = runner.invoke(cli, ["profile", str(spec), "--dxf", str(dxf), "--plot", str(png), "--allow-infeasible", "--json"])
    assert r.exit_code == 0 and dxf.exists() and png.exists()
    d = json.loads(r.stdout)
    assert d["feasible"] is False and d["nearest_feasible"]["l_over_c"] < 0.45


@pytest.mark.parametrize(
    "old,new,message",
    [
        ("rollers_per_index: 2 ", "rollers_per_index: 3 ", "cam.rollers_per_index: must be one of"),
        ("roller_pitch_radius_mm: 45", "roller_pitch_radius_mm: 120", "must be smaller than center_distance_mm"),
        ("roller_radius_mm: 8", "roller_radius_mm: 30", "cam.roller_radius_mm: neighbouring rollers"),
        ("stops: 4 ", "stops: 3 ", "x rollers_per_index"),  # with Gm = 1 below: 3 x 1 is odd
    ],
)
def test_cli_bad_input(runner, cli, tmp_path, old, new, message):
    text = SPEC.read_text().replace(old, new)
    if "stops: 3" in new:
        text = text.replace("rollers_per_index: 2 ", "rollers_per_index: 1 ").replace("index_angle_deg: 180 ", "index_angle_deg: 90 ")
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    r = runner.invoke(cli, ["profile", str(spec)])
    assert r.exit_code == 2, r.output
    assert message in r.output and "Traceback" not in r.output


def test_eq_3_5_as_printed_for_one_turn():
    law = get_law("cycloid")
    lc, tau_h = 0.45, math.pi / 2
    book = 2 / 0.5 * math.atan(lc * math.sin(0.75 * tau_h) / (1 - lc * math.cos(0.75 * tau_h)))
    assert checks.theta_h_min_outer(law, 4, 2, lc) == pytest.approx(book, rel=1e-12)


@pytest.mark.parametrize("n,Gm", [(4, 2), (6, 2)])
def test_eq_3_5_is_where_the_paths_stop_meeting(n, Gm):
    """Just above the outer-diameter limit the plates close; just below, a plate's paths miss."""
    law = get_law("cycloid")
    lc = 0.3
    limit = math.degrees(checks.theta_h_min_outer(law, n, Gm, lc))
    r = 1e-5  # a thin roller: Eq 3-5 speaks of the roller centres
    ok = synthesise(ParallelGeometry(n, Gm, math.radians(limit * 1.03), 0.1, lc * 0.1, r, law))
    bad = synthesise(ParallelGeometry(n, Gm, math.radians(limit * 0.97), 0.1, lc * 0.1, r, law))
    assert ok[0].closed and ok[1].closed
    assert bad[0].open_body or bad[1].open_body


def test_point_count_option(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text(SPEC.read_text().replace("chord_tolerance_mm: 0.001", "points: 3000"))
    d = json.loads(runner.invoke(cli, ["profile", str(spec), "--json"]).stdout)
    assert abs(d["points"]["1"] - 3000) <= 10 and d["conjugacy_error_deg"] < 1e-4


# hooks, undercut near Eq 3-6, and suggestions that hold (issue 11 item 2) ---------------------

HOOK = "name: hook\ncam: {kind: parallel, stops: 4, rollers_per_index: 2, index_angle_deg: %s, center_distance_mm: 100, " \
       "roller_pitch_radius_mm: %s, roller_radius_mm: 8, motion: {law: cycloid}}\n"


def test_hook_design_is_feasible():
    """theta_h = 240 deg, l/c = 0.6, cycloid: between T = 0.568 and 0.614 the contour's polar angle
    runs backwards (a hook). It is still the plate's boundary, the design is feasible, and the
    simulation of the drawn plates confirms the conjugacy."""
    g = design(theta_deg=240.0, lc=0.6)
    plates = synthesise(g)
    pts = [contour_points(g, p, 1e-6)[0] for p in plates]
    rep = checks.check(g, plates, pts, search=False)
    assert rep.problems == [] and not rep.undercut and rep.continuous
    assert printed(math.degrees(rep.max_pressure_angle_rad), "40.2")
    assert printed(rep.min_pitch_curvature_radius_m * 1000, "13.5")
    hooked = 0
    for P in pts:
        phi = np.unwrap(np.arctan2(P[:, 1], P[:, 0]))
        hooked += int(np.any(np.diff(phi) < 0))
        assert not _self_intersects(P[:: max(1, len(P) // 1500)])
    assert hooked == 2  # both plates carry a hook
    sim = simulate(pts[0], pts[1], 4, 2, 0.1, 0.06, 0.008, g.law, g.index_angle_rad)
    assert sim.locked and sim.conjugacy_error_deg < 1e-4


def test_undercut_just_above_eq_3_6_is_found():
    """Eq 3-6 gives 225.9 deg (the pitch curve's cusp); at 226 deg the pitch curve still turns
    tighter than the 8 mm roller in the hook region. The design is undercut, and the simulation
    of the drawn plates shows it as a conjugacy error; by 240 deg the error is gone."""
    g = design(theta_deg=226.0, lc=0.6)
    plates = synthesise(g)
    pts = [contour_points(g, p, 1e-6)[0] for p in plates]
    rep = checks.check(g, plates, pts, search=False)
    assert rep.undercut and rep.min_pitch_curvature_radius_m < 0.008
    assert any(p.self_crossings for p in plates)  # the offset crosses itself on the contour
    assert all("undercut" in p for p in rep.problems)
    sim = simulate(pts[0], pts[1], 4, 2, 0.1, 0.06, 0.008, g.law, g.index_angle_rad)
    assert sim.conjugacy_error_deg > 1e-2


def test_closed_form_limits_do_not_decide():
    """Eq 3-5 speaks of roller centres: at l/c = 0.3 it asks for 69.5 deg, but with 8 mm rollers the
    plates close at 69 deg. The geometry decides, the closed form is a warning, and the simulation
    agrees (to 2e-4 deg, 0.1 um at the rollers: the nose of the profile has a radius of 1.4 mm)."""
    g = design(theta_deg=69.0, lc=0.3)
    plates = synthesise(g)
    pts = [contour_points(g, p, 1e-6)[0] for p in plates]
    rep = checks.check(g, plates, pts, search=False)
    assert math.degrees(rep.theta_h_min_outer_rad) > 69.0
    assert rep.problems == []
    assert any("Eq 3-5" in w and "estimates" in w for w in rep.warnings)
    sim = simulate(pts[0], pts[1], 4, 2, 0.1, 0.03, 0.008, g.law, g.index_angle_rad)
    assert sim.locked and sim.conjugacy_error_deg < 2e-4


def test_open_body_message_is_true():
    """A plate whose paths do not meet says so, and the Eq 3-5 estimate it cites is above the index
    angle."""
    law = get_law("cycloid")
    limit = math.degrees(checks.theta_h_min_outer(law, 4, 2, 0.3))
    g = ParallelGeometry(4, 2, math.radians(0.97 * limit), 0.1, 0.03, 1e-5, law)
    plates = synthesise(g)
    assert any(p.open_body for p in plates)
    found, _ = checks.problems(g, plates)
    (msg,) = [m for m in found if "do not meet" in m]
    assert f"{limit:.1f}" in msg


@pytest.mark.slow
@pytest.mark.parametrize("angle,pitch", [(200, 60), (100, 45)])
def test_nearest_feasible_is_accepted(runner, cli, tmp_path, angle, pitch):
    """Each suggestion of an infeasible design, written back into the spec, passes `camtool profile`."""
    spec = tmp_path / "s.yaml"
    spec.write_text(HOOK % (angle, pitch))
    r = runner.invoke(cli, ["profile", str(spec), "--json"])
    assert r.exit_code == 3
    nf = json.loads(r.stdout)["nearest_feasible"]
    assert nf["index_angle_deg"] > angle and nf["roller_pitch_radius_mm"] < pitch
    for a, p in ((nf["index_angle_deg"], pitch), (angle, nf["roller_pitch_radius_mm"])):
        spec.write_text(HOOK % (a, p))
        assert runner.invoke(cli, ["profile", str(spec), "--json"]).exit_code == 0, (a, p)
    # one step short of the suggested index angle is still infeasible: the suggestion is the nearest
    spec.write_text(HOOK % (round(nf["index_angle_deg"] - checks.NEAREST_ANGLE_STEP_DEG, 6), pitch))
    assert runner.invoke(cli, ["profile", str(spec), "--json"]).exit_code == 3


def test_cam_body_keys_carry_their_units(runner, cli):
    """3.5's body values are reported in mm under _mm keys (they were mm under _m keys)."""
    d = json.loads(runner.invoke(cli, ["profile", str(SPEC), "--json"]).stdout)
    body = d["cam_body"]
    assert not any(k.endswith("_m") for k in body)
    l, r, c, Z = 45.0, 8.0, 100.0, 8
    H = 2 * l * math.sin(math.pi / Z)
    assert body["largest_lift_mm"] == pytest.approx(H) and body["width_mm"] == pytest.approx(H - 2 * r)
    assert body["width_limit_mm"] == pytest.approx(2 * (l - r))
    assert body["max_outer_radius_mm"] == pytest.approx(c - math.sqrt(l**2 - (H - 2 * r) ** 2 / 4))
    assert body["min_outer_radius_mm"] == pytest.approx(c - l)
    assert d["outer_radius_mm"] > body["max_outer_radius_mm"]  # a reference of the radial type, no bound here


@pytest.mark.parametrize("n, Gm, theta_deg, lc, r, law", [
    (6, 1, 178.6, 0.343, 0.0032, "simple_harmonic"),  # a dwell of 1.4 deg into the next roller's index
    (10, 1, 178.9, 0.394, 0.0048, "modified_sine"),
    (3, 2, 328.1, 0.565, 0.0202, "poly4567"),  # an index into its own dwell
    (10, 1, 75.5, 0.613, 0.0034, "modified_constant_velocity"),  # an index leaving the dwell circle
])
def test_where_offsets_continue_each_other_the_contour_closes_whatever_the_sampling(monkeypatch, n, Gm, theta_deg,
                                                                                   lc, r, law):
    """Where one roller's path runs into the next path (a dwell into an index, an index into its
    dwell), their offsets touch tangentially and Newton's method stalls short of the joint: the
    joint is taken. Where an index leaves the circle of the dwell arcs tangentially, the other
    dwell's offset crosses it there (the same stall, some 1e-9 m apart), and vertices of the
    dwell offsets break the run of the index's: it goes on through them. So the plates close
    within checks.CONTOUR_STEP_M and the design is feasible at every sampling of the paths for
    the topology, the same contours to it (at 6001, 4001, 8001 or 12001 samples each of these
    had stepped by 0.03-0.25 mm, "a crossing that could not be solved exactly", or had an offset
    crossing itself, an undercut, and failed)."""
    import camtool.geometry.parallel as P

    g = design(n, Gm, theta_deg, 0.1, lc, r, law)
    contours = []
    for samples in (4001, 6001, 8001, 12001):
        monkeypatch.setattr(P, "_PATH_SAMPLES", samples)
        plates = synthesise(g)
        assert checks.problems(g, plates, first_only=True)[0] == []
        assert max(p.largest_step_m for p in plates) < checks.CONTOUR_STEP_M
        contours.append([contour_points(g, p, 1e-6)[0] for p in plates])
    from camtool.fitting.path import distance_to_polyline

    for other in contours[1:]:  # the same plates, wherever their point lists start
        for a, b in zip(contours[0], other):
            assert max(distance_to_polyline(a, b).max(), distance_to_polyline(b, a).max()) < checks.CONTOUR_STEP_M


@settings(max_examples=10, deadline=None, derandomize=True)
@given(
    st.sampled_from([(2, 1), (4, 1), (6, 1), (10, 1), (2, 2), (3, 2), (4, 2), (6, 2), (8, 2), (4, 3), (6, 3)]),
    st.floats(60.0, 330.0),
    st.floats(0.25, 0.75),
    st.floats(0.05, 0.95),
    st.sampled_from(["cycloid", "modified_sine", "modified_constant_velocity", "poly4567", "simple_harmonic"]),
)
@pytest.mark.slow
def test_whether_a_design_is_feasible_does_not_depend_on_the_sampling_of_its_paths(stops_gm, theta_deg, lc, r_share,
                                                                                     law):
    """Random valid designs (a half-turn cam below 180 deg, rollers clear of each other): the
    same verdict, feasible or not, with the roller paths sampled at the default and at 8001
    points for the body's topology, and where feasible the same contours to CONTOUR_STEP_M."""
    import camtool.geometry.parallel as P
    from camtool.fitting.path import distance_to_polyline

    n, Gm = stops_gm
    assume(Gm > 1 or theta_deg < 180.0)
    r = r_share * lc * 0.1 * math.sin(math.pi / (n * Gm))
    g = ParallelGeometry(n, Gm, math.radians(theta_deg), 0.1, lc * 0.1, r, get_law(law))
    verdicts, contours = [], []
    for samples in (P._PATH_SAMPLES, 8001):
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(P, "_PATH_SAMPLES", samples)
            plates = synthesise(g)
        feasible = not checks.problems(g, plates, first_only=True)[0]
        verdicts.append(feasible)
        contours.append([contour_points(g, p, 1e-6)[0] for p in plates] if feasible else None)
    assert verdicts[0] == verdicts[1]
    if verdicts[0]:
        for a, b in zip(*contours):
            assert max(distance_to_polyline(a, b).max(), distance_to_polyline(b, a).max()) < checks.CONTOUR_STEP_M
