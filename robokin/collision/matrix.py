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

A pair is settled once it has collided at least once and missed in more than ``1 - always`` of
all the samples: it can then be neither Never nor Always, and is checked no more. The samples come
in chunks of :data:`~robokin.collision.configurations.CHUNK`, each drawn from its own seeded
stream, and pairs are settled between rounds of :data:`ROUND_CHUNKS` chunks, so the matrix (and
every count) depends on ``random_state`` and ``samples`` only, never on how many processes
(``client``, a Dask cluster) drew them.
"""

from __future__ import annotations

import os
import uuid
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
#: chunks between two settlements of the pairs
ROUND_CHUNKS = 2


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
        enabled: the pairs that collide sometimes: (pair, collisions, samples checked) sorted; a pair
            is checked until it is settled (see the module), so its count is over those samples.
        samples, random_state: the sampling.
        skipped: collision shapes that could not be built (left out).
    """

    robot: str
    links: tuple[str, ...]
    disabled: tuple[MatrixEntry, ...]
    enabled: tuple[tuple[Pair, int, int], ...]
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
    """What a process needs to count collisions in chunks (coal's objects do not travel: a new
    process loads the geometry once per job, keyed on ``key``)."""

    key: str
    robot: Robot
    package_paths: tuple[str, ...]
    base_dir: str | None
    pairs: tuple[Pair, ...]
    samples: int
    random_state: int


#: per process: job key -> the checker of all its pairs (the geometry loaded once)
_CHECKERS: dict[str, SelfCollision] = {}


def _checker_of(job: _Job) -> SelfCollision:
    found = _CHECKERS.get(job.key)
    if found is None:
        geometry = collision_geometry(job.robot, package_paths=job.package_paths, base_dir=job.base_dir,
                                      links=sorted({name for p in job.pairs for name in p}))
        found = _CHECKERS[job.key] = SelfCollision(job.robot, geometry, job.pairs)
        while len(_CHECKERS) > 4:
            _CHECKERS.pop(next(iter(_CHECKERS)))
    return found


def _count_chunk(job: _Job, task: tuple[int, tuple[int, ...]]) -> np.ndarray:
    """Collisions of the pairs ``job.pairs[k]`` for k in ``active`` in sample chunk ``chunk``, shape
    (len(active),) int64 in that order."""
    chunk, active = task
    count = min(CHUNK, job.samples - chunk * CHUNK)
    Q = random_configurations(job.robot.compiled, chunk, count, job.random_state)
    checker = _checker_of(job).subset([job.pairs[k] for k in active])
    hits = checker.collisions(Q).sum(axis=0)
    index = {p: k for k, p in enumerate(checker.pairs)}   # the checker keeps its pairs sorted
    return np.array([hits[index[job.pairs[k]]] for k in active], dtype=np.int64)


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
    job = _Job(uuid.uuid4().hex, robot, roots, base_dir, sampled, int(samples), int(random_state))
    _CHECKERS[job.key] = SelfCollision(robot, geometry, sampled)
    counts = np.zeros(len(sampled), dtype=np.int64)
    checked = np.zeros(len(sampled), dtype=np.int64)
    chunks = -(-int(samples) // CHUNK)
    active = tuple(range(len(sampled)))
    try:
        for first in range(0, chunks, ROUND_CHUNKS):
            tasks = [(c, active) for c in range(first, min(chunks, first + ROUND_CHUNKS))] if active else []
            for (chunk, _), part in zip(tasks, map_ordered(_count_chunk, tasks, client=client, shared=(job,))):
                counts[list(active)] += part
                checked[list(active)] += min(CHUNK, int(samples) - chunk * CHUNK)
            misses = checked - counts
            active = tuple(k for k in active if not (counts[k] > 0 and misses[k] > (1.0 - always) * samples))
            if progress is not None:
                progress(min(int(samples), (first + ROUND_CHUNKS) * CHUNK), int(samples))
    finally:
        _CHECKERS.pop(job.key, None)
    enabled = []
    for p, n, m in zip(sampled, counts.tolist(), checked.tolist()):
        if n == 0:
            reasons[p] = MatrixEntry(*p, "Never", 0)
        elif n >= always * samples:
            reasons[p] = MatrixEntry(*p, "Always", n)
        else:
            enabled.append((p, n, m))
    return CollisionMatrix(robot.name or "", links, tuple(reasons[p] for p in sorted(reasons)), tuple(enabled),
                           int(samples), int(random_state), geometry.skipped)
