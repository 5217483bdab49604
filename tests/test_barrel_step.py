"""The barrel cam as one B-rep solid (--step): the B-spline fit of the groove's faces, the solid
the CAD kernel makes of them, and FreeCAD's reading of the STEP file (book 3.3.4)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from camtool.fitting.bspline_surface import interpolate_surface
from camtool.geometry import barrel as b
from camtool.geometry.barrel_body import groove_model
from camtool.geometry.barrel_design import barrel_geometry
from camtool.spec.load import load_spec
from conftest import SPECS, freecad_reads_step

SPEC = SPECS / "barrel-6stop.yaml"
needs_kernel = pytest.mark.skipif(not __import__("camtool.drawing.step", fromlist=["available"]).available(),
                                  reason="the CAD kernel OCP (camtool[cad]) is not installed")


def test_interpolated_surface_is_fitpacks_and_converges_at_fourth_order():
    """Cubic interpolation through a torus patch (R = 60, r = 10 mm over 90 x 180 deg) passes
    through every grid point, is the interpolant FITPACK makes of the same points in the same
    spline space (scipy RectBivariateSpline, s = 0), and halving the spacing divides its error
    between the points by about 2^4; two patches on grids that share a row share that boundary
    curve exactly (the faces meet without a gap)."""
    from scipy.interpolate import RectBivariateSpline

    R, r = 0.060, 0.010

    def torus(u, v):
        u, v = np.broadcast_arrays(u, v)
        return np.stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1)

    errors = []
    for n in (13, 25):
        u, v = np.linspace(0.0, math.pi / 2, 2 * n - 1), np.linspace(0.0, math.pi, n)
        grid = torus(u[:, None], v[None, :])
        s = interpolate_surface(grid, u, v)
        assert np.max(np.abs(s(u[:, None], v[None, :]) - grid)) < 1e-15
        um, vm = (u[:-1] + u[1:]) / 2, (v[:-1] + v[1:]) / 2
        errors.append(np.max(np.linalg.norm(s(um[:, None], vm[None, :]) - torus(um[:, None], vm[None, :]), axis=-1)))
        rng = np.random.default_rng(n)
        pu, pv = rng.uniform(0.0, math.pi / 2, 500), rng.uniform(0.0, math.pi, 500)
        fitpack = np.stack([RectBivariateSpline(u, v, grid[..., c], kx=3, ky=3, s=0).ev(pu, pv) for c in range(3)], -1)
        assert np.max(np.abs(s(pu, pv) - fitpack)) < 1e-15
    assert 12.0 < errors[0] / errors[1] < 20.0
    u2 = np.linspace(math.pi / 2, math.pi, 25)
    s2 = interpolate_surface(torus(u2[:, None], v[None, :]), u2, v)
    vv = np.linspace(0.0, math.pi, 101)
    assert np.max(np.abs(s(u[-1], vv) - s2(u2[0], vv))) < 1e-15


def test_interpolation_needs_a_grid():
    with pytest.raises(ValueError, match="4 x 4"):
        interpolate_surface(np.zeros((3, 5, 3)), np.arange(3.0), np.arange(5.0))


@pytest.mark.slow
@needs_kernel
def test_step_flanks_lie_within_the_fit_tolerance_of_the_exact_flanks():
    """The flank surfaces as the kernel holds them (Geom_BSplineSurface, mm), at 2000 random
    (T, l3) on the cam of each main and secondary groove, against Eq 3-21's R8: within the
    stated tolerance (cam.mesh_tolerance_mm / FLANK_FIT_SHARE = 0.002 mm), and not trivially
    (the fit is not exact)."""
    from camtool.drawing.step import MM_PER_M, geom_surface
    from camtool.fitting.groove_surfaces import FLANK_FIT_SHARE, groove_surfaces

    g = barrel_geometry(load_spec(SPEC).cam)
    tolerance = 0.02e-3 / FLANK_FIT_SHARE
    surfaces = groove_surfaces(groove_model(g), tolerance)
    rng = np.random.default_rng(7)
    worst, checked = 0.0, 0
    for chain in surfaces.chains:
        for index in chain:
            if index.Gn not in g.grooves:
                continue  # off the cam
            tau_0 = float(g.start_angle(index.Gn))
            for face, flank, sign in ((index.faces[1], b.PRESSING, 1.0), (index.faces[3], b.RELEASING, -1.0)):
                S = geom_surface(face)
                T = rng.uniform(0.0, 1.0, 2000)
                l3 = rng.uniform(g.outer_radius_m - g.groove_depth_m, g.outer_radius_m, 2000)
                exact = b.flank_points(g, T, l3, tau_0, flank)
                on_cam = np.hypot(exact[:, 1], exact[:, 2]) <= g.outer_radius_m
                for t, l, p in zip(T[on_cam], l3[on_cam], exact[on_cam]):
                    q = S.Value(float(t), float(sign * l))
                    worst = max(worst, math.dist((q.X(), q.Y(), q.Z()), p * MM_PER_M) / MM_PER_M)
                    checked += 1
    assert checked > 4000
    assert 1e-8 < worst <= tolerance
    assert surfaces.flank_deviation_m <= tolerance


#: A double-groove cam (Gm = 2: twelve rollers, two threads of groove cut one after the other).
DOUBLE = {"threads": 2, "roller_radius_mm": 6, "effective_radius_mm": 100, "index_angle_deg": 180,
          "pressure_angle_limit_deg": 52}


#: bench/brep_survey.py 5 8's barrel design that failed: the cut returned the blank whole.
SEAM = {"stops": 12, "threads": 1, "index_angle_deg": 124.05574564895974, "center_distance_mm": 130.88822331392376,
        "roller_pitch_radius_mm": 121.96864759240917, "roller_radius_mm": 9.842827404536806,
        "roller_length_mm": 17.528552924352244, "motion": {"law": "simple_harmonic"}, "hand": "left",
        "effective_radius_mm": 56.89649824817437}


@needs_kernel
@pytest.mark.slow
@pytest.mark.parametrize("spec", ["barrel-6stop.yaml", "book-11.1-barrel-cam.yaml", "double", "seam"])
def test_step_is_one_valid_solid_in_freecad_with_the_mesh_volume(runner, cli, tmp_path, spec):
    """FreeCAD reads the STEP file as one valid solid, of the volume of the STL written beside it
    within 0.5 %, within the cam's cylinder. "seam": a 12-stop cam from bench/brep_survey.py whose
    cut the kernel made silently as the whole blank (12.7 % over the mesh's volume) while the
    blank's seam crossed the index faces (drawing.step.seam_angle)."""
    import trimesh
    import yaml

    if spec in ("double", "seam"):
        data = yaml.safe_load(SPEC.read_text())
        data["cam"].update(DOUBLE if spec == "double" else SEAM)
        path = tmp_path / f"{spec}.yaml"
        path.write_text(yaml.safe_dump(data))
    else:
        path = SPECS / spec
    step, stl = tmp_path / "cam.step", tmp_path / "cam.stl"
    r = runner.invoke(cli, ["profile", str(path), "--step", str(step), "--stl", str(stl), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)["solid"]
    assert d["step"]["valid"] and d["step"]["solids"] == 1
    assert d["step"]["flank_fit_deviation_mm"] <= d["step"]["flank_fit_tolerance_mm"]
    assert d["step"]["flank_fit_tolerance_mm"] == pytest.approx(d["mesh_tolerance_mm"] / 10, rel=1e-12)
    assert step.read_bytes().startswith(b"ISO-10303-21;")
    fc = freecad_reads_step(step)
    assert fc["solids"] == 1 and fc["valid"]
    mesh = trimesh.load(stl)
    assert fc["volume_mm3"] == pytest.approx(mesh.volume, rel=0.005)
    assert fc["volume_mm3"] == pytest.approx(d["step"]["volume_mm3"], rel=1e-6)
    vertices = np.array(fc["vertices_mm"])  # the solid's corners: on the blank's cylinder and ends, or inside
    radius = json.loads(r.stdout)["outer_radius_mm"]
    assert np.max(np.hypot(vertices[:, 1], vertices[:, 2])) == pytest.approx(radius, abs=1e-3)
    assert [vertices[:, 0].min(), vertices[:, 0].max()] == pytest.approx(d["x_range_mm"], abs=1e-3)


def test_step_is_for_barrel_cams_and_needs_the_kernel(runner, cli, tmp_path, monkeypatch):
    step = tmp_path / "cam.step"
    r = runner.invoke(cli, ["profile", str(SPECS / "parallel-4stop.yaml"), "--step", str(step)])
    assert r.exit_code == 2 and "--step: the B-rep solid is made for barrel and roller-gear cams" in r.output and not step.exists()
    import camtool.drawing.step as step_module

    monkeypatch.setattr(step_module, "available", lambda: False)
    r = runner.invoke(cli, ["profile", str(SPEC), "--step", str(step)])
    assert r.exit_code == 2 and "pip install 'camtool[cad]'" in r.output and not step.exists()
    assert len(r.output.strip().splitlines()) == 1


@needs_kernel
@pytest.mark.parametrize("made, message", [
    (dict(solids=2, valid=True, volume_scale=1.0), "is not one valid solid: the kernel finds 2 solid(s)"),
    (dict(solids=1, valid=False, volume_scale=1.0), "with faults"),
    (dict(solids=1, valid=True, volume_scale=1.01), "differs from the mesh's by 1.0"),
])
@pytest.mark.slow
def test_a_step_solid_that_fails_its_checks_is_not_written(runner, cli, tmp_path, monkeypatch, made, message):
    """The kernel's solid is held to one valid solid of the mesh's volume (within 0.5 %): a solid
    that is not (here the kernel's answer replaced) is the builder's fault, not the design's
    (issue 'products'): it exits 1 naming the design and writes no file, even with
    --allow-infeasible."""
    import dataclasses

    import camtool.drawing.step as step_module

    real = step_module.cam_step

    def kernel_says(*args, **kwargs):
        solid = real(*args, **kwargs)
        return dataclasses.replace(solid, solids=made["solids"], valid=made["valid"],
                                   volume_m3=solid.volume_m3 * made["volume_scale"])

    monkeypatch.setattr(step_module, "cam_step", kernel_says)
    step = tmp_path / "cam.step"
    r = runner.invoke(cli, ["profile", str(SPEC), "--step", str(step), "--allow-infeasible"])
    assert r.exit_code == 1 and message in r.output and "not of the design" in r.output and not step.exists(), r.output
