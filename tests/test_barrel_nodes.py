"""Cylindrical-cam node table of book 11.1 (Table 11-1): arc correction,
pulses, exact closure, chord steps and width gains."""

import pytest

from camtool.motion import get_law
from camtool.nc.barrel_nodes import arc_width_gain, cam_curve_nodes, chord_step_deg, groove_of, width_gain
from camtool.spec.load import load_spec
from conftest import SPECS, printed

_BOOK = load_spec(SPECS / "book-11.1-barrel-cam.yaml")
BOOK_CAM = groove_of(_BOOK.cam, _BOOK.machining.barrel)  # lift 2 x 158.366 sin 10 deg = 55 mm, 80 deg, 18 stops
LAW = get_law("simple_harmonic")


@pytest.fixture(scope="module")
def table():
    # the cam curve starts at D1: x = -21.50 mm after the entry grooves, table at -360 deg
    return {r["node"]: r for r in cam_curve_nodes(BOOK_CAM, LAW, x_start_mm=-21.50, table_start_deg=-360).rows}


# Table 11-1 (line 4093): phi, S, dy, y_lin, y_lin + dy, X, Y, table angle, X pulses, table pulses, dX, dY
ROWS = {
    "D39": ("-38", "25.34", "2.39", "49.74", "52.13", "-46.84", "-52.13", "-399.83", -4684, -31986, None, None),
    "D40": ("-39", "26.42", "2.40", "51.05", "53.45", "-47.92", "-53.45", "-400.84", -4792, -32067, -108, -81),
    "E1": ("-40", "27.5", "2.41", "52.36", "54.77", "-49.00", "-54.77", "-401.84", -4900, -32147, -108, -80),
    # E40's printed dX is -2 because the book's E39 is wrong (see test_table_11_1_E39_misprint)
    "E40": ("-79", "54.98", "0", "103.41", "103.41", "-76.48", "-103.41", "-439", -7648, -35120, -6, -79),
}
# the book numbers the second half E1 ... E40 (our D41 ... D80)
OURS = {"D39": "D39", "D40": "D40", "E1": "D41", "E40": "D80"}


@pytest.mark.parametrize("book_node", list(ROWS))
def test_table_11_1_rows(table, book_node):
    r = table[OURS[book_node]]
    phi, S, dy, ylin, ycorr, x, y, ang, xp, tp, dxp, dtp = ROWS[book_node]
    assert printed(r["phi_deg"], phi)
    assert printed(r["lift_mm"], S) and printed(r["dy_mm"], dy)  # magnitudes, as the table prints them
    assert printed(r["y_lin_mm"], ylin) and printed(r["y_corr_mm"], ycorr)
    assert printed(r["x_mm"], x) and printed(r["y_mm"], y) and printed(r["table_deg"], ang)
    assert (r["x_pulses"], r["table_pulses"]) == (xp, tp)
    if dxp is not None:
        assert (r["dx_pulses"], r["dtable_pulses"]) == (dxp, dtp)


def test_table_11_1_E39_misprint(table):
    """The book prints E39 (phi = -78 deg) with S = -54.96, X = -76.46, -7646 pulses, and so E40's
    dX = -2. The law gives S = 27.5 (1 - cos(pi 78/80)) = 54.915: X = -76.42, -7642 pulses, dX at
    E40 = -6. Its own neighbours agree with the law (E2: 28.58, E40: 54.98). docs/errata.md."""
    import math

    r = table["D79"]
    h0 = 2.0 * 158.366 * math.sin(math.radians(10.0))  # the cam's lift, 55 mm to 0.0001 mm
    assert r["lift_mm"] == pytest.approx(h0 / 2 * (1 - math.cos(math.pi * 78 / 80)), abs=1e-9)
    assert printed(r["lift_mm"], "54.92") and not printed(r["lift_mm"], "54.96")
    assert r["x_pulses"] == -7642 and table["D80"]["dx_pulses"] == -6
    assert printed(table["D42"]["lift_mm"], "28.58")  # E2


def test_closure_of_the_cam_segment():
    """11.1.7 item 1: the cam curve's increments add up exactly to 5500 X and 6400 rotary pulses,
    and no block is off its ideal increment by more than one count."""
    t = cam_curve_nodes(BOOK_CAM, LAW, x_start_mm=-21.50, table_start_deg=-360)
    assert t.x_pulses_total == -5500 and t.table_pulses_total == -6400
    rows = t.rows
    assert sum(r["dx_pulses"] for r in rows) == -5500 and sum(r["dtable_pulses"] for r in rows) == -6400
    for a, b in zip(rows, rows[1:]):
        ideal_x = (b["x_mm"] - a["x_mm"]) / 0.01
        ideal_t = (b["table_deg"] - a["table_deg"]) * 80
        assert abs(b["dx_pulses"] - ideal_x) <= 1 and abs(b["dtable_pulses"] - ideal_t) <= 1


def test_chord_steps():
    """11.1.6 (2): R96 and R44 at 0.02 mm give 2.34 and 3.46 deg."""
    assert printed(chord_step_deg(96, 0.02), "2.34")
    assert printed(chord_step_deg(44, 0.02), "3.46")


def test_width_gains():
    """Eq 11-3, 11-4: 0.014 mm at phi = 40 deg for 0.02 mm (groove bottom 118 mm); arc point at
    137.809 deg: 0.015 mm; full 0.02 mm at the ends of the curve."""
    assert printed(float(width_gain(40, 0.02, BOOK_CAM, LAW, 118)), "0.014")
    assert float(width_gain(0, 0.02, BOOK_CAM, LAW, 118)) == pytest.approx(0.02)
    assert printed(float(arc_width_gain(137.809, 0.02)), "0.015")
