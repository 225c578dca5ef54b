"""Monte-Carlo sampling of a workspace: which variables move the tip, their ranges, the chunks.

Configurations are uniform within the joint limits of the variables that move the tip relative to
the base (the others stay 0). Angles without limits (continuous joints, a planar joint's heading,
a floating joint's roll, pitch, yaw) are sampled in [-pi, pi]; a length without limits (a
prismatic joint without ``<limit>``, a planar or floating joint's translation) has no natural
range, so it must be given (``limits={"slider": (0.0, 0.5)}``).

Chunk ``i`` draws its configurations from ``numpy.random.default_rng([random_state, i])`` (see
:func:`chunk_configurations`), so a
chunk's samples do not depend on which process draws them, nor on how chunks are batched: a run
on a cluster gives the grid of a local run with the same seed.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError, UnknownNameError
from .workspace_grid import Accumulator, Partial, VoxelGrid

if TYPE_CHECKING:
    from ..kinematics import CompiledRobot
    from ..model import Robot

__all__ = ["WorkspaceSpec", "chain_variables", "sampling_ranges", "reach_bound", "chunk_count", "chunk_size_for",
           "chunk_configurations", "run_chunks", "run_free_chunks", "Pilot", "pilot", "path_motions"]

#: the stream of the pilot sample (flatness, ranks); chunk streams are [random_state, i], i < 2**63
_PILOT_STREAM = 2**64 - 1
_PILOT_SAMPLES = 4096
_RANK_SAMPLES = 64
#: the largest configuration array a chunk or the pilot holds [floats]: (samples, dof) of doubles
_Q_FLOATS = 2**22
#: Jacobian columns per chunk for the manipulability mean: samples x chain variables
_MANIPULABILITY_COLUMNS = 2**18


@dataclass(frozen=True)
class WorkspaceSpec:
    """Everything a worker needs besides the robot (small, sent with every task).

    Attributes:
        tip, base: link names (base None: the root).
        dof: the robot's number of joint variables.
        variables: indices of the sampled variables (those that move the tip relative to the base).
        lower, upper: their sampling ranges [rad] or [m], one per entry of ``variables``.
        samples: total number of samples.
        chunk_size: samples per chunk (the last chunk may be smaller).
        random_state: the seed; chunk i uses ``default_rng([random_state, i])``.
        grid: the voxel grid.
        manipulability_share: the share of each chunk's samples whose manipulability is computed.
    """

    tip: str
    base: str | None
    dof: int
    variables: tuple[int, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    samples: int
    chunk_size: int
    random_state: int
    grid: VoxelGrid
    manipulability_share: float


def _link_index(cr: CompiledRobot, name: str) -> int:
    try:
        return cr.link_index[name]
    except KeyError:
        raise UnknownNameError("link", name, cr.link_names) from None


def path_links(cr: CompiledRobot, tip: str, base: str | None) -> list[int]:
    """Indices of the links whose joints lie between ``base`` and ``tip`` (each joint carries its
    child link), i.e. the links below their common ancestor on either side."""
    up = cr.ancestors(_link_index(cr, tip))
    down = cr.ancestors(_link_index(cr, base)) if base is not None else [0]
    common = set(up) & set(down)
    return [i for i in up if i not in common] + [i for i in down if i not in common]


def chain_variables(cr: CompiledRobot, tip: str, base: str | None) -> tuple[int, ...]:
    """Indices of the joint variables that move ``tip`` relative to ``base``, ascending."""
    links = set(path_links(cr, tip, base))
    return tuple(sorted({m.variable for m in cr.motions if m.link in links}))


def sampling_ranges(cr: CompiledRobot, variables: Sequence[int],
                    limits: Mapping[str, tuple[float, float]] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Sampling ranges of ``variables``: the joint limits, ``limits`` overrides (name -> (lower,
    upper)), [-pi, pi] for unlimited angles.

    Raises:
        RobokinError: a sampled length variable without limits (and none given), an unknown name
            in ``limits``, or a range that is empty or not finite.
    """
    limits = dict(limits or {})
    for name in limits:
        if name not in cr.joint_names:
            raise UnknownNameError("joint variable", name, cr.joint_names)
    lo, hi = [], []
    for v in variables:
        name = cr.joint_names[v]
        if name in limits:
            a, b = (float(x) for x in limits[name])
        else:
            a, b = float(cr.lower[v]), float(cr.upper[v])
            if not (math.isfinite(a) and math.isfinite(b)):
                if not cr.angular[v]:
                    raise RobokinError(
                        f"joint variable {name!r} is a length without limits, so the workspace has no bound; "
                        f"give its range [m], e.g. --limit {name}=LOWER:UPPER")
                a = a if math.isfinite(a) else -math.pi
                b = b if math.isfinite(b) else math.pi
        if not (math.isfinite(a) and math.isfinite(b)) or a > b:
            raise RobokinError(f"joint variable {name!r}: sampling range [{a:g}, {b:g}] is empty or not finite")
        lo.append(a)
        hi.append(b)
    return np.array(lo, dtype=float), np.array(hi, dtype=float)


def reach_bound(cr: CompiledRobot, tip: str, base: str | None, variables: Sequence[int],
                lower: np.ndarray, upper: np.ndarray) -> float:
    """An upper bound of the tip's distance from the base origin [m] over the sampling ranges.

    The tip's position is a sum of the joint origins' translations and the prismatic motions along
    the path from the base to the tip, each rotated, so its norm is at most the sum of their norms.
    """
    span = {v: max(abs(a), abs(b)) for v, a, b in zip(variables, lower, upper)}
    total = 0.0
    for i in path_links(cr, tip, base):
        link = cr.links[i]
        total += float(np.linalg.norm(link.T_parent_joint[:3, 3]))
        for m in link.motions:
            motion = cr.motions[m]
            if motion.kind == "P":
                total += abs(motion.multiplier) * span.get(motion.variable, 0.0) + abs(motion.offset)
    return total


def chunk_count(samples: int, chunk_size: int) -> int:
    return -(-samples // chunk_size)


def chunk_size_for(dof: int, chunk_size: int) -> int:
    """``chunk_size``, or less for robots so large that a chunk's configurations, (n, dof) doubles,
    would pass 32 MiB: a power of two, at least 16 (deterministic: the spec carries it)."""
    size = chunk_size
    while size > 16 and size * dof > _Q_FLOATS:
        size //= 2
    return size


def path_motions(cr: CompiledRobot, tip: str, base: str | None) -> int:
    """The number of elementary motions between base and tip: the cost of one FK [motions]."""
    return sum(len(cr.links[i].motions) for i in path_links(cr, tip, base))


def chunk_configurations(spec: WorkspaceSpec, index: int) -> np.ndarray:
    """The configurations of chunk ``index``, shape (n, dof) [rad, m]; unsampled variables 0.

    Drawn from ``numpy.random.default_rng([random_state, index])``: the k-th sampled variable
    (in ``spec.variables`` order) takes the k-th block of n draws of ``random()``, scaled to its
    range. The array is row-major, the layout the compiled FK kernel reads without a copy.
    """
    n = min(spec.chunk_size, spec.samples - index * spec.chunk_size)
    rng = np.random.default_rng([spec.random_state, index])
    draws = rng.random((len(spec.variables), n))     # block k: the k-th variable's n draws
    lower = np.asarray(spec.lower, dtype=float)[:, None]
    span = np.asarray(spec.upper, dtype=float)[:, None] - lower
    draws *= span
    draws += lower
    if list(spec.variables) == list(range(spec.dof)):   # every variable sampled: a plain transpose
        Q = np.empty((n, spec.dof))
        Q[:] = draws.T
    else:
        Q = np.zeros((n, spec.dof))
        Q[:, list(spec.variables)] = draws.T
    return Q


_scratch = threading.local()


def _scratch_accumulator(grid: VoxelGrid) -> Accumulator:
    """One dense accumulator per thread and grid, reused across tasks (it is reset by
    :meth:`Accumulator.take_partial`)."""
    acc = getattr(_scratch, "acc", None)
    if acc is None or acc.grid != grid:
        acc = _scratch.acc = Accumulator(grid)
    return acc


def run_chunks(robot: Robot, spec: WorkspaceSpec, chunks: Sequence[int], collision: Any = None) -> Partial:
    """Sample ``chunks``, run batched FK of the tip and count the voxels: the task a worker runs.
    With ``collision`` (a :class:`robokin.ik.collision_step.CollisionStep`) the samples in which the
    robot collides with itself are dropped first.

    Returns:
        The voxels these chunks touched, with their counts and manipulability sums.
    """
    from ._long_chain import yoshikawa

    acc = _scratch_accumulator(spec.grid)
    per_chunk = max(1, _MANIPULABILITY_COLUMNS // max(1, len(spec.variables)))
    for index in chunks:
        Q = chunk_configurations(spec, index)
        if collision is not None:
            Q = np.ascontiguousarray(Q[collision.checker.is_free(Q)])
            if not len(Q):
                continue
        # always the compiled kernel: the fastest, and the same arithmetic in every process (the
        # default picks by what the process has loaded, and a cluster's grid must equal the local one)
        T = robot.fk(Q, link=spec.tip, base=spec.base, compiled=True)
        keys = acc.add_points(T[:, 0, 3], T[:, 1, 3], T[:, 2, 3])
        m = min(int(round(len(Q) * spec.manipulability_share)), per_chunk)
        if m:
            acc.add_manipulability(keys[:m], yoshikawa(robot, Q[:m], spec.tip, spec.base))
    return acc.take_partial()


def _singular_values(J: np.ndarray) -> np.ndarray:
    """Singular values of (N, 3, n) matrices, shape (N, min(3, n)): those of the triangle R of
    J^T = Q R when n > 3, which costs O(n) where the SVD of a 3 x n matrix can cost far more."""
    if J.shape[-1] > 3:
        J = np.swapaxes(np.linalg.qr(np.swapaxes(J, 1, 2), mode="r"), 1, 2)
    return np.linalg.svd(J, compute_uv=False)


def run_free_chunks(robot: Robot, spec: WorkspaceSpec, collision: Any, chunks: Sequence[int]) -> Partial:
    """:func:`run_chunks` dropping the samples that collide (the shared objects come first)."""
    return run_chunks(robot, spec, chunks, collision)


@dataclass(frozen=True)
class Pilot:
    """What a small sample tells about the workspace's shape.

    Attributes:
        flat: per axis, True where the tip never moves (extent below a billionth of the reach).
        layer: the mean coordinate per axis [m] (the plane of a flat axis).
        position_rank: the largest rank of the position rows of the Jacobian (3: a volume).
        rotation_rank: the largest rank of the rotation rows of the Jacobian: the dimension of the
            set of orientations the tip takes (3: all of SO(3) locally; 1: rotations about one
            fixed axis; 0: a constant orientation).
        rotation_axis: that fixed axis (unit, base frame) when ``rotation_rank`` is 1, else None.
        R_base_tip: the tip's orientation at the first pilot configuration, shape (3, 3).
    """

    flat: tuple[bool, bool, bool]
    layer: tuple[float, float, float]
    position_rank: int
    rotation_rank: int
    rotation_axis: tuple[float, float, float] | None
    R_base_tip: np.ndarray


def pilot(robot: Robot, tip: str, base: str | None, variables: Sequence[int], lower: np.ndarray,
          upper: np.ndarray, random_state: int, reach: float) -> Pilot:
    """Sample a few thousand configurations (their own stream of ``random_state``) to find flat
    axes and the ranks of the position and rotation Jacobians."""
    from ._long_chain import jacobians

    cr = robot.compiled
    rng = np.random.default_rng([random_state, _PILOT_STREAM])
    # 4096 samples, fewer on chains of more than 512 motions (each costs a whole FK)
    motions = max(1, path_motions(cr, tip, base))
    count = chunk_size_for(cr.dof, max(_RANK_SAMPLES, min(_PILOT_SAMPLES, 2**21 // motions)))
    Q = np.zeros((count, cr.dof))
    Q[:, list(variables)] = rng.uniform(lower, upper, size=(count, len(variables)))
    T = robot.fk(Q, link=tip, base=base, compiled=True)
    p = T[:, :3, 3]
    scale = max(1.0, reach)
    extent = p.max(axis=0) - p.min(axis=0)
    flat = tuple(bool(e <= 1e-9 * scale) for e in extent)
    layer = tuple(float(c) for c in p.mean(axis=0))
    J = jacobians(robot, Q[:_RANK_SAMPLES], tip, base)
    tol = 1e-9 * scale
    s_v = _singular_values(J[:, :3, :])
    position_rank = int((s_v > tol).sum(axis=-1).max()) if s_v.size else 0
    s_w = _singular_values(J[:, 3:, :])
    rotation_rank = int((s_w > 1e-9).sum(axis=-1).max()) if s_w.size else 0
    axis = None
    if rotation_rank == 1:  # every rotation axis parallel, so the axis never turns: the span's direction
        W = np.concatenate(list(J[:, 3:, :]), axis=1)  # every angular-velocity column, shape (3, K*dof)
        U = np.linalg.svd(W, full_matrices=False)[0]
        axis = tuple(float(c) for c in U[:, 0])
    return Pilot(flat, layer, position_rank, rotation_rank, axis, T[0, :3, :3].copy())  # type: ignore[arg-type]
