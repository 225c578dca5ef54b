"""``--fix --unsafe-fixes`` over the real corpus, verified file by file (also ``python -m
tests.checks.fix.corpus_fix`` for the counts).

For every corpus file that the fixes change (one pass, on a copy): the fixed file still loads,
no longer has the fixed findings, has the same FK on every link at random configurations, still
parses with urdfdom's ``check_urdf`` and still reads in Pinocchio (where the original did), and differs from the original only
inside the spans of the applied edits (the text between the spans is found unchanged and in order;
the edits' replacement texts are not trusted).
"""

from __future__ import annotations

import os
import shutil
import subprocess
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from robokin.checks.engine import check_paths
from robokin.checks.fixes.apply import plan_fixes, write_fixes
from robokin.errors import RobokinError

CORPUS = Path(__file__).resolve().parents[2] / "corpus"


@dataclass
class FileVerdict:
    path: str
    fixed: Counter = field(default_factory=Counter)
    problems: list[str] = field(default_factory=list)
    findings_before: int = 0
    findings_after: int = 0


def only_spans_changed(before: str, after: str, spans: list[tuple[int, int]]) -> bool:
    """Whether ``after`` is ``before`` with only the ``[start, end)`` spans of ``before`` replaced
    (by anything): the text between the spans is found in ``after`` whole and in order, the
    first piece at its start and the last at its end (glob matching, which needs no edit text)."""
    merged: list[list[int]] = []
    for s, e in sorted(spans):
        if merged and s <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], e)
        else:
            merged.append([s, e])
    cuts = [0] + [x for m in merged for x in m] + [len(before)]
    pieces = [before[cuts[i]:cuts[i + 1]] for i in range(0, len(cuts), 2)]
    if len(pieces) == 1:
        return after == before
    first, *middle, last = pieces
    if not (after.startswith(first) and after.endswith(last) and len(first) + len(last) <= len(after)):
        return False
    at, end = len(first), len(after) - len(last)
    for piece in middle:
        at = after.find(piece, at, end)
        if at < 0:
            return False
        at += len(piece)
    return True


def _fk_difference(old, new, rng) -> str | None:  # type: ignore[no-untyped-def]
    """What differs in FK between two loads at 20 random configurations within the limits, or None
    (also None when neither has kinematics: a file with no single root link fails alike)."""
    try:
        dof = old.dof
        lo = np.nan_to_num(old.compiled.lower, nan=-1.0, posinf=1.0, neginf=-1.0)
        hi = np.nan_to_num(old.compiled.upper, nan=1.0, posinf=1.0, neginf=-1.0)
    except RobokinError as exc:
        try:
            _ = new.compiled
        except RobokinError as again:
            return None if str(again) == str(exc) else f"kinematics fail differently: {again}"
        return f"kinematics changed: the original failed ({exc}), the fixed one does not"
    q = rng.uniform(np.minimum(lo, hi), np.maximum(lo, hi), (20, dof)) if dof else np.zeros((1, 0))
    a, b = old.fk(q), new.fk(q)
    if set(a) != set(b) or any(not np.allclose(a[k], b[k], atol=1e-12, rtol=0) for k in a):
        return "FK differs"
    return None


def verify_corpus(work: Path, check_urdf: str | None, pinocchio=None) -> list[FileVerdict]:  # type: ignore[no-untyped-def]
    """Copy the corpus to ``work``, apply one pass of every fix there, verify each changed file
    (with urdfdom's ``check_urdf`` executable and the ``pinocchio`` module where given)."""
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
    pinocchio_ok = {real: _pinocchio_reads(pinocchio, real) for real in originals} if pinocchio else {}
    old_robots = {real: robokin.load(real, problems=[]) for real in originals}
    written, refused = write_fixes(plan)
    assert not refused, refused
    out = []
    rng = np.random.default_rng(0)
    after_report = check_paths(sorted(originals), target="mujoco")
    remaining = {(os.path.realpath(d.path), d.code, d.element) for d in after_report.diagnostics}
    count_before = Counter(os.path.realpath(d.path) for d in report.diagnostics)
    count_after = Counter(os.path.realpath(d.path) for d in after_report.diagnostics)
    # a fix breaks urdfdom's parse when the fixed file fails and the original (kept in memory) parsed
    urdfdom_after = _parse_all(check_urdf, originals) if check_urdf else {}
    urdfdom_broken = _parse_all_texts(check_urdf, {real: originals[real] for real, ok in urdfdom_after.items()
                                                   if not ok}) if check_urdf else {}
    for real, before in sorted(originals.items()):
        v = FileVerdict(os.path.relpath(real, dst))
        v.fixed.update(d.code for d in fixed.get(real, ()))
        v.findings_before, v.findings_after = count_before[real], count_after[real]
        after = Path(real).read_text(encoding="utf-8")
        if not only_spans_changed(before, after, edits.get(real, [])):
            v.problems.append("changed outside the fixed spans")
        try:
            new = robokin.load(real, problems=[])
        except Exception as exc:  # noqa: BLE001 - the verdict names it
            v.problems.append(f"no longer loads: {exc}")
            out.append(v)
            continue
        fk = _fk_difference(old_robots[real], new, rng)
        if fk:
            v.problems.append(fk)
        again = [d.code for d in fixed.get(real, ()) if (real, d.code, d.element) in remaining]
        if again:
            v.problems.append(f"still has fixed findings {sorted(set(again))}")
        if urdfdom_broken.get(real):
            v.problems.append("check_urdf no longer parses it")
        if pinocchio_ok.get(real) and not _pinocchio_reads(pinocchio, real):
            v.problems.append("Pinocchio no longer reads it")
        out.append(v)
    return out


def _pinocchio_reads(pinocchio, path: str) -> bool:  # type: ignore[no-untyped-def]
    try:
        pinocchio.buildModelFromUrdf(path)
    except Exception:  # noqa: BLE001 - Pinocchio raises ValueError or RuntimeError
        return False
    return True


def _parses(check_urdf: str, path: str) -> bool:
    return subprocess.run([check_urdf, path], capture_output=True, timeout=60).returncode == 0


def _parse_all(check_urdf: str, paths) -> dict[str, bool]:  # type: ignore[no-untyped-def]
    """``_parses`` of every path, the ``check_urdf`` processes run four at a time (each one mostly
    waits on its own start-up)."""
    from concurrent.futures import ThreadPoolExecutor

    paths = list(paths)
    with ThreadPoolExecutor(4) as pool:
        return dict(zip(paths, pool.map(lambda p: _parses(check_urdf, p), paths)))


def _parse_all_texts(check_urdf: str, texts: dict[str, str]) -> dict[str, bool]:
    """For each file, whether its original text (written next to it, so that its relative paths
    resolve alike) parses with ``check_urdf``."""
    copies = {}
    for real, text in texts.items():
        copy = Path(real).with_name("original-" + Path(real).name)
        copy.write_text(text, encoding="utf-8")
        copies[real] = str(copy)
    parsed = _parse_all(check_urdf, copies.values())
    return {real: parsed[copy] for real, copy in copies.items()}


if __name__ == "__main__":
    import sys
    import tempfile

    exe = shutil.which("check_urdf") or str(Path(sys.executable).parent / "check_urdf")
    with tempfile.TemporaryDirectory() as tmp:
        import pinocchio

        verdicts = verify_corpus(Path(tmp), exe, pinocchio)
    total = Counter()
    for v in verdicts:
        total.update(v.fixed)
        for p in v.problems:
            print(v.path, p)
    print(f"{len(verdicts)} files changed, {sum(total.values())} findings fixed: {dict(sorted(total.items()))}; "
          f"{sum(1 for v in verdicts if not v.problems)} pass every check; findings in these files "
          f"(--target mujoco) {sum(v.findings_before for v in verdicts)} before, "
          f"{sum(v.findings_after for v in verdicts)} after")
