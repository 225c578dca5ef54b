"""Counting tip positions into the voxel grid, compiled: one pass over the points for their voxel
keys, the counts, the bounds and the extremes of the squared distance (numpy took four passes and
``np.add.at``, a third of a workspace run once the FK was compiled)."""

from __future__ import annotations

from numba import njit

__all__ = ["count_points"]


@njit(cache=True, nogil=True, error_model="numpy")
def count_points(x, y, z, origin, inv_voxel, shape, counts, keys, extremes):
    """keys [N] <- the C-order voxel index of each point (x, y, z [N]), as VoxelGrid.keys computes
    it (truncation of (c - origin) / voxel, clipped into the grid; an axis of one voxel adds
    nothing); counts[key] += 1; extremes [8] (lo x, y, z, hi x, y, z, least and greatest x^2 +
    y^2 + z^2) widened by the points."""
    for i in range(x.shape[0]):
        c = (x[i], y[i], z[i])
        key = 0
        for a in range(3):
            v = c[a]
            if v < extremes[a]:
                extremes[a] = v
            if v > extremes[3 + a]:
                extremes[3 + a] = v
            n = shape[a]
            if n == 1:
                continue
            s = (v - origin[a]) * inv_voxel
            part = 0
            if s >= n:
                part = n - 1
            elif s > 0:
                part = min(int(s), n - 1)
            key = key * n + part
        keys[i] = key
        counts[key] += 1
        r2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2]
        if r2 < extremes[6]:
            extremes[6] = r2
        if r2 > extremes[7]:
            extremes[7] = r2
