"""The workspace of a tip link: reachable volume by Monte-Carlo sampling, the dexterous volume and
reachability map by batch IK, both on a voxel grid, locally or on a Dask cluster.

The reachable workspace is every point the tip reaches in some orientation; the dexterous
workspace every point it reaches in every orientation (the lecture). :func:`workspace` samples
configurations uniformly within the limits in chunks (:mod:`.workspace_sampling`), runs batched
FK of the tip, and counts samples per voxel (:mod:`.workspace_grid`); memory is the grid's,
whatever the number of samples. The volume and its uncertainty come from the occupied voxels
(:mod:`.workspace_measure`). With ``dexterous=True`` every reachable voxel's centre is tried with
a fixed set of orientations by batch IK (:mod:`.workspace_dexterous`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError
from .distributed import map_ordered, worker_threads
from .workspace_dexterous import IKFunction, default_ik, ik_successes, orientation_set
from .workspace_grid import Accumulator, VoxelGrid, grid_for, nice_voxel
from .workspace_measure import Measure, measure_of, unseen_voxels
from .workspace_sampling import (
    WorkspaceSpec,
    chain_variables,
    chunk_count,
    chunk_size_for,
    path_motions,
    pilot,
    reach_bound,
    run_chunks,
    run_free_chunks,
    sampling_ranges,
)

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["Workspace", "workspace", "default_voxel", "default_samples", "CHUNK_SIZE", "CHUNKS_PER_TASK",
           "MAX_SAMPLES", "MAX_ORIENTATIONS", "MAX_IK_ATTEMPTS"]

#: samples per chunk: one batched FK call; its arrays (a few MB) are all the samples ever held
CHUNK_SIZE = 65_536
#: chunks per task; fixed, so that sums over voxels are added in the same order everywhere
CHUNKS_PER_TASK = 4
#: voxel centres per IK task of the reachability map
VOXELS_PER_IK_TASK = 256
#: IK targets (voxels x orientations) per task at most: what one task holds is bounded
TARGETS_PER_IK_TASK = 65_536
#: the default sample count, and the work it may cost: samples x motions of the chain
DEFAULT_SAMPLES = 1_000_000
DEFAULT_WORK = 30_000_000
#: the largest counts asked for (10^10 samples: about 20 minutes for a 6-joint arm on two cores)
MAX_SAMPLES = 10**10
MAX_ORIENTATIONS = 10_000
MAX_IK_ATTEMPTS = 10_000

#: progress(phase, done, total): phase "samples" (done samples) or "orientations" (done voxels)
Progress = Callable[[str, int, int], None]


def default_voxel(reach: float, dimension: int) -> float:
    """The default voxel edge [m]: the reach over 20 for a volume, over 50 for an area, rounded
    down to 1, 2, 2.5 or 5 times a power of ten."""
    if reach <= 0:
        return 0.01
    return nice_voxel(reach / (20.0 if dimension >= 3 else 50.0))


@dataclass(frozen=True, eq=False)
class Workspace:
    """A sampled workspace on its voxel grid.

    Attributes:
        robot, tip, base: names (``base`` is the link the positions are expressed in).
        samples: configurations sampled; random_state: their seed.
        grid: the voxel grid; every array below has shape ``grid.shape``.
        counts: samples per voxel.
        manipulability_sum, manipulability_count: Yoshikawa's measure summed over the samples
            it was computed on (a share of them), and their number.
        bounds_min, bounds_max: smallest and largest sampled tip coordinate [m], shape (3,).
        reach_min, reach_max: smallest and largest sampled distance from the base origin [m].
        reachable: the reachable volume (or area) with its uncertainty.
        position_rank: the dimension of the tip's motion (3: a volume; less: a surface or curve).
        rotation_rank: how many independent directions the tip's orientation can turn in.
        share: per voxel, the share of ``orientations`` reached at its centre (NaN where not
            tested); None without the dexterous map.
        orientations: the tested orientations R_base_tip, shape (K, 3, 3), or None.
        dexterous: the dexterous volume (or area): voxels whose centre reaches every orientation.
        reach_bound: the bound of the reach the grid spans [m].
        notes: sentences about how to read the figures.
    """

    robot: str
    tip: str
    base: str
    samples: int
    random_state: int
    grid: VoxelGrid
    counts: np.ndarray
    manipulability_sum: np.ndarray
    manipulability_count: np.ndarray
    bounds_min: np.ndarray
    bounds_max: np.ndarray
    reach_min: float
    reach_max: float
    reachable: Measure
    position_rank: int
    rotation_rank: int
    share: np.ndarray | None
    orientations: np.ndarray | None
    dexterous: Measure | None
    reach_bound: float
    notes: tuple[str, ...] = ()
    colliding_samples: int | None = None

    @property
    def voxel(self) -> float:
        return self.grid.voxel

    @property
    def dimension(self) -> int:
        """3 when the tip moves through a volume, 2 for an area, less for a curve or a point."""
        return min(self.grid.dimension, self.position_rank)

    @property
    def volume(self) -> float:
        """The reachable volume [m^3] (0 when the tip moves on a surface or a curve)."""
        return self.reachable.value if self.dimension == 3 else 0.0

    @property
    def area(self) -> float | None:
        """The reachable area [m^2] of a workspace in a plane normal to a base axis, else None."""
        return self.reachable.value if self.dimension == 2 and self.grid.dimension == 2 else None

    @property
    def dexterous_volume(self) -> float | None:
        """The dexterous volume [m^3], None without the dexterous map."""
        if self.dexterous is None:
            return None
        return self.dexterous.value if self.dimension == 3 else 0.0

    @property
    def manipulability(self) -> np.ndarray:
        """Mean Yoshikawa manipulability per voxel (NaN where it was not computed)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(self.manipulability_count > 0,
                            self.manipulability_sum / np.maximum(self.manipulability_count, 1), np.nan)

    def summary(self) -> dict[str, Any]:
        """The figures as the JSON of ``robokin workspace --format json`` (radians, metres)."""
        from .workspace_output import summary_dict

        return summary_dict(self)

    def save(self, path: str, protect: tuple[str, ...] = ()) -> None:
        """Write the voxel grid as ``.npz`` atomically; see :func:`.workspace_output.save_npz`."""
        from .workspace_output import save_npz

        save_npz(self, path, protect=protect)


def _tasks(total_chunks: int) -> Iterator[tuple[int, ...]]:
    """The chunk indices of each task, made as they are submitted (10^10 samples are 38,147 tasks)."""
    for i in range(0, total_chunks, CHUNKS_PER_TASK):
        yield tuple(range(i, min(i + CHUNKS_PER_TASK, total_chunks)))


def default_samples(motions: int) -> int:
    """10^6 samples, or fewer on a chain so long that they would cost more than
    :data:`DEFAULT_WORK` motion evaluations (at least 1,000)."""
    return int(min(DEFAULT_SAMPLES, max(1_000, DEFAULT_WORK // max(1, motions))))


def workspace(robot: Robot, tip: str, *, base: str | None = None, samples: int | None = None,
              voxel: float | None = None, random_state: int = 0,
              limits: Mapping[str, tuple[float, float]] | None = None,
              manipulability_share: float = 0.125, dexterous: bool = False, orientations: int = 50,
              solver: str = "auto", ik_attempts: int = 50, ik: IKFunction | None = None, client: Any = None,
              progress: Progress | None = None, collision_free: Any = None) -> Workspace:
    """Sample the workspace of ``tip`` relative to ``base``.

    Args:
        robot: the robot.
        tip: the link whose origin is tracked.
        base: the frame positions are expressed in (None: the root link).
        samples: configurations to sample, uniform within the limits, at most :data:`MAX_SAMPLES`
            (None: :func:`default_samples`, 10^6 but on chains of more than 30 motions).
        voxel: voxel edge [m]; None for :func:`default_voxel` of the bound of the reach.
        random_state: the seed (chunk i draws from ``default_rng([random_state, i])``).
        limits: sampling ranges that replace the joint limits, name -> (lower, upper) [rad, m];
            needed for length variables without limits.
        manipulability_share: the share of samples whose Yoshikawa measure is computed for the
            per-voxel mean (0 to skip it; it costs a Jacobian and an SVD per sample).
        dexterous: also build the reachability map and the dexterous volume (batch IK).
        orientations: orientations tested per voxel for the map (K).
        solver: the IK solver for the map.
        ik_attempts: IK attempts per target for the map (see
            :class:`.workspace_dexterous.RobokinIK`).
        ik: replaces ``robokin.ik`` for the map: ``ik(robot, T (N, 4, 4), tip, base) -> (N,) bool``.
        client: a ``distributed.Client`` to run the chunks on; None runs them here.
        progress: called as ``progress(phase, done, total)`` after every task.
        collision_free: a self-collision step (:func:`robokin.ik.collision_step.collision_step`):
            samples in which the robot collides with itself are dropped (counted in
            ``colliding_samples``).

    Raises:
        RobokinError: an unknown link, no variable moving the tip, a length variable without
            limits, bad counts or sizes.
    """
    cr = robot.compiled
    notes = []
    if samples is None:
        motions = path_motions(cr, tip, base)
        samples = default_samples(motions)
        if samples < DEFAULT_SAMPLES:
            notes.append(f"{samples:,} samples, not {DEFAULT_SAMPLES:,}: the chain has {motions:,} joints "
                         f"(--samples sets the number)")
    if samples < 1:
        raise RobokinError(f"--samples must be at least 1, not {samples}")
    if samples > MAX_SAMPLES:
        raise RobokinError(f"--samples {samples:.3g} is more than robokin samples: at most {MAX_SAMPLES:.0e} "
                           "(about 20 minutes for a 6-joint arm on two cores)")
    if random_state < 0:
        raise RobokinError(f"--random-state must be a non-negative integer, not {random_state}")
    if not 0.0 <= manipulability_share <= 1.0:
        raise RobokinError(f"the manipulability share must lie in [0, 1], not {manipulability_share:g}")
    solve = None
    if dexterous:
        if orientations < 1:
            raise RobokinError(f"--orientations must be at least 1, not {orientations}")
        for flag, value, most in (("--orientations", orientations, MAX_ORIENTATIONS),
                                  ("--ik-attempts", ik_attempts, MAX_IK_ATTEMPTS)):
            if value > most:
                raise RobokinError(f"{flag} {value:,} is more than the map can use: at most {most:,}")
        if ik is None and solver != "auto":
            from ..ik.registry import get_backend

            get_backend(solver)  # an unknown or unavailable solver fails now, not after the sampling
        solve = ik or default_ik(solver, ik_attempts)
    variables = chain_variables(cr, tip, base)
    base_name = base if base is not None else cr.link_names[0]
    if not variables:
        raise RobokinError(f"no joint variable moves link {tip!r} relative to {base_name!r}: the workspace is a point")
    lower, upper = sampling_ranges(cr, variables, limits)
    bound = reach_bound(cr, tip, base, variables, lower, upper)
    shape = pilot(robot, tip, base, variables, lower, upper, random_state, bound)
    grid_dim = 3 - sum(shape.flat)
    if voxel is None:
        voxel = default_voxel(bound, grid_dim)
    grid = grid_for(bound, voxel, shape.flat, shape.layer)
    spec = WorkspaceSpec(tip, base, cr.dof, variables, tuple(lower.tolist()), tuple(upper.tolist()), samples,
                         chunk_size_for(cr.dof, CHUNK_SIZE), random_state, grid, manipulability_share)

    total = Accumulator(grid)
    tasks = _tasks(chunk_count(samples, spec.chunk_size))
    parts = map_ordered(run_chunks, tasks, client=client, shared=(robot, spec)) if collision_free is None else \
        map_ordered(run_free_chunks, tasks, client=client, shared=(robot, spec, collision_free))
    for done, part in enumerate(parts, 1):   # every task but the last holds CHUNKS_PER_TASK chunks
        total.merge(part)
        if progress is not None:
            progress("samples", min(samples, done * CHUNKS_PER_TASK * spec.chunk_size), samples)

    occupied = total.counts > 0
    colliding = None if collision_free is None else samples - int(total.samples)
    if colliding:
        notes.append(f"{colliding:,} of {samples:,} samples collide with the robot itself and were left out")
    dim = min(grid.dimension, shape.position_rank)
    if dim < grid.dimension:
        reachable = Measure(dim, 0.0, 0.0, int(occupied.sum()), 0, 0.0, grid.cell)
        kind = {2: "a surface", 1: "a curve", 0: "a point"}[dim]
        notes.append(f"the tip moves on {kind} (rank {shape.position_rank}), so its volume is 0")
    else:
        reachable = measure_of(grid, occupied, unseen_voxels(total.counts))
    share = dex = oris = None
    if dexterous:
        oris = orientation_set(shape, orientations)
        share, dex = _dexterous(robot, spec, occupied, oris, solve, client, progress)
        if shape.rotation_rank == 2:
            notes.append("the tip's orientation turns about only two independent axes, so no voxel "
                         "reaches every orientation")
        if dim < grid.dimension:
            dex = Measure(dim, 0.0, 0.0, dex.voxels, 0, 0.0, grid.cell)
    return Workspace(
        robot=cr.name, tip=tip, base=base_name, samples=samples, random_state=random_state, grid=grid,
        counts=total.counts.reshape(grid.shape), manipulability_sum=total.m_sum.reshape(grid.shape),
        manipulability_count=total.m_count.reshape(grid.shape), bounds_min=total.lo.copy(),
        bounds_max=total.hi.copy(), reach_min=math.sqrt(max(total.r2_min, 0.0)),
        reach_max=math.sqrt(max(total.r2_max, 0.0)), reachable=reachable, position_rank=shape.position_rank,
        rotation_rank=shape.rotation_rank, share=share, orientations=oris, dexterous=dex, reach_bound=bound,
        notes=tuple(notes), colliding_samples=colliding)


def _dexterous(robot: Robot, spec: WorkspaceSpec, occupied: np.ndarray, orientations: np.ndarray,
               ik: IKFunction, client: Any, progress: Progress | None) -> tuple[np.ndarray, Measure]:
    """Share of the orientations reached at each reachable voxel's centre, and the dexterous measure."""
    grid = spec.grid
    keys = np.flatnonzero(occupied)
    centres = grid.centres(keys)
    block = max(1, min(VOXELS_PER_IK_TASK, TARGETS_PER_IK_TASK // len(orientations),
                       -(-len(keys) // (4 * worker_threads(client)))))
    tasks = [centres[i:i + block] for i in range(0, len(keys), block)]
    shared = (robot, spec.tip, spec.base, ik, orientations)
    reached = np.zeros(len(keys), dtype=np.int64)
    done = 0
    for hits in map_ordered(ik_successes, tasks, client=client, shared=shared):
        reached[done:done + len(hits)] = hits
        done += len(hits)
        if progress is not None:
            progress("orientations", done, len(keys))
    K = len(orientations)
    share = np.full(grid.size, np.nan)
    share[keys] = reached / K
    full = np.zeros(grid.size, dtype=bool)
    full[keys] = reached == K
    m = measure_of(grid, full)
    # a voxel counts when its centre is dexterous (the midpoint rule): no half-boundary correction,
    # and the uncertainty stays half the boundary voxels
    dex = Measure(m.dimension, m.voxels * m.cell, m.uncertainty, m.voxels, m.boundary, 0.0, m.cell)
    return share.reshape(grid.shape), dex
