"""Life factor Cd (Table 5-1) from the roller life law L ~ (C/P)^(10/3) (Eq 4-1)."""

import numpy as np
import pytest

from camtool.sizing.life_factor import life_factor
from conftest import printed

TABLE_5_1 = [(8000, "1.00"), (12000, "1.13"), (16000, "1.23"), (20000, "1.32"), (30000, "1.49"),
             (40000, "1.62"), (60000, "1.83"), (80000, "2.00")]


@pytest.mark.parametrize("hours,text", TABLE_5_1)
def test_table_5_1(hours, text):
    assert printed(float(life_factor(hours)), text)


def test_vectorised_and_consistent_with_life_law():
    L = np.array([8000.0, 16000.0])
    Cd = life_factor(L)
    # carrying torque M for L hours = carrying M*Cd for 8000 h: (Cd)^(10/3) = L/8000
    np.testing.assert_allclose(Cd ** (10 / 3), L / 8000)
