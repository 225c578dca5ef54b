"""Nothing below robokin.cli imports typer or rich (DESIGN.md: the CLI is the only place)."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "robokin"


def test_no_typer_or_rich_below_cli():
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        if path.relative_to(PACKAGE).parts[0] == "cli":
            continue
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module or ""] if isinstance(node, ast.ImportFrom) and node.level == 0 else [])
            offenders += [f"{path}:{node.lineno} {n}" for n in names if n.split(".")[0] in ("typer", "rich", "click")]
    assert offenders == []


def test_help_does_not_import_the_heavy_modules():
    import subprocess
    import sys

    code = ("import sys, robokin.cli.app; heavy = [m for m in ('lxml', 'scipy', 'trimesh', 'yourdfpy', 'xacro', "
            "'matplotlib') if m in sys.modules]; print(','.join(heavy))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == ""
