"""The barrel (cylindrical) cam of book 3.3.2-3.3.4: the planar approximation against Fig 3-20,
the exact solution against the approximation at the effective radius, the kinematics against
finite differences, the flank's curvature against a numerical section of the exact flank, and
the profile command."""

import json
import math

import numpy as np
import pytest

from camtool.geometry import barrel as b
from camtool.geometry.barrel_design import barrel_geometry, design_barrel, machining_table, on_cam
from camtool.motion.characteristics import characteristics
from camtool.motion.laws import get_law
from camtool.spec.load import load_spec
from camtool.spec.model import BarrelCam
from conftest import SPECS, freecad_reads_mesh, librecad_renders, printed, needs_matplotlib

SPEC = SPECS / "barrel-6stop.yaml"
BASE = dict(kind="barrel", stops=6, index_angle_deg=150, center_distance_mm=80, roller_pitch_radius_mm=80,
            roller_radius_mm=10, roller_length_mm=16, effective_radius_mm=64)


def geometry(**changes) -> b.BarrelGeometry:
    return barrel_geometry(BarrelCam(**{**BASE, **changes}))


def test_fig_3_20_main_groove_and_straight_follower():
    """Fig 3-20: Gm = 1, n = 6, kp = 0.5, cycloid: psi_m = 48.6 deg on the main groove (Eq 3-10)
    and psi_sm = 45.0 deg for the straight-line follower (Eq 3-12, v_m = 2.00)."""
    law = get_law("cycloidal")
    psi_m = b.largest_main_groove_pressure_angle(law, 0.5, 6, 1)
    assert printed(math.degrees(psi_m), "48.6")
    Cv = characteristics(law).Cv
    assert printed(Cv, "2.00") and printed(math.degrees(b.nominal_pressure_angle(0.5, Cv)), "45.0")
    assert math.degrees(np.max(b.straight_follower_pressure_angle(law, 0.5, np.linspace(0, 1, 2001)))) == \
        pytest.approx(45.0, abs=1e-6)


def test_fig_3_21_read_backwards():
    """The kp whose psi_m is the given angle gives that angle back, and R_c follows from Eq 3-10."""
    law = get_law("cycloidal")
    for psi in (40.0, 48.6, 55.0):
        kp = b.aspect_ratio_for(law, math.radians(psi), 6, 1)
        assert math.degrees(b.largest_main_groove_pressure_angle(law, kp, 6, 1)) == pytest.approx(psi, abs=1e-6)
    kp = b.aspect_ratio_for(law, math.radians(48.6), 6, 1)
    assert kp == pytest.approx(0.5, abs=2e-3)  # Fig 3-20 read the other way
    R_c = b.effective_radius_for(law, math.radians(48.6), 6, 1, math.radians(150), 0.08)
    assert b.aspect_ratio(math.pi / 3, math.radians(150), 0.08, R_c) == pytest.approx(kp)
    with pytest.raises(ValueError, match="dwell"):
        b.aspect_ratio_for(law, math.radians(25.0), 6, 1)  # below the dwell's 180/(n Gm) = 30 deg


@pytest.mark.parametrize("hand", ["right", "left"])
@pytest.mark.parametrize("law,threads,c", [("modified_sine", 1, 80), ("cycloidal", 2, 70), ("modified_trapezoid", 1, 90)])
def test_exact_pressure_angle_is_the_approximation_with_l3_for_R_c(hand, law, threads, c):
    """The book's remark after Eq 3-24: Eq 3-19 and 3-23 are Eq 3-10 with l3 in place of R_c, so
    at the effective radius the two agree, and along the roller the exact angle is Eq 3-10 with
    kp = tau_h R_r / (theta_h l3). The exact angle comes from the vectors of Eq 3-15..3-19."""
    g = geometry(hand=hand, motion={"law": law}, threads=threads, center_distance_mm=c,
                 roller_radius_mm=6 if threads == 2 else 10)
    T = np.linspace(0.0, 1.0, 501)
    for Gn in g.grooves:
        tau_0_right = abs(g.tau_h) / g.threads * (Gn - 2.5)
        for l3 in (0.056, g.effective_radius_m, 0.072):
            kp = b.aspect_ratio(abs(g.tau_h), g.index_angle_rad, g.pitch_radius_m, l3)
            approx = b.approximate_pressure_angle(g.law, kp, abs(g.tau_h), tau_0_right, T)
            assert b.pressure_angle(g, T, l3, float(g.start_angle(Gn))) == pytest.approx(approx, abs=1e-12)


def test_kinematics_against_finite_differences():
    """Eq 3-17 and 3-25 (the velocity and acceleration of the roller centre against the cam,
    turned back by theta) against central differences of the roller centre R5 in the cam frame."""
    g = geometry()
    tau_0, l3, h = float(g.start_angle(2)), 0.06, 1e-5
    T = np.array([0.05, 0.3, 0.5, 0.77, 1.4])

    def R5(t):
        return b.to_cam_frame(g.index_angle_rad * t, b.roller_centre(g, t, l3, tau_0))

    turn = g.index_angle_rad * T
    v = b.to_cam_frame(turn, b.path_velocity(g, T, l3, tau_0))
    a = b.to_cam_frame(turn, b.path_acceleration(g, T, l3, tau_0))
    assert v == pytest.approx((R5(T + h) - R5(T - h)) / (2 * h), abs=1e-8)
    assert a == pytest.approx((R5(T + h) - 2 * R5(T) + R5(T - h)) / h**2, abs=2e-5)


@pytest.mark.parametrize("hand", ["right", "left"])
def test_contact_normal_and_quadrant_rule(hand):
    """B6 is normal to the roller axis and to the path (the envelope condition of Eq 3-19);
    during the index phi lies in [0, 90] deg on a right-hand cam and in [90, 180] on a left-hand
    one (Eq 3-19); the force on the roller (-B6) has a component along its travel."""
    g = geometry(hand=hand)
    T = np.linspace(0.0, 1.0, 301)
    tau_0 = float(g.start_angle(2))
    d = b.contact_offset(g, T, 0.064, tau_0, b.PRESSING)
    v = b.path_velocity(g, T, 0.064, tau_0)
    assert np.allclose(np.sum(d * v, -1), 0.0, atol=1e-15) and np.allclose(d[:, 2], 0.0)
    phi = np.degrees(b.contact_angle(g, T, 0.064, tau_0))
    lo, hi = (0.0, 90.0) if hand == "right" else (90.0, 180.0)
    assert np.all((phi >= lo - 1e-9) & (phi <= hi + 1e-9))
    f = b.follower(g, T, tau_0)
    travel = np.sign(g.tau_h) * np.stack([-np.cos(f.tau_p), -np.sin(f.tau_p)], -1)  # k x B2 per unit rate
    assert np.all(np.sum(-d[:, :2] * travel, -1) > 0)


def _section_radius(g, T0, l3_0, tau_0, flank):
    """The flank's radius of curvature in the roller's section, measured: the exact flank cut by
    the plane normal to the roller axis through the contact point, and the circle through three
    of the cut's points."""
    from scipy.optimize import brentq

    K = b.flank_points(g, T0, l3_0, tau_0, flank)
    axis = b.to_cam_frame(g.index_angle_rad * T0, np.array([0.0, 0.0, 1.0]))
    cut = []
    for T in (T0 - 0.002, T0, T0 + 0.002):
        l3 = brentq(lambda x: float(np.dot(b.flank_points(g, T, x, tau_0, flank) - K, axis)), l3_0 - 0.01, l3_0 + 0.01,
                    xtol=1e-15)
        cut.append(b.flank_points(g, T, l3, tau_0, flank))
    A, B, C = cut
    area = 0.5 * np.linalg.norm(np.cross(B - A, C - A))
    return np.linalg.norm(B - C) * np.linalg.norm(A - C) * np.linalg.norm(A - B) / (4.0 * area)


@pytest.mark.parametrize("c", [80.0, 80.0 * math.cos(math.pi / 6)])
def test_flank_radius_is_the_section_of_the_exact_flank(c):
    """The normal curvature of the flank in the roller's section against the measured section;
    Eq 3-28 as printed (the path's centre of curvature projected into the section) is far from
    it: docs/errata.md."""
    g = geometry(center_distance_mm=c)
    tau_0 = float(g.start_angle(2))
    for T0, flank in ((0.3, b.PRESSING), (0.3, b.RELEASING), (0.62, b.PRESSING), (0.8, b.RELEASING)):
        got = b.flank_section_radius(g, T0, 0.064, tau_0, flank)
        measured = _section_radius(g, T0, 0.064, tau_0, flank)
        assert abs(got.radius_m) == pytest.approx(measured, rel=2e-3) and not got.undercut
        assert abs(b.book_flank_radius(g, T0, 0.064, tau_0, flank) - measured) > 0.2 * measured


def test_outer_edge_lies_on_the_cylinder():
    """Eq 3-22: where the contact line leaves the cam, the contact point is r_c from the cam axis;
    a roller that does not reach the cam has no edge."""
    g = geometry(center_distance_mm=90)
    T = np.linspace(0.0, 1.0, 101)
    for Gn in g.grooves:
        tau_0 = float(g.start_angle(Gn))
        for f in (b.PRESSING, b.RELEASING):
            l3 = b.outer_edge_l3(g, T, tau_0, f)
            ok = np.isfinite(l3)
            R7 = b.roller_centre(g, T[ok], l3[ok], tau_0) + b.contact_offset(g, T[ok], l3[ok], tau_0, f)
            assert np.hypot(R7[:, 1], R7[:, 2]) == pytest.approx(g.outer_radius_m, abs=1e-10)
    # beyond the roller's reach (its centre more than r_c + b6 across the cam axis) there is none
    y4 = b.roller_centre(g, T, 0.0, float(g.start_angle(1)))[:, 1]
    far = np.abs(y4) > g.outer_radius_m + g.roller_radius_m
    assert far.any() and np.all(np.isnan(b.outer_edge_l3(g, T, float(g.start_angle(1)), b.PRESSING)[far]))


def test_machining_coordinates_eq_3_13_3_14():
    """x = R_r sin tau_p, y = c - R_r cos tau_p: the cutter stays on the turret's circle (the arc
    correction), the main groove runs from -tau_h/2 to +tau_h/2, and dwells after the index."""
    g = geometry()
    rows = [r for r in machining_table(g) if r["groove"] == 2]
    assert len(rows) == 361 and rows[0]["tau_p_deg"] == pytest.approx(-30.0) and rows[150]["tau_p_deg"] == pytest.approx(30.0)
    assert all(r["tau_p_deg"] == pytest.approx(30.0) for r in rows[150:])
    for r in rows:
        assert math.hypot(r["x_mm"], 80.0 - r["y_mm"]) == pytest.approx(80.0)
    assert rows[0]["x_mm"] == pytest.approx(-40.0) and rows[75]["x_mm"] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.slow
def test_design_checks_and_undercut():
    d = design_barrel(BarrelCam(**BASE))
    assert d.feasible and not d.undercut
    main = d.main[0]
    # the largest exact angle is at the roller's inner end in the groove: Eq 3-10 with l3 for R_c
    lo = d.geometry.contact_band_m[0]
    assert main.exact_max_at[1] == pytest.approx(lo)
    kp_lo = b.aspect_ratio(math.pi / 3, math.radians(150), 0.08, lo)
    assert main.exact_max_rad == pytest.approx(b.largest_main_groove_pressure_angle(d.geometry.law, kp_lo, 6, 1,
                                                                                    samples=721), abs=1e-9)
    # the radius that brings the inner end to the limit does
    R_exact = d.effective_radius_for_limit_m[1] * 1000.0
    at_limit = design_barrel(BarrelCam(**{**BASE, "effective_radius_mm": R_exact}))
    assert math.degrees(at_limit.max_pressure_angle_rad) == pytest.approx(50.0, abs=0.01)
    steep = design_barrel(BarrelCam(**{**BASE, "index_angle_deg": 60, "effective_radius_mm": 30,
                                       "roller_length_mm": 10}))
    assert steep.undercut and any("undercut" in f for f in steep.failures)


@pytest.mark.parametrize("change,message", [
    ({"roller_radius_mm": 45}, "roller_radius_mm: neighbouring rollers of the turret"),
    ({"groove_depth_mm": 80}, "groove_depth_mm: 80 mm reaches the cam axis"),
    ({"outer_radius_mm": 60}, "effective_radius_mm: 64 mm lies outside the groove"),
    ({"center_distance_mm": 140}, "center_distance_mm: the roller does not reach the cam"),
    ({"threads": 0}, "cam.threads"),
    ({"stops": 1}, "cam.stops"),
    ({"hand": "up"}, "cam.hand"),
])
def test_impossible_barrel_cams_are_bad_input(runner, cli, tmp_path, change, message):
    import yaml

    data = yaml.safe_load(SPEC.read_text())
    data["cam"].update(change)
    spec = tmp_path / "s.yaml"
    spec.write_text(yaml.safe_dump(data))
    r = runner.invoke(cli, ["profile", str(spec)])
    assert r.exit_code == 2 and message in r.output and "Traceback" not in r.output, r.output
    assert len(r.output.strip().splitlines()) == 1


@pytest.mark.slow
@needs_matplotlib
def test_profile_command_writes_what_it_checked(runner, cli, tmp_path):
    import ezdxf

    out = {k: tmp_path / f"g.{k}" for k in ("dxf", "csv", "png")}
    r = runner.invoke(cli, ["profile", str(SPEC), "--json", "--dxf", str(out["dxf"]), "--csv", str(out["csv"]),
                            "--plot", str(out["png"])])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert {"max_pressure_angle_deg", "kp", "min_flank_curvature_radius_mm", "outer_radius_mm", "groove_depth_mm",
            "undercut", "warnings", "failures"} <= set(d)
    assert d["kp"] == pytest.approx(0.5) and d["outer_radius_mm"] == 72 and d["groove_depth_mm"] == 16
    assert set(d["max_pressure_angle_deg"]) == {"exact", "approximate", "straight_follower"}
    doc = ezdxf.readfile(out["dxf"])
    assert not doc.audit().has_errors
    layers = {e.dxf.layer for e in doc.modelspace()}
    assert {"CENTRE", "FLANK_PRESSING", "FLANK_RELEASING"} <= layers
    # the flank traces lie one roller radius either side of the centre line, across it
    centre = [e for e in doc.modelspace() if e.dxf.layer == "CENTRE"]
    assert centre and all(len(e) > 10 for e in centre)
    header = out["csv"].read_text().splitlines()[0]
    assert header == "groove,theta_deg,tau_deg,tau_p_deg,x_mm,y_mm"
    assert out["png"].read_bytes()[:4] == b"\x89PNG"
    librecad_renders(out["dxf"])


@pytest.mark.slow
def test_infeasible_barrel_cam_exits_3_and_writes_nothing(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text(SPEC.read_text().replace("effective_radius_mm: 64", "effective_radius_mm: 58"))
    dxf = tmp_path / "g.dxf"
    r = runner.invoke(cli, ["profile", str(spec), "--dxf", str(dxf)])
    assert r.exit_code == 3 and "pressure_angle_limit_deg" in r.output and not dxf.exists()
    r = runner.invoke(cli, ["profile", str(spec), "--dxf", str(dxf), "--allow-infeasible"])
    assert r.exit_code == 0 and dxf.exists()


def test_developed_groove_is_on_the_cam():
    """Every point of the drawing lies where the groove is (between its bottom and the cylinder)."""
    from camtool.geometry.barrel_design import developed_groove

    g = geometry()
    curves = developed_groove(g)
    assert all(curves[k] for k in ("centre", "pressing", "releasing"))
    R4 = b.roller_centre(g, np.linspace(0, 1, 11), g.effective_radius_m, float(g.start_angle(2)))
    assert np.all(on_cam(g, R4))


# the solid and the simulation of the rollers against it ------------------------------------------


@pytest.mark.slow
def test_solid_is_closed_and_the_rollers_fit_it():
    """The body is one closed, consistently wound solid whose volume trimesh and manifold3d agree
    on, smaller than the blank by the groove; the rollers carried through a turn touch a flank
    on each side and enter none, within the mesh tolerance."""
    import trimesh

    from camtool.geometry.barrel_body import cam_body
    from camtool.verify.barrel_sim import Turret
    from camtool.verify.roller_sim import simulate

    g = geometry()
    body = cam_body(g, 2e-5)
    mesh = trimesh.Trimesh(body.vertices, body.faces, process=False)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.body_count == 1
    assert mesh.volume == pytest.approx(body.volume_m3, rel=1e-9)
    lo, hi = body.x_range_m
    blank = math.pi * g.outer_radius_m**2 * (hi - lo)
    assert 0.8 * blank < body.volume_m3 < blank
    r = simulate(body.vertices, body.faces, Turret.of(g), body.tolerance_m)
    assert r.contacts > r.positions  # the main groove's roller, and others, in the groove all turn
    assert r.max_gap_m <= body.tolerance_m and r.max_penetration_m <= body.tolerance_m


@pytest.mark.slow
@pytest.mark.parametrize("error_mm", [-0.06, 0.06, 0.5])
def test_simulation_finds_a_groove_too_narrow_or_too_wide(error_mm):
    """A solid made for rollers 0.06 mm smaller (or larger) in radius than the turret's: the
    simulation, which knows only the turret, finds the penetration (or the gap). A groove 0.5 mm
    too wide leaves the main roller with no flank within the rays' reach (b6 + 10 tolerances):
    found as a gap of that reach."""
    import dataclasses

    from camtool.geometry.barrel_body import cam_body
    from camtool.verify.barrel_sim import Turret
    from camtool.verify.roller_sim import simulate

    g = geometry()
    wrong = cam_body(dataclasses.replace(g, roller_radius_m=g.roller_radius_m + error_mm / 1000.0), 2e-5)
    r = simulate(wrong.vertices, wrong.faces, Turret.of(g), wrong.tolerance_m)
    found = r.max_penetration_m if error_mm < 0 else r.max_gap_m
    assert found == pytest.approx(min(abs(error_mm) / 1000.0, 10 * wrong.tolerance_m), abs=wrong.tolerance_m)
    assert found > wrong.tolerance_m


@pytest.mark.slow
def test_profile_writes_the_solid(runner, cli, tmp_path):
    import trimesh

    stl = tmp_path / "cam.stl"
    r = runner.invoke(cli, ["profile", str(SPEC), "--stl", str(stl), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    solid = d["solid"]
    assert solid["mesh_tolerance_mm"] == 0.02
    assert solid["simulation"]["max_gap_mm"] <= 0.02 and solid["simulation"]["max_penetration_mm"] <= 0.02
    mesh = trimesh.load(stl)
    assert mesh.is_watertight and mesh.volume == pytest.approx(solid["volume_mm3"], rel=1e-5)  # mm, float32
    assert mesh.bounds[1][1] == pytest.approx(72.0, abs=0.02)  # the cam's radius, in mm
    fc = freecad_reads_mesh(stl)  # a CAD program's reading: one closed solid, nothing crossing itself
    assert fc["solid"] and not fc["non_manifold"] and fc["self_intersections"] == 0
    assert fc["facets"] == solid["triangles"] and fc["volume_mm3"] == pytest.approx(solid["volume_mm3"], rel=1e-4)


def test_stl_is_for_barrel_cams_and_needs_a_solid(runner, cli, tmp_path):
    stl = tmp_path / "cam.stl"
    r = runner.invoke(cli, ["profile", str(SPECS / "parallel-4stop.yaml"), "--stl", str(stl)])
    assert r.exit_code == 2 and "--stl: the solid is made for barrel and roller-gear cams" in r.output and not stl.exists()
    r = runner.invoke(cli, ["profile", str(SPECS / "parallel-4stop.yaml"), "--flanks-stl", str(stl)])
    assert r.exit_code == 2 and "--flanks-stl: the flanks are a barrel or roller-gear cam's" in r.output and not stl.exists()
    spec = tmp_path / "s.yaml"
    spec.write_text(SPEC.read_text().replace("index_angle_deg: 150", "index_angle_deg: 60")
                    .replace("effective_radius_mm: 64", "effective_radius_mm: 30").replace("roller_length_mm: 16",
                                                                                          "roller_length_mm: 10"))
    r = runner.invoke(cli, ["profile", str(spec), "--stl", str(stl), "--allow-infeasible"])
    # --allow-infeasible writes what can be made and says what it could not (issue 'products')
    assert r.exit_code == 0 and "undercut" in r.output and "--stl not written" in r.output and not stl.exists()


@pytest.mark.slow
def test_on_a_triple_groove_the_entering_rollers_lose_a_flank_to_the_groove_beside_them():
    """Gm = 3 on 8 stops: 24 rollers 27.4 mm apart on the pitch circle, 13.6 mm wide; off the line
    of centres their grooves close up (the spacing along the cam axis shrinks with cos tau) and a
    roller entering the cam finds one flank taken away by its neighbour's groove. That roller is
    not in contact on that side, and is no gap; the roller nearest the line of centres touches
    both flanks at every cam angle, within the tolerance."""
    from camtool.geometry.barrel_body import cam_body
    from camtool.verify.barrel_sim import Turret
    from camtool.verify.roller_sim import simulate

    g = geometry(stops=8, threads=3, index_angle_deg=172.3, center_distance_mm=91.6, roller_pitch_radius_mm=104.5,
                 roller_radius_mm=6.8, roller_length_mm=13.6, effective_radius_mm=65.8, motion={"law": "cycloid"})
    t = Turret.of(g)
    spacing = np.diff(np.sort(t.roller_angles(0.0)))
    assert spacing == pytest.approx(np.full(23, math.radians(15.0)))  # tau_h / Gm (Eq 3-9)
    body = cam_body(g, 2e-5)
    r = simulate(body.vertices, body.faces, t, body.tolerance_m)
    assert r.max_gap_m <= body.tolerance_m and r.max_penetration_m <= body.tolerance_m
    assert r.contacts > 3 * r.positions


@pytest.mark.slow
def test_a_ray_grazing_an_edge_of_the_solid_is_no_surface():
    """12 stops, a roller whose outer end lies on the cam's cylinder: a ray from that end of its
    axis grazes an edge of the mesh, met as an entry and an exit at one point. Taken for the
    axis inside material, it made a penetration of a whole roller radius; it is no surface."""
    from camtool.geometry.barrel_body import cam_body
    from camtool.verify.barrel_sim import Turret
    from camtool.verify.roller_sim import simulate

    g = barrel_geometry(BarrelCam(
        kind="barrel", stops=12, threads=1, index_angle_deg=151.33797084656504, center_distance_mm=102.6892729413757,
        roller_pitch_radius_mm=119.61967859078018, roller_radius_mm=6.0889215778348955,
        roller_length_mm=12.006975280619741, motion={"law": "modified_constant_velocity"}, hand="left",
        effective_radius_mm=43.198676464172266))
    body = cam_body(g, 2e-5)
    r = simulate(body.vertices, body.faces, Turret.of(g), body.tolerance_m)
    assert r.max_penetration_m <= body.tolerance_m and r.max_gap_m <= body.tolerance_m


@pytest.mark.slow
def test_a_carrying_roller_without_a_land_beside_it_is_infeasible():
    """12 stops, Gm = 2, rollers 17 mm wide 21.4 mm apart on the pitch circle: the groove of the
    next roller takes the land, and the roller nearest the line of centres finds no flank on one
    side: infeasible, with the reason."""
    cam = dict(kind="barrel", stops=12, threads=2, index_angle_deg=110.53680601293374,
               center_distance_mm=81.1643571827052, roller_pitch_radius_mm=81.89044902965858,
               roller_radius_mm=8.48164756030644, roller_length_mm=16.428997929832573, motion={"law": "cycloid"},
               hand="left", effective_radius_mm=62.65956445855569)
    from camtool.api import profile

    r = profile({"name": "no land", "cam": cam})
    assert not r.passed
    assert any("finds no flank within reach on one side" in f for f in r.failures), r.failures


@pytest.mark.slow
def test_a_solid_with_a_roller_in_it_is_not_written(runner, cli, tmp_path):
    """The cycloid on specs/barrel-6stop.yaml's cam, beyond the pressure-angle limit (51.6 deg):
    where the third roller leaves the cam its pressing flank's envelope folds over, the envelope
    solid is not the swept groove there and the simulation finds that roller in material. The
    design is infeasible; with --allow-infeasible the drawing is written, the solid is not, and
    the command says why (a command that writes files exits 0)."""
    spec = tmp_path / "cycloid.yaml"
    spec.write_text(SPEC.read_text().replace("motion: {law: modified_sine}", "motion: {law: cycloid}"))
    stl, dxf = tmp_path / "cam.stl", tmp_path / "groove.dxf"
    r = runner.invoke(cli, ["profile", str(spec), "--stl", str(stl), "--dxf", str(dxf), "--allow-infeasible"])
    assert r.exit_code == 0 and "--stl not written: the solid is not written" in r.output and "envelope folds" in r.output
    assert not stl.exists() and dxf.exists()
    r = runner.invoke(cli, ["profile", str(spec), "--stl", str(stl), "--dxf", str(dxf), "--force"])
    assert r.exit_code == 3 and not stl.exists()


def test_a_many_stop_turret_has_more_rollers_in_the_groove():
    """Eq 3-9 numbers Gm + 2 rollers about an index; on 11.1's 18-stop turret (tau_h = 20 deg,
    c = R0 cos 10 deg) rollers further off the middle still reach into the cam, numbered on from
    Eq 3-9: the solid is cut by every one of them, and those whose flanks touch the roller on the
    cam are checked too."""
    spec = load_spec(SPECS / "book-11.1-barrel-cam.yaml")
    g = barrel_geometry(spec.cam)
    assert list(g.grooves) == [-1, 0, 1, 2, 3, 4, 5] and list(g.main_grooves) == [2]
    assert not g.meets_cam(-2) and not g.meets_cam(6)
    d = design_barrel(spec.cam)
    assert [r.Gn for r in d.grooves] == [0, 1, 2, 3, 4]
    assert all(math.isfinite(r.exact_max_rad) for r in d.grooves)
    # groove 4 (beyond Eq 3-9) is largest at its start, in the dwell: psi = -tau_0 = -30 deg
    assert math.degrees(d.grooves[-1].exact_max_rad) == pytest.approx(30.0, abs=1e-9)


@pytest.mark.slow
def test_flank_mesh_faces_out_of_the_material_onto_the_groove(runner, cli, tmp_path):
    """--flanks-stl: both flanks of every groove on the cam, within the groove's band, each facet
    facing out of the material: of the main groove's facets, a point 0.05 mm in front of each lies
    in the groove (outside the solid, an independent mesh) and one 0.05 mm behind it in the
    material. FreeCAD reads the file with its facets."""
    import manifold3d as m3
    import trimesh

    from camtool.geometry.barrel_body import cam_body, flank_mesh

    g = geometry()
    tol = 0.02e-3
    body = cam_body(g, tol)
    flanks = flank_mesh(g, tol)
    r = np.hypot(flanks.vertices[:, 1], flanks.vertices[:, 2])
    assert r.min() >= g.outer_radius_m - g.groove_depth_m - 1e-9 and r.max() <= g.outer_radius_m + 1e-9
    solid = m3.Manifold(m3.Mesh64(vert_properties=np.ascontiguousarray(body.vertices),
                                  tri_verts=np.ascontiguousarray(body.faces, dtype=np.uint32)))

    def inside(p):
        return len(solid.ray_cast(p.tolist(), [1.0, float(p[1]), float(p[2])])) % 2 == 1

    mesh = trimesh.Trimesh(flanks.vertices, flanks.faces, process=False)
    centre, normal = mesh.triangles_center, mesh.face_normals
    # the main groove's facets: those nearest the line of centres, x within the main roller's travel
    x_main = g.pitch_radius_m * np.sin(np.radians(30.0)) - g.roller_radius_m
    pick = np.flatnonzero(np.abs(centre[:, 0]) < x_main)[::40]
    assert len(pick) > 100 and mesh.is_winding_consistent
    front = np.mean([not inside(c + 5e-5 * n) for c, n in zip(centre[pick], normal[pick])])
    behind = np.mean([inside(c - 5e-5 * n) for c, n in zip(centre[pick], normal[pick])])
    assert front > 0.98 and behind > 0.98
    path = tmp_path / "flanks.stl"
    res = runner.invoke(cli, ["profile", str(SPEC), "--flanks-stl", str(path)])
    assert res.exit_code == 0, res.output
    assert freecad_reads_mesh(path)["facets"] == len(flanks.faces)


def test_the_developed_groove_is_a_sheet_like_the_plates(tmp_path):
    """The barrel cam's DXF (issue 'products'): the developed groove on a sheet with a frame, the
    turn at R_c and the lift dimensioned, a data block with the spec's name, the law, R_c and the
    pressure angle, and an A3 layout; ezdxf's audit finds nothing and LibreCAD prints it."""
    import math

    import ezdxf

    from camtool import api
    from conftest import librecad_renders

    r = api.profile(SPEC, solid=False)
    path = tmp_path / "groove.dxf"
    path.write_bytes(r.dxf)
    doc = ezdxf.readfile(path)
    assert not doc.audit().has_errors
    msp = doc.modelspace()
    assert {"FRAME", "TEXT", "DIMENSIONS", "CENTRE"} <= {e.dxf.layer for e in msp}
    assert "Developed groove" in [layout.name for layout in doc.layouts]
    text = " ".join(e.text for e in msp if e.dxftype() == "MTEXT")
    assert "barrel cam, 6 stops" in text and "Rc = 64 mm" in text and "modified_sine" in text and "49.29°" in text
    dims = [e for e in msp if e.dxftype() == "DIMENSION"]
    measured = sorted(round(e.get_measurement(), 3) for e in dims)
    turn = 2 * math.pi * 64.0
    lift = 2 * 80 * math.sin(math.pi / 6)  # h0 = 2 b2 sin(tau_h / 2) = 80 mm
    assert len(measured) == 2
    assert measured[1] == pytest.approx(turn, abs=1e-3) and measured[0] == pytest.approx(lift, rel=0.02)
    librecad_renders(path)
