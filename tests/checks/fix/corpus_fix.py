"""``--fix --unsafe-fixes`` over the real corpus, verified file by file (also ``python -m
tests.checks.fix.corpus_fix`` for the counts).

For every corpus file that the fixes change (one pass, on a copy): the fixed file still loads,
no longer has the fixed findings, has the same FK on every link at random configurations, still
parses with urdfdom's ``check_urdf`` (where the original did), and differs from the original only
inside the spans of the applied edits (found by difflib on the two texts, not by trusting the
edits).
"""

from __future__ import annotations

import difflib
import os
import shutil
import subprocess
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from robokin.checks.engine import check_paths
from robokin.checks.fixes.apply import plan_fixes, write_fixes

CORPUS = Path(__file__).resolve().parents[2] / "corpus"


@dataclass
class FileVerdict:
    path: str
    fixed: Counter = field(default_factory=Counter)
    problems: list[str] = field(default_factory=list)


def changed_ranges(before: str, after: str) -> list[tuple[int, int]]:
    """[start, end) ranges of ``before`` that differ in ``after`` (an insertion: start == end)."""
    sm = difflib.SequenceMatcher(None, before, after, autojunk=False)
    return [(i1, i2) for tag, i1, i2, _, _ in sm.get_opcodes() if tag != "equal"]


def _inside(r: tuple[int, int], spans: list[tuple[int, int]]) -> bool:
    return any(s <= r[0] and r[1] <= e for s, e in spans)


def _fk(robot, q):  # type: ignore[no-untyped-def]
    return robot.fk(q)


def verify_corpus(work: Path, check_urdf: str | None) -> list[FileVerdict]:
    """Copy the corpus to ``work``, apply one pass of every fix there, verify each changed file."""
    import robokin

    dst = work / "corpus"
    shutil.copytree(CORPUS, dst, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    report = check_paths([str(dst)], target="mujoco")
    plan = plan_fixes(report.diagnostics, report.sources, unsafe=True)
    originals = {real: before for real, (_, before, _) in plan.texts.items()}
    edits: dict[str, list[tuple[int, int]]] = {}
    fixed: dict[str, list] = {}
    for d in plan.fixed:
        for e in d.fix.edits:
            edits.setdefault(os.path.realpath(e.path), []).append(e.offsets)
        fixed.setdefault(os.path.realpath(d.path), []).append(d)
    urdfdom_ok = {real: _parses(check_urdf, real) for real in originals} if check_urdf else {}
    old_robots = {real: robokin.load(real, problems=[]) for real in originals}
    written, refused = write_fixes(plan)
    assert not refused, refused
    out = []
    rng = np.random.default_rng(0)
    for real, before in sorted(originals.items()):
        v = FileVerdict(os.path.relpath(real, dst))
        v.fixed.update(d.code for d in fixed.get(real, ()))
        after = Path(real).read_text(encoding="utf-8")
        outside = [r for r in changed_ranges(before, after) if not _inside(r, edits.get(real, []))]
        if outside:
            v.problems.append(f"changed outside the fixed spans at offsets {outside[:3]}")
        try:
            new = robokin.load(real, problems=[])
        except Exception as exc:  # noqa: BLE001 - the verdict names it
            v.problems.append(f"no longer loads: {exc}")
            out.append(v)
            continue
        old = old_robots[real]
        if old.dof:
            lo = np.nan_to_num(old.compiled.lower, nan=-1.0, posinf=1.0, neginf=-1.0)
            hi = np.nan_to_num(old.compiled.upper, nan=1.0, posinf=1.0, neginf=-1.0)
            q = rng.uniform(np.minimum(lo, hi), np.maximum(lo, hi), (20, old.dof))
        else:
            q = np.zeros((1, 0))
        a, b = _fk(old, q), _fk(new, q)
        if set(a) != set(b) or any(not np.allclose(a[k], b[k], atol=1e-12, rtol=0) for k in a):
            v.problems.append("FK differs")
        after_report = check_paths([real], target="mujoco")
        remaining = {(d.code, d.element) for d in after_report.diagnostics}
        again = [d.code for d in fixed.get(real, ()) if (d.code, d.element) in remaining]
        if again:
            v.problems.append(f"still has fixed findings {sorted(set(again))}")
        if urdfdom_ok.get(real) and not _parses(check_urdf, real):
            v.problems.append("check_urdf no longer parses it")
        out.append(v)
    return out


def _parses(check_urdf: str, path: str) -> bool:
    return subprocess.run([check_urdf, path], capture_output=True, timeout=60).returncode == 0


if __name__ == "__main__":
    import sys
    import tempfile

    exe = shutil.which("check_urdf") or str(Path(sys.executable).parent / "check_urdf")
    with tempfile.TemporaryDirectory() as tmp:
        verdicts = verify_corpus(Path(tmp), exe)
    total = Counter()
    for v in verdicts:
        total.update(v.fixed)
        for p in v.problems:
            print(v.path, p)
    print(f"{len(verdicts)} files changed, {sum(total.values())} findings fixed: {dict(sorted(total.items()))}; "
          f"{sum(1 for v in verdicts if not v.problems)} pass every check")
