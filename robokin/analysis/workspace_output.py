"""A workspace as JSON-ready figures and as an ``.npz`` voxel grid (written atomically).

The ``.npz`` holds, for a grid of shape (nx, ny, nz) (C order; voxel (i, j, k) has its centre at
``origin + (i + 1/2, j + 1/2, k + 1/2) * voxel``; a flat axis has one layer):

    counts            (nx, ny, nz) int64    samples per voxel
    share             (nx, ny, nz) float64  share of the orientations reached (NaN: not tested
                                            or no map)
    manipulability    (nx, ny, nz) float64  mean Yoshikawa measure (NaN: not computed there)
    manipulability_samples (nx, ny, nz) int64  samples the mean is over
    origin (3,) [m], voxel () [m], flat (3,) bool, x, y, z: voxel centres per axis [m]
    orientations      (K, 3, 3)             the tested R_base_tip (K = 0 without a map)
    bounds_min, bounds_max (3,) [m], reach (2,) = (min, max) [m], samples, random_state,
    volume, volume_uncertainty, dexterous_volume (NaN without a map), robot, tip, base (strings)
"""

from __future__ import annotations

import io
import math
import os
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .workspace import Workspace

__all__ = ["summary_dict", "save_npz", "load_npz"]


def summary_dict(ws: Workspace) -> dict[str, Any]:
    """The contract's fields (robot, tip, samples, voxel, bounds, reach, volume, dexterous_volume)
    followed by the extras: base, seed, dimension, area, uncertainties, voxel counts, notes."""
    out: dict[str, Any] = {
        "robot": ws.robot, "tip": ws.tip, "samples": ws.samples, "voxel": ws.voxel,
        "bounds": {"min": ws.bounds_min.tolist(), "max": ws.bounds_max.tolist()},
        "reach": {"max": ws.reach_max, "min": ws.reach_min},
        "volume": ws.volume,
        "dexterous_volume": ws.dexterous_volume,
        "base": ws.base,
        "random_state": ws.random_state,
        "dimension": ws.dimension,
    }
    if ws.colliding_samples is not None:
        out["colliding_samples"] = ws.colliding_samples
    m = ws.reachable
    unit = "area" if ws.area is not None else "volume"
    if ws.area is not None:
        out["area"] = ws.area
    out[f"{unit}_uncertainty"] = m.uncertainty if (ws.area is not None or ws.dimension == 3) else 0.0
    out["more_samples_would_change_it"] = bool(m.more_samples_would_change_it)
    out["voxels"] = {"occupied": m.voxels, "boundary": m.boundary, "unseen_estimate": m.unseen,
                     "grid": list(ws.grid.shape), "origin": list(ws.grid.origin), "flat": list(ws.grid.flat)}
    if ws.dexterous is not None and ws.share is not None and ws.orientations is not None:
        d = ws.dexterous
        if ws.area is not None:
            out["dexterous_area"] = d.value
        out[f"dexterous_{unit}_uncertainty"] = d.uncertainty if (ws.area is not None or ws.dimension == 3) else 0.0
        tested = ws.share[np.isfinite(ws.share)]
        out["orientations"] = len(ws.orientations)
        out["dexterous_voxels"] = d.voxels
        out["mean_share"] = float(tested.mean()) if tested.size else None
    out["position_rank"] = ws.position_rank
    out["rotation_rank"] = ws.rotation_rank
    out["notes"] = list(ws.notes)
    return out


def save_npz(ws: Workspace, path: str | os.PathLike[str], protect: Iterable[str | os.PathLike[str]] = ()) -> None:
    """Write the grid (see the module docstring) to ``path`` atomically; ``.npz`` is appended by
    numpy only when missing, so the name is used as given."""
    from ..io.atomic import atomic_write_bytes

    g = ws.grid
    share = ws.share if ws.share is not None else np.full(g.shape, np.nan)
    oris = ws.orientations if ws.orientations is not None else np.zeros((0, 3, 3))
    dex = ws.dexterous_volume
    arrays = {
        "counts": ws.counts, "share": share, "manipulability": ws.manipulability,
        "manipulability_samples": ws.manipulability_count,
        "origin": np.asarray(g.origin), "voxel": np.float64(g.voxel), "flat": np.asarray(g.flat),
        "x": g.axis_centres(0), "y": g.axis_centres(1), "z": g.axis_centres(2),
        "orientations": oris, "bounds_min": ws.bounds_min, "bounds_max": ws.bounds_max,
        "reach": np.array([ws.reach_min, ws.reach_max]), "samples": np.int64(ws.samples),
        "random_state": np.int64(ws.random_state), "volume": np.float64(ws.reachable.value),
        "volume_uncertainty": np.float64(ws.reachable.uncertainty),
        "dexterous_volume": np.float64(math.nan if dex is None else ws.dexterous.value),  # type: ignore[union-attr]
        "robot": np.str_(ws.robot), "tip": np.str_(ws.tip), "base": np.str_(ws.base),
    }
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    atomic_write_bytes(path, buffer.getvalue(), protect=protect)


def load_npz(path: str | os.PathLike[str]) -> dict[str, np.ndarray]:
    """The arrays of a written grid (no pickled objects are read)."""
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}
