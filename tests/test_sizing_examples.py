"""Book 5.12 examples 1-6 in SI (docs/sizing.md), selection and book comparison."""

import json

import pytest

from camtool.sizing.selection import size_indexer
from camtool.spec import load_spec
from conftest import SPECS, printed

# 5.12 examples in SI (docs/sizing.md): J_T, alpha_max, M_J, M_F, M_L, M_D, M_P, Cd, M_V, k, M_1, M_e, P [W]
# (M_1 and M_e with the Ja of the book's size).
SI = {
    1: (1.92875, 157.118, 303.04, 0.165, 0, 303.21, 14.0, 1.2311, 373.29, 0.6303, 2.117, 192.5, 1200),
    2: (4.44224, 50.345, 223.65, 0.972, 0, 224.62, 10.83, 1.2311, 276.54, 0.8586, 0.196, 193.7, 1014),
    3: (2.00582, 176.757, 354.54, 1.513, 0, 356.06, 0, 1.1293, 402.11, 0.7878, 2.381, 283.3, 2119),
    4: (1.92180, 50.345, 96.75, 0, 13.293, 110.05, 13.29, 1.2311, 135.48, 0.8586, 0.678, 104.0, 545),
    5: (8.54792, 20.787, 177.68, 0, 21.588, 199.27, 0, 1.0, 199.27, 0.7878, 0.301, 170.5, 536),
    6: (10.69609, 27.136, 290.24, 0, 32.337, 322.58, 32.34, 1.2311, 397.14, 0.7405, 0.281, 257.8, 675),
}
BOOK_SIZE = {1: "130P", 2: "105P", 3: "130P", 4: "130P", 5: "130P", 6: "130P"}


def sized(n, fix_size=None):
    spec = load_spec(SPECS / f"book-5.12-ex{n}.yaml")
    if fix_size:
        spec.indexer.size = fix_size
    return spec, size_indexer(spec)


def close(value, expected, rel=0.002, abs_=0.002):
    return abs(value - expected) <= max(rel * abs(expected), abs_)


@pytest.mark.parametrize("n", sorted(SI))
def test_si_values(n):
    _, r = sized(n, BOOK_SIZE[n])
    J, alpha, MJ, MF, ML, MD, MP, Cd, MV, k, M1, Me, P = SI[n]
    t = r.torques
    got = (r.inertia_kgm2, r.alpha_max_rad_s2, t.inertia, t.friction, t.external, t.dynamic, t.dwell,
           r.life_factor, t.design, r.coefficients.k, t.internal_inertia, t.input_peak, r.power_W)
    names = ("J_T", "alpha", "M_J", "M_F", "M_L", "M_D", "M_P", "Cd", "M_V", "k", "M_1", "M_e", "P")
    for name, value, expected in zip(names, got, SI[n]):
        assert close(value, expected), (n, name, value, expected)


def test_example_2_book_inertia_variant():
    """With the book's ring (De^2 - Di^2)/8 the total is the printed 3.77 (SI table row 2, book J_T)."""
    from camtool.sizing.book import book_inertia

    spec, _ = sized(2)
    J_book, ring = book_inertia(spec.load)
    assert ring and close(J_book, 3.76646, rel=2e-4)


@pytest.mark.parametrize("n", [1, 2, 3])
def test_selects_book_size(n):
    _, r = sized(n)
    assert r.selection.size == BOOK_SIZE[n]
    assert r.selection.margin >= 1.0
    assert r.feasible


def test_designations():
    assert sized(1)[1].selection.designation == "CF3 130P-6-150"
    assert sized(6, "130P")[1].selection.designation == "CF3 H45-130P-60"


# The book's printed numbers, reproduced by repeating the book's arithmetic (sizing/book.py).
# A few differ for reasons recorded in each spec's reference.notes:
KNOWN = {
    (1, "P_kW"): "book uses n_e = 60 r/min (rounded), exact 59.5",
    (3, "P_kW"): "book uses n_e = 71 r/min, exact 71.43",
    (5, "M_D"): "book rounds M_L = 21.5875 to 21.6 before adding",
    (5, "M_V"): "book rounds M_L = 21.5875 to 21.6 before adding",
    (5, "M_e"): "book rounds M_L = 21.5875 to 21.6 before adding",
    (6, "M_e"): "book's 64.2 needs Cv = 1.75; its printed Cv is 1.76",
    (6, "P_kW"): "follows from the book's M_e = 64.2",
}


@pytest.mark.parametrize("n", sorted(SI))
def test_book_method_reproduces_printed_values(n):
    spec, r = sized(n)
    q = r.book_comparison["quantities"]
    for key, entry in q.items():
        if entry["printed"] is None:
            continue
        text = f"{entry['printed']}"
        if (n, key) in KNOWN:
            assert not printed(entry["book_method"], text)
            assert entry["book_method"] == pytest.approx(entry["printed"], rel=0.01), key
        else:
            # the book adds values it has already rounded (example 5: M_D = 17.75 + 21.6 = 39.35),
            # so its last printed digit may be one unit off the unrounded arithmetic
            digits = len(text.split(".")[1]) if "." in text else 0
            assert abs(entry["book_method"] - entry["printed"]) <= 10.0**-digits + 1e-9, (n, key, entry["book_method"])


@pytest.mark.parametrize("n", sorted(SI))
def test_book_inertia_as_printed(n):
    """The book's J_T (its ring variant in example 2) to one unit of its last printed digit:
    the book sums parts it has already rounded (example 5: 6.05 + 2.38 + 0.11 = 8.54)."""
    _, r = sized(n)
    J = r.book_comparison["book_inertia_kgm2"]
    text = f"{J['printed']}"
    digits = len(text.split(".")[1])
    assert abs(J["computed"] - J["printed"]) <= 10.0**-digits, (J, text)


def test_book_inertia_torque_is_daNm():
    """docs/errata.md: the book's M_J values are the SI M_J / 10."""
    for n in (1, 3, 4, 5, 6):  # example 2's book J_T uses the ring variant
        _, r = sized(n)
        q = r.book_comparison["quantities"]["M_J"]
        assert q["book_method"] == pytest.approx(q["camtool"] / 10, rel=0.01)
    assert "daN*m" in q["reason"]


def test_half_turn_reason_only_for_6_and_8_stops():
    assert "half a revolution" in sized(1)[1].book_comparison["quantities"]["M_e"]["reason"]
    assert "half a revolution" not in sized(3)[1].book_comparison["quantities"]["M_e"]["reason"]
    assert "(D^2 - d^2)/8" in sized(2)[1].book_comparison["quantities"]["M_J"]["reason"]


JSON_KEYS = {
    "input_angle_deg", "index_rate_per_min", "input_speed_rpm", "Cv", "Ca", "k", "omega_max_rad_s",
    "alpha_max_rad_s2", "inertia_kgm2", "life_factor", "torque_Nm", "power_W", "selection", "book_comparison",
    "warnings",
}
TORQUE_KEYS = {"inertia", "friction", "external", "dynamic", "dwell", "design", "internal_inertia", "input_peak"}


def test_cli_json(runner, cli):
    r = runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex1.yaml"), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert JSON_KEYS <= set(d)
    assert set(d["torque_Nm"]) == TORQUE_KEYS
    assert set(d["selection"]) >= {"designation", "size", "rated_torque_Nm", "margin"}
    assert d["selection"]["designation"] == "CF3 130P-6-150"
    assert d["index_rate_per_min"] == pytest.approx(150 / (6 * 0.21))
    assert d["input_speed_rpm"] == pytest.approx(150 / (6 * 0.21) / 2)
    assert d["power_W"] == pytest.approx(1200, rel=0.002)
    assert set(d["book_comparison"]["quantities"]) == {"M_J", "M_D", "M_V", "M_e", "P_kW"}
    assert any("0.294" in w for w in d["warnings"])  # example 1's t2 is 0.29 against 0.294


def test_cli_table(runner, cli):
    r = runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex2.yaml")])
    assert r.exit_code == 0, r.output
    assert "CF3 105P-1-300" in r.output and "book printed" in r.output


def test_estimated_catalogue_is_stated(runner, cli):
    r = runner.invoke(cli, ["size", "--help"])
    assert "ESTIMATED" in r.output
    d = json.loads(runner.invoke(cli, ["size", str(SPECS / "book-5.12-ex3.yaml"), "--json"]).stdout)
    assert any("estimates, not vendor data" in w for w in d["warnings"])


@pytest.mark.parametrize("example", [4, 5, 6])
def test_where_camtool_picks_another_size_than_the_book_it_says_why(example):
    """Examples 4-6 select a smaller size than the book's 130P (issue 'products'): the reason
    gives the book's size's rating against camtool's M_V, and the choice is the smallest size
    of the catalogue that carries M_V at the index rate (the next smaller one does not)."""
    from camtool import api

    r = api.size(SPECS / f"book-5.12-ex{example}.yaml")
    bc, s = r.to_dict()["book_comparison"], r.sizing
    assert bc["book_size"] == "130P" and bc["camtool_size"] != "130P"
    assert bc["size_reason"].startswith("the book's 130P carries M_V") and f"but {bc['camtool_size']} is the smallest" in bc["size_reason"]
    cat, rate, M_V = s.catalogue, s.cycle.index_rate_per_min, s.torques.design
    sizes = sorted(cat.sizes, key=lambda z: z.center_distance_mm)
    k = [z.size for z in sizes].index(bc["camtool_size"])
    assert cat.rated_torque(sizes[k], rate) >= M_V
    assert k == 0 or cat.rated_torque(sizes[k - 1], rate) < M_V or sizes[k - 1].static_torque_Nm < s.torques.dwell
