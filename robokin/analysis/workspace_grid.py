"""The voxel grid of a workspace: its geometry, and the counts it accumulates in bounded memory.

The grid is axis-aligned in the base frame. Voxel edges lie on integer multiples of the voxel size
(the base origin is a voxel corner), so grids of the same voxel size from different runs line up.
An axis along which the tip never moves (a planar arm's normal) is *flat*: the grid has one layer
there, centred on the plane, and the workspace is measured as an area instead of a volume.

Samples arrive chunk by chunk. A chunk only adds to the dense per-voxel arrays (counts, sums of
manipulability), so memory is the grid's, never the samples'. A batch of chunks run on a worker
comes back as a :class:`Partial`: only the voxels it touched (sparse), plus its running extremes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import RobokinError

__all__ = ["VoxelGrid", "Partial", "Accumulator", "MAX_VOXELS", "grid_for"]

#: The largest grid robokin allocates: 24 bytes a voxel (count, manipulability sum and count), held
#: twice while a batch of chunks is summed, so at most about 400 MB.
MAX_VOXELS = 1 << 23


@dataclass(frozen=True)
class VoxelGrid:
    """An axis-aligned voxel grid in the base frame.

    Attributes:
        origin: lower corner of voxel (0, 0, 0) [m], shape (3,).
        voxel: edge length [m].
        shape: voxels along x, y, z.
        flat: per axis, True where the workspace has no extent (that axis has one layer).
    """

    origin: tuple[float, float, float]
    voxel: float
    shape: tuple[int, int, int]
    flat: tuple[bool, bool, bool]

    @property
    def size(self) -> int:
        """Number of voxels."""
        return self.shape[0] * self.shape[1] * self.shape[2]

    @property
    def dimension(self) -> int:
        """3 for a volume, 2 for an area (one flat axis), 1 or 0 for a curve or a point."""
        return 3 - sum(self.flat)

    @property
    def cell(self) -> float:
        """The measure of one voxel in the workspace's dimension: voxel**dimension [m^d]."""
        return self.voxel ** self.dimension

    def axis_centres(self, axis: int) -> np.ndarray:
        """Voxel centres along one axis [m], shape (shape[axis],)."""
        return self.origin[axis] + (np.arange(self.shape[axis]) + 0.5) * self.voxel

    def centres(self, flat_index: np.ndarray) -> np.ndarray:
        """Centres of the voxels with these linear (C-order) indices [m], shape (M, 3)."""
        ijk = np.unravel_index(np.asarray(flat_index, dtype=np.int64), self.shape)
        return np.stack([self.origin[a] + (ijk[a] + 0.5) * self.voxel for a in range(3)], axis=-1)

    def keys(self, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Linear (C-order) voxel index of each point, shape (N,) int32 (grids stay below 2**31).

        Points are inside the grid by construction (it spans a bound of the reach); a point a
        rounding error outside is put into the edge voxel.
        """
        key = np.zeros(x.shape, dtype=np.int32)
        scaled = np.empty(x.shape)
        inv = 1.0 / self.voxel
        for a, coord in enumerate((x, y, z)):
            n = self.shape[a]
            if n == 1:
                continue
            np.subtract(coord, self.origin[a], out=scaled)
            scaled *= inv
            # coord - origin >= 0 up to rounding, so truncation is floor; the clip catches the rest
            part = scaled.astype(np.int32)
            np.clip(part, 0, n - 1, out=part)
            key *= n
            key += part
        return key


def nice_voxel(length: float) -> float:
    """``length`` rounded down to 1, 2, 2.5 or 5 times a power of ten [m]."""
    if not length > 0 or not math.isfinite(length):
        raise ValueError(f"voxel length must be positive, not {length}")
    exp = math.floor(math.log10(length))
    for m in (5.0, 2.5, 2.0, 1.0):
        if m * 10.0 ** exp <= length * (1 + 1e-12):
            return m * 10.0 ** exp
    return 10.0 ** exp  # pragma: no cover - 1 * 10**exp <= length always


def grid_for(reach_bound: float, voxel: float, flat: tuple[bool, bool, bool],
             layer: tuple[float, float, float]) -> VoxelGrid:
    """The grid that covers the ball of radius ``reach_bound`` around the base origin.

    Args:
        reach_bound: an upper bound of the tip's distance from the base origin [m].
        voxel: the edge length [m].
        flat: axes with no extent; they get one layer centred on ``layer[axis]``.
        layer: the coordinate of each flat axis [m] (ignored for the others).

    Raises:
        RobokinError: the grid would exceed :data:`MAX_VOXELS` (the message suggests a voxel size).
    """
    if not (voxel > 0 and math.isfinite(voxel)):
        raise RobokinError(f"voxel size must be a positive length in metres, not {voxel:g}")
    n = max(1, math.ceil(reach_bound / voxel - 1e-9))
    origin = tuple(layer[a] - voxel / 2 if flat[a] else -n * voxel for a in range(3))
    shape = tuple(1 if flat[a] else 2 * n for a in range(3))
    grid = VoxelGrid(origin, float(voxel), shape, tuple(flat))  # type: ignore[arg-type]
    if grid.size > MAX_VOXELS:
        d = grid.dimension
        smallest = nice_voxel(2 * reach_bound / MAX_VOXELS ** (1 / d)) * 2
        raise RobokinError(f"--voxel {voxel:g} m makes a grid of {grid.size:,} voxels over the reach "
                           f"{reach_bound:.3g} m; the limit is {MAX_VOXELS:,}: choose a voxel of "
                           f"at least {smallest:g} m")
    return grid


@dataclass
class Partial:
    """What a batch of chunks adds: the voxels it touched (sparse) and its extremes.

    Attributes:
        keys: linear voxel indices, sorted, shape (M,) int64.
        counts: samples per voxel, shape (M,) int64.
        m_sum, m_count: sum of manipulability and the number of samples it was computed on, (M,).
        samples: samples in the batch.
        lo, hi: the smallest and largest tip coordinate per axis [m], shape (3,).
        r2_min, r2_max: the smallest and largest squared distance from the base origin [m^2].
    """

    keys: np.ndarray
    counts: np.ndarray
    m_sum: np.ndarray
    m_count: np.ndarray
    samples: int
    lo: np.ndarray
    hi: np.ndarray
    r2_min: float
    r2_max: float


@dataclass
class Accumulator:
    """Dense per-voxel sums and running extremes, filled chunk by chunk or partial by partial."""

    grid: VoxelGrid
    counts: np.ndarray = field(init=False)
    m_sum: np.ndarray = field(init=False)
    m_count: np.ndarray = field(init=False)
    samples: int = 0
    lo: np.ndarray = field(init=False)
    hi: np.ndarray = field(init=False)
    r2_min: float = math.inf
    r2_max: float = -math.inf

    def __post_init__(self) -> None:
        n = self.grid.size
        self.counts = np.zeros(n, dtype=np.int64)
        self.m_sum = np.zeros(n, dtype=np.float64)
        self.m_count = np.zeros(n, dtype=np.int64)
        self.lo = np.full(3, math.inf)
        self.hi = np.full(3, -math.inf)

    def add_points(self, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Count tip positions [m], each shape (N,); returns their voxel keys, shape (N,) int32."""
        from .._jit import KernelRun

        keys = np.empty(len(x), dtype=np.int32)
        ext = np.concatenate([self.lo, self.hi, [self.r2_min, self.r2_max]])
        g = self.grid
        # through KernelRun, as every kernel: a compile says so once and is shared across processes
        KernelRun(True).call("robokin.analysis._grid_kernel", "count_points", x, y, z,
                             np.asarray(g.origin, dtype=float), 1.0 / g.voxel, np.asarray(g.shape, dtype=np.int64),
                             self.counts, keys, ext)
        self.samples += len(keys)
        self.lo[:], self.hi[:] = ext[:3], ext[3:6]
        self.r2_min, self.r2_max = float(ext[6]), float(ext[7])
        return keys

    def add_manipulability(self, keys: np.ndarray, w: np.ndarray) -> None:
        """Add manipulability values ``w`` (shape (M,)) of samples in voxels ``keys``."""
        np.add.at(self.m_sum, keys, w)
        np.add.at(self.m_count, keys, 1)

    def take_partial(self) -> Partial:
        """The touched voxels as a :class:`Partial`; the accumulator is reset to empty."""
        keys = np.flatnonzero(self.counts)
        part = Partial(keys, self.counts[keys].copy(), self.m_sum[keys].copy(), self.m_count[keys].copy(),
                       self.samples, self.lo.copy(), self.hi.copy(), self.r2_min, self.r2_max)
        self.counts[keys] = 0
        self.m_sum[keys] = 0.0
        self.m_count[keys] = 0
        self.samples = 0
        self.lo[:] = math.inf
        self.hi[:] = -math.inf
        self.r2_min, self.r2_max = math.inf, -math.inf
        return part

    def merge(self, part: Partial) -> None:
        """Add a partial (its keys are unique, so plain fancy-index addition is exact)."""
        self.counts[part.keys] += part.counts
        self.m_sum[part.keys] += part.m_sum
        self.m_count[part.keys] += part.m_count
        self.samples += part.samples
        np.minimum(self.lo, part.lo, out=self.lo)
        np.maximum(self.hi, part.hi, out=self.hi)
        self.r2_min = min(self.r2_min, part.r2_min)
        self.r2_max = max(self.r2_max, part.r2_max)
