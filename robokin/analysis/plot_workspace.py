"""A picture of a workspace's voxel grid: three orthogonal projections (one view for a planar arm).

Each panel looks along one base axis and shows, for every line of voxels along it, the best
value on the line: the largest reachability share (``color="share"``), the largest mean
manipulability (``"manipulability"``), or the total number of samples on a log scale
(``"count"``). Empty lines are blank. The base origin is marked with a black cross, the axes are
in metres with equal scaling, and the colour bar names what the colour means.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError
from ._plot import new_figure, save_figure

if TYPE_CHECKING:
    from .workspace import Workspace

__all__ = ["plot_workspace", "projection"]

_COLORS = ("auto", "share", "manipulability", "count")
_LABELS = {"share": "reachability: share of orientations reached (max along the view)",
           "manipulability": "mean manipulability (max along the view)",
           "count": "samples (sum along the view)"}


def _values(ws: Workspace, color: str) -> np.ndarray:
    if color == "share":
        if ws.share is None:
            raise RobokinError("colour by share needs the reachability map: add --dexterous")
        return ws.share
    if color == "manipulability":
        return ws.manipulability
    return np.where(ws.counts > 0, ws.counts.astype(float), np.nan)


def projection(values: np.ndarray, axis: int, how: str) -> np.ndarray:
    """Collapse ``values`` (nx, ny, nz; NaN = empty) along ``axis``: ``"max"`` or ``"sum"``;
    lines that are all NaN stay NaN."""
    empty = np.all(np.isnan(values), axis=axis)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        out = np.nansum(values, axis=axis) if how == "sum" else np.nanmax(values, axis=axis)
    out = out.astype(float)
    out[empty] = np.nan
    return out


def plot_workspace(ws: Workspace, path: str | os.PathLike[str], *, color: str = "auto",
                   protect: Iterable[str | os.PathLike[str]] = ()) -> Any:
    """Draw the workspace grid to ``path`` (.png or .svg), written atomically.

    Args:
        color: ``"share"``, ``"manipulability"``, ``"count"``, or ``"auto"`` (share when the map
            was computed, else manipulability when it was, else count).

    Returns:
        The matplotlib Figure (one axes per view, then the colour bar).
    """
    from matplotlib.colors import LogNorm

    if color not in _COLORS:
        raise RobokinError(f"unknown colour {color!r}; choose one of {', '.join(_COLORS)}")
    if color == "auto":
        color = ("share" if ws.share is not None
                 else "manipulability" if np.any(ws.manipulability_count > 0) else "count")
    values = _values(ws, color)
    g = ws.grid
    # (looking along, horizontal axis, vertical axis, title)
    views = [(2, 0, 1, "top (along z)"), (1, 0, 2, "front (along y)"), (0, 1, 2, "side (along x)")]
    if g.dimension == 2:
        flat = g.flat.index(True)
        views = [v for v in views if v[0] == flat]
    fig = new_figure(5.2 * len(views) + 0.8, 5.0)
    axes = fig.subplots(1, len(views), squeeze=False)[0]
    finite = values[np.isfinite(values)]
    norm = None
    vmin, vmax = (0.0, 1.0) if color == "share" else (
        (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0))
    if color == "count" and finite.size:
        norm = LogNorm(vmin=max(vmin, 1.0), vmax=max(vmax * 1.0 if vmax > 0 else 1.0, 1.0) * (1 + 1e-9))
    image = None
    for ax, (along, h, v, title) in zip(axes, views):
        img = projection(values, along, "sum" if color == "count" else "max")
        # img is indexed [h, v] (after dropping `along`, axes keep their order)
        if h > v:
            img = img.T
        lo = np.asarray(g.origin)
        hi = lo + np.asarray(g.shape) * g.voxel
        image = ax.imshow(img.T, origin="lower", extent=(lo[h], hi[h], lo[v], hi[v]), cmap="viridis",
                          interpolation="nearest", vmin=None if norm else vmin, vmax=None if norm else vmax,
                          norm=norm)
        ax.plot([0.0], [0.0], marker="+", color="black", markersize=14, markeredgewidth=2, linestyle="none",
                label="base origin")
        ax.set_xlabel(f"{'xyz'[h]} [m]")
        ax.set_ylabel(f"{'xyz'[v]} [m]")
        ax.set_aspect("equal")
        ax.set_title(title if g.dimension == 3 else f"plane {'xyz'[h]}{'xyz'[v]}")
        pad = g.voxel
        bmin, bmax = ws.bounds_min, ws.bounds_max
        if np.all(np.isfinite([bmin[h], bmax[h], bmin[v], bmax[v]])):
            ax.set_xlim(min(bmin[h], 0.0) - pad, max(bmax[h], 0.0) + pad)
            ax.set_ylim(min(bmin[v], 0.0) - pad, max(bmax[v], 0.0) + pad)
        ax.grid(True, linewidth=0.3, alpha=0.5)
    axes[0].legend(loc="upper left", fontsize="small")
    if image is not None:
        label = _LABELS[color] if g.dimension == 3 else _LABELS[color].split(" (")[0]
        fig.colorbar(image, ax=list(axes), shrink=0.85, label=label)
    unit, value = ("area", ws.area) if ws.area is not None else ("volume", ws.volume)
    power = "m²" if unit == "area" else "m³"
    dexterous = ""
    if ws.dexterous is not None:
        d_value = ws.dexterous.value if unit == "area" else ws.dexterous_volume
        dexterous = f", dexterous {d_value:.3g} ± {ws.dexterous.uncertainty:.2g} {power}"
    fig.suptitle(f"{ws.robot}: workspace of {ws.tip} in {ws.base}\n{ws.samples:,} samples, voxel {ws.voxel:g} m, "
                 f"{unit} {value:.4g} ± {ws.reachable.uncertainty:.2g} {power}{dexterous}", fontsize="medium")
    save_figure(fig, path, protect=protect)
    return fig
