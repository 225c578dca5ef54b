"""TP07 mimic-cycle."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["MimicCycle"]


class MimicCycle(Rule):
    """Mimic joints that follow each other in a circle (a mimics b, b mimics a; or a mimics a).

    Why: no joint in the circle has a value of its own, so none has one at all. Consumers that
    resolve mimic chains loop or fail (Pinocchio, MoveIt); the others read all of them as 0.

    Fails:
        <joint name="a" ...><mimic joint="b"/></joint>
        <joint name="b" ...><mimic joint="a"/></joint>

    Passes:
        <joint name="a" .../>
        <joint name="b" ...><mimic joint="a"/></joint>

    Fix: none: which joint leads is not in the file.

    Options: none
    """

    code = "TP07"
    name = "mimic-cycle"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        by_name = topology(ctx.robot).joints_by_name
        target = {name: js[0].mimic.joint for name, js in by_name.items()
                  if js[0].mimic is not None and js[0].mimic.joint}
        reported: set[str] = set()
        for start in target:
            if start in reported:
                continue
            path, index = [start], {start: 0}
            nxt = target.get(start)
            while nxt is not None and nxt in target and nxt not in index:
                index[nxt] = len(path)
                path.append(nxt)
                nxt = target.get(nxt)
            if nxt is None or nxt not in index:
                continue
            cycle = path[index[nxt]:]
            if reported.intersection(cycle):
                continue
            reported.update(cycle)
            joint = by_name[cycle[0]][0]
            ring = " -> ".join(q(n) for n in [*cycle, cycle[0]])
            yield Finding(f"mimic joints follow each other in a cycle: {ring}", span_of(joint.mimic, joint))
