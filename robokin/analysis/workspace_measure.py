"""The volume (or area) of a voxel set, with an uncertainty, and an estimate of what sampling missed.

A voxel holding a sample intersects the workspace; a voxel whose face neighbours all hold samples
lies (at the voxel scale) inside it. The *boundary* voxels, occupied with an empty face neighbour,
are cut by the workspace's surface, and a smooth surface leaves on average half of each cut voxel
inside. So, with n occupied voxels of which b are on the boundary, cell = voxel**d:

    measure = (n - b/2) cell,     discretisation uncertainty = (b/2) cell

the two ends being "only the inner voxels" and "every occupied voxel".

Sampling can miss voxels where samples are sparse (near joint-limit surfaces). Chao's estimator
of unseen classes (Chao 1984, bias-corrected form) gives the expected number of voxels not yet hit
from the number hit exactly once (f1) and twice (f2): f0 = f1 (f1 - 1) / (2 (f2 + 1)). More samples
would add about f0 voxels; the uncertainty adds f0 * cell to the discretisation term.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .workspace_grid import VoxelGrid

__all__ = ["Measure", "boundary_mask", "measure_of", "unseen_voxels"]


@dataclass(frozen=True)
class Measure:
    """A volume (dimension 3) or area (2) with its uncertainty.

    Attributes:
        dimension: 3, 2 (a flat axis), or 1 / 0 for a degenerate grid.
        value: the estimate [m^dimension].
        uncertainty: half-width of the interval the true value lies in [m^dimension].
        voxels: occupied voxels; boundary: those of them with an empty face neighbour.
        unseen: estimated voxels that more samples would still add (Chao1; 0 for a map of voxel
            centres, which sampling does not thin out).
        cell: the measure of one voxel [m^dimension].
    """

    dimension: int
    value: float
    uncertainty: float
    voxels: int
    boundary: int
    unseen: float
    cell: float

    @property
    def more_samples_would_change_it(self) -> bool:
        """True when the voxels sampling is estimated to have missed add more than 1 % to the value
        or more than a fifth of the discretisation uncertainty."""
        gain = self.unseen * self.cell
        return gain > 0.01 * self.value or gain > 0.2 * (self.boundary / 2) * self.cell


def boundary_mask(grid: VoxelGrid, occupied: np.ndarray) -> np.ndarray:
    """Occupied voxels with at least one empty face neighbour along a non-flat axis (outside the
    grid counts as empty); ``occupied`` and the result have shape ``grid.shape``."""
    occ = occupied.reshape(grid.shape)
    inner = occ.copy()
    for axis in range(3):
        if grid.flat[axis] or grid.shape[axis] == 1:
            if not grid.flat[axis]:
                inner[:] = False  # a one-voxel extent along a real axis: everything is surface
            continue
        lower = np.zeros_like(occ)
        upper = np.zeros_like(occ)
        head = [slice(None)] * 3
        tail = [slice(None)] * 3
        head[axis], tail[axis] = slice(1, None), slice(None, -1)
        lower[tuple(head)] = occ[tuple(tail)]   # the neighbour at index - 1
        upper[tuple(tail)] = occ[tuple(head)]   # the neighbour at index + 1
        inner &= lower & upper
    return occ & ~inner


def unseen_voxels(counts: np.ndarray) -> float:
    """Chao1 (bias-corrected) estimate of the voxels no sample has hit yet: f1 (f1 - 1) / (2 (f2 + 1))."""
    f1 = int(np.count_nonzero(counts == 1))
    f2 = int(np.count_nonzero(counts == 2))
    return f1 * (f1 - 1) / (2.0 * (f2 + 1))


def measure_of(grid: VoxelGrid, occupied: np.ndarray, unseen: float = 0.0) -> Measure:
    """The measure of the occupied voxels (see the module docstring)."""
    n = int(np.count_nonzero(occupied))
    b = int(np.count_nonzero(boundary_mask(grid, occupied))) if n else 0
    cell = grid.cell
    return Measure(grid.dimension, (n - b / 2) * cell, (b / 2 + unseen) * cell, n, b, unseen, cell)
