"""The chains ``robokin diff`` compares when no tip is given, found in O(n log n) for trees of n links.

Links are stored depth first (:class:`robokin.kinematics.compiled.CompiledRobot`), so the subtree
of link i is the index range [i, end[i]): "a is an ancestor of b" is a range test. The tip wanted
is the common link whose chains in A and B share the most joint variables (by name), then whose
chains are closest in length; without one, each tree's leaf with the most variables. Counting the
shared variables of every common link at once is a sweep over A's tree in preorder that keeps, in
a Fenwick tree over B's link order, +1 on B's subtree of each shared variable's joint whose joint
in A is on the current path: a point query at the link's place in B is then its shared count.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..kinematics.compiled import CompiledRobot

__all__ = ["default_tips", "leaf_tip"]


def _subtree_ends(cr: CompiledRobot) -> list[int]:
    """end[i]: one past the last link of i's subtree (depth-first order)."""
    end = list(range(1, len(cr.links) + 1))
    for i in range(len(cr.links) - 1, 0, -1):
        parent = cr.links[i].parent
        end[parent] = max(end[parent], end[i])
    return end


def _owned(cr: CompiledRobot) -> list[tuple[str, ...]]:
    """The variable names each link's joint owns (mimic joints own none)."""
    out: list[tuple[str, ...]] = []
    for link in cr.links:
        if link.joint is None or link.joint.mimic is not None:
            out.append(())
            continue
        names = dict.fromkeys(cr.joint_names[cr.motions[m].variable] for m in link.motions)
        out.append(tuple(names))
    return out


def _counts(cr: CompiledRobot, owned: list[tuple[str, ...]], start: int, end: list[int]) -> dict[int, int]:
    """Variables on the path start -> link, for every link of start's subtree."""
    count = {start: 0}
    for i in range(start + 1, end[start]):
        count[i] = count[cr.links[i].parent] + len(owned[i])
    return count


class _Fenwick:
    """Range add, point query over positions 0..n-1."""

    def __init__(self, n: int) -> None:
        self.tree = [0] * (n + 1)

    def _add(self, i: int, value: int) -> None:
        i += 1
        while i < len(self.tree):
            self.tree[i] += value
            i += i & -i

    def add_range(self, lo: int, hi: int, value: int) -> None:
        """value on [lo, hi)."""
        self._add(lo, value)
        if hi < len(self.tree) - 1:
            self._add(hi, -value)

    def at(self, i: int) -> int:
        i += 1
        total = 0
        while i > 0:
            total += self.tree[i]
            i -= i & -i
        return total


def leaf_tip(cr: CompiledRobot, base: str | None) -> str:
    """The leaf below ``base`` (None: the root) whose chain has the most variables, then the deepest,
    then the first; ``base`` itself when it is a leaf."""
    start = cr.link_index[base] if base is not None else 0
    end = _subtree_ends(cr)
    count = _counts(cr, _owned(cr), start, end)
    depth = {start: 0}
    best: tuple[int, int, int] | None = None
    for i in range(start, end[start]):
        if i != start:
            depth[i] = depth[cr.links[i].parent] + 1
        if end[i] != i + 1:
            continue   # not a leaf
        key = (count[i], depth[i], -i)
        if best is None or key > best:
            best = key
    return cr.links[-best[2]].name if best is not None else cr.links[start].name


def default_tips(a: CompiledRobot, b: CompiledRobot, base_a: str | None, base_b: str | None,
                 by_order: bool) -> tuple[str, str]:
    """(tip in A, tip in B): see the module docstring. ``by_order`` compares no names: the leaves."""
    if not by_order:
        best = _best_common(a, b, base_a, base_b)
        if best is not None:
            return best, best
    return leaf_tip(a, base_a), leaf_tip(b, base_b)


def _best_common(a: CompiledRobot, b: CompiledRobot, base_a: str | None, base_b: str | None) -> str | None:
    start_a = a.link_index[base_a] if base_a is not None else 0
    start_b = b.link_index[base_b] if base_b is not None else 0
    end_a, end_b = _subtree_ends(a), _subtree_ends(b)
    owned_a, owned_b = _owned(a), _owned(b)
    count_a, count_b = _counts(a, owned_a, start_a, end_a), _counts(b, owned_b, start_b, end_b)
    owner_b = {name: i for i in range(start_b + 1, end_b[start_b]) for name in owned_b[i]}
    active = _Fenwick(len(b.links))
    stack: list[tuple[int, list[int]]] = []   # (end of an A ancestor's subtree, the B links it added)
    best, best_key = None, (0, 0)
    for i in range(start_a, end_a[start_a]):
        while stack and stack[-1][0] <= i:
            for j in stack.pop()[1]:
                active.add_range(j, end_b[j], -1)
        added = [owner_b[name] for name in owned_a[i] if name in owner_b] if i != start_a else []
        for j in added:
            active.add_range(j, end_b[j], 1)
        stack.append((end_a[i], added))
        j = b.link_index.get(a.links[i].name)
        if j is None or not start_b <= j < end_b[start_b]:
            continue
        shared = active.at(j)
        key = (shared, -abs(count_a[i] - count_b[j]))
        if shared and key > best_key:
            best, best_key = a.links[i].name, key
    return best
