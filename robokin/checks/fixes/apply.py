"""Applying fixes: pick the fixes a run may apply, merge their edits, write or diff the files.

Edits are applied to the text each fix was computed against; every other character stays.
A fix is applied whole or not at all: when one of its edits overlaps an edit already taken
(other than the very same edit, which a macro expanded twice proposes twice), the fix waits for
the next pass. Files are written atomically (:mod:`robokin.io.atomic`), and never when the file
on disk no longer holds the text that was checked, nor when the path is a symbolic link (the
link's target may lie anywhere; fix the file it points to).
"""

from __future__ import annotations

import difflib
import os
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from .model import Edit, Fix
from .resolve import SourceTexts, read_text

__all__ = ["FixPlan", "plan_fixes", "unified_diff", "write_fixes"]


@dataclass
class FixPlan:
    """What a run's fixes do.

    Attributes:
        texts: real path -> (path as shown, the text before, the text after) of each changed file.
        fixed: the findings whose fix is in ``texts``.
        skipped: findings whose fix overlapped another's (a later pass may apply them).
    """

    texts: dict[str, tuple[str, str, str]] = field(default_factory=dict)
    fixed: list[Any] = field(default_factory=list)
    skipped: list[Any] = field(default_factory=list)


def _wanted(fix: Fix | None, unsafe: bool) -> bool:
    return fix is not None and fix.applicable and (fix.safe or unsafe)


def plan_fixes(diagnostics: Iterable[Any], sources: SourceTexts, *, unsafe: bool = False) -> FixPlan:
    """The edits of every applicable fix (safe ones; unsafe ones too with ``unsafe``), merged."""
    plan = FixPlan()
    taken: dict[str, list[Edit]] = {}
    shown: dict[str, str] = {}
    seen: set[int] = set()
    for d in diagnostics:
        fix = getattr(d, "fix", None)
        if not _wanted(fix, unsafe) or id(fix) in seen:
            continue
        seen.add(id(fix))
        new = [(os.path.realpath(e.path), e) for e in fix.edits]
        if any(sources.text_of(real) is None for real, _ in new):
            plan.skipped.append(d)
            continue
        if any(_conflicts(e, taken.get(real, ())) for real, e in new):
            plan.skipped.append(d)
            continue
        for real, e in new:
            if not any(_same(e, t) for t in taken.get(real, ())):
                taken.setdefault(real, []).append(e)
                shown.setdefault(real, e.path)
        plan.fixed.append(d)
    for real, edits in taken.items():
        before = sources.text_of(real) or ""
        after = before
        for e in sorted(edits, key=lambda e: e.offsets, reverse=True):
            start, end = e.offsets
            after = after[:start] + e.text + after[end:]
        if after != before:
            plan.texts[real] = (shown[real], before, after)
    return plan


def _same(a: Edit, b: Edit) -> bool:
    return a.offsets == b.offsets and a.text == b.text


def _conflicts(e: Edit, taken: Iterable[Edit]) -> bool:
    """An edit overlaps a taken one (two insertions at one place overlap too), unless identical."""
    s, t = e.offsets
    for o in taken:
        if _same(e, o):
            continue
        u, v = o.offsets
        if (s < v and u < t) or (s == t == u == v):
            return True
    return False


def unified_diff(plan: FixPlan) -> str:
    """The plan as a unified diff (``--- PATH`` / ``+++ PATH``, as ruff prints it), files in order."""
    out: list[str] = []
    for _, (shown, before, after) in sorted(plan.texts.items(), key=lambda kv: kv[1][0]):
        name = shown.replace(os.sep, "/")
        lines = difflib.unified_diff(before.splitlines(keepends=True), after.splitlines(keepends=True),
                                     name, name)
        for line in lines:
            out.append(line if line.endswith("\n") else line + "\n\\ No newline at end of file\n")
    return "".join(out)


def write_fixes(plan: FixPlan) -> tuple[list[str], list[str]]:
    """Write every changed file of ``plan`` atomically: (paths written, one-line reasons for the
    files not written)."""
    from ...errors import RobokinError
    from ...io.atomic import atomic_write_bytes

    written, refused = [], []
    for shown, before, after in sorted(plan.texts.values()):
        if os.path.islink(shown):
            refused.append(f"{shown}: not fixed: it is a symbolic link (to {os.readlink(shown)}); "
                           "fix the file it points to")
            continue
        now = read_text(shown)
        if now is None or now[1] != before:
            refused.append(f"{shown}: not fixed: the file changed on disk since it was checked")
            continue
        bom = b"\xef\xbb\xbf" if now[0].startswith(b"\xef\xbb\xbf") else b""
        try:
            atomic_write_bytes(shown, bom + after.encode("utf-8"))
        except RobokinError as exc:
            refused.append(f"{shown}: not fixed: {exc}")
            continue
        written.append(shown)
    return written, refused
