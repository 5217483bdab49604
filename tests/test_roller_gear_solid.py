"""The solid of a roller-gear cam (geometry.roller_gear_body) and the rollers simulated against
it (verify.roller_gear_sim): the globoidal blank less the grooves between the ribs."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from scipy.integrate import quad

from conftest import SPECS, freecad_reads_mesh, freecad_reads_step, needs_matplotlib
from camtool.geometry import roller_gear as rg
from camtool.geometry import roller_gear_body as rb
from camtool.geometry.roller_gear_design import ribs, roller_gear_geometry
from camtool.spec.load import load_spec
from camtool.verify.roller_gear_sim import GloboidTurret
from camtool.verify.roller_sim import simulate

SPEC = SPECS / "roller-gear-8stop.yaml"
TOL = 2e-5


def geometry(**changes) -> rg.RollerGearGeometry:
    cam = load_spec(SPEC).cam.model_copy(update=changes)
    return roller_gear_geometry(type(cam).model_validate(cam.model_dump()))


@pytest.fixture(scope="module")
def body():
    return rb.cam_body(geometry(), TOL)


def _inside(solid, p) -> bool:
    """A point in the mesh's material: an odd number of crossings along +x out of the cam."""
    return len(solid.ray_cast(p.tolist(), [1.0, float(p[1]), float(p[2])])) % 2 == 1


def _manifold(body):
    import manifold3d as m3

    return m3.Manifold(m3.Mesh64(vert_properties=np.ascontiguousarray(body.vertices),
                                 tri_verts=np.ascontiguousarray(body.faces, dtype=np.uint32)))


def test_the_blank_is_the_globoid():
    """The blank's mesh against Pappus's volume of the globoid, pi int R(x)^2 dx with
    R = c1 - sqrt(r2c^2 - x^2) over the cam's length, within the chord's share."""
    g = geometry()
    blank = rb.blank_solid(g, TOL / 2)
    h, c1, r2c = g.length_m / 2, g.center_distance_m, g.center_distance_m - g.outer_radius_m
    exact = quad(lambda x: math.pi * (c1 - math.sqrt(r2c**2 - x**2)) ** 2, -h, h)[0]
    area = 2 * math.pi * 0.09 * g.length_m  # at most: the end radius times the length, and the ends
    assert blank.volume() == pytest.approx(exact, abs=area * TOL / 2)


@pytest.mark.slow
def test_solid_is_closed_and_holds_the_ribs(body):
    """One closed, consistently wound solid, smaller than the blank by the grooves; at theta = 0
    the rollers' axes lie in the grooves and the dwell rib between the two rollers that straddle
    the line of centres is material."""
    import trimesh

    g = geometry()
    mesh = trimesh.Trimesh(body.vertices, body.faces, process=False)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.body_count == 1
    assert mesh.volume == pytest.approx(body.volume_m3, rel=1e-9)
    blank = rb.blank_solid(g, TOL / 2).volume()
    assert 0.7 * blank < body.volume_m3 < 0.98 * blank
    solid = _manifold(body)
    for Gn in ribs(g):  # the rollers at T = 0, the start of the index: axis points in their grooves
        for r2 in np.linspace(g.roller_span_m[0], g.roller_span_m[1] - 1e-3, 5):
            p = rg.roller_point(g, 0.0, r2, float(g.start_angle(Gn)))
            if g.inside_blank(p):
                assert not _inside(solid, p)
    assert _inside(solid, np.array([0.0, -(g.center_distance_m - g.pitch_radius_m), 0.0]))  # the dwell rib


def test_the_flanks_are_on_the_solid(body):
    """Points of the exact flanks (Eq 3-33) on the cam, a millimetre clear of its edges, lie on the
    solid's surface within the mesh tolerance: along the contact normal B6 (which is the flank's
    normal) the mesh is met within it."""
    from camtool.geometry.indexing import to_cam_frame

    g = geometry()
    solid = _manifold(body)
    rng = np.random.default_rng(7)
    T = rng.uniform(0.0, g.turn_T, 300)
    r2 = rng.uniform(*g.roller_span_m, 300)
    worst, n = 0.0, 0
    for Gn in ribs(g):
        tau_0 = float(g.start_angle(Gn))
        for f in (rg.PRESSING, rg.RELEASING):
            P = rg.flank_points(g, T, r2, tau_0, f)
            N = to_cam_frame(g.index_angle_rad * T, rg.contact_offset(g, T, r2, tau_0, rg.PRESSING)) / g.roller_radius_m
            R = np.hypot(P[:, 1], P[:, 2])
            clear = (np.abs(P[:, 0]) < g.length_m / 2 - 1e-3) & (r2 < g.roller_span_m[1] - 1e-3)
            clear &= np.hypot(P[:, 0], g.center_distance_m - R) > g.waist_radius_m + 1e-3
            for p, e in zip(P[clear], N[clear]):
                hits = solid.ray_cast((p - 1e-4 * e).tolist(), (p + 1e-4 * e).tolist())
                worst = max(worst, min((np.linalg.norm(np.asarray(h.position) - p) for h in hits), default=1.0))
                n += 1
    assert n > 300 and worst <= body.tolerance_m


@pytest.mark.slow
def test_the_rollers_fit_the_solid(body):
    """Carried through a turn, the rollers touch a flank on each side and enter none, within the
    mesh tolerance; two rollers are in the grooves at most cam angles."""
    g = geometry()
    r = simulate(body.vertices, body.faces, GloboidTurret.of(g), body.tolerance_m)
    assert r.max_gap_m <= body.tolerance_m and r.max_penetration_m <= body.tolerance_m
    assert r.contacts > 1.5 * r.positions


@pytest.mark.slow
@pytest.mark.parametrize("error_mm", [-0.1, 0.1])
def test_simulation_finds_a_groove_too_narrow_or_too_wide(error_mm):
    """A solid made for rollers 0.1 mm smaller (or larger) in radius than the turret's: the
    simulation, which knows only the turret, finds the penetration (or the gap)."""
    g = geometry()
    wrong = rb.cam_body(dataclasses.replace(g, roller_radius_m=g.roller_radius_m + error_mm / 1000.0), TOL)
    r = simulate(wrong.vertices, wrong.faces, GloboidTurret.of(g), TOL, positions=120)
    found = r.max_penetration_m if error_mm < 0 else r.max_gap_m
    assert found == pytest.approx(abs(error_mm) / 1000.0, abs=TOL)


@pytest.mark.slow
@pytest.mark.parametrize("changes", [dict(hand="left"), dict(threads=2, roller_radius_mm=7, stops=6,
                                                                    index_angle_deg=150)])
def test_left_hand_and_double_rib_cams_make_solids_the_rollers_fit(changes):
    """A left-hand cam (the mirror) and a double-thread one (two tubes, Gm = 2: 12 rollers)."""
    import trimesh

    g = geometry(**changes)
    body = rb.cam_body(g, TOL)
    mesh = trimesh.Trimesh(body.vertices, body.faces, process=False)
    assert mesh.is_watertight and mesh.body_count == 1
    r = simulate(body.vertices, body.faces, GloboidTurret.of(g), TOL, positions=180)
    assert r.max_gap_m <= TOL and r.max_penetration_m <= TOL and r.contacts > 180
    if changes.get("hand") == "left":  # the mirror in the turret's plane x -> -x of the right-hand cam
        right = rb.cam_body(geometry(), TOL)
        assert body.volume_m3 == pytest.approx(right.volume_m3, rel=1e-4)


@pytest.mark.slow
def test_profile_writes_the_solid_and_the_flanks(runner, cli, tmp_path):
    """--stl: the solid in mm, read by FreeCAD as one closed solid crossing nothing; --flanks-stl:
    the flanks, each facet facing out of the material (a point 0.05 mm in front of it lies in a
    groove, one behind it in the material)."""
    import trimesh

    stl, flanks = tmp_path / "cam.stl", tmp_path / "flanks.stl"
    r = runner.invoke(cli, ["profile", str(SPEC), "--stl", str(stl), "--flanks-stl", str(flanks), "--json"])
    assert r.exit_code == 0, r.output
    solid = json.loads(r.stdout)["solid"]
    assert solid["simulation"]["max_gap_mm"] <= 0.02 and solid["simulation"]["max_penetration_mm"] <= 0.02
    mesh = trimesh.load(stl)
    assert mesh.is_watertight and mesh.volume == pytest.approx(solid["volume_mm3"], rel=1e-5)
    g = geometry()
    assert mesh.bounds[1][0] == pytest.approx(g.length_m / 2 * 1000, abs=0.02)  # the end face, within the tolerance
    fc = freecad_reads_mesh(stl)
    assert fc["solid"] and not fc["non_manifold"] and fc["self_intersections"] == 0
    assert fc["facets"] == solid["triangles"]
    cam = _manifold(rb.cam_body(g, TOL))
    fm = trimesh.load(flanks)
    assert fm.is_winding_consistent
    assert np.abs(fm.vertices[:, 0]).max() == pytest.approx(g.length_m / 2 * 1000, abs=1e-3)  # to the end faces
    pick = np.arange(0, len(fm.faces), 25)
    centre, normal = fm.triangles_center[pick] / 1000, fm.face_normals[pick]
    front = np.mean([not _inside(cam, c + 5e-5 * n) for c, n in zip(centre, normal)])
    behind = np.mean([_inside(cam, c - 5e-5 * n) for c, n in zip(centre, normal)])
    assert len(pick) > 200 and front > 0.97 and behind > 0.97
    assert freecad_reads_mesh(flanks)["facets"] == len(fm.faces)


needs_kernel = pytest.mark.skipif(not __import__("camtool.drawing.step", fromlist=["available"]).available(),
                                  reason="the CAD kernel OCP (camtool[cad]) is not installed")


@needs_kernel
def test_step_flanks_lie_within_the_fit_tolerance_of_the_exact_flanks():
    """The flank surfaces as the kernel holds them (mm), at random (T, r2) on the cam of every rib,
    against Eq 3-33's R8: within cam.mesh_tolerance_mm / FLANK_FIT_SHARE, and not trivially."""
    from camtool.drawing.step import MM_PER_M, geom_surface
    from camtool.fitting.groove_surfaces import FLANK_FIT_SHARE, groove_surfaces

    g = geometry()
    tolerance = 0.02e-3 / FLANK_FIT_SHARE
    surfaces = groove_surfaces(rb.groove_model(g), tolerance)
    rng = np.random.default_rng(3)
    worst, checked = 0.0, 0
    for chain in surfaces.chains:
        for index in chain:
            tau_0 = float(g.start_angle(index.Gn))
            for face, flank, sign in ((index.faces[1], rg.PRESSING, 1.0), (index.faces[3], rg.RELEASING, -1.0)):
                S = geom_surface(face)
                T, r2 = rng.uniform(0.0, 1.0, 1000), rng.uniform(*g.roller_span_m, 1000)
                exact = rg.flank_points(g, T, r2, tau_0, flank)
                on = g.inside_blank(exact)
                for t, r, p in zip(T[on], r2[on], exact[on]):
                    q = S.Value(float(t), float(-sign * r))  # along = -r2 on the pressing flank
                    worst = max(worst, math.dist((q.X(), q.Y(), q.Z()), p * MM_PER_M) / MM_PER_M)
                    checked += 1
    assert checked > 2000
    assert 1e-9 < worst <= tolerance


@needs_kernel
@pytest.mark.slow
@pytest.mark.parametrize("changes", [{}, {"threads": 2, "roller_radius_mm": 7, "stops": 6, "index_angle_deg": 150},
                                     {"stops": 4, "index_angle_deg": 180, "roller_pitch_radius_mm": 50}])
def test_step_is_one_valid_solid_in_freecad_with_the_mesh_volume(runner, cli, tmp_path, changes):
    """FreeCAD reads the STEP file as one valid solid, of the volume of the STL written beside it
    within 0.5 %, within the globoidal blank: its corners on or inside the end faces, and its
    tight bounds those of the blank. On 4 stops the waist circle is short against the cam's
    length (the ends stand 75 deg round it), and the blank grown to trim the grooves stops its
    arc short of the grown ends."""
    import trimesh
    import yaml

    data = yaml.safe_load(SPEC.read_text())
    data["cam"].update(changes)
    data.pop("machining")  # its cutter is the bundled rollers'
    path = tmp_path / "cam.yaml"
    path.write_text(yaml.safe_dump(data))
    step, stl = tmp_path / "cam.step", tmp_path / "cam.stl"
    r = runner.invoke(cli, ["profile", str(path), "--step", str(step), "--stl", str(stl), "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    d = doc["solid"]
    assert d["step"]["valid"] and d["step"]["solids"] == 1
    assert d["step"]["flank_fit_deviation_mm"] <= d["step"]["flank_fit_tolerance_mm"]
    fc = freecad_reads_step(step)
    assert fc["solids"] == 1 and fc["valid"]
    assert fc["volume_mm3"] == pytest.approx(trimesh.load(stl).volume, rel=0.005)
    vertices = np.array(fc["vertices_mm"])
    assert np.max(np.abs(vertices[:, 0])) == pytest.approx(doc["length_mm"] / 2, abs=1e-3)
    assert np.max(np.hypot(vertices[:, 1], vertices[:, 2])) <= doc["end_radius_mm"] + 1e-3


@pytest.mark.slow
def test_a_solid_with_a_roller_in_it_is_not_written(runner, cli, tmp_path):
    """A cycloid over 100 deg: near the line of centres the end discs of the cutter sweep deeper
    than the envelope of their own diameter (the bottom's envelope folds over), so the rollers
    carried through the turn find material at their outer end: exit 3, the reason given, and with
    --allow-infeasible no solid, saying why (docs/roller-gear.md)."""
    import yaml

    data = yaml.safe_load(SPEC.read_text())
    data["cam"].update({"motion": {"law": "cycloid"}, "index_angle_deg": 100})
    path = tmp_path / "fast.yaml"
    path.write_text(yaml.safe_dump(data))
    stl = tmp_path / "cam.stl"
    r = runner.invoke(cli, ["profile", str(path), "--stl", str(stl), "--allow-infeasible"])
    assert r.exit_code == 0 and "--stl not written: the solid is not written" in r.output
    assert "docs/roller-gear.md" in r.output and not stl.exists()
    r = runner.invoke(cli, ["profile", str(path)])  # the table for people says why, too
    assert r.exit_code == 3 and "infeasible: the simulated rollers against the solid" in r.output, r.output


#: A 6-stop roller-gear cam whose B-rep the kernel does not make valid: a sound design, its mesh
#: solid verified, only its B-rep fails (docs/roller-gear.md, "The B-rep").
SIX_STOPS = {"name": "roller-gear 6 stops", "cam": {
    "kind": "roller_gear", "stops": 6, "threads": 1, "index_angle_deg": 120, "center_distance_mm": 130,
    "roller_pitch_radius_mm": 65, "roller_radius_mm": 12, "roller_length_mm": 14, "motion": {"law": "modified_sine"}}}


@pytest.mark.slow
@needs_kernel
def test_a_b_rep_the_builder_cannot_close_is_its_fault_not_the_designs(tmp_path):
    """The design passes (its verdict does not take in the B-rep); --step then fails with exit 1,
    saying it is the builder's limit and naming the design, and writes no file; without --step
    the STL is written."""
    import yaml
    from click.testing import CliRunner

    from camtool import api
    from camtool.cli.main import cli

    r = api.profile(SIX_STOPS, step=True)
    assert r.passed, r.failures
    assert r.brep is None and r.step_problem and "(--step)" in r.step_problem
    assert r.fault("step") and "not of the design" in r.fault("step") and r.problem("stl") is None
    spec = tmp_path / "rg6.yaml"
    spec.write_text(yaml.safe_dump(SIX_STOPS))
    out = CliRunner().invoke(cli, ["profile", str(spec), "--step", str(tmp_path / "c.step"), "--stl", str(tmp_path / "c.stl")])
    assert out.exit_code == 1 and "--step:" in out.output and "stops 6" in out.output and "index_angle_deg 120" in out.output
    assert not (tmp_path / "c.step").exists() and not (tmp_path / "c.stl").exists()
    ok = CliRunner().invoke(cli, ["profile", str(spec), "--stl", str(tmp_path / "c.stl")])
    assert ok.exit_code == 0 and (tmp_path / "c.stl").stat().st_size > 0


@pytest.mark.slow
@needs_matplotlib
def test_allow_infeasible_writes_every_output_that_can_be_made(tmp_path):
    """A 4-stop design over its pressure-angle limit whose flanks' envelope folds (a roller in
    the solid): with --allow-infeasible the JSON and the figure are written and the solid is not,
    saying why; without it, exit 3 and nothing."""
    import json

    import yaml
    from click.testing import CliRunner

    from camtool.cli.main import cli

    spec = json.loads(json.dumps(SIX_STOPS))
    spec["cam"]["stops"] = 4
    path = tmp_path / "rg4.yaml"
    path.write_text(yaml.safe_dump(spec))
    args = ["profile", str(path), "--stl", str(tmp_path / "c.stl"), "--plot", str(tmp_path / "c.png")]
    r = CliRunner().invoke(cli, args)
    assert r.exit_code == 3 and not (tmp_path / "c.png").exists()
    r = CliRunner().invoke(cli, args + ["--allow-infeasible"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "c.png").exists() and not (tmp_path / "c.stl").exists()
    assert "--stl not written: the solid is not written" in r.output


def test_a_station_square_to_the_cam_axis_gives_one_section_from_either_index():
    """At tau_p = +-90 deg at rest the end disc slides in its own plane and every chord of it is
    on the envelope: the section takes the index's limit, so the index that ends at the station
    and the one that starts there (the station reached by two sums of angles, 1e-16 rad apart)
    give the same bottom, turned through the dwell; before, the quotient of two roundings chose
    the chord, and the B-rep's faces left 4 free edges there."""
    g = geometry(stops=6)
    chain = rb.threads(g)[0]
    dwell = 2.0 * math.pi - g.index_angle_rad
    turn = np.array([[1.0, 0.0, 0.0], [0.0, math.cos(dwell), math.sin(dwell)], [0.0, -math.sin(dwell), math.cos(dwell)]])
    square = 0
    for a, b in zip(chain, chain[1:]):
        end = rb.section(g, np.array([1.0]), float(g.start_angle(a)), 24).bottom[0]
        start = rb.section(g, np.array([0.0]), float(g.start_angle(b)), 24).bottom[0]
        square += abs(math.cos(float(g.start_angle(b)))) < 1e-9
        turned = min((end @ M.T for M in (turn, turn.T)), key=lambda p: float(np.max(np.abs(p - start))))
        assert np.max(np.linalg.norm(turned - start, axis=-1)) < 1e-12
    assert square == 2  # the stations at -90 and +90 deg are in the chain


@pytest.mark.slow
@pytest.mark.parametrize("stops", [8, 6])
def test_no_point_of_the_cutters_end_disc_is_left_in_material(stops):
    """The groove's bottom, against the swept volume itself rather than the envelope it is built
    from: points of the cutter's end disc (r2 = r2u, 0.03 mm inside the cutter), at random over
    its face at 121 instants of every index of every rib, carried into the cam frame: none that
    lies in the blank lies in the solid's material (ray parity). A bottom built from the flat
    chord along B6 instead (checked here to be caught) leaves a quarter of them in material."""
    import dataclasses

    from camtool.geometry.indexing import to_cam_frame, vec

    g = geometry(stops=stops)

    def disc_points_in_material(section) -> tuple[int, int]:
        original = rb.section
        rb.section = section
        try:
            body = rb.cam_body(g, TOL)
        finally:
            rb.section = original
        solid = _manifold(body)
        rng = np.random.default_rng(0)
        T = np.linspace(0.0, 1.0, 121)
        k = np.array([0.0, 0.0, 1.0])
        found = total = 0
        for Gn in ribs(g):
            tau_0 = float(g.start_angle(Gn))
            f = rg.follower(g, T, tau_0)
            w = np.cross(k, vec(-np.sin(f.tau_p), np.cos(f.tau_p), 0.0))
            angle = rng.uniform(0.0, 2.0 * math.pi, (len(T), 12))
            radius = 0.999 * g.roller_radius_m * np.sqrt(rng.uniform(0.0, 1.0, (len(T), 12)))
            centre = rg.roller_point(g, T, g.roller_span_m[1] - 3e-5, tau_0)[:, None, :]
            P = centre + radius[..., None] * (np.cos(angle)[..., None] * k + np.sin(angle)[..., None] * w[:, None, :])
            P = to_cam_frame(g.index_angle_rad * T[:, None], P)
            for p in P[g.inside_blank(P * [1.0 - 1e-4, 1.0, 1.0])]:
                total += 1
                found += _inside(solid, p)
        return found, total

    found, total = disc_points_in_material(rb.section)
    assert total > 1000 and found == 0

    def flat(g, T, tau_0, rim_steps, flank_samples=rb.FLANK_SAMPLES):
        sec = original_section(g, T, tau_0, rim_steps, flank_samples)
        Q, P = sec.bottom[:, :1], sec.bottom[:, -1:]
        share = (1.0 - np.cos(sec.rim))[None, :, None] / 2.0
        return dataclasses.replace(sec, bottom=Q + share * (P - Q))

    original_section = rb.section
    found, total = disc_points_in_material(flat)
    assert found > 0.1 * total
