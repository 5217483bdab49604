"""Figures of results as PNG, JPEG, SVG or PDF, by the file's suffix (needs the `plot` extra:
matplotlib)."""

from __future__ import annotations

import os
from typing import Any

from ..errors import BadInput


def pyplot() -> Any:
    """matplotlib.pyplot with the file-only Agg backend, or a clear message if it is missing."""
    try:
        import matplotlib
    except ImportError:
        raise BadInput("--plot needs matplotlib: pip install 'camtool[plot]'") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


#: Figure formats by file suffix: what matplotlib's Agg backend writes.
FORMATS = {".png": "png", ".jpg": "jpeg", ".jpeg": "jpeg", ".svg": "svg", ".pdf": "pdf"}


def figure_format(path: str | os.PathLike[str]) -> str:
    """The format a figure file's suffix asks for, once matplotlib is known to be there; an
    unknown suffix or a missing matplotlib is bad input (exit 2), found before any work."""
    from pathlib import Path

    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS and str(path) not in ("-", "/dev/stdout"):
        raise BadInput(f"--plot {path}: write a figure as {', '.join(FORMATS)} (by the file's suffix)")
    pyplot()
    return FORMATS.get(suffix, "png")


def render(fig: Any, fmt: str) -> bytes:
    """The figure as a file's bytes in format `fmt` (`figure_format`), and the figure closed."""
    import io

    buf = io.BytesIO()
    fig.savefig(buf, dpi=120, format=fmt)
    pyplot().close(fig)
    return buf.getvalue()
