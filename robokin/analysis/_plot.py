"""Shared plotting plumbing: a headless matplotlib figure (Agg, no pyplot state) saved atomically."""

from __future__ import annotations

import io
import os
from collections.abc import Iterable
from typing import Any

from ..errors import RobokinError

__all__ = ["new_figure", "save_figure", "FORMATS"]

#: file suffix -> matplotlib format
FORMATS = {".png": "png", ".svg": "svg"}


def _format_of(path: str | os.PathLike[str]) -> str:
    suffix = os.path.splitext(os.fspath(path))[1].lower()
    if suffix not in FORMATS:
        raise RobokinError(f"{os.fspath(path)}: a picture must be .png or .svg, not {suffix or 'no suffix'!r}")
    return FORMATS[suffix]


def new_figure(width: float, height: float) -> Any:
    """A matplotlib Figure on the Agg canvas (headless; no global pyplot state), size in inches."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def save_figure(fig: Any, path: str | os.PathLike[str], protect: Iterable[str | os.PathLike[str]] = (),
                dpi: int = 150) -> None:
    """Render ``fig`` as PNG or SVG (by the suffix of ``path``) and write it atomically."""
    from ..io.atomic import atomic_write_bytes

    fmt = _format_of(path)
    buffer = io.BytesIO()
    # a fixed SVG hash salt and no date keep the same picture byte-for-byte the same file; SVG
    # text stays text (searchable, smaller) instead of glyph outlines
    metadata = {"Date": None} if fmt == "svg" else {"Software": None}
    import matplotlib

    with matplotlib.rc_context({"svg.hashsalt": "robokin", "svg.fonttype": "none"}):
        fig.savefig(buffer, format=fmt, dpi=dpi, metadata=metadata)
    atomic_write_bytes(path, buffer.getvalue(), protect=protect)
