"""Chapter 4: rated life, factors, Hertz pressure, load history, system and indexer life."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from camtool.life import factors as fx
from camtool.life import hertz, indexer, rating
from camtool.life.load import LoadHistory, book_two_level, equivalent_load
from conftest import SPECS, printed

LIFE_SPEC = SPECS / "rotary-table-life.yaml"


def test_rated_life_independent_arithmetic():
    """C/P = 2, p = 10/3: L10 = 2^(10/3) = 10.08e6 rev, 1680 h at 100 r/min (Eq 4-1, 4-2)."""
    L = float(rating.rated_life_rev(2.0, 1.0))
    assert printed(L, "10.08")
    assert printed(float(rating.life_hours(L, 100.0)), "1680")


def test_eq_4_3_equals_eq_4_2():
    C, P, n = 20000.0, 7000.0, 250.0
    via_fh = 500.0 * float(rating.life_coefficient(C, P, n)) ** (10 / 3)
    direct = float(rating.life_hours(rating.rated_life_rev(C, P), n))
    assert via_fh == pytest.approx(direct, rel=1e-12)
    assert float(rating.speed_factor(100 / 3)) == pytest.approx(1.0)


def test_dynamic_rating_eq_4_9():
    C = float(rating.dynamic_rating(75.0, 1, 10.0, 0.0, 20, 5.0))
    assert C == pytest.approx(75.0 * 10.0 ** (7 / 9) * 20**0.75 * 5.0 ** (29 / 27), rel=1e-12)


# a1 (4.4.3): ISO 281:1990 (the book's 0.62, 0.21) and ISO 281:2007 ---------------------------
ISO_1990 = [(90, "1"), (95, "0.62"), (96, "0.53"), (97, "0.44"), (98, "0.33"), (99, "0.21")]
ISO_2007 = [(90, "1"), (95, "0.64"), (96, "0.55"), (97, "0.47"), (98, "0.37"), (99, "0.25"),
            (99.2, "0.22"), (99.4, "0.19"), (99.6, "0.16"), (99.8, "0.12"), (99.9, "0.093")]


@pytest.mark.parametrize("R,text", ISO_1990)
def test_a1_iso281_1990(R, text):
    assert printed(float(fx.reliability_factor(R, "iso281_1990")), text)


@pytest.mark.parametrize("R,text", ISO_2007)
def test_a1_iso281_2007(R, text):
    assert printed(float(fx.reliability_factor(R, "iso281_2007")), text)


def test_a2_a3():
    assert [fx.material_factor(m) for m in ("air_melted", "vacuum_degassed", "vacuum_melted")] == [1, 3, 5]
    assert float(fx.lubrication_factor(13 * 4, "roller")) == pytest.approx(2.0)  # sqrt(52/13)
    assert float(fx.lubrication_factor(1000, "ball")) == 3.0  # capped (Eq 4-21)
    assert float(fx.lubrication_factor(13 / 4, "roller")) == pytest.approx(0.5)  # below 1 kept (4.4.5)
    assert float(fx.lubrication_factor(30, "spherical_thrust_roller")) == pytest.approx(1.0)


def test_viscosity_walther():
    nu40, nu100 = 68.0, 8.7
    assert float(fx.viscosity_at(40, nu40, nu100)) == pytest.approx(nu40, rel=1e-10)
    assert float(fx.viscosity_at(100, nu40, nu100)) == pytest.approx(nu100, rel=1e-10)
    T = np.linspace(0, 150, 31)
    nu = fx.viscosity_at(T, nu40, nu100)
    assert np.all(np.diff(nu) < 0)
    # Walther: log log(nu + 0.7) is linear in log T
    y = np.log10(np.log10(nu + 0.7))
    x = np.log10(T + 273.15)
    assert np.allclose(np.diff(y) / np.diff(x), (y[1] - y[0]) / (x[1] - x[0]), rtol=1e-9)


def test_temperature_and_hardness():
    assert float(fx.temperature_factor(100)) == 1.0
    assert float(fx.temperature_factor(200)) == pytest.approx(0.90)
    assert float(fx.temperature_factor(225)) == pytest.approx(0.825)
    with pytest.raises(ValueError):
        fx.temperature_factor(350)
    assert float(fx.hardness_factor(62)) == 1.0
    assert float(fx.hardness_factor(50)) == pytest.approx((50 / 58) ** 3.6)


def test_clearance_eq_4_25_to_4_28():
    assert float(fx.clearance_factor(1.0)) == pytest.approx(1.0)
    assert float(fx.clearance_factor(1.3)) == pytest.approx(1 / 3 + 2 / 3 * 1.3)
    assert fx.output_backlash_deg(0.1, 1.76, 4, 180) == pytest.approx(0.1 * 1.76 * 360 / 720)
    # two stages: K1 (B1 + K2 B2)
    assert fx.input_backlash_deg([(0.05, 1.0), (0.2, 0.5)], 100.0) == pytest.approx((0.05 + 0.5 * 0.2) ** (1 / 3))
    assert fx.inertia_load_ratio(300, 2, 2, 1000) == pytest.approx(0.3)


# Hertz (Eq 4-7) ----------------------------------------------------------------------------


def test_hertz_steel_constant_timoshenko():
    """Timoshenko & Goodier, Theory of Elasticity (3rd ed., art. 140): for two steel cylinders
    (nu = 0.3) p_max = 0.418 sqrt(q E (1/R1 + 1/R2)), q the load per unit length."""
    E, q, R1, R2, L = 206e9, 1.2e6, 0.013, 0.040, 0.014
    p = float(hertz.line_contact_pressure(q * L, L, hertz.curvature_sum(R1, R2), hertz.contact_modulus(E, 0.3)))
    assert p / math.sqrt(q * E * (1 / R1 + 1 / R2)) == pytest.approx(0.418, abs=0.0005)


def test_hertz_pressure_carries_the_load():
    """The semi-elliptic pressure p0 sqrt(1 - x^2/b^2) over 2b x L integrates to Q."""
    Q, L = 7000.0, 0.014
    rho = float(hertz.curvature_sum(0.013, 0.04))
    E = hertz.contact_modulus(212e9, 0.3)
    p0 = float(hertz.line_contact_pressure(Q, L, rho, E))
    b = float(hertz.contact_half_width(Q, L, rho, E))
    x = np.linspace(-b, b, 20001)
    assert np.trapezoid(p0 * np.sqrt(np.clip(1 - (x / b) ** 2, 0, None)), x) * L == pytest.approx(Q, rel=1e-4)


def test_concave_cam_lowers_pressure():
    E = hertz.contact_modulus(212e9, 0.3)
    convex = hertz.line_contact_pressure(5000, 0.01, hertz.curvature_sum(0.01, 0.05), E)
    concave = hertz.line_contact_pressure(5000, 0.01, hertz.curvature_sum(0.01, -0.05), E)
    assert concave < convex


# load history (Eq 4-12..4-15) --------------------------------------------------------------


def _history(levels, fraction):
    n = 4001
    u = np.linspace(0, 1, n)
    Q = np.where(u <= fraction, levels[0], levels[1])
    return LoadHistory(2 * np.pi * u, Q, Q, fraction)


def test_equivalent_load_two_levels():
    p = 10 / 3
    f = 150 / 360
    P1 = 1000.0
    # constant load: P_m = load
    assert equivalent_load(_history((P1, P1), f), p) == pytest.approx(P1, rel=1e-9)
    # load only during the index: Eq 4-15
    eq413, eq415 = book_two_level(P1, f, p)
    assert equivalent_load(_history((P1, 0.0), f), p) == pytest.approx(eq415, rel=2e-3)
    # dwell load with P^p / 20: Eq 4-13
    assert equivalent_load(_history((P1, P1 * 20 ** (-1 / p)), f), p) == pytest.approx(eq413, rel=2e-3)


# indexer life (Eq 4-16) --------------------------------------------------------------------


def test_indexer_life_and_inverse():
    assert indexer.indexer_life_h(500.0, 500.0) == pytest.approx(8000.0)
    assert indexer.indexer_life_h(500.0, 250.0) == pytest.approx(8000.0 * 2 ** (10 / 3))
    need = indexer.required_rated_torque(300.0, 16000.0)
    assert need == pytest.approx(300.0 * 2**0.3)
    assert indexer.indexer_life_h(need, 300.0) == pytest.approx(16000.0)
    assert indexer.load_torque(100, 2, 1, -5, a4=1.2) == pytest.approx(1.2 * 102 + 1 + 5)


# properties ------------------------------------------------------------------------------


@settings(max_examples=50, deadline=None)
@given(st.floats(1e3, 1e5), st.floats(100, 5e4), st.floats(1.01, 3.0), st.floats(1, 3000))
def test_life_falls_as_load_rises(C, P, k, n):
    L1 = rating.life_hours(rating.rated_life_rev(C, P), n)
    L2 = rating.life_hours(rating.rated_life_rev(C, P * k), n)
    assert L2 < L1


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(1.0, 1e7), min_size=1, max_size=8))
def test_system_life_below_shortest(lives):
    L = rating.system_life(lives)
    assert L <= min(lives) * (1 + 1e-12)
    if len(lives) > 1:
        assert L < min(lives)


@settings(max_examples=50, deadline=None)
@given(st.floats(90, 99.9), st.floats(0.5, 2000), st.floats(-40, 300), st.floats(20.5, 70), st.floats(1, 5))
def test_factors_in_documented_ranges(R, nu, T, H, ratio):
    for std in ("iso281_1990", "iso281_2007"):
        assert 0 < float(fx.reliability_factor(R, std)) <= 1 + 1e-12
    assert 0 < float(fx.lubrication_factor(nu)) <= 3
    assert 0.6 <= float(fx.temperature_factor(T)) <= 1
    assert 0 < float(fx.hardness_factor(H)) <= 1
    assert float(fx.clearance_factor(ratio)) >= 1


# the command ---------------------------------------------------------------------------------

KEYS = {"components", "factors", "hertz_pressure_MPa", "system_life_h", "required_life_h", "limiting_component",
        "failures"}


def test_cli_json(runner, cli):
    r = runner.invoke(cli, ["life", str(LIFE_SPEC), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert KEYS <= set(d)
    assert set(d["factors"]) >= {"a1", "a2", "a3", "a4", "fn", "fh"}
    for c in d["components"]:
        assert {"name", "L10_rev", "L10_h", "adjusted_life_h"} <= set(c)
        assert c["L10_h"] == pytest.approx(c["L10_rev"] / (60 * c["speed_rpm"]), rel=1e-12)
    assert d["system_life_h"] < min(c["adjusted_life_h"] for c in d["components"])
    assert d["factors"]["a1"] == pytest.approx(float(fx.reliability_factor(95)))
    follower = d["components"][0]
    assert follower["load_source"].startswith("load history")
    # peak roller load: a4 (J_T + Ja) alpha_max + M_F over l cos(phi), example 1's numbers
    peak = (1.2 * (1.92875 + 0.0134711) * 157.118 + 0.165) / (0.058 * math.cos(math.radians(30)))
    assert follower["equivalent_load_book"]["peak_index_load_N"] == pytest.approx(peak, rel=2e-4)
    assert follower["equivalent_load_N"] < follower["equivalent_load_book"]["eq_4_15_N"]
    assert d["components"][1]["equivalent_load_book"] is None  # given
    assert d["indexer"]["size"] == "130P" and d["indexer"]["life_h"] > 0


def test_cli_table(runner, cli):
    r = runner.invoke(cli, ["life", str(LIFE_SPEC)])
    assert r.exit_code == 0, r.output
    assert "system life" in r.output and "Hertz pressure" in r.output


@pytest.mark.parametrize(
    "old,new,message",
    [
        ("equivalent_load_N: 4000", "equivalent_load_N: -4000", "life.components[1].equivalent_load_N: must be > 0"),
        ("reliability_pct: 95", "reliability_pct: 99.95", "life.reliability_pct: must be <= 99.9"),
        ("reliability_pct: 95", "reliability_pct: 85", "life.reliability_pct: must be >= 90"),
        ("material: air_melted", "material: cast_iron", "life.material: must be one of"),
        ("    pressure_angle_deg: 30        # largest pressure angle of the loaded flank\n", "", "life.follower.pressure_angle_deg: required"),
    ],
)
def test_bad_input(runner, cli, tmp_path, old, new, message):
    text = LIFE_SPEC.read_text()
    assert old in text
    spec = tmp_path / "s.yaml"
    spec.write_text(text.replace(old, new))
    r = runner.invoke(cli, ["life", str(spec)])
    assert r.exit_code == 2, r.output
    assert message in r.output and "Traceback" not in r.output


def test_missing_life_section(runner, cli):
    r = runner.invoke(cli, ["life", str(SPECS / "book-5.12-ex1.yaml")])
    assert r.exit_code == 2 and "life: missing section" in r.output


def test_hertz_over_allowable_exit_3(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text(LIFE_SPEC.read_text().replace("length_mm: 14", "length_mm: 14\n    allowable_MPa: 1000"))
    r = runner.invoke(cli, ["life", str(spec), "--json"])
    assert r.exit_code == 3
    assert json.loads(r.stdout)["feasible"] is False


def test_loads_need_sizing_sections(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text("name: x\nlife:\n  components:\n    - {name: f, dynamic_rating_N: 1000, speed_rpm: 10}\n")
    r = runner.invoke(cli, ["life", str(spec)])
    assert r.exit_code == 2 and "give equivalent_load_N" in r.output


def test_backlash_reported(runner, cli, tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text(LIFE_SPEC.read_text().replace(
        "clearance: {a4: 1.2}", "clearance: {a4: 1.2, input_stages: [{backlash_deg: 0.1, speed_ratio: 1}]}"))
    d = json.loads(runner.invoke(cli, ["life", str(spec), "--json"]).stdout)
    c = d["factors"]["clearance"]
    assert c["input_backlash_deg"] == pytest.approx((100 / 130 * 0.1) ** (1 / 3))
    assert c["output_backlash_deg"] == pytest.approx(c["input_backlash_deg"] * 1.4041 * 360 / (6 * 150), rel=1e-4)


def test_pressure_angle_history_from_the_cam(runner, cli, tmp_path):
    """Without a fixed pressure angle, the follower load takes the governing flank's pressure
    angle of the synthesised cam (half-turn cam of the 6-stop table, 75 deg per index)."""
    cam = (
        "cam:\n  kind: parallel\n  stops: 6\n  rollers_per_index: 1\n  index_angle_deg: 75\n"
        "  center_distance_mm: 130\n  roller_pitch_radius_mm: 45.5\n  roller_radius_mm: 12\n"
        "  roller_width_mm: 14\n  motion: {law: msc, F: 1/3}\n"
    )
    text = LIFE_SPEC.read_text().replace("    pressure_angle_deg: 30        # largest pressure angle of the loaded flank\n", "")
    text = text.replace("    pitch_radius_mm: 58           # l, roller pitch radius of the turret\n", "    rollers_in_contact: 1\n")
    spec = tmp_path / "s.yaml"
    spec.write_text(text + cam)
    d = json.loads(runner.invoke(cli, ["life", str(spec), "--json"]).stdout)
    from camtool.geometry.contact import contacts, governing_pressure_angle
    from camtool.geometry.parallel import ParallelGeometry, synthesise
    from camtool.motion import get_law

    g = ParallelGeometry(6, 1, math.radians(75), 0.13, 0.0455, 0.012, get_law("msc", F=1 / 3))
    Tg, pos, neg = governing_pressure_angle(contacts(g, synthesise(g)))
    # example 1's output torque over the index, a4 = 1.2, over l cos(phi) of the flank that carries it
    T = np.linspace(0, 1, 4001)
    k = g.law(T)
    M = 1.2 * (1.92875 + 0.0134711) * (math.pi / 3) * k.a / 0.21**2 + 0.165 * np.sign(k.v)
    phi = np.where(M >= 0, np.interp(T, Tg, pos), np.interp(T, Tg, neg))
    Q = np.abs(M) / (0.0455 * np.cos(phi))
    assert d["components"][0]["equivalent_load_book"]["peak_index_load_N"] == pytest.approx(Q.max(), rel=1e-3)


def test_system_life_below_required_fails(runner, cli, tmp_path):
    """A follower rated 2000 N instead of 21000 N: the system life falls to hours against
    life_h = 16000 h. That fails like any required check (exit 3), naming the limiting part and
    the rating it needs: with the other lives L_j fixed, 1/L = 1/16000 - sum 1/L_j (Eq 4-6) and
    C = 2000 (L/L_now)^(3/10) (Eq 4-1)."""
    spec = tmp_path / "s.yaml"
    spec.write_text(LIFE_SPEC.read_text().replace("dynamic_rating_N: 21000", "dynamic_rating_N: 2000"))
    r = runner.invoke(cli, ["life", str(spec), "--json"])
    assert r.exit_code == 3
    d = json.loads(r.stdout)
    assert d["feasible"] is False and d["system_life_h"] < 16000 and d["required_life_h"] == 16000
    follower, *others = d["components"]
    assert d["limiting_component"] == follower["name"]
    need_life = 1 / (1 / 16000 - sum(1 / c["adjusted_life_h"] for c in others))
    need = 2000 * (need_life / follower["adjusted_life_h"]) ** 0.3
    (msg,) = d["failures"]
    assert "cam follower" in msg and f"at least {need:,.0f} N" in msg and "now 2,000 N" in msg
    text = runner.invoke(cli, ["life", str(spec)])
    assert text.exit_code == 3 and "below the required 16,000 h" in text.output
    # with that rating the system just reaches the required life
    spec.write_text(LIFE_SPEC.read_text().replace("dynamic_rating_N: 21000", f"dynamic_rating_N: {need * 1.0001:.1f}"))
    d = json.loads(runner.invoke(cli, ["life", str(spec), "--json"]).stdout)
    assert d["feasible"] is True and d["system_life_h"] == pytest.approx(16000, rel=1e-3)


def test_each_component_reports_its_own_load(runner, cli, tmp_path):
    """Two followers whose loads both come from the load history, one a roller (p = 10/3) and one
    a ball bearing (p = 3), and a bearing with a given load: each row holds its own equivalent
    load (Eq 4-12 with its own p) and its own book forms, not the last one computed."""
    from camtool.life.analysis import life_analysis
    from camtool.life.load import equivalent_load
    from camtool.spec import load_spec

    text = LIFE_SPEC.read_text().replace(
        "    - {name: cam follower, kind: roller, dynamic_rating_N: 21000, speed_rpm: 300}\n",
        "    - {name: cam follower, kind: roller, dynamic_rating_N: 21000, speed_rpm: 300}\n"
        "    - {name: ball follower, kind: ball, dynamic_rating_N: 21000, speed_rpm: 300}\n",
    )
    spec = tmp_path / "s.yaml"
    spec.write_text(text)
    d = json.loads(runner.invoke(cli, ["life", str(spec), "--json"]).stdout)
    roller, ball, given = d["components"][:3]
    s = load_spec(spec)
    from camtool.geometry.design import pressure_history
    from camtool.life.analysis import follower_load_history
    from camtool.sizing.selection import size_indexer

    phi = lambda: pressure_history(s.cam)  # noqa: E731
    history = follower_load_history(s, size_indexer(s), 1.2, phi)
    assert roller["equivalent_load_N"] == pytest.approx(equivalent_load(history, 10 / 3), rel=1e-12)
    assert ball["equivalent_load_N"] == pytest.approx(equivalent_load(history, 3.0), rel=1e-12)
    assert roller["equivalent_load_N"] != pytest.approx(ball["equivalent_load_N"], rel=1e-6)
    assert roller["equivalent_load_book"]["eq_4_13_N"] != pytest.approx(ball["equivalent_load_book"]["eq_4_13_N"], rel=1e-6)
    assert given["equivalent_load_N"] == 4000 and given["equivalent_load_book"] is None
    assert life_analysis(s, None, phi).components[0].equivalent_load_N == pytest.approx(roller["equivalent_load_N"])


def test_life_on_a_roller_gear_spec_takes_the_designed_pressure_angle():
    """A roller-gear spec with timing, load and a life section whose follower gives no pressure
    angle: the load history takes the designed cam's (the main rib at the pitch point, Eq 3-38)
    and its roller pitch radius, and says so (issue 'products'); a 0 deg angle given by hand
    gives a smaller load, a 40 deg one a larger (the cam's peaks at 33.5 deg)."""
    import yaml

    from camtool import api

    spec = yaml.safe_load((SPECS / "roller-gear-8stop.yaml").read_text())
    life = yaml.safe_load((SPECS / "rotary-table-life.yaml").read_text())["life"]
    ex1 = yaml.safe_load((SPECS / "book-5.12-ex1.yaml").read_text())
    spec.pop("machining")
    life["follower"] = {}
    life.pop("contact")
    spec.update(timing={"index_time_s": 0.2, "dwell_time_s": 0.4}, load=ex1["load"], life_h=16000, life=life)
    r = api.life(spec)
    d = r.to_dict()
    assert d["load_history_from"] == {"pressure_angle": "the designed roller_gear cam, over the cycle",
                                      "pitch_radius": "cam.roller_pitch_radius_mm"}
    designed = d["components"][0]["equivalent_load_N"]
    loads = []
    for angle in (0.0, 40.0):
        spec["life"]["follower"] = {"pressure_angle_deg": angle}
        loads.append(api.life(spec).to_dict()["components"][0]["equivalent_load_N"])
    assert loads[0] < designed < loads[1]
