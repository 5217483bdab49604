"""Sizing mechanics: timing, coefficients, catalogue, selection, and bad input."""

import json
import math
import re

import pytest

from camtool.errors import BadInput
from camtool.sizing.catalogue import load_catalogue
from camtool.sizing.selection import size_indexer
from camtool.sizing.timing import indexer_cycle, oscillator_cycle
from camtool.spec import load_spec
from camtool.spec.model import Timing
from conftest import SPECS

EX1 = SPECS / "book-5.12-ex1.yaml"


def edited(tmp_path, old, new, src=EX1, count=1):
    text = src.read_text()
    assert old in text, old
    p = tmp_path / "spec.yaml"
    p.write_text(text.replace(old, new, count))
    return p


# timing (Eq 5-1..5-5) -------------------------------------------------------------------------


def test_eq_5_3_to_5_5():
    c = indexer_cycle(6, 150, Timing(index_time_s=0.21))
    assert c.index_rate_per_min == pytest.approx(150 / (6 * 0.21))
    assert c.input_speed_rpm == pytest.approx(c.index_rate_per_min / 2)  # 6 stops: n_e = n_u/2
    assert c.cam_angle_rad == pytest.approx(math.radians(75))
    c3 = indexer_cycle(3, 120, Timing(index_time_s=0.28))
    assert c3.input_speed_rpm == pytest.approx(c3.index_rate_per_min)  # 1-4 stops: n_e = n_u


def test_timing_from_speed_or_rate():
    a = indexer_cycle(4, 180, Timing(input_speed_rpm=60))
    assert a.index_time_s == pytest.approx(0.5)
    b = indexer_cycle(8, 180, Timing(index_rate_per_min=120))
    assert b.input_speed_rpm == pytest.approx(60) and b.index_time_s == pytest.approx(0.25)


def test_timing_contradiction():
    with pytest.raises(BadInput, match=r"timing.dwell_time_s: 0.35 contradicts"):
        indexer_cycle(6, 150, Timing(index_time_s=0.21, dwell_time_s=0.35))
    with pytest.raises(BadInput, match=r"timing.input_speed_rpm"):
        indexer_cycle(3, 120, Timing(index_time_s=0.28, input_speed_rpm=80))
    c = indexer_cycle(6, 150, Timing(index_time_s=0.21, dwell_time_s=0.29))
    assert len(c.warnings) == 1 and "0.294" in c.warnings[0]


def test_start_stop():
    c = indexer_cycle(1, 300, Timing(input="start_stop", index_time_s=1, dwell_time_s=5))
    assert c.index_rate_per_min == pytest.approx(50) and not c.warnings
    with pytest.raises(BadInput, match="shorter than"):
        indexer_cycle(1, 300, Timing(input="start_stop", index_time_s=1, dwell_time_s=0.1))


def test_oscillator_cycle():
    c = oscillator_cycle(45, 60, Timing(index_time_s=0.4, input_speed_rpm=25))
    assert c.output_angle_rad == pytest.approx(math.radians(45))
    assert c.input_speed_rpm == pytest.approx(25)
    with pytest.raises(BadInput, match="timing.input_speed_rpm"):
        oscillator_cycle(45, 60, Timing(index_time_s=0.4, input_speed_rpm=30))


# catalogue --------------------------------------------------------------------------------------


def test_cf3_follows_its_documented_model():
    """camtool/data/cf3.yaml: M_u(50) = K (c/100 mm)^3, K = 300 N*m, to 3 digits; M_s = 2 M_u(50)."""
    cat = load_catalogue("cf3")
    for s in cat.sizes:
        model = 300.0 * (s.center_distance_mm / 100.0) ** 3
        assert s.rated_torque_Nm == pytest.approx(float(f"{model:.3g}"), rel=1e-9), s.size
        assert s.static_torque_Nm == pytest.approx(float(f"{2 * s.rated_torque_Nm:.3g}"), rel=0.01)


def test_cf3_inertia_is_table_5_3():
    cat = load_catalogue("cf3")
    s = cat.size("130P")
    assert s.output_inertia_kgm2 == {"indexer": 0.0134711, "indexer_2_4_8": 0.0144756, "oscillator": 0.0103496}
    assert cat.size("315p").output_inertia_kgm2["oscillator"] == 1.2272114


def test_rating_rule():
    cat = load_catalogue("cf3")
    s = cat.size("130P")
    assert cat.rated_torque(s, 50) == pytest.approx(659)
    assert cat.rated_torque(s, 100) == pytest.approx(659 * 0.5**0.3)
    assert cat.rated_torque(s, 0.001) == pytest.approx(s.static_torque_Nm)  # capped


def test_calibration_band():
    """K is bounded by examples 1-3 selecting 130P, 105P, 130P (the file's provenance note)."""
    lo = 276.54 / 1.05**3  # ex 2: 105P carries 276.54 N*m at 50/min
    hi = 402.11 / (1.05**3 * (50 / (120 / (6 * 0.28))) ** 0.3)  # ex 3: 105P must not carry 402.11 at 71.4/min
    assert 238 < lo < 240 and 386 < hi < 388
    assert lo < 300 < hi


def test_vendor_catalogue_file(tmp_path):
    (tmp_path / "vendor.yaml").write_text(
        """
series: ACME
sizes:
  - {size: S1, center_distance_mm: 100, static_torque_Nm: 400,
     rating_table: {rates_per_min: [10, 100], torque_Nm: [300, 150]}, output_inertia_kgm2: {std: 0.01}}
  - {size: S2, center_distance_mm: 150, static_torque_Nm: 2000,
     rating_table: {rates_per_min: [10, 200], torque_Nm: [1500, 900]}, output_inertia_kgm2: {std: 0.05}}
configurations:
  - {kind: parallel, stops: [6], input_angles_deg: [150], motion: {law: modified_sine}, inertia: std, k: 0.7}
"""
    )
    spec = edited(tmp_path, "catalogue: cf3", "catalogue: vendor.yaml")
    r = size_indexer(load_spec(spec), base_dir=tmp_path)
    assert r.catalogue_series == "ACME"
    assert r.selection.size == "S2"  # S1 is not rated above 100/min
    assert r.coefficients.k == 0.7 and r.coefficients.source == "catalogue"
    assert not any("estimates" in w for w in r.warnings)
    cat = load_catalogue(str(tmp_path / "vendor.yaml"))
    # log-log interpolation: halfway in log rate is the geometric mean in torque
    assert cat.rated_torque(cat.size("S1"), math.sqrt(10 * 100)) == pytest.approx(math.sqrt(300 * 150))


def test_bad_catalogue_file(tmp_path):
    (tmp_path / "bad.yaml").write_text("series: X\nsizes: []\nconfigurations: []\n")
    with pytest.raises(BadInput, match=r"catalogue: .*bad.yaml:\d+: sizes: "):
        load_catalogue(str(tmp_path / "bad.yaml"))


# selection and the CLI ----------------------------------------------------------------------


def test_motion_from_spec_overrides_catalogue(tmp_path):
    spec = edited(tmp_path, "  input_angle_deg: 150         # beta", "  input_angle_deg: 150\n  motion: {law: cycloid}\n  #")
    r = size_indexer(load_spec(spec))
    assert r.coefficients.law == "cycloid"
    assert r.coefficients.Ca == pytest.approx(2 * math.pi, rel=1e-9)
    assert any("differs from the catalogue" in w for w in r.warnings)


def test_fixture_ratio_warning(tmp_path):
    spec = edited(tmp_path, "  ratio: 1 ", "  fixture_center_distance_m: 0.9\n  ratio: 1 ")
    r = size_indexer(load_spec(spec))
    assert any("Ls/L = 6.92" in w for w in r.warnings)


@pytest.mark.parametrize(
    "old,new,message",
    [
        ("stops: 6 ", "stops: 5 ", "indexer.stops: 5 not offered by catalogue CF3"),
        ("input_angle_deg: 150", "input_angle_deg: 360", "indexer.input_angle_deg: must be < 360"),
        ("input_angle_deg: 150", "input_angle_deg: 155", "indexer.input_angle_deg: 155 not offered"),
        ("dwell_time_s: 0.29 ", "dwell_time_s: 0.35 ", "timing.dwell_time_s: 0.35 contradicts"),
        ("mass_kg: 31, diameter_m: 0.5", "mass_kg: 31", "load.bodies[0].diameter_m: required"),
        ("catalogue: cf3", "catalogue: nothere.yaml", "catalogue: 'nothere.yaml': no such catalogue file"),
        ("  kind: parallel ", "  size: 999P\n  kind: parallel ", "indexer.size: '999P' is not in catalogue"),
    ],
)
def test_bad_input_exit_2(runner, cli, tmp_path, old, new, message):
    spec = edited(tmp_path, old, new)
    r = runner.invoke(cli, ["size", str(spec)])
    assert r.exit_code == 2, r.output
    assert message in r.output
    lines = [ln for ln in r.output.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("camtool: error: ") and "Traceback" not in r.output


def test_missing_section(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text("name: x\nindexer: {stops: 6, input_angle_deg: 150}\n")
    r = runner.invoke(cli, ["size", str(spec)])
    assert r.exit_code == 2 and "timing: missing section; `camtool size` needs it" in r.output


def test_no_size_fits_exit_3(runner, cli, tmp_path):
    spec = edited(tmp_path, "mass_kg: 31,", "mass_kg: 3100,")
    r = runner.invoke(cli, ["size", str(spec), "--json"])
    assert r.exit_code == 3
    d = json.loads(r.stdout)
    assert d["selection"] is None and d["feasible"] is False
    assert any("no size of catalogue CF3 carries" in w for w in d["warnings"])


def test_fixed_size_reports_margin_and_fails_when_short(runner, cli, tmp_path):
    spec = edited(tmp_path, "  kind: parallel ", "  size: 105P\n  kind: parallel ")
    r = runner.invoke(cli, ["size", str(spec), "--json"])
    assert r.exit_code == 3
    d = json.loads(r.stdout)
    assert d["selection"]["size"] == "105P" and d["selection"]["fixed"] is True
    assert d["selection"]["margin"] == pytest.approx(347 * (50 / (150 / 1.26)) ** 0.3 / d["torque_Nm"]["design"])
    assert d["selection"]["margin"] < 1


def test_json_has_no_nan(runner, cli):
    for path in sorted(SPECS.glob("book-5.12-ex*.yaml")):
        r = runner.invoke(cli, ["size", str(path), "--json"])
        assert r.exit_code == 0, (path, r.output)
        assert not re.search(r"\bNaN\b|Infinity", r.stdout)


def test_asymmetric_law_sized_on_its_larger_power_side():
    """k uses max|v*a| over both signs (Table 3-1 column 3): the mirror image of the asymmetric
    modified trapezoid (m = 3/2 brakes harder than it accelerates) gets the same k as m = 2/3,
    whose +10.11 side leads; taking only max(v*a) would size the mirror on its 6.74 side."""
    from camtool.motion import get_law
    from camtool.motion.characteristics import characteristics
    from camtool.sizing.selection import coefficients

    cycle = indexer_cycle(4, 180.0, Timing(index_time_s=0.5, dwell_time_s=0.5))
    fwd, mirror = get_law("amt", m=2 / 3), get_law("amt", m=3 / 2)
    cf, cm = coefficients(fwd, cycle, None), coefficients(mirror, cycle, None)
    assert characteristics(mirror).AVmax < -characteristics(mirror).AVmin
    assert cm.k == pytest.approx(cf.k, rel=1e-6) and cm.Ca == pytest.approx(cf.Ca, rel=1e-9)
    assert cf.power_ratio == pytest.approx(10.11 / 6.11, abs=0.002)


VENDOR = """
series: ACME
designation: {indexer: "%s"}
sizes:
  - {size: S2, center_distance_mm: 150, static_torque_Nm: 2000,
     rating_table: {rates_per_min: [10, 200], torque_Nm: [1500, 900]}, output_inertia_kgm2: {std: 0.05}}
configurations:
  - {kind: parallel, stops: [6], input_angles_deg: [150], motion: {law: modified_sine}, inertia: std}
"""


@pytest.mark.parametrize("template", ["{0}", "{series.__class__.__mro__}", "{size!r}", "{stops:>999999}"])
def test_designation_templates_are_not_evaluated(tmp_path, template):
    """A catalogue is data: its designation template takes only the named placeholders, filled
    by substitution; anything else is refused as bad input, never formatted."""
    (tmp_path / "v.yaml").write_text(VENDOR % template)
    with pytest.raises(BadInput, match="designation.indexer: unknown placeholder"):
        load_catalogue(str(tmp_path / "v.yaml"))


def test_designation_filled(tmp_path):
    (tmp_path / "v.yaml").write_text(VENDOR % "{series}-{size}/{stops}x{angle} {size}")
    spec = edited(tmp_path, "catalogue: cf3", "catalogue: v.yaml")
    assert size_indexer(load_spec(spec), base_dir=tmp_path).selection.designation == "ACME-S2/6x150 S2"


@pytest.mark.parametrize(
    "catalogue,message",
    [
        ("/bin/ls", "nor a catalogue file (.yaml)"),
        ("../../../../etc/passwd", "nor a catalogue file (.yaml)"),
        ("x" * 300 + ".yaml", "no such catalogue file"),
        ("cf9", "nor a catalogue file (.yaml)"),
        ("missing.yaml", "no such catalogue file"),
        ("binary.yaml", "binary file"),
        ("latin1.yaml", "not UTF-8"),
        ("passwd.yaml", "must be a mapping"),
    ],
)
def test_catalogue_is_confined_data(runner, cli, tmp_path, catalogue, message):
    """Only a YAML catalogue, relative to the spec, of bounded size; errors quote at most a short
    piece of the offending line."""
    (tmp_path / "binary.yaml").write_bytes(b"series: \x00\x01\x02")
    (tmp_path / "latin1.yaml").write_bytes("series: Mütze\n".encode("latin-1"))
    (tmp_path / "passwd.yaml").write_text("root:x:0:0:root:/root:/bin/bash " * 20 + "\n" + "daemon:x:1:1\n" * 50)
    spec = edited(tmp_path, "catalogue: cf3", f"catalogue: {catalogue}")
    for args in (["size", str(spec)], ["check", str(spec)]):
        r = runner.invoke(cli, args)
        assert r.exit_code == 2, r.output
        assert message in r.output and len(r.output) < 400 and "daemon" not in r.output


def test_a_kind_the_catalogue_has_no_rows_for_is_sized_without_a_size(tmp_path):
    """CF3 has no barrel indexers: size still computes the cycle, torques and power, says that no
    size was selected (a warning, exit 0), and its cam turns once per index (a right-angle cam,
    3.3.2), where a 6-stop parallel indexer's turns half a turn (Eq 5-5)."""
    from camtool import api

    text = (SPECS / "book-5.12-ex1.yaml").read_text()
    path = tmp_path / "barrel.yaml"
    path.write_text(text.replace("  kind: parallel", "  kind: barrel"))
    r = api.size(path)
    assert r.passed and r.sizing.selection is None
    assert any("catalogue CF3 has no barrel indexers, so no size is selected" in w for w in r.warnings)
    parallel = api.size(SPECS / "book-5.12-ex1.yaml")
    stops = parallel.sizing.cycle.output_angle_rad
    assert r.sizing.cycle.cam_angle_rad == pytest.approx(r.sizing.cycle.index_angle_rad)  # one turn per index
    assert parallel.sizing.cycle.cam_angle_rad == pytest.approx(0.5 * parallel.sizing.cycle.index_angle_rad)
    assert r.sizing.inertia_kgm2 == pytest.approx(parallel.sizing.inertia_kgm2, rel=1e-12)
    assert stops == pytest.approx(r.sizing.cycle.output_angle_rad)


def test_size_reads_a_roller_gear_cam_section_and_turns_it_once_per_index(tmp_path):
    """Without an indexer section, size takes the cam's stops, index angle and law: a roller-gear
    cam of 8 stops turns once per index (3.3.5), so its cam angle per index is the profile's
    theta_h, 120 deg, where Eq 5-5 would have halved it (issue 'products')."""
    import math

    import yaml

    from camtool import api

    spec = yaml.safe_load((SPECS / "roller-gear-8stop.yaml").read_text())
    ex1 = yaml.safe_load(EX1.read_text())
    spec.update(timing={"index_time_s": 0.2, "dwell_time_s": 0.4}, load=ex1["load"], life_h=16000)
    spec.pop("machining")
    r = api.size(spec)
    c = r.sizing.cycle
    assert math.degrees(c.cam_angle_rad) == pytest.approx(120.0) and math.degrees(c.index_angle_rad) == pytest.approx(120.0)
    assert math.degrees(c.output_angle_rad) == pytest.approx(45.0)
    assert c.index_rate_per_min == pytest.approx(120.0 / (6 * 0.2))  # Eq 5-3: beta / (6 t1)
    assert r.sizing.coefficients.law.startswith("modified_sine") and r.sizing.selection is None
    assert "size" in load_spec_jobs(spec)
    # with an indexer section too, the two must describe one machine
    from camtool.errors import BadInput

    spec["indexer"] = {"kind": "roller_gear", "stops": 6, "input_angle_deg": 120}
    with pytest.raises(BadInput, match=r"indexer.stops: 6, but cam.stops is 8"):
        api.size(spec)
    spec["indexer"] = {"kind": "roller_gear", "stops": 8, "input_angle_deg": 60}
    with pytest.raises(BadInput, match=r"indexer.input_angle_deg: 60, but cam.index_angle_deg 120"):
        api.size(spec)
    spec["indexer"] = {"kind": "roller_gear", "stops": 8, "input_angle_deg": 120}
    assert api.size(spec).sizing.cycle.cam_angle_rad == pytest.approx(c.cam_angle_rad)


def load_spec_jobs(data):
    from camtool.spec.load import validate

    return validate(data, "spec").jobs()
