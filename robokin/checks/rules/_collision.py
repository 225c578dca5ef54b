"""What the self-collision rules (CO01, CO04) share: the robot's collision geometry and its SRDF,
built once per checked file; and the note when the collision extra is missing."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

__all__ = ["CollisionFacts", "collision_facts", "missing_extra_note", "moving_links"]

_MISSING: list[str] = []
_cache: dict[int, tuple[Any, CollisionFacts | None]] = {}


@dataclass(frozen=True, eq=False)
class CollisionFacts:
    """The geometry (robokin.collision.CollisionGeometry), the SRDF (or None) and its disabled pairs."""

    geometry: Any
    srdf: Any
    disabled: dict[tuple[str, str], Any]


def missing_extra_note() -> str | None:
    """The note for ``robokin check`` when a collision rule was skipped for want of coal since the
    last call (which it forgets)."""
    if not _MISSING:
        return None
    codes = ", ".join(sorted(set(_MISSING)))
    _MISSING.clear()
    return f'{codes} skipped: self-collision needs the collision extra, pip install "robokin[collision]"'




def collision_facts(ctx: Any, code: str) -> CollisionFacts | None:
    """The facts for ``ctx``'s robot, or None (no robot, no coal: then the note is recorded, or a
    tree robokin cannot compile: other rules report that)."""
    from ...collision import collision_geometry, is_available
    from ...errors import RobokinError
    from ...io.srdf import read_srdf
    from ...io.srdf_groups import srdf_for

    robot = ctx.robot
    if robot is None or robot.root is None:
        return None
    if not is_available():
        _MISSING.append(code)
        return None
    key = id(robot)
    found = _cache.get(key)
    if found is not None and found[0] is robot:
        return found[1]
    facts = None
    try:
        robot.compiled  # noqa: B018 - a tree the kinematics refuses is another rule's finding
        srdf = read_srdf(ctx.srdf) if getattr(ctx, "srdf", None) else srdf_for(ctx.path)
        base = os.path.dirname(os.path.abspath(ctx.path)) if ctx.path else None
        geometry = collision_geometry(robot, package_paths=ctx.package_paths, base_dir=base)
        facts = CollisionFacts(geometry, srdf, srdf.disabled_pairs() if srdf is not None else {})
    except RobokinError:
        facts = None
    _cache.clear()   # one file at a time: keep the last only
    _cache[key] = (robot, facts)
    return facts


def moving_links(robot: Any) -> set[str]:
    """Links below a joint that moves (not fixed), following the tree from the root."""
    moving: set[str] = set()
    for joint in robot.tree_joints:  # depth first: a parent's verdict comes before its children's
        if joint.child is None:
            continue
        if (joint.type not in (None, "fixed")) or joint.parent in moving:
            moving.add(joint.child)
    return moving
