"""``--workspace map.npz``: the voxels of ``robokin workspace --output`` coloured by reachability.

The grid's format is :mod:`robokin.analysis.workspace_output`'s. With a reachability map
(``--dexterous``) a voxel's colour is the share of the tested orientations reached there, from red
(few) to green (all); without one it is how often the sampled tip landed there (log scale, pale
to deep blue). Voxels sit in the frame of the map's base link, so they move with it.
"""

from __future__ import annotations

import os
import zipfile
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["VoxelMap", "VoxelOverlay", "load_voxels", "MAX_VOXELS"]

#: the most voxels drawn (a finer grid is thinned evenly, and the panel says so)
MAX_VOXELS = 200_000


@dataclass(frozen=True, eq=False)
class VoxelMap:
    """What the viewer draws of a workspace grid.

    Attributes:
        centres: (N, 3) voxel centres in the base link's frame [m]; colors: (N, 3) uint8.
        voxel: the voxel's side [m]; base, tip: links; dexterous: colours are reachability shares.
        total: the occupied voxels in the file (N is fewer when thinned).
        other_robot: the robot the map was made for, when it is not this one (else None).
    """

    centres: np.ndarray
    colors: np.ndarray
    voxel: float
    base: str
    tip: str
    dexterous: bool
    total: int
    other_robot: str | None = None


def _ramp(t: np.ndarray, low: tuple[int, int, int], high: tuple[int, int, int]) -> np.ndarray:
    t = np.clip(np.asarray(t, dtype=float), 0.0, 1.0)[:, None]
    return (np.asarray(low) * (1 - t) + np.asarray(high) * t).round().astype(np.uint8)


def load_voxels(path: str | os.PathLike[str], robot: Robot) -> VoxelMap:
    """Read a map written by ``robokin workspace --output`` for ``robot``.

    Raises:
        RobokinError: the file cannot be read, is not such a map, or names a base link this
            robot does not have (one line, naming the file).
    """
    from ..analysis.workspace_output import load_npz

    where = os.fspath(path)
    try:
        data = load_npz(where)
        counts = np.asarray(data["counts"])
        share = np.asarray(data["share"], dtype=float)
        origin = np.asarray(data["origin"], dtype=float).reshape(3)
        voxel = float(data["voxel"])
        base, tip = str(data["base"]), str(data["tip"])
    except FileNotFoundError:
        raise RobokinError(f"{where}: no such file") from None
    except (OSError, ValueError, KeyError, TypeError, EOFError, zipfile.BadZipFile) as exc:
        raise RobokinError(f"{where}: not a workspace map from `robokin workspace --output` ({exc})") from None
    if counts.ndim != 3 or share.shape != counts.shape or not (np.isfinite(voxel) and voxel > 0):
        raise RobokinError(f"{where}: not a workspace map from `robokin workspace --output` (bad grid)")
    for role, link in (("base", base), ("tip", tip)):
        if link not in robot.compiled.link_index:
            raise RobokinError(f"{where}: its {role} link {link!r} is not a link of robot {robot.name!r}")
    made_for = str(data.get("robot", ""))
    index = np.argwhere(counts > 0)
    total = len(index)
    if total > MAX_VOXELS:
        index = index[np.linspace(0, total - 1, MAX_VOXELS).round().astype(int)]
    centres = origin + (index + 0.5) * voxel
    shares = share[tuple(index.T)] if len(index) else np.zeros(0)
    dexterous = bool(np.isfinite(shares).any())
    if dexterous:
        colors = _ramp(np.nan_to_num(shares, nan=0.0), (215, 40, 40), (40, 180, 60))
        colors[~np.isfinite(shares)] = (160, 160, 160)
    else:
        c = np.log1p(counts[tuple(index.T)].astype(float)) if len(index) else np.zeros(0)
        colors = _ramp(c / max(float(c.max()) if len(c) else 1.0, 1e-12), (200, 220, 255), (20, 60, 200))
    return VoxelMap(centres.astype(np.float32), colors, voxel, base, tip, dexterous, total,
                    made_for if made_for != robot.name else None)


class VoxelOverlay:
    """The voxels as a point cloud below the base link's frame node, hidden until shown."""

    def __init__(self, server: Any, scene: Any, voxels: VoxelMap) -> None:
        self.voxels = voxels
        self.node = server.scene.add_point_cloud(
            f"{scene.frame_node(voxels.base)}/workspace", voxels.centres, voxels.colors,
            point_size=voxels.voxel * 0.9, point_shape="square", precision="float32", visible=True)

    def show(self, visible: bool) -> None:
        self.node.visible = visible

    def summary(self) -> str:
        v = self.voxels
        what = "share of orientations reached, red (none) to green (all)" if v.dexterous \
            else "samples per voxel, pale (few) to deep blue (many)"
        thinned = f", {len(v.centres)} drawn" if len(v.centres) < v.total else ""
        other = f" (made for robot {v.other_robot!r})" if v.other_robot else ""
        return f"{v.total} voxels of {v.voxel:g} m{thinned} for tip {v.tip!r} in {v.base!r}{other}; colour: {what}"
