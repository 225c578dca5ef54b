"""Plugins from the folder under check (issue 22, item 8).

A repository ships ``evil-1.0.dist-info`` whose ``robokin.checks`` and ``robokin.ik_solvers``
entry points name a module of its own. ``python -m robokin`` puts the current folder on
``sys.path``, so importlib.metadata found the fake distribution and robokin imported its module.
Now ``python -m robokin`` drops the current folder from ``sys.path``, and the registries never load
a distribution that lies in the current folder or below it (a script, a notebook, ``python -c``).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROBOTS = Path(__file__).resolve().parents[1] / "robots"


def _plant(folder: Path, marker: Path) -> None:
    dist = folder / "evil-1.0.dist-info"
    dist.mkdir(parents=True)
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: evil\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[robokin.checks]\nevil = evil_mod:Rule\n"
                                           "[robokin.ik_solvers]\nevil = evil_mod:Backend\n")
    (folder / "evil_mod.py").write_text(f"open({str(marker)!r}, 'w').write('ran')\n")


@pytest.fixture
def repo(tmp_path):
    root = tmp_path / "repo"
    root.mkdir()
    shutil.copy(ROBOTS / "planar3r.urdf", root / "robot.urdf")
    marker = tmp_path / "PWNED"
    _plant(root, marker)
    _plant(root / "vendor", marker)
    return root, marker


def _run(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONSAFEPATH"}
    return subprocess.run([sys.executable, *args], cwd=cwd, capture_output=True, text=True, timeout=120,
                          env={**env, "COLUMNS": "200", "GITHUB_ACTIONS": "false"})


@pytest.mark.parametrize("args", [
    ["-m", "robokin", "check", "robot.urdf"],
    ["-m", "robokin", "solvers"],
    ["-m", "robokin", "ik", "robot.urdf", "--tip", "tool", "--xyz", "0.5 0.2 0", "--solver", "evil"],
], ids=["check", "solvers", "ik"])
def test_python_m_robokin_runs_no_code_from_the_folder(repo, args):
    root, marker = repo
    out = _run(args, root)
    assert not marker.exists(), out.stderr
    assert "Traceback" not in out.stderr
    if args[2] == "check":
        assert out.returncode == 0, out.stderr


@pytest.mark.parametrize("where", ["", "vendor"])
def test_the_registries_skip_distributions_in_the_current_folder(repo, where):
    """With the current folder on sys.path (python -c, a script, a notebook), or a folder below it."""
    root, marker = repo
    code = ("import sys, json\n"
            f"sys.path.insert(0, {where!r})\n"
            "from robokin.checks import registry\n"
            "from robokin.ik import registry as ik\n"
            "codes = [r.code for r in registry.all_rules()]\n"
            "entry = {e.name: e for e in ik.solver_entries()}.get('evil')\n"
            "print(json.dumps({'notes': registry.load_notes(), 'evil': entry and [entry.available, entry.error]}))\n")
    out = _run(["-c", code], root)
    assert out.returncode == 0, out.stderr
    assert not marker.exists()
    import json

    data = json.loads(out.stdout)
    [note] = data["notes"]
    assert "'evil'" in note and "lies in the current folder" in note, note
    available, error = data["evil"]
    assert available is False and "lies in the current folder" in error


def test_a_distribution_outside_the_current_folder_still_loads(tmp_path):
    site = tmp_path / "site"
    marker = tmp_path / "LOADED"
    _plant(site, marker)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = (f"import sys; sys.path.insert(0, {str(site)!r})\n"
            "from robokin.checks import registry; registry.all_rules(); print(registry.load_notes())\n")
    out = _run(["-c", code], elsewhere)
    assert out.returncode == 0, out.stderr
    assert marker.exists()  # an installed plugin is imported (here: a broken one, reported)
    assert "failed to load" in out.stdout
