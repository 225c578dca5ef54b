"""``--fix`` and ``--diff`` over a whole run: check, apply, check again until nothing changes.

A pass checks the paths, merges the fixes it may apply (:func:`~.apply.plan_fixes`) and writes
the files. Fixes that overlapped another wait for the next pass; a pass that writes nothing ends
the loop, and the report of the last check is what remains. ``--diff`` makes one pass and
writes nothing.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass, field

from ..engine import CheckReport
from .apply import plan_fixes, unified_diff, write_fixes

__all__ = ["FixOutcome", "fix_run", "diff_run", "MAX_PASSES"]

#: most check-and-fix passes of one ``--fix`` run
MAX_PASSES = 10


@dataclass
class FixOutcome:
    """What ``--fix`` or ``--diff`` did.

    Attributes:
        report: the findings that remain (for ``--diff``: those no fix would repair), with
            ``fixed`` set (for ``--diff``: the findings the fixes would repair).
        diff: the unified diff (``--diff`` only).
        written: the files written (``--fix`` only).
        refused: one line for each file not written, and why.
    """

    report: CheckReport
    diff: str = ""
    written: list[str] = field(default_factory=list)
    refused: list[str] = field(default_factory=list)


def fix_run(check: Callable[[], CheckReport], *, unsafe: bool = False) -> FixOutcome:
    """Check, apply the fixes (safe ones; unsafe ones too with ``unsafe``), repeat until a pass
    changes nothing; the outcome's report is the last check's."""
    fixed = 0
    written: list[str] = []
    refused: list[str] = []
    report = check()
    for _ in range(MAX_PASSES):
        plan = plan_fixes(report.diagnostics, report.sources, unsafe=unsafe)
        if not plan.texts:
            break
        done, skipped = write_fixes(plan)
        refused.extend(skipped)
        if not done:
            break
        wrote = {os.path.realpath(p) for p in done}
        fixed += sum(all(os.path.realpath(e.path) in wrote for e in d.fix.edits) for d in plan.fixed)
        written.extend(p for p in done if p not in written)
        report = check()
    report.fixed = fixed
    return FixOutcome(report, written=written, refused=refused)


def diff_run(check: Callable[[], CheckReport], *, unsafe: bool = False) -> FixOutcome:
    """One check; the diff of what ``--fix`` would change in it, and the findings it would leave."""
    report = check()
    plan = plan_fixes(report.diagnostics, report.sources, unsafe=unsafe)
    fixed = {id(d) for d in plan.fixed}
    for f in report.files:
        f.diagnostics = [d for d in f.diagnostics if id(d) not in fixed]
    report.fixed = len(fixed)
    return FixOutcome(report, diff=unified_diff(plan))
