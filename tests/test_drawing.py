"""The plates' drawing (issue 19): fitted arcs within the tolerance both ways, one sheet per plate
that overlaps nothing, hub, phase mark, dimensions and data block, audit, LibreCAD and the PDF,
and the conjugacy simulation on the fitted contours."""

import io
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner
from conftest import librecad_renders, needs_matplotlib

from camtool import api
from camtool.cli.main import cli

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "parallel-4stop.yaml"
HUB = {"bore_diameter_mm": 30, "keyway_width_mm": 8, "keyway_depth_mm": 3.3, "keyway_angle_deg": 90}


def spec_with(**cam):
    data = yaml.safe_load(SPEC.read_text())
    data["cam"].update(cam)
    return data


@pytest.fixture(scope="module")
def result():
    return api.profile(spec_with(hub=HUB), base_dir=ROOT / "specs")


@pytest.fixture(scope="module")
def doc(result):
    import ezdxf

    return ezdxf.read(io.StringIO(result.dxf.decode("utf-8")))


def flattened(entity, step=0.01):
    """Points along a closed LWPOLYLINE at most `step` [mm] apart, each bulge taken as the exact
    arc DXF defines (ezdxf.math.bulge_to_arc: its centre, angles and radius), not a Bezier."""
    from ezdxf.math import bulge_to_arc

    v = list(entity.get_points("xyb"))
    out = []
    for (x0, y0, b), (x1, y1, _) in zip(v, v[1:] + v[:1]):
        if b == 0.0:
            n = max(2, int(math.hypot(x1 - x0, y1 - y0) / step) + 1)
            t = np.linspace(0.0, 1.0, n)[:-1]
            out.append(np.stack([x0 + t * (x1 - x0), y0 + t * (y1 - y0)], -1))
            continue
        c, a0, a1, r = bulge_to_arc((x0, y0), (x1, y1), b)
        a1 = a1 if a1 > a0 else a1 + 2 * math.pi
        n = max(2, int(r * (a1 - a0) / step) + 1)
        a = np.linspace(a0, a1, n)
        arc = np.stack([c[0] + r * np.cos(a), c[1] + r * np.sin(a)], -1)
        out.append(arc[:-1] if b > 0 else arc[::-1][:-1])  # a negative bulge runs clockwise
    return np.concatenate(out)


def true_profile(result, plate):
    """The true profile of a plate as drawn [mm], sampled at 1e-5 mm chords, independently of
    the fit (geometry.parallel.contour_points)."""
    from camtool.geometry.parallel import contour_points

    pts, _ = contour_points(result.design.geometry, result.design.plates[plate - 1], 1e-8)
    return result.design.drawn(pts)


def polyline_distance(q, P):
    """Distance from points q to the closed polyline P, exact (shapely)."""
    import shapely

    ring = shapely.LinearRing(P)
    return shapely.distance(shapely.points(q), ring)


@pytest.mark.slow
def test_contours_are_arcs_within_the_tolerance_both_ways(result, doc):
    """Each CAM layer holds one closed LWPOLYLINE of arcs (bulges), within cam.chord_tolerance_mm
    (0.001 mm) of the true profile: the arcs sampled against the true polyline, and the true
    points against the arcs."""
    msp = doc.modelspace()
    tol = 0.001
    for plate in (1, 2):
        (poly,) = msp.query(f"LWPOLYLINE[layer=='CAM{plate}']")
        assert poly.closed and len(poly) < 100
        assert sum(1 for *_, b in poly.get_points("xyb") if b != 0.0) >= len(poly) - 2
        drawn = flattened(poly)
        truth = true_profile(result, plate)
        assert polyline_distance(drawn, truth).max() <= tol + 1e-5
        assert polyline_distance(truth, drawn).max() <= tol + 1e-5


def test_the_simulation_accepts_the_fitted_contours(result, doc):
    """verify.conjugacy carries the turret round the contours read back from the drawing: the
    output is held from both sides at every cam angle (the check the dense contours pass), and
    the follower strays from the law no more than it does on the true contours grown by the
    tolerance (0.001 mm of extra material everywhere; on a steep flank that is some 0.03 deg)."""
    import shapely

    from camtool.verify.conjugacy import simulate

    g = result.design.geometry
    msp = doc.modelspace()

    def run(plates):
        return simulate(plates[0], plates[1], g.stops, g.rollers_per_index, g.center_distance_m * 1000,
                        g.pitch_radius_m * 1000, g.roller_radius_m * 1000, g.law, g.index_angle_rad)

    def cam_frame(pts):
        # the drawing of a counter-clockwise cam is its mirror image: mirrored back, and
        # counter-clockwise again, as the simulation takes a contour
        return (pts * np.array([1.0, -1.0]))[::-1] if result.design.mirror else pts

    fitted = run([cam_frame(flattened(msp.query(f"LWPOLYLINE[layer=='CAM{n}']")[0], 0.02)) for n in (1, 2)])
    grown = []
    for n in (1, 2):
        ring = shapely.Polygon(true_profile(result, n)).buffer(0.001, quad_segs=64, join_style="mitre")
        P = np.asarray(ring.exterior.coords)[:-1]
        grown.append(cam_frame(P if shapely.LinearRing(P).is_ccw else P[::-1]))
    bound = run(grown)
    assert fitted.locked and bound.locked
    assert fitted.conjugacy_error_deg <= bound.conjugacy_error_deg


def test_one_plate_per_sheet_and_nothing_overlaps(doc):
    """The sheets are blocks inserted to the right of the assembly; each holds one plate's
    contour; no two sheets, nor a sheet and the assembly, overlap; each layout's viewport shows
    its own sheet and no other."""
    from ezdxf import bbox

    msp = doc.modelspace()
    inserts = {e.dxf.name: e for e in msp.query("INSERT")}
    assert set(inserts) == {"PLATE_1", "PLATE_2"}
    assembly = bbox.extents(e for e in msp if e.dxftype() != "INSERT")
    boxes = {name: bbox.extents([e]) for name, e in inserts.items()}

    def apart(a, b):
        return a.extmax.x < b.extmin.x or b.extmax.x < a.extmin.x or a.extmax.y < b.extmin.y or b.extmax.y < a.extmin.y

    assert apart(boxes["PLATE_1"], boxes["PLATE_2"])
    assert all(apart(box, assembly) for box in boxes.values())
    for n in (1, 2):
        layers = {e.dxf.layer for e in doc.blocks.get(f"PLATE_{n}") if e.dxf.layer.startswith("CAM")}
        assert layers == {f"CAM{n}"}
        views = [v for v in doc.layouts.get(f"Plate {n}").query("VIEWPORT") if v.dxf.status >= 2]
        assert len(views) == 1
        v = views[0]
        half_h = v.dxf.view_height / 2
        half_w = half_h * v.dxf.width / v.dxf.height
        cx, cy = v.dxf.view_center_point.x, v.dxf.view_center_point.y
        own, other = boxes[f"PLATE_{n}"], boxes[f"PLATE_{3 - n}"]
        assert cx - half_w <= own.extmin.x + 1e-6 and own.extmax.x <= cx + half_w + 1e-6
        assert cy - half_h <= own.extmin.y + 1e-6 and own.extmax.y <= cy + half_h + 1e-6
        assert other.extmax.x < cx - half_w or other.extmin.x > cx + half_w


def test_dimensions_hub_phase_and_data_block(result, doc):
    d = result.to_dict()
    g = result.design.geometry
    block = doc.blocks.get("PLATE_1")
    dims = [e for e in block if e.dxftype() == "DIMENSION"]
    measured = sorted(round(e.get_measurement(), 4) for e in dims)
    from camtool.drawing.plates import dwell_radius

    expected = sorted(round(v, 4) for v in (g.center_distance_m * 1000, dwell_radius(result.design, 1) * 1000,
                                            HUB["bore_diameter_mm"], max(np.hypot(*true_profile(result, 1).T))))
    assert measured == pytest.approx(expected, abs=2e-3)
    # the bore broken by the keyway, at 90 deg from the phase mark (the +x line of centres)
    (hub,) = [e for e in block if e.dxf.layer == "HUB"]
    pts = np.array([(x, y) for x, y, *_ in hub.get_points("xyb")])
    r = np.hypot(pts[:, 0], pts[:, 1])
    assert r.max() == pytest.approx(math.hypot(15 + 3.3, 4), rel=1e-9)
    far = pts[r > 15 + 1e-6]
    assert np.allclose(far[:, 1], 15 + 3.3) and sorted(far[:, 0]) == pytest.approx([-4, 4])
    (phase,) = [e for e in block if e.dxftype() == "LINE" and e.dxf.layer == "PHASE"]
    assert phase.dxf.start == (0, 0, 0) and phase.dxf.end.y == pytest.approx(0) and phase.dxf.end.x > 0
    # centre marks as crossed lines, dash-dot; contours continuous; units mm
    assert doc.layers.get("CENTRES").dxf.linetype == "CENTER" and doc.layers.get("CAM1").dxf.linetype == "CONTINUOUS"
    assert doc.header["$INSUNITS"] == 4
    assert len([e for e in block if e.dxftype() == "LINE" and e.dxf.layer == "CENTRES"]) == 4
    (mtext,) = [e for e in block if e.dxftype() == "MTEXT"]
    text = mtext.plain_text()
    for piece in ("modified_sine", "stops n = 4", "Gm = 2", "theta_h = 180", "c = 100 mm", "l = 45 mm", "r = 8 mm",
                  f"{d['max_pressure_angle_deg']:.2f} deg", f"{d['min_curvature_radius_mm']:.3f} mm",
                  "within 0.001 mm", "camtool 0.1.0", "parallel indexer, 4 stops"):
        assert piece in text, piece


@pytest.mark.slow
@needs_matplotlib
def test_audit_librecad_and_the_pdf(result, tmp_path):
    """ezdxf's audit finds nothing; LibreCAD prints the drawing headless and its page is not blank
    (pdftoppm, where installed); --pdf has one page per plate, not blank."""
    from camtool.drawing.dxf import audit

    dxf = tmp_path / "plates.dxf"
    dxf.write_bytes(result.dxf)
    assert audit(dxf) == (0, 0)
    librecad_renders(dxf)
    pdf = tmp_path / "sheets.pdf"
    pdf.write_bytes(result.pdf())
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.read_bytes().count(b"/Type /Page\n") + pdf.read_bytes().count(
        b"/Type /Page ") >= 2
    if shutil.which("pdftoppm") is None:
        pytest.skip("pdftoppm (poppler-utils) not installed")
    from PIL import Image

    for name in ("plates.pdf", "sheets.pdf"):
        subprocess.run(["pdftoppm", "-png", "-scale-to", "800", name, name[:-4]], cwd=tmp_path, check=True)
        pages = sorted(tmp_path.glob(f"{name[:-4]}*.png"))
        assert pages and len(pages) == (1 if name == "plates.pdf" else 2)
        for page in pages:
            dark = np.asarray(Image.open(page).convert("L")) < 128
            assert dark.mean() > 0.002, page  # lines on the page, not a blank one


@pytest.mark.slow
@needs_matplotlib
def test_the_command_writes_the_drawing_and_the_pdf(tmp_path):
    dxf, pdf = tmp_path / "c.dxf", tmp_path / "c.pdf"
    r = CliRunner().invoke(cli, ["profile", str(SPEC), "--dxf", str(dxf), "--pdf", str(pdf)])
    assert r.exit_code == 0, r.output
    assert dxf.read_bytes().startswith(b"  0\nSECTION") and pdf.read_bytes()[:5] == b"%PDF-"
    r = CliRunner().invoke(cli, ["profile", str(SPEC), "--dxf-points"])
    assert r.exit_code == 2 and "--dxf" in r.output
    r = CliRunner().invoke(cli, ["profile", str(ROOT / "specs" / "barrel-6stop.yaml"), "--pdf", str(tmp_path / "b.pdf")])
    assert r.exit_code == 2 and "parallel" in r.output and not (tmp_path / "b.pdf").exists()


@pytest.mark.parametrize("hub, field", [
    ({"bore_diameter_mm": 200}, "cam.hub"),
    ({"bore_diameter_mm": 60, "keyway_width_mm": 10, "keyway_depth_mm": 30}, "cam.hub"),
    ({"bore_diameter_mm": 30, "keyway_width_mm": 8}, "keyway_depth_mm"),
    ({"bore_diameter_mm": 30, "keyway_width_mm": 40, "keyway_depth_mm": 3}, "keyway_width_mm"),
])
def test_a_hub_that_does_not_fit_is_bad_input(tmp_path, hub, field):
    spec = tmp_path / "s.yaml"
    spec.write_text(yaml.safe_dump(spec_with(hub=hub)))
    dxf = tmp_path / "c.dxf"
    for args in (["profile", str(spec), "--dxf", str(dxf)], ["check", str(spec)]):
        r = CliRunner().invoke(cli, args)
        assert r.exit_code == 2 and field in r.output and "Traceback" not in r.output, r.output
    assert not dxf.exists()
