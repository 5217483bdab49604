"""Dimensionless motion laws (book 3.1): definitions, registry and characteristic values."""

from ..spec.laws import Param, law_names
from .laws import SHAPES, MotionLaw, get_law, law_of
from .piecewise import Kinematics

__all__ = ["SHAPES", "MotionLaw", "Param", "Kinematics", "get_law", "law_names", "law_of"]
