"""Tangents and fillets against the worked coordinates of book 11.2 example 1."""

import math

import numpy as np
import pytest

from camtool.fitting.circles import common_tangents, fillet_circle_circle, fillet_line_circle
from conftest import printed


def test_common_tangent_example_1():
    """O1 (0, 0) r 69, O2 (57, 12) r 90: tangent point A (-37.600983, 57.854696) (line 4380).

    The book solves y = 1.5386485 x (1/k1 rounded to 8 digits), which moves x by 5e-6; the exact
    tangent point agrees to 1e-5 and to the program word (-37.601, 57.855) of Table 11-3."""
    tangents = common_tangents((0, 0), 69, (57, 12), 90)
    A = [t.a for t in tangents if t.a[0] < 0 and t.a[1] > 0]
    assert len(A) == 1
    assert A[0] == pytest.approx((-37.600983, 57.854696), abs=1e-5)
    assert (round(A[0][0], 3), round(A[0][1], 3)) == (-37.601, 57.855)
    B = [t.b for t in tangents if t.a[0] < 0 and t.a[1] > 0][0]
    assert (round(B[0], 3), round(B[1], 3)) == (7.955, 87.463)  # Table 11-3, block to (7.955, 87.463)
    # the book's intermediate values
    assert printed(12 / 57, "0.2105263")
    assert printed(math.hypot(57, 12), "58.249464")
    theta = math.asin(21 / math.hypot(57, 12))
    assert abs(math.degrees(theta) - 21.132032) < 1e-6  # 21.1320326, printed truncated
    assert printed((math.tan(theta) + 12 / 57) / (1 - 12 / 57 * math.tan(theta)), "0.649921")


def test_tangents_touch_both_circles():
    for internal in (False, True):
        for t in common_tangents((1, 2), 3, (20, -4), 5, internal=internal):
            a, b = np.array(t.a), np.array(t.b)
            assert np.hypot(*(a - (1, 2))) == pytest.approx(3) and np.hypot(*(b - (20, -4))) == pytest.approx(5)
            d = (b - a) / np.hypot(*(b - a))
            assert abs(np.dot(a - (1, 2), d)) < 1e-9 and abs(np.dot(b - (20, -4), d)) < 1e-9  # tangent


def test_fillet_example_1():
    """R 72 inside (0, 0) r 150 and (65, 17) r 93: centre (77.998357, 0.506282), tangent points
    (149.996840, 0.973620) and F (122.564152, -56.043606); the book's hand arithmetic prints
    (77.998354, 0.506728) and F (122.5651, -56.042858), its program words agree to 0.001 mm."""
    fillets = fillet_circle_circle((0, 0), 150, (65, 17), 93, 72, inside1=True, inside2=True)
    f = min(fillets, key=lambda f: abs(f.center[1]))
    assert f.center == pytest.approx((77.998357, 0.506282), abs=5e-7)
    assert f.t1 == pytest.approx((149.996840, 0.973620), abs=5e-7)
    assert f.t2 == pytest.approx((122.564152, -56.043606), abs=5e-7)
    # the program words of Table 11-3 (0.001 mm)
    assert round(f.t1[0], 3) == 149.997 and round(f.t1[1], 3) == 0.974
    assert round(f.t2[0], 3) == 122.564 and round(f.t2[1], 3) == -56.044


def test_fillet_line_circle():
    fillets = fillet_line_circle((0, 0), (1, 0), (10, 5), 3, 2, inside=False)
    assert fillets
    for f in fillets:
        o = np.array(f.center)
        assert abs(abs(o[1]) - 2) < 1e-12  # 2 from the line y = 0
        assert np.hypot(*(o - (10, 5))) == pytest.approx(5)  # r + R from the circle centre
        assert f.t1[1] == pytest.approx(0, abs=1e-12)
