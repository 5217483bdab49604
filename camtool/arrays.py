"""The array types of the core's signatures. The core is vectorised over angle arrays: a function
of the cam angle, the time or a load takes one value or an array of them and gives the same."""

from __future__ import annotations

from typing import Union

import numpy as np

#: One value or an array of values (a float in, a float or a 0-d array out).
Floats = Union[float, np.ndarray]
