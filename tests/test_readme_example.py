"""The README's Python example runs as written, on robots/panda.urdf and on a published Panda with its
finger joints (example-robot-data: 8 joint variables, a mimic finger), and its comments hold."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
PUBLISHED = ROOT / "tests" / "corpus" / "example-robot-data" / "panda_description" / "urdf" / "panda.urdf"


def _example() -> str:
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)
    assert blocks, "README.md has no python example"
    return blocks[0]


@pytest.mark.parametrize("path", [ROOT / "robots" / "panda.urdf", PUBLISHED], ids=["robots", "example-robot-data"])
def test_the_readme_example_runs(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    code = _example().replace('"robots/panda.urdf"', repr(str(path)))
    scope: dict = {}
    exec(compile(code, "README.md", "exec"), scope)   # noqa: S102 - the project's own README
    robot, T, q = scope["robot"], scope["T"], scope["q"]
    assert T.shape == (4, 4) and scope["J"].shape == (6, robot.dof)
    assert all(v.shape == (10_000, 4, 4) for v in scope["poses"].values())
    res = scope["res"]
    assert res.success and np.allclose(robot.fk(res.q, link="panda_link8"), T, atol=1e-6)
    assert scope["batch"].success.shape == (1000,) and scope["batch"].success.all()
    assert [q[name] for name in robot.joint_names[:7]] == scope["arm"]
    assert isinstance(scope["findings"], list)
