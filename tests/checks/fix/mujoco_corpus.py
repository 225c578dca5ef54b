"""Which corpus files MuJoCo refuses for their inertias, before and after ``--fix --unsafe-fixes
--target mujoco`` (also ``python -m tests.checks.fix.mujoco_corpus`` for the counts).

The corpus ships no meshes, so MuJoCo is given each file without its mesh geometry (robokin reads
and writes the real file; the copy MuJoCo loads drops the ``<visual>`` and ``<collision>``
elements that name a mesh, the same before and after): what it refuses is then what the
description itself says. "For its inertias" means MuJoCo's error names mass or inertia.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from lxml import etree

CORPUS = Path(__file__).resolve().parents[2] / "corpus"
_INERTIA_WORDS = ("inertia", "mass")


def mujoco_error(path: Path) -> str | None:
    """MuJoCo's error loading ``path`` without its mesh geometry, or None when it loads."""
    import mujoco

    data = path.read_bytes()
    head = data.lstrip()
    if head.startswith(b"<?xml"):
        data = head[head.index(b"?>") + 2:]
    parser = etree.XMLParser(recover=True, resolve_entities=False, no_network=True)
    root = etree.fromstring(data, parser)
    if root is None:
        return "unreadable"
    for el in list(root.iter("visual", "collision")):
        if el.find(".//mesh") is not None:
            el.getparent().remove(el)
    for el in list(root.iter()):  # undeclared prefixes (drake:) are kept by recovery; MuJoCo needs none
        if isinstance(el.tag, str) and ":" in el.tag and el.getparent() is not None:
            el.getparent().remove(el)
    try:
        mujoco.MjModel.from_xml_string(etree.tostring(root).decode())
    except ValueError as exc:
        return str(exc)
    return None


def refused_for_inertia(message: str | None) -> bool:
    return message is not None and any(w in message.lower() for w in _INERTIA_WORDS)


def before_after(work: Path, density: float | None) -> tuple[list[str], list[str], dict[str, str]]:
    """(files refused for inertias before, those still refused after the fixes, their errors after)."""
    from robokin.checks.engine import check_paths
    from robokin.checks.fixes.run import fix_run

    dst = work / "corpus"
    shutil.copytree(CORPUS, dst, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    files = sorted(dst.rglob("*.urdf"))
    before = [p for p in files if refused_for_inertia(mujoco_error(p))]
    fix_run(lambda: check_paths([str(p) for p in before], target="mujoco", density=density), unsafe=True)
    after = {p: mujoco_error(p) for p in before}
    still = [p for p, e in after.items() if refused_for_inertia(e)]
    rel = lambda p: p.relative_to(dst).as_posix()  # noqa: E731
    return [rel(p) for p in before], [rel(p) for p in still], {rel(p): after[p] or "" for p in still}


if __name__ == "__main__":
    import tempfile

    for density in (None, 1000.0):
        with tempfile.TemporaryDirectory() as tmp:
            before, still, errors = before_after(Path(tmp), density)
        print(f"--density {density}: refused for inertias before {len(before)}, after {len(still)}")
        for p in still:
            print("  ", p, errors[p][:150])
