"""Self-collision: collision geometry as coal objects, queries over configurations, the SRDF matrix.

Needs the optional extra ``pip install "robokin[collision]"`` (coal); without it every entry
point raises :class:`~robokin.errors.MissingDependencyError` whose message is that line.

    from robokin.collision import collision_geometry, SelfCollision, collision_matrix
    geometry = collision_geometry(robot, package_paths=["ros_ws/src"])
    checker = SelfCollision.all_pairs(robot, geometry)          # every non-adjacent pair
    checker.colliding_pairs(q)                                  # [("link1", "link4"), ...]
    matrix = collision_matrix(robot, geometry=geometry, samples=10_000, random_state=0)
"""

from ._coal import is_available
from .adjacency import Pair, adjacent_pairs, pair
from .checker import SelfCollision
from .configurations import default_configuration, random_configurations, sampling_bounds
from .geometry import CollisionGeometry, CollisionShape, SkippedShape, collision_geometry
from .matrix import ALWAYS, CollisionMatrix, MatrixEntry, collision_matrix

__all__ = [
    "is_available", "Pair", "pair", "adjacent_pairs", "SelfCollision", "default_configuration",
    "random_configurations", "sampling_bounds", "CollisionGeometry", "CollisionShape", "SkippedShape",
    "collision_geometry", "ALWAYS", "CollisionMatrix", "MatrixEntry", "collision_matrix",
]
