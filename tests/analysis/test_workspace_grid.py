"""The voxel grid: indexing against numpy's own binning, accumulation, the measure and Chao1."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.analysis.workspace_grid import MAX_VOXELS, Accumulator, VoxelGrid, grid_for, nice_voxel
from robokin.analysis.workspace_measure import boundary_mask, measure_of, unseen_voxels
from robokin.errors import RobokinError


@settings(max_examples=30, deadline=None)
@given(st.floats(0.05, 1.0), st.sampled_from([0.013, 0.05, 0.1, 0.25]), st.integers(0, 2**32 - 1))
def test_keys_match_histogramdd(reach, voxel, seed):
    grid = grid_for(reach, voxel, (False, False, False), (0.0, 0.0, 0.0))
    rng = np.random.default_rng(seed)
    p = rng.uniform(-reach, reach, size=(5000, 3))
    edges = [grid.origin[a] + np.arange(grid.shape[a] + 1) * voxel for a in range(3)]
    expected, _ = np.histogramdd(p, bins=edges)
    acc = Accumulator(grid)
    acc.add_points(p[:, 0].copy(), p[:, 1].copy(), p[:, 2].copy())
    assert acc.counts.sum() == len(p)
    assert np.array_equal(acc.counts.reshape(grid.shape), expected.astype(np.int64))
    # points on voxel faces (and on the grid's outer faces) go to a voxel that holds them
    on_faces = np.round(p[:200] / voxel) * voxel
    on_faces[:3] = [grid.origin, -np.asarray(grid.origin), [0.0, 0.0, 0.0]]
    ijk = np.unravel_index(grid.keys(*on_faces.T.copy()), grid.shape)
    for a in range(3):
        low = grid.origin[a] + ijk[a] * voxel
        assert np.all((low - 1e-12 <= on_faces[:, a]) & (on_faces[:, a] <= low + voxel + 1e-12))


def test_grid_spans_the_reach_with_edges_on_multiples_of_the_voxel():
    grid = grid_for(0.93, 0.1, (False, False, True), (0.0, 0.0, 0.25))
    assert grid.shape == (20, 20, 1)
    assert grid.origin[:2] == (-1.0, -1.0)
    assert grid.axis_centres(2).tolist() == [0.25]
    assert grid.dimension == 2 and grid.cell == pytest.approx(0.01)
    centres = grid.centres(np.array([0, grid.size - 1]))
    assert np.allclose(centres, [[-0.95, -0.95, 0.25], [0.95, 0.95, 0.25]])


def test_partials_merge_to_the_direct_sums():
    grid = grid_for(1.0, 0.1, (False, False, False), (0.0,) * 3)
    rng = np.random.default_rng(5)
    chunks = [rng.uniform(-1, 1, size=(1000, 3)) for _ in range(4)]
    direct = Accumulator(grid)
    merged = Accumulator(grid)
    scratch = Accumulator(grid)
    for i, p in enumerate(chunks):
        keys = direct.add_points(*p.T.copy())
        direct.add_manipulability(keys[:100], np.full(100, float(i)))
        keys = scratch.add_points(*p.T.copy())
        scratch.add_manipulability(keys[:100], np.full(100, float(i)))
        if i % 2:
            merged.merge(scratch.take_partial())
    assert not scratch.counts.any() and scratch.samples == 0  # take_partial resets
    for name in ("counts", "m_sum", "m_count", "lo", "hi"):
        assert np.array_equal(getattr(direct, name), getattr(merged, name)), name
    assert (direct.samples, direct.r2_min, direct.r2_max) == (merged.samples, merged.r2_min, merged.r2_max)
    P = np.concatenate(chunks)
    assert direct.r2_max == pytest.approx(float((P ** 2).sum(axis=1).max()))
    assert np.allclose(direct.lo, P.min(axis=0)) and np.allclose(direct.hi, P.max(axis=0))


def test_measure_of_a_cube_of_voxels():
    """A 6 x 6 x 6 block of occupied voxels: 6^3 - 4^3 = 152 of them touch an empty face
    neighbour; the measure is (216 - 76) voxels, give or take 76."""
    grid = VoxelGrid((0.0, 0.0, 0.0), 0.5, (10, 10, 10), (False, False, False))
    occ = np.zeros(grid.shape, dtype=bool)
    occ[2:8, 2:8, 2:8] = True
    assert boundary_mask(grid, occ).sum() == 152
    m = measure_of(grid, occ.ravel())
    assert (m.voxels, m.boundary) == (216, 152)
    assert m.value == pytest.approx((216 - 76) * 0.125) and m.uncertainty == pytest.approx(76 * 0.125)
    # a block touching the grid's side: outside counts as empty
    occ2 = np.zeros(grid.shape, dtype=bool)
    occ2[:3, :3, :3] = True
    assert boundary_mask(grid, occ2).sum() == 27 - 1


def test_measure_of_a_square_in_a_flat_grid():
    grid = VoxelGrid((0.0, 0.0, -0.05), 0.1, (8, 8, 1), (False, False, True))
    occ = np.zeros(grid.shape, dtype=bool)
    occ[1:6, 1:6, 0] = True  # 5 x 5: 16 on the edge, 9 inside
    m = measure_of(grid, occ.ravel())
    assert (m.dimension, m.voxels, m.boundary) == (2, 25, 16)
    assert m.value == pytest.approx(17 * 0.01)


def test_chao1():
    counts = np.array([0, 1, 1, 1, 1, 2, 5, 9])   # f1 = 4, f2 = 1: 4 * 3 / (2 * 2) = 3
    assert unseen_voxels(counts) == 3.0
    assert unseen_voxels(np.array([3, 4, 0])) == 0.0


def test_nice_voxel():
    assert [nice_voxel(x) for x in (0.049, 0.05, 0.031, 0.0221, 0.0199, 1.7)] == [0.025, 0.05, 0.025, 0.02, 0.01, 1.0]


def test_huge_grid_is_refused_with_a_voxel_that_fits():
    with pytest.raises(RobokinError, match="choose a voxel of at least") as info:
        grid_for(1.0, 0.001, (False, False, False), (0.0,) * 3)
    smallest = float(str(info.value).rsplit("at least ", 1)[1].split()[0])
    assert grid_for(1.0, smallest, (False, False, False), (0.0,) * 3).size <= MAX_VOXELS
    with pytest.raises(RobokinError, match="positive"):
        grid_for(1.0, -0.1, (False, False, False), (0.0,) * 3)
    assert math.isclose(grid_for(1.0, 0.001, (False, False, True), (0.0,) * 3).size, 2000 ** 2)


@settings(max_examples=30, deadline=None)
@given(st.sampled_from([0.013, 0.05, 0.25]), st.integers(0, 2**32 - 1), st.sampled_from([(False,) * 3, (False, False, True)]))
def test_compiled_count_equals_the_numpy_keys_and_extremes(voxel, seed, flat):
    grid = grid_for(0.8, voxel, flat, (0.0, 0.0, 0.1))
    rng = np.random.default_rng(seed)
    T = np.zeros((3000, 4, 4))
    T[:, :3, 3] = rng.uniform(-0.85, 0.85, size=(3000, 3))       # some points a little outside the grid
    T[:50, :3, 3] = np.round(T[:50, :3, 3] / voxel) * voxel       # on voxel faces
    x, y, z = T[:, 0, 3], T[:, 1, 3], T[:, 2, 3]                 # strided views, as the sampler passes them
    acc = Accumulator(grid)
    keys = acc.add_points(x, y, z)
    expected = grid.keys(x.copy(), y.copy(), z.copy())
    assert np.array_equal(keys, expected)
    assert np.array_equal(acc.counts, np.bincount(expected, minlength=grid.size))
    p = T[:, :3, 3]
    assert acc.lo.tolist() == p.min(axis=0).tolist() and acc.hi.tolist() == p.max(axis=0).tolist()
    r2 = np.sum(p * p, axis=1)
    assert acc.r2_min == pytest.approx(r2.min(), rel=1e-15) and acc.r2_max == pytest.approx(r2.max(), rel=1e-15)


def test_counting_points_loads_its_kernel_as_every_kernel_is_loaded(monkeypatch):
    """The grid kernel goes through robokin._jit.KernelRun, whose first load of a kernel says once that the
    workspace kernels compile (where the cache lacks them) and takes the compile lock; it is loaded once."""
    from robokin import _jit

    loads: list[str] = []
    real = _jit.KernelRun._load

    def spy(self, module, fn, args):  # type: ignore[no-untyped-def]
        loads.append(module)
        real(self, module, fn, args)

    monkeypatch.setattr(_jit.KernelRun, "_load", spy)
    monkeypatch.setattr(_jit, "_ready", set())
    acc = Accumulator(grid_for(1.0, 0.25, (False, False, False), (0.0, 0.0, 0.0)))
    p = np.random.default_rng(0).uniform(-1, 1, (100, 3))
    acc.add_points(p[:, 0], p[:, 1], p[:, 2])
    acc.add_points(p[:, 0], p[:, 1], p[:, 2])
    assert loads == ["robokin.analysis._grid_kernel"]
    assert _jit._GROUPS[loads[0]] == "the workspace kernels"
    assert acc.counts.sum() == 200
