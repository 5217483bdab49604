"""Motion laws against book Tables 3-1 and 3-2, closed forms, and properties of every law."""

import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from camtool.motion import get_law, law_names
from camtool.motion.characteristics import characteristics
from conftest import printed

INF = "inf"

# Table 3-1: law, params, Cv, Am+, Am-, max(v*a), Jm+, Jm-; as printed.
TABLE_3_1 = [
    ("constant_velocity", {}, "1.00", INF, INF, INF, INF, INF),
    ("constant_acceleration", {}, "2.00", "4.00", "-4.00", "8.00", INF, INF),
    ("simple_harmonic", {}, "1.57", "4.93", "-4.93", "3.88", INF, None),
    ("cycloid", {}, "2.00", "6.28", "-6.28", "8.16", "39.5", "-39.5"),
    ("composite_sine", {}, "2.00", "5.13", "-5.13", "8.12", "59.2", "-59.2"),
    ("modified_trapezoid", {"Ta": 1 / 8}, "2.00", "4.89", "-4.89", "8.09", "61.4", "-61.4"),
    ("modified_sine", {"Ta": 1 / 8}, "1.76", "5.53", "-5.53", "5.46", "69.5", "-23.2"),
    ("modified_constant_velocity", {"Ta": 1 / 16, "Tb": 1 / 4}, "1.28", "8.01", "-8.01", "5.73", "201.4", "-67.1"),
    # row 9: Am+ printed 6.13 is a misprint for 6.11 (see test_amt_peak_misprint)
    ("asymmetric_modified_trapezoid", {"m": 2 / 3}, "2.00", "6.11", "-4.07", "10.11", "96.0", "-96.0"),
    ("trapecloid", {}, "2.18", "6.17", "-6.17", "10.84", "77.5", "-77.5"),
]


def _check(value, text):
    if text is None:
        return
    if text == INF:
        assert math.isinf(value)
    else:
        assert printed(value, text), (value, text)


@pytest.mark.parametrize("row", TABLE_3_1, ids=[r[0] for r in TABLE_3_1])
def test_table_3_1(row):
    name, params, Cv, Ap, An, AV, Jp, Jn = row
    c = characteristics(get_law(name, **params))
    _check(c.Cv, Cv)
    _check(c.Am_pos, Ap)
    _check(c.Am_neg, An)
    _check(c.AVmax, AV)
    _check(c.Jm_pos, Jp)
    _check(c.Jm_neg, Jn)


def test_amt_signed_power_factor():
    # Table 3-1 row 9 prints max(v*a) as +10.11 / -6.74
    c = characteristics(get_law("asymmetric_modified_trapezoid"))
    assert printed(c.AVmin, "-6.74")


def test_amt_peak_misprint():
    """Row 9 prints Am+ 6.13; the definition gives 2/(0.4 (1/2 + 1/pi)) = 6.110 (docs/motion-laws.md)."""
    c = characteristics(get_law("asymmetric_modified_trapezoid", m=2 / 3))
    closed_form = 2.0 / (0.4 * (0.5 + 1.0 / math.pi))
    assert c.Am_pos == pytest.approx(closed_form, rel=1e-9)
    assert c.Am_neg == pytest.approx(-2 / 3 * closed_form, rel=1e-9)
    assert not printed(c.Am_pos, "6.13")


def test_trapecloid_construction():
    """Row 10: ramps of 1/8 (Jm/Am = 4 pi), a flat of c = 1/(pi + 2) that closes v(1) = 0, equal
    and opposite peaks (m = 1), and a braking side as strong as the accelerating one."""
    law = get_law("trapecloid")
    c = characteristics(law)
    assert c.Jm_pos / c.Am_pos == pytest.approx(4 * math.pi, rel=1e-9)
    assert c.Am_neg == pytest.approx(-c.Am_pos, rel=1e-9)
    assert c.AVmin == pytest.approx(-c.AVmax, rel=1e-6)
    flat = 1 / (math.pi + 2)
    T = np.array([1 / 8, 1 / 8 + flat / 2, 1 / 8 + flat, 1 / 8 + flat + 1 / 4, 1.0])
    k = law(T)
    np.testing.assert_allclose(k.a[:4], [c.Am_pos, c.Am_pos, c.Am_pos, c.Am_neg], rtol=1e-9)
    assert k.v[-1] == pytest.approx(0.0, abs=1e-12) and k.a[-1] == pytest.approx(0.0, abs=1e-9)
    assert k.S[-1] == pytest.approx(1.0, abs=1e-12)


def test_trapecloid_takes_no_parameter():
    with pytest.raises(ValueError, match="no parameter 'm'"):
        get_law("trapecloid", m=1.0)


# Table 3-2: T25, v25, T50, v50, T75, v75
TABLE_3_2 = [
    ("cycloid", {}, ("0.36763", "1.6736", "0.50000", "2.0000", "0.63237", "1.6736")),
    ("modified_trapezoid", {}, ("0.36384", "1.5565", "0.50000", "2.0000", "0.63616", "1.5565")),
    ("modified_sine", {}, ("0.35078", "1.5101", "0.50000", "1.7596", "0.64922", "1.5101")),
    # Table 3-2's "modified cycloid" is the trapecloid of Table 3-1 row 10
    ("modified_cycloid", {}, ("0.32850", "1.7466", "0.45138", "2.1803", "0.57824", "1.6372")),
]


@pytest.mark.parametrize("name,params,row", TABLE_3_2, ids=[r[0] for r in TABLE_3_2])
def test_table_3_2(name, params, row):
    c = characteristics(get_law(name, **params))
    for value, text in zip((c.T25, c.v25, c.T50, c.v50, c.T75, c.v75), row):
        assert printed(value, text), (value, text)


@pytest.mark.parametrize("F", [0.0, 1 / 3, 0.5, 0.7])
def test_msc_family(F):
    """The catalogue's msc formulas (docs/motion-laws.md): Cv = 1.7596/(1+0.7596F), Am = 5.528/((1-F)(1+0.7596F))."""
    c = characteristics(get_law("msc", F=F))
    assert c.Cv == pytest.approx(1.7596 / (1 + 0.7596 * F), rel=5e-5)
    assert c.Ca == pytest.approx(5.528 / ((1 - F) * (1 + 0.7596 * F)), rel=5e-5)


@pytest.mark.parametrize("F,printed_ratio", [(0.0, "0.9873"), (1 / 3, "0.7878"), (0.5, "0.7155")])
def test_msc_power_ratio(F, printed_ratio):
    """max(v*a)/Am of the msc family (docs/motion-laws.md), used for k in sizing."""
    c = characteristics(get_law("msc", F=F))
    assert printed(c.AVmax / c.Ca, printed_ratio)


def test_msc_zero_is_modified_sine():
    T = np.linspace(0, 1, 1001)
    a, b = get_law("msc", F=0.0)(T), get_law("modified_sine")(T)
    for x, y in zip(a, b):
        np.testing.assert_allclose(x, y, atol=1e-12)


def test_closed_forms():
    """Spot values against textbook closed forms."""
    T = np.linspace(0, 1, 257)
    cyc = get_law("cycloid")(T)
    np.testing.assert_allclose(cyc.S, T - np.sin(2 * np.pi * T) / (2 * np.pi), atol=1e-13)
    shm = get_law("simple_harmonic")(T)
    np.testing.assert_allclose(shm.S, (1 - np.cos(np.pi * T)) / 2, atol=1e-13)
    p = get_law("poly345")(T)
    np.testing.assert_allclose(p.S, 10 * T**3 - 15 * T**4 + 6 * T**5, atol=1e-13)
    q = get_law("poly4567")(T)
    np.testing.assert_allclose(q.S, 35 * T**4 - 84 * T**5 + 70 * T**6 - 20 * T**7, atol=1e-12)
    cs = get_law("composite_sine")(T)
    np.testing.assert_allclose(cs.a, 15 * np.pi / 8 * np.sin(2 * np.pi * T) + 3 * np.pi / 8 * np.sin(6 * np.pi * T), atol=1e-12)


def test_scalar_and_array_agree():
    law = get_law("modified_trapezoid")
    arr = law(np.array([0.1, 0.3]))
    for i, t in enumerate((0.1, 0.3)):
        k = law(t)
        assert float(k.S) == pytest.approx(arr.S[i], abs=1e-15)
        assert np.ndim(k.S) == 0


def test_dwell_outside_unit_interval():
    k = get_law("cycloid")(np.array([-0.5, 1.5]))
    np.testing.assert_array_equal(k.S, [0.0, 1.0])
    np.testing.assert_array_equal(k.v, [0.0, 0.0])


def test_registry_lists_itself():
    names = law_names()
    assert len(names) == len(set(names)) >= 13
    assert get_law("mcv").name == "modified_constant_velocity"  # alias


@pytest.mark.parametrize(
    "name,params,fragment",
    [
        ("nope", {}, "unknown motion law"),
        ("msc", {"G": 1}, "no parameter 'G'"),
        ("msc", {"F": 1.0}, "F must be in [0, 1)"),
        ("modified_sine", {"Ta": "x"}, "must be a number"),
        ("modified_constant_velocity", {"Ta": 0.3, "Tb": 0.2}, "Ta must be < Tb"),
    ],
)
def test_bad_law_parameters(name, params, fragment):
    with pytest.raises(ValueError, match=re.escape(fragment)):
        get_law(name, **params)


# Properties over every law and random admissible parameters ---------------------------------------


def _param_value(p, draw):
    lo = p.low + (p.high - p.low) * 0.02
    hi = p.high - (p.high - p.low) * 0.02
    if p.name == "m":
        lo, hi = 0.2, 3.0
    return draw(st.floats(lo, hi))


@st.composite
def laws(draw):
    from camtool.spec.laws import BY_NAME

    name = draw(st.sampled_from(law_names()))
    defn = BY_NAME[name]
    params = {p.name: _param_value(p, draw) for p in defn.params}
    if name == "modified_constant_velocity" and params["Ta"] >= params["Tb"] * 0.95:
        params["Ta"] = params["Tb"] * draw(st.floats(0.05, 0.9))
    return get_law(name, **params)


@settings(max_examples=60, deadline=None)
@given(laws())
def test_boundary_conditions(law):
    k = law(np.array([0.0, 1.0]))
    assert k.S[0] == pytest.approx(0.0, abs=1e-12)
    assert k.S[1] == pytest.approx(1.0, abs=1e-12)
    if law.definition.continuity >= 2:  # v and a vanish at both ends
        first, last = law.curve.limits(0)[0], law.curve.limits(len(law.curve.segments) - 1)[1]
        for end in (first, last):
            assert end.v == pytest.approx(0.0, abs=1e-9)
            assert end.a == pytest.approx(0.0, abs=1e-9)


@settings(max_examples=60, deadline=None)
@given(laws())
def test_continuity_where_claimed(law):
    """S, v, a (up to the law's declared order) agree on both sides of every boundary,
    the dwells before T=0 and after T=1 included."""
    curve = law.curve
    n = len(curve.segments)
    limits = [curve.limits(k) for k in range(n)]
    dwell0 = (0.0, 0.0, 0.0, 0.0)
    dwell1 = (1.0, 0.0, 0.0, 0.0)
    lefts = [dwell0] + [tuple(lim[1]) for lim in limits]
    rights = [tuple(lim[0]) for lim in limits] + [dwell1]
    scale = max(1.0, max(abs(x) for side in lefts + rights for x in side))
    for left, right in zip(lefts, rights):
        for order in range(law.definition.continuity + 1):
            assert left[order] == pytest.approx(right[order], abs=1e-9 * scale), (order, left, right)


@settings(max_examples=60, deadline=None)
@given(laws())
def test_monotonic_displacement(law):
    T = np.linspace(0, 1, 4001)
    k = law(T)
    assert np.all(k.v >= -1e-12)
    assert np.all(np.diff(k.S) >= -1e-12)


@settings(max_examples=40, deadline=None)
@given(laws())
def test_derivatives_consistent(law):
    """v, a, j are the derivatives of S, v, a (central differences inside each segment)."""
    h = 1e-6
    for seg in law.curve.segments:
        t = np.linspace(seg.t0, seg.t1, 9)[1:-1]
        t = t[(t - h > seg.t0) & (t + h < seg.t1)]
        if t.size == 0:
            continue
        lo, hi, mid = law(t - h), law(t + h), law(t)
        for order in range(3):
            numeric = (hi[order] - lo[order]) / (2 * h)
            scale = max(1.0, float(np.max(np.abs(mid[order + 1]))))
            np.testing.assert_allclose(numeric, mid[order + 1], atol=1e-5 * scale * max(1.0, scale))


def test_regression_last_segment_end_rounds_below_one():
    """The last breakpoint of AMT(m) is 1 - 1e-16 for some m; T = 1 must still give S = 1."""
    law = get_law("asymmetric_modified_trapezoid", m=0.7432459968881748)
    assert law.curve.segments[-1].t1 < 1.0
    assert float(law(1.0).S) == pytest.approx(1.0, abs=1e-12)


def test_a_parameter_called_name_is_just_unknown():
    """get_law's own argument cannot be hit by a law parameter of the same name (fuzz seed 959)."""
    with pytest.raises(ValueError, match="has no parameter 'name'"):
        get_law("modified_sine", name=1)


def test_every_law_of_the_vocabulary_has_a_shape():
    """The spec validates a motion section against its vocabulary (spec/laws.py); motion gives
    every one of those laws a shape, and no other."""
    from camtool.motion.laws import SHAPES
    from camtool.spec.laws import TERMS

    assert set(SHAPES) == {t.name for t in TERMS}
