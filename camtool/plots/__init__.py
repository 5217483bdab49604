"""Figures of results as PNG, JPEG, SVG or PDF, by the file's suffix (needs the `plot` extra:
matplotlib)."""

from __future__ import annotations

from ..errors import BadInput


def pyplot():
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


def figure_format(path) -> str:
    """The format a figure file's suffix asks for; an unknown suffix is bad input (exit 2)."""
    from pathlib import Path

    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise BadInput(f"--plot {path}: write a figure as {', '.join(FORMATS)} (by the file's suffix)")
    return FORMATS[suffix]


def save(fig, path, target=None) -> None:
    """Write `fig` to `path` in the format of `target`'s suffix (the file it becomes; default
    `path` itself)."""
    fig.savefig(path, dpi=120, format=figure_format(target or path))
