"""NC dialect writers: each formats a dialect-neutral Program (base.py)."""

from . import bk211, fanuc  # noqa: F401  (each registers its dialect)
from .base import DIALECTS

__all__ = ["DIALECTS"]
