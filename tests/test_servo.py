"""`camtool servo` (book chapter 6): each closed form against the full model's simulation, the
reflections against hand arithmetic, the checks, the contour error and the command's edges."""

import json
import math

import numpy as np
import pytest
import yaml
from click.testing import CliRunner
from scipy import signal

from camtool import api
from camtool.cli.main import cli
from camtool.servo import loop as lp
from camtool.servo.analysis import ContourArc, servo_analysis
from camtool.servo.drive import feed_drive, flywheel_effect
from camtool.spec.model import Servo
from conftest import needs_matplotlib

#: The issue's example section.
ISSUE = """
motor: {inertia_kgm2: 0.0012, torque_constant_Nm_per_A: 0.6, resistance_ohm: 1.2, inductance_H: 0.004,
        rated_torque_Nm: 6, rated_speed_rpm: 2000}
stages:
  - {kind: gear, ratio: 2, inertia_kgm2: 0.0002, stiffness_Nm_per_rad: 5.0e4}
  - {kind: screw, lead_mm: 10, inertia_kgm2: 0.0008, stiffness_N_per_um: 300}
table_mass_kg: 150
position_gain_1_s: 25
feed_mm_min: 1000
"""


def section(text=ISSUE, **changes):
    data = yaml.safe_load(text)
    data.update(changes)
    return Servo.model_validate(data)


def fast_inner_loops(**changes):
    """A drive whose inner loops are fast against 1/k_s, where the first-order forms hold: a
    small armature inductance, a stiff well-damped screw."""
    data = yaml.safe_load(ISSUE)
    data["motor"]["inductance_H"] = 1e-5
    data.update({"guide_damping_N_s_per_m": 5.0e4, "position_gain_1_s": 15,
                 "velocity_loop": {"amplifier_gain": 1000, "tacho_V_s_per_rad": 0.002}})
    data.update(changes)
    return Servo.model_validate(data)


def test_reflection_through_the_stages_by_hand():
    """6.2.2: J_L = J_gear/i^2 + J_screw/i^2 + m (L / 2 pi i)^2; 1/k_L the sum of the stages'
    compliances at the motor (Eq 6-7), the screw's axial k as torsion k (L / 2 pi)^2."""
    d = feed_drive(section())
    p = 0.010 / (2 * math.pi * 2)
    assert d.travel_per_rad_m == pytest.approx(p, rel=1e-12)
    assert d.load_inertia_kgm2 == pytest.approx(0.0002 / 4 + 0.0008 / 4 + 150 * p**2, rel=1e-12)
    k_gear = 5.0e4 / 4
    k_screw = 300e6 * (0.010 / (2 * math.pi)) ** 2 / 4
    assert d.torsional_stiffness_Nm_per_rad == pytest.approx(1 / (1 / k_gear + 1 / k_screw), rel=1e-12)
    assert d.stiffness_N_per_m == pytest.approx(d.torsional_stiffness_Nm_per_rad / p**2, rel=1e-12)
    # GD^2 in kgf m^2 = 4 g J / g: a disc of 10 kg and 0.2 m diameter, J = m D^2 / 8, has the
    # catalogues' GD^2 = m D^2 / 2 (its diameter of gyration D / sqrt 2)
    assert flywheel_effect(10 * 0.2**2 / 8) == pytest.approx(10 * 0.2**2 / 2, rel=1e-12)


def test_worm_and_rigid_stages_reflect_like_gears():
    """A worm of 40:1 before a gear of 2:1: its wheel's inertia by 1/40^2, the gear's by 1/80^2;
    a stage without a stiffness is rigid (adds no compliance)."""
    text = ISSUE.replace("- {kind: gear, ratio: 2, inertia_kgm2: 0.0002, stiffness_Nm_per_rad: 5.0e4}",
                         "- {kind: worm, ratio: 40, inertia_kgm2: 0.01}\n  - {kind: gear, ratio: 2, inertia_kgm2: 0.002}")
    d = feed_drive(section(text))
    p = 0.010 / (2 * math.pi * 80)
    assert d.transmission_inertia_kgm2 == pytest.approx(0.01 / 40**2 + 0.002 / 80**2 + 0.0008 / 80**2, rel=1e-12)
    assert d.torsional_stiffness_Nm_per_rad == pytest.approx(300e6 * (0.010 / (2 * math.pi)) ** 2 / 80**2, rel=1e-12)
    assert d.travel_per_rad_m == pytest.approx(p, rel=1e-12)


def test_mechanical_second_order_against_its_step_response():
    """Eq 6-18's omega_n = sqrt(k/m) and xi = C_r / 2 sqrt(mk) against the simulated step of
    k / (m s^2 + C_r s + k): the overshoot exp(-pi xi / sqrt(1 - xi^2)) and the peak time
    pi / omega_d."""
    s = section(guide_damping_N_s_per_m=8.0e4)
    a = servo_analysis(s, 1000 / 60_000)
    d = a.drive
    k, m, c = d.stiffness_N_per_m, d.table_mass_kg, d.guide_damping_N_s_per_m
    t = np.linspace(0, 20 / a.omega_n_rad_s, 20001)
    _, y = signal.step(([k], [m, c, k]), T=t)
    xi, wn = a.damping_ratio, a.omega_n_rad_s
    assert 0.05 < xi < 0.5
    assert y.max() - 1 == pytest.approx(math.exp(-math.pi * xi / math.sqrt(1 - xi**2)), rel=1e-3)
    assert t[np.argmax(y)] == pytest.approx(math.pi / (wn * math.sqrt(1 - xi**2)), rel=2e-3)


def test_motor_time_constants_against_its_poles_and_gain():
    """Eq 6-23: with T_E << T_M the poles of Eq 6-22 are -1/T_M and -1/T_E, and the speed per
    volt settles at k_M."""
    k_T, k_e, R, L, f, J = 0.6, 0.6, 1.2, 4e-5, 0.002, 0.0015
    T_M = lp.mechanical_time_constant(k_T, k_e, R, f, J)
    T_E = lp.electrical_time_constant(L, R)
    poles = np.sort(lp.motor_poles(k_T, k_e, R, L, f, J).real)
    assert poles[1] == pytest.approx(-1 / T_M, rel=0.02)
    assert poles[0] == pytest.approx(-1 / T_E, rel=0.02)
    t = np.linspace(0, 10 * T_M, 5001)
    _, w = signal.step(([k_T], [L * J, L * f + R * J, R * f + k_e * k_T]), T=t)
    assert w[-1] == pytest.approx(lp.motor_gain(k_T, k_e, R, f), rel=1e-4)


def test_velocity_loop_shortens_the_time_constant():
    """Eq 6-42: inside the velocity loop the motor's time constant is T_M / (1 + k_A k_M k_V);
    simulated (L_a small), the speed reaches 63.2 % of its final value then."""
    k_T, k_e, R, L, f, J = 0.6, 0.6, 1.2, 1e-6, 0.0, 0.0015
    k_A, k_V = 1000.0, 0.002
    k_M = lp.motor_gain(k_T, k_e, R, f)
    T = lp.velocity_loop_time_constant(lp.mechanical_time_constant(k_T, k_e, R, f, J), k_A, k_M, k_V)
    # J dw = k_T I - f w;  L dI = k_A (u - k_V w) - R I - k_e w
    A = np.array([[-f / J, k_T / J], [-(k_A * k_V + k_e) / L, -R / L]])
    sys = signal.StateSpace(A, [[0.0], [k_A / L]], [[1.0, 0.0]], [[0.0]])
    t = np.linspace(0, 8 * T, 40001)
    _, w = signal.step(sys, T=t)
    t63 = np.interp(1 - math.exp(-1), w / w[-1], t)
    assert t63 == pytest.approx(T, rel=0.02)
    assert T < lp.mechanical_time_constant(k_T, k_e, R, f, J) / 4


@pytest.mark.parametrize("loop", ["closed", "semi_closed"])
def test_following_error_of_a_ramp(loop):
    """Eq 6-38: at the feed F the full model lags by F / k_s (Eq 6-40's k_s with every viscous
    damping in k_M); closed on the motor, the table lags by the spring's C_r F / k more."""
    s = section(guide_damping_N_s_per_m=2.0e5, loop=loop)
    a = servo_analysis(s, 1000 / 60_000)
    A, B, C, _ = a.matrices()
    t = np.linspace(0, 12 / a.system_gain_1_s, 20001)
    e = lp.ramp_error(A, B, C, t, a.feed_m_s)
    expected = a.feed_m_s / 25.0 + (0 if loop == "closed" else 2.0e5 * a.feed_m_s / a.drive.stiffness_N_per_m)
    assert a.following_error_m == pytest.approx(expected, rel=1e-12)
    assert e[-1] == pytest.approx(expected, rel=1e-4)


@pytest.mark.parametrize("loop", ["closed", "semi_closed"])
def test_positioning_error_and_servo_stiffness_are_the_final_values(loop):
    """Eq 6-43/6-44: a positioning against the solid friction F_D (Eq 6-24) stops short by the
    static compliance (Eq 6-48/6-49) times F_D: the full model's final value, and its
    simulation."""
    s = section(loop=loop, friction_N=300.0, friction_torque_Nm=0.1, guide_damping_N_s_per_m=5.0e4)
    a = servo_analysis(s, 1000 / 60_000)
    d, c = a.drive, a.loop
    F_D = 300.0 + 0.1 / d.travel_per_rad_m
    assert a.friction_N == pytest.approx(F_D, rel=1e-12)
    book = d.travel_per_rad_m * c.R_a / (c.k_N * c.k_A * c.k_T) + (0 if loop == "closed" else 1 / d.stiffness_N_per_m)
    assert a.compliance_m_per_N == pytest.approx(book, rel=1e-12)
    A, B, C, _ = a.matrices()
    step = 1e-3
    final = lp.steady_state(A, B, C, np.array([step, F_D]))[0]
    assert step - final == pytest.approx(a.positioning_error_m, rel=1e-9)
    t = np.linspace(0, 15 / a.system_gain_1_s, 30001)
    u = np.column_stack([np.full(len(t), step), np.full(len(t), F_D)])
    assert step - lp.response(A, B, C, t, u)[-1] == pytest.approx(a.positioning_error_m, rel=1e-3)
    stiffness = a.as_dict()["servo_stiffness_N_per_um"]
    assert stiffness == pytest.approx(1e-6 / book, rel=1e-12)


def test_first_order_loop_time_constant_and_start_acceleration():
    """Eq 6-30/6-35/6-36: with fast inner loops the table follows a step as 1 - exp(-k_s t)
    (63.2 % at T = 1/k_s), and a feed F commanded at once starts with the acceleration F k_s."""
    a = servo_analysis(fast_inner_loops(), 1000 / 60_000)
    A, B, C, _ = a.matrices()
    k_s = a.system_gain_1_s
    t = np.linspace(0, 8 / k_s, 40001)
    y = lp.step_response(A, B, C, t)
    assert np.interp(1 - math.exp(-1), y, t) == pytest.approx(1 / k_s, rel=0.02)
    assert a.bandwidth_rad_s == pytest.approx(k_s, rel=0.03)
    # the velocity of a ramp's start: F (1 - exp(-t/T)) of Eq 6-35, its slope F k_s at t = 0+
    F = a.feed_m_s
    x = F * t - lp.ramp_error(A, B, C, t, F)
    v = np.gradient(x, t)
    assert np.interp(1 / k_s, t, v) == pytest.approx(F * (1 - math.exp(-1)), rel=0.03)
    assert a.start_acceleration_m_s2 == pytest.approx(F * k_s, rel=1e-12)


def test_contour_error_of_a_circle_against_simulation():
    """A circle of radius R at feed F through two equal axes comes out R |G(j F/R)| (the full
    model's form, simulated here) and, for the first-order loop, R (1 - 1/sqrt(1 + (w/k_s)^2)),
    about F^2 / (2 R k_s^2)."""
    s = fast_inner_loops()
    R, F = 0.005, 2.0 / 60
    a = servo_analysis(s, F, ContourArc(radius_m=R, tolerance_m=1e-5, where="test"))
    A, B, C, _ = a.matrices()
    w = F / R
    t = np.linspace(0, 2 * math.pi / w * 6, 60001)
    ux = np.column_stack([R * np.sin(w * t), np.zeros(len(t))])
    uy = np.column_stack([R * (1 - np.cos(w * t)), np.zeros(len(t))])
    x, y = lp.response(A, B, C, t, ux), lp.response(A, B, C, t, uy)
    late = t > t[-1] / 2
    # the circle's centre is (0, R); the steady orbit is a circle about it
    r = np.hypot(x[late], y[late] - R)
    # the y command starts with an offset R, which the loop's transient carries off
    assert R - np.median(r) == pytest.approx(a.contour["error_mm"] / 1000, rel=2e-3)
    assert a.contour["error_mm"] == pytest.approx(a.contour["first_order_error_mm"], rel=0.05)
    k_s = a.system_gain_1_s
    slow = 0.1 * k_s * R  # omega = k_s / 10
    assert lp.circle_radial_error(R, slow, k_s) == pytest.approx(slow**2 / (2 * R * k_s**2), rel=0.01)


def test_checks_warn_or_fail_as_required():
    """A table too heavy for the motor fails inertia_match: a warning, or a failure when
    servo.required names it; an unstable drive always fails."""
    heavy = section(table_mass_kg=2000)
    a = servo_analysis(heavy, 1000 / 60_000)
    check = {c.name: c for c in a.checks}["inertia_match"]
    assert check.passed is False and check.value > 1 / 3
    assert any("load inertia" in w for w in a.warnings) and not a.failures
    a = servo_analysis(section(table_mass_kg=2000, required=["inertia_match"]), 1000 / 60_000)
    assert any("load inertia" in f for f in a.failures)
    data = yaml.safe_load(ISSUE)
    data["motor"]["inductance_H"] = 0.05
    data["velocity_loop"] = {"amplifier_gain": 1e5, "tacho_V_s_per_rad": 0.05}
    a = servo_analysis(Servo.model_validate(data), 1000 / 60_000)
    assert max(np.real(a.poles)) > 0
    assert any("unstable" in f for f in a.failures)


def test_working_band_and_table_6_1():
    """A working band over the mechanical natural frequency fails working_band; a soft drive
    below Table 6-1's 500 rad/s fails mechanical_frequency; k_s outside 8-20 1/s position_gain."""
    soft = section(stages=[{"kind": "screw", "lead_mm": 10, "stiffness_N_per_um": 10}], working_band_rad_s=[100, 400])
    a = servo_analysis(soft, 1000 / 60_000)
    checks = {c.name: c.passed for c in a.checks}
    assert a.omega_n_rad_s < 500
    assert checks["mechanical_frequency"] is False and checks["working_band"] is False
    assert checks["position_gain"] is False  # 25 1/s
    assert {c.name: c.passed for c in servo_analysis(section(), 1000 / 60_000).checks}["working_band"] is None


STADIUM = """
name: stadium plate
machining:
  dialect: fanuc
  tolerance_mm: 0.01
  cutter_diameter_mm: 16
  compensation: g41
  cut: %s
  feed_mm_min: 300
  spindle_rpm: 1200
  contour:
    start: [0, 0]
    elements: [{to: [40, 0]}, {to: [40, 40], center: [40, 20], dir: ccw}, {to: [0, 40]},
               {to: [0, 0], center: [0, 20], dir: ccw}]
servo:
%s
"""


@pytest.mark.parametrize("cut, radius", [("outside", 28.0), ("inside", 12.0)])
def test_tightest_arc_is_the_tool_centre_s(cut, radius):
    """The contour error is taken on the arc the tool centre runs: a 20 mm corner cut outside by
    a 16 mm cutter is a 28 mm arc, inside a 12 mm one."""
    body = "\n".join("  " + line for line in ISSUE.strip().splitlines())
    r = api.servo(yaml.safe_load(STADIUM % (cut, body.replace("feed_mm_min: 1000", ""))))
    c = r.to_dict()["contour"]
    assert c["radius_mm"] == pytest.approx(radius, abs=1e-6)
    assert r.to_dict()["feed_mm_min"] == 300
    assert c["first_order_error_mm"] == pytest.approx(
        lp.circle_radial_error(radius / 1000, 0.3 / 60, 25.0) * 1000, rel=1e-12)


def test_a_convex_corner_is_the_cutters_arc():
    """A square cut outside under G41: the control carries the tool round each corner on an arc
    of the register's radius (8 mm), the tightest the axes run."""
    body = "\n".join("  " + line for line in ISSUE.strip().splitlines())
    text = STADIUM % ("outside", body.replace("feed_mm_min: 1000", ""))
    text = text.replace("elements: [{to: [40, 0]}, {to: [40, 40], center: [40, 20], dir: ccw}, {to: [0, 40]},\n"
                        "               {to: [0, 0], center: [0, 20], dir: ccw}]",
                        "elements: [{to: [40, 0]}, {to: [40, 40]}, {to: [0, 40]}, {to: [0, 0]}]")
    assert "{to: [40, 40]}, {to: [0, 40]}" in text
    assert api.servo(yaml.safe_load(text)).to_dict()["contour"]["radius_mm"] == pytest.approx(8.0, abs=1e-9)


@pytest.mark.slow
@needs_matplotlib
def test_command_on_the_bundled_spec(tmp_path):
    """`camtool servo specs/feed-drive.yaml --json --plot`: the issue's keys, a PNG, exit 0."""
    png = tmp_path / "servo.png"
    r = CliRunner().invoke(cli, ["servo", "specs/feed-drive.yaml", "--json", "--plot", str(png)])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    for key in ("omega_n_rad_s", "damping_ratio", "system_gain_1_s", "following_error_mm", "positioning_error_mm",
                "servo_stiffness_N_per_um", "contour_error_mm", "checks"):
        assert key in d
    assert d["following_error_mm"] == pytest.approx(200 / 60 / 17 + 2000 * 200 / 60e3 / (d["drive"][
        "stiffness_N_per_um"] * 1e6) * 1000, rel=1e-9)
    assert d["contour_error_mm"] < d["contour"]["tolerance_mm"]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("change, field", [
    ({"stages": [{"kind": "gear", "ratio": 2}]}, "stages"),
    ({"table_mass_kg": -5}, "table_mass_kg"),
    ({"position_gain_1_s": float("nan")}, "position_gain_1_s"),
    ({"working_band_rad_s": [300, 100]}, "working_band_rad_s"),
    ({"required": ["inertia"]}, "required"),
    ({"feed_mm_min": None}, "feed_mm_min"),
])
def test_bad_sections_exit_2_naming_the_field(tmp_path, change, field):
    data = {"name": "drive", "servo": {**yaml.safe_load(ISSUE), **change}}
    if change.get("feed_mm_min", 0) is None:
        del data["servo"]["feed_mm_min"]
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    r = CliRunner().invoke(cli, ["servo", str(path)])
    assert r.exit_code == 2, r.output
    assert field in r.output and "Traceback" not in r.output and len(r.output.strip().splitlines()) == 1


@needs_matplotlib
def test_missing_section_and_failed_requirement(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("name: x\n")
    r = CliRunner().invoke(cli, ["servo", str(path)])
    assert r.exit_code == 2 and "servo: missing section" in r.output
    data = {"name": "drive", "servo": {**yaml.safe_load(ISSUE), "table_mass_kg": 3000, "required": ["inertia_match"]}}
    path.write_text(yaml.safe_dump(data))
    png = tmp_path / "p.png"
    r = CliRunner().invoke(cli, ["servo", str(path), "--plot", str(png)])
    assert r.exit_code == 3 and "load inertia" in r.output
    assert not png.exists()
