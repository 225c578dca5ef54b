"""The self-collision matrix of an SRDF, computed as MoveIt's Setup Assistant does, without MoveIt.

Over the links that have collision geometry, every pair gets a reason not to be checked, or none:

1. **Adjacent**: joined by a joint (directly or through links without geometry, see
   :mod:`.adjacency`);
2. **Default**: in collision at the default configuration (zero, or mid-range where zero is
   outside the limits, see :mod:`.configurations`);
3. **Always**: in collision in at least ``always`` (95 %) of ``samples`` random configurations;
4. **Never**: in collision in none of them.

The other pairs collide sometimes: they are the ones a planner must check. The Setup Assistant
finds "Always" pairs with rounds of 200 samples before its "Never" pass; here one pass over the
``samples`` configurations counts every pair's collisions, so both verdicts rest on all of them.

The samples come in chunks of :data:`~robokin.collision.configurations.CHUNK`, each drawn from its
own seeded stream, so the matrix depends on ``random_state`` and ``samples`` only, never on how
many processes (``client``, a Dask cluster) drew them.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..model import Robot
from .adjacency import Pair, adjacent_pairs, pair
from .checker import SelfCollision
from .configurations import CHUNK, default_configuration, random_configurations
from .geometry import CollisionGeometry, SkippedShape, collision_geometry

__all__ = ["MatrixEntry", "CollisionMatrix", "collision_matrix", "ALWAYS"]

#: the share of samples in collision from which a pair is "Always" in collision
ALWAYS = 0.95


@dataclass(frozen=True)
class MatrixEntry:
    """A pair that needs no check: its links (sorted), the reason, and its collisions in the samples
    (None for Adjacent and Default pairs, which are not sampled)."""

    link1: str
    link2: str
    reason: str
    collisions: int | None = None


@dataclass(frozen=True)
class CollisionMatrix:
    """The result of :func:`collision_matrix`.

    Attributes:
        robot: the robot's name.
        links: the links with collision geometry.
        disabled: the pairs that need no check, sorted by (link1, link2).
        enabled: the pairs that collide sometimes, with their collision counts, sorted.
        samples, random_state: the sampling.
        skipped: collision shapes that could not be built (left out).
    """

    robot: str
    links: tuple[str, ...]
    disabled: tuple[MatrixEntry, ...]
    enabled: tuple[tuple[Pair, int], ...]
    samples: int
    random_state: int
    skipped: tuple[SkippedShape, ...] = ()

    def reasons(self) -> dict[Pair, str]:
        """pair -> reason of every disabled pair."""
        return {(e.link1, e.link2): e.reason for e in self.disabled}

    def count(self, reason: str) -> int:
        return sum(e.reason == reason for e in self.disabled)


@dataclass(eq=False)
class _Job:
    """What a process needs to count collisions in chunks (the checker is rebuilt in a new process)."""

    robot: Robot
    package_paths: tuple[str, ...]
    base_dir: str | None
    pairs: tuple[Pair, ...]
    samples: int
    random_state: int
    checker: SelfCollision | None = None

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state["checker"] = None   # coal objects do not travel; a worker loads the geometry once
        return state

    def get_checker(self) -> SelfCollision:
        if self.checker is None:
            geometry = collision_geometry(self.robot, package_paths=self.package_paths, base_dir=self.base_dir,
                                          links=sorted({name for p in self.pairs for name in p}))
            self.checker = SelfCollision(self.robot, geometry, self.pairs)
        return self.checker


def _count_chunk(job: _Job, chunk: int) -> np.ndarray:
    """Collisions per pair of ``job.pairs`` in sample chunk ``chunk``, shape (P,) int64."""
    count = min(CHUNK, job.samples - chunk * CHUNK)
    Q = random_configurations(job.robot.compiled, chunk, count, job.random_state)
    checker = job.get_checker()
    hits = checker.collisions(Q)
    # the checker keeps its pairs sorted: map back to the job's order
    index = {p: k for k, p in enumerate(checker.pairs)}
    out = np.zeros(len(job.pairs), dtype=np.int64)
    for k, p in enumerate(job.pairs):
        if p in index:
            out[k] = int(hits[:, index[p]].sum())
    return out


def collision_matrix(robot: Robot, *, geometry: CollisionGeometry | None = None, samples: int = 10_000,
                     random_state: int = 0, always: float = ALWAYS,
                     package_paths: Sequence[str | os.PathLike[str]] = (), base_dir: str | None = None,
                     progress: Callable[[int, int], None] | None = None, client: Any = None) -> CollisionMatrix:
    """The self-collision matrix of ``robot`` (see the module).

    Args:
        robot: the description.
        geometry: its collision shapes (default: built with ``package_paths`` and ``base_dir``).
        samples: random configurations, >= 1.
        random_state: seeds them (an int >= 0).
        always: the share of samples from which a pair is "Always" in collision.
        progress: called with (samples done, samples) after each chunk.
        client: a ``distributed.Client`` to spread the chunks over, or None for this process.

    Raises:
        MissingDependencyError: coal is not installed.
        ValueError: samples < 1 or random_state < 0.
    """
    from ..analysis.distributed import map_ordered

    if int(samples) != samples or samples < 1:
        raise ValueError(f"samples must be a whole number >= 1, not {samples!r}")
    if int(random_state) != random_state or random_state < 0:
        raise ValueError(f"random_state must be a whole number >= 0, not {random_state!r}")
    roots = tuple(os.fspath(p) for p in package_paths)
    if geometry is None:
        geometry = collision_geometry(robot, package_paths=roots, base_dir=base_dir)
    links = geometry.links
    every = [pair(a, b) for i, a in enumerate(links) for b in links[i + 1:]]
    reasons: dict[Pair, MatrixEntry] = {}
    for p in sorted(adjacent_pairs(robot, links)):
        reasons[p] = MatrixEntry(*p, "Adjacent")
    rest = [p for p in every if p not in reasons]
    at_default = SelfCollision(robot, geometry, rest).colliding_pairs(default_configuration(robot.compiled))
    for p in at_default:
        reasons[p] = MatrixEntry(*p, "Default")
    sampled = tuple(p for p in rest if p not in reasons)
    job = _Job(robot, roots, base_dir, sampled, int(samples), int(random_state),
               SelfCollision(robot, geometry, sampled))
    counts = np.zeros(len(sampled), dtype=np.int64)
    chunks = -(-int(samples) // CHUNK)
    done = 0
    if sampled:
        for k, part in enumerate(map_ordered(_count_chunk, range(chunks), client=client, shared=(job,))):
            counts += part
            done = min(int(samples), (k + 1) * CHUNK)
            if progress is not None:
                progress(done, int(samples))
    elif progress is not None:
        progress(int(samples), int(samples))
    enabled = []
    for p, n in zip(sampled, counts.tolist()):
        if n == 0:
            reasons[p] = MatrixEntry(*p, "Never", 0)
        elif n >= always * samples:
            reasons[p] = MatrixEntry(*p, "Always", n)
        else:
            enabled.append((p, n))
    return CollisionMatrix(robot.name or "", links, tuple(reasons[p] for p in sorted(reasons)), tuple(enabled),
                           int(samples), int(random_state), geometry.skipped)
