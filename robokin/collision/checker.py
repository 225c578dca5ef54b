"""Self-collision queries: which link pairs collide at which configurations.

:class:`SelfCollision` checks a chosen set of link pairs over a batch of configurations in two
phases:

1. **broad phase**, vectorised over the batch: robokin's FK gives every shape's pose, the 8 corners
   of the box around each shape become a world-aligned box per configuration, and a pair of shapes
   goes on only where their boxes overlap (coal's broad-phase managers hold one scene at a time,
   and their Python binding cannot hand the pairs back without a Python callback per pair);
2. **narrow phase**, exact, in coal (``coal.collide``: GJK/EPA on primitives, the OBB-RSS
   hierarchy on meshes), for the remaining (configuration, shape pair), stopping at the first
   contact of each link pair. A mesh is first tested by its convex hull (GJK, cheap): when the
   hulls do not touch, neither do the meshes inside them, and the triangle test is skipped (on
   Talos this rules out about 80 % of the mesh pairs the boxes let through).

Two links collide when any shape of one touches any shape of the other (penetration or contact;
coal's ``security_margin`` widens that by a distance when asked).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..kinematics.fk import as_configuration, link_poses
from ..model import Robot
from ._coal import coal
from .adjacency import Pair, adjacent_pairs, pair
from .geometry import CollisionGeometry

__all__ = ["SelfCollision", "PAIR_CHUNK"]

#: configurations per pass of the broad phase (bounds the memory of the poses)
PAIR_CHUNK = 1024


@dataclass(frozen=True, eq=False)
class _ShapePairs:
    """The shape index pairs (into the geometry's shapes) of each checked link pair."""

    a: np.ndarray       # (S,) shape index on the first link
    b: np.ndarray       # (S,) shape index on the second link
    owner: np.ndarray   # (S,) index of the link pair


class SelfCollision:
    """Checks the link pairs ``pairs`` of ``robot`` for collision.

    Args:
        robot: the description.
        geometry: its collision shapes (:func:`robokin.collision.collision_geometry`).
        pairs: the link pairs to check (canonical, see :func:`robokin.collision.pair`); pairs
            naming a link without shapes are dropped.
        margin: report pairs closer than this distance [m] as colliding (0: touching).
    """

    def __init__(self, robot: Robot, geometry: CollisionGeometry, pairs: Iterable[Pair], *,
                 margin: float = 0.0) -> None:
        lib = coal()
        self.robot = robot
        self.geometry = geometry
        solid = set(geometry.links)
        self.pairs: tuple[Pair, ...] = tuple(sorted({pair(*p) for p in pairs if p[0] in solid and p[1] in solid
                                                     and p[0] != p[1]}))
        self.margin = float(margin)
        shapes_of: dict[str, list[int]] = {}
        for i, s in enumerate(geometry.shapes):
            shapes_of.setdefault(s.link, []).append(i)
        a, b, owner = [], [], []
        for k, (l1, l2) in enumerate(self.pairs):
            for i in shapes_of[l1]:
                for j in shapes_of[l2]:
                    a.append(i)
                    b.append(j)
                    owner.append(k)
        used = sorted(set(a) | set(b))                      # the shapes checked, by index into geometry.shapes
        local = {i: u for u, i in enumerate(used)}
        self._sp = _ShapePairs(np.array([local[i] for i in a], dtype=np.int64),
                               np.array([local[j] for j in b], dtype=np.int64), np.array(owner, dtype=np.int64))
        self._shapes = tuple(geometry.shapes[i] for i in used)
        self._links = sorted({s.link for s in self._shapes})
        self._link_of = np.array([self._links.index(s.link) for s in self._shapes], dtype=np.int64)
        names = robot.compiled.link_names
        self._link_index = tuple(names.index(link) for link in self._links)
        self._T_link_shape = np.stack([s.T_link_shape for s in self._shapes]) if used else np.zeros((0, 4, 4))
        corners = np.stack([s.corners for s in self._shapes]) if used else np.zeros((0, 8, 3))
        self._center = 0.5 * (corners.max(axis=1) + corners.min(axis=1))   # (U, 3) in each shape's frame
        self._half = 0.5 * (corners.max(axis=1) - corners.min(axis=1))     # (U, 3)
        self._request = lib.CollisionRequest()
        self._request.num_max_contacts = 1
        self._request.enable_contact = False
        self._request.security_margin = self.margin
        self._result = lib.CollisionResult()
        self._lib = lib

    @classmethod
    def all_pairs(cls, robot: Robot, geometry: CollisionGeometry, *, disabled: Iterable[Pair] = (),
                  adjacent: bool = False, margin: float = 0.0) -> SelfCollision:
        """Every pair of links with geometry, less ``disabled`` and (unless ``adjacent``) the adjacent ones."""
        links = geometry.links
        skip = {pair(*p) for p in disabled}
        if not adjacent:
            skip |= adjacent_pairs(robot, links)
        candidates = (pair(x, y) for i, x in enumerate(links) for y in links[i + 1:])
        return cls(robot, geometry, (p for p in candidates if p not in skip), margin=margin)

    def subset(self, pairs: Iterable[Pair]) -> SelfCollision:
        """A checker of some of these pairs, on the same geometry (nothing is loaded again)."""
        return SelfCollision(self.robot, self.geometry, pairs, margin=self.margin)

    # -- queries ---------------------------------------------------------------------------------

    def collisions(self, q: Any, *, first: bool = False) -> np.ndarray:
        """Which pairs collide: q (dof,) -> (P,) bool; q (N, dof) -> (N, P) bool, P = len(pairs).
        With ``first``, a configuration's check stops at its first colliding pair (in the order of
        ``pairs``): a row then holds at most one True."""
        cr = self.robot.compiled
        Q = as_configuration(cr, q)
        single = Q.ndim == 1
        Q = np.atleast_2d(Q)
        out = np.zeros((len(Q), len(self.pairs)), dtype=bool)
        if self.pairs:
            for start in range(0, len(Q), PAIR_CHUNK):
                out[start:start + PAIR_CHUNK] = self._chunk(Q[start:start + PAIR_CHUNK], first)
        return out[0] if single else out

    def colliding_pairs(self, q: Any) -> list[Pair]:
        """The pairs that collide at one configuration q (dof,), in the order of ``pairs``."""
        hits = self.collisions(np.asarray(q, dtype=float).reshape(-1))
        return [p for p, hit in zip(self.pairs, hits) if hit]

    def clearances(self, q: Any) -> np.ndarray:
        """The distance between the links of each pair at one configuration q (dof,), shape (P,) [m]
        (coal's exact distance between their closest shapes; 0 or less where they touch)."""
        lib = self._lib
        Q = np.atleast_2d(as_configuration(self.robot.compiled, q))[:1]
        T = self.shape_poses(Q)[0]
        sp, shapes = self._sp, self._shapes
        out = np.full(len(self.pairs), np.inf)
        request, result = lib.DistanceRequest(), lib.DistanceResult()
        for k in range(len(sp.a)):
            i, j = sp.a[k], sp.b[k]
            result.clear()
            d = lib.distance(shapes[i].geometry, _transform(lib, T[i]), shapes[j].geometry, _transform(lib, T[j]),
                             request, result)
            out[sp.owner[k]] = min(out[sp.owner[k]], float(d))
        return out

    def is_free(self, q: Any) -> np.ndarray | bool:
        """True where no checked pair collides: q (dof,) -> bool; (N, dof) -> (N,) bool."""
        hits = self.collisions(q)
        return bool(not hits.any()) if hits.ndim == 1 else ~hits.any(axis=1)

    # -- the two phases --------------------------------------------------------------------------

    def shape_poses(self, Q: np.ndarray) -> np.ndarray:
        """T_root_shape of every checked shape, shape (N, U, 4, 4), in the order of ``shapes``."""
        if not self._links:
            return np.zeros((len(Q), 0, 4, 4))
        cr = self.robot.compiled
        if len(Q) == 1:   # one configuration: the single-configuration code (the batch code costs more)
            links = link_poses(cr, Q[0], self._link_index)[None]                   # (1, L, 4, 4)
        else:
            links = link_poses(cr, Q, self._link_index).transpose(1, 0, 2, 3)     # (N, L, 4, 4)
        return links[:, self._link_of] @ self._T_link_shape

    @property
    def shapes(self) -> tuple:
        """The checked shapes (those of the links of ``pairs``)."""
        return self._shapes

    def _chunk(self, Q: np.ndarray, first: bool = False) -> np.ndarray:
        T = self.shape_poses(Q)
        sp = self._sp
        hit = np.zeros((len(Q), len(self.pairs)), dtype=bool)
        box = self._boxes(T)
        A, B = box[:, sp.a], box[:, sp.b]                                   # (N, S, 6) each
        if self.margin:
            A = A + self.margin * np.array([-1.0, -1.0, -1.0, 1.0, 1.0, 1.0])   # A grown by the margin
        near = ((A[..., :3] <= B[..., 3:]) & (B[..., :3] <= A[..., 3:])).all(axis=2)   # (N, S)
        lib, shapes, request, result = self._lib, self._shapes, self._request, self._result
        transforms: dict[tuple[int, int], Any] = {}
        done = np.zeros(len(Q), dtype=bool)
        owners, first_shape, second_shape = sp.owner.tolist(), sp.a.tolist(), sp.b.tolist()
        rows, cols = np.nonzero(near)
        for n, k in zip(rows.tolist(), cols.tolist()):
            owner = owners[k]
            if done[n] or hit[n, owner]:
                continue
            i, j = first_shape[k], second_shape[k]
            ti = transforms.get((n, i)) or transforms.setdefault((n, i), _transform(lib, T[n, i]))
            tj = transforms.get((n, j)) or transforms.setdefault((n, j), _transform(lib, T[n, j]))
            si, sj = shapes[i], shapes[j]
            if si.hull is not None or sj.hull is not None:   # hulls apart: the meshes inside them too
                result.clear()
                if not lib.collide(si.hull or si.geometry, ti, sj.hull or sj.geometry, tj, request, result):
                    continue
            result.clear()
            if lib.collide(si.geometry, ti, sj.geometry, tj, request, result):
                hit[n, owner] = True
                done[n] = first
        return hit

    def _boxes(self, T: np.ndarray) -> np.ndarray:
        """World-aligned boxes of every shape, (lo, hi) side by side, shape (N, U, 6): the box of
        the shape's own box, centre R c + p and half extents |R| h."""
        R = T[..., :3, :3]
        center = (R @ self._center[:, :, None])[..., 0] + T[..., :3, 3]
        half = (np.abs(R) @ self._half[:, :, None])[..., 0]
        return np.concatenate((center - half, center + half), axis=-1)


def _transform(lib: Any, T: np.ndarray) -> Any:
    return lib.Transform3s(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]))
