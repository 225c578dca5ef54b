"""Deep trees in ``robokin tree``: past a depth the text tree is plain, iterative and linear.

The text is read back (depth from the guides or the ``[N]`` marker, the parent from the nearest
line above one level up) and compared with the model's own parent links: a renderer that drops,
reorders or misplaces a joint fails. The 16,000-link chain runs through the command line with a
generous time guard (a hang or a quadratic blow-up fails; figures live in benchmarks/check.py).
"""

from __future__ import annotations

import re
import subprocess
import sys
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.analysis.tree import TEXT_INDENT_LEVELS, text_tree, tree_depth
from robokin.cli.tree import RICH_MAX_DEPTH
from robokin.model import Joint, Link, Robot

_LINE = re.compile(r"^(?P<guides>(?:[│ ]   )*)[├└]── (?:\[(?P<depth>\d+)\] )?(?P<joint>\S+) .* -> "
                   r"(?P<child>\S+)$")


def robot_of(parents: list[int]) -> Robot:
    """Link i+1 hangs from link parents[i] (< i + 1) on joint j{i+1}."""
    links = tuple(Link(name=f"l{i}") for i in range(len(parents) + 1))
    joints = tuple(Joint(name=f"j{i + 1}", type="revolute" if i % 2 else "fixed",
                         parent=f"l{p}", child=f"l{i + 1}", axis=(0.0, 0.0, 1.0))
                   for i, p in enumerate(parents))
    return Robot(name="deep", links=links, joints=joints)


def read_back(text: str, levels: int = TEXT_INDENT_LEVELS) -> dict[str, tuple[str, int]]:
    """joint -> (parent link, depth), recovered from the text alone."""
    lines = text.splitlines()
    assert lines[0].startswith("deep  ")
    root = lines[0].split()[-1]
    out: dict[str, tuple[str, int]] = {}
    last_child_at: dict[int, str] = {0: root}
    for line in lines[1:]:
        m = _LINE.match(line)
        assert m, line
        depth = int(m["depth"]) if m["depth"] else len(m["guides"]) // 4 + 1
        assert (depth > levels) == bool(m["depth"]), line  # the marker exactly below the cap
        out[m["joint"]] = (last_child_at[depth - 1], depth)
        last_child_at[depth] = m["child"]
    return out


def expected(robot: Robot) -> dict[str, tuple[str, int]]:
    depth = {robot.root: 0}
    out = {}
    for j in robot.tree_joints:
        depth[j.child] = depth[j.parent] + 1
        out[j.name] = (j.parent, depth[j.child])
    return out


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0, 1), min_size=1, max_size=120), st.integers(1, 8))
def test_text_tree_reads_back_to_the_same_tree(fractions, levels):
    # parents drawn so that both bushy and long chains occur
    parents = [int(f * i) if f < 0.5 else i for i, f in enumerate(fractions)]
    robot = robot_of(parents)
    text = text_tree(robot, indent_levels=levels)
    assert len(text.splitlines()) == len(robot.joints) + 1
    assert read_back(text, levels) == expected(robot)


def test_lines_do_not_grow_with_depth():
    robot = robot_of(list(range(3000)))  # a chain
    assert tree_depth(robot) == 3000
    text = text_tree(robot)
    widths = [len(line) for line in text.splitlines()[1:]]
    assert max(widths) <= 4 * TEXT_INDENT_LEVELS + len("└── [3000] j3000 revolute  axis [0 0 1] -> l3000")
    assert read_back(text) == expected(robot)


def test_shallow_trees_keep_the_rich_tree(run, tmp_path):
    robot = tmp_path / "shallow.urdf"
    robot.write_text(_chain_urdf(RICH_MAX_DEPTH))
    out = run("tree", robot)
    assert out.exit_code == 0 and "[" + str(RICH_MAX_DEPTH) + "]" not in out.stdout
    deep = tmp_path / "deep.urdf"
    deep.write_text(_chain_urdf(RICH_MAX_DEPTH + 1))
    out = run("tree", deep)
    assert out.exit_code == 0 and f"[{RICH_MAX_DEPTH + 1}] j{RICH_MAX_DEPTH + 1} " in out.stdout


def _chain_urdf(n: int) -> str:
    parts = ['<robot name="deep">', '<link name="l0"/>']
    for i in range(1, n + 1):
        parts.append(f'<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" '
                     f'ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>')
        parts.append(f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/>'
                     f'<child link="l{i}"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>'
                     '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>')
    parts.append("</robot>")
    return "\n".join(parts)


@pytest.fixture(scope="module")
def chain16k(tmp_path_factory):
    path = tmp_path_factory.mktemp("deep") / "chain.urdf"
    path.write_text(_chain_urdf(16_000))
    return path


@pytest.mark.parametrize("command", [["tree"], ["check", "--format", "concise"],
                                     ["convert", "-o", "{out}"]])
def test_a_16000_link_chain_is_no_denial_of_service(chain16k, tmp_path, command):
    args = [a.replace("{out}", str(tmp_path / "out.urdf")) for a in command]
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-m", "robokin", args[0], str(chain16k), *args[1:]],
                         capture_output=True, text=True, timeout=180)
    elapsed = time.perf_counter() - start
    assert out.returncode in (0, 1), out.stderr[-2000:]
    assert "Traceback" not in out.stderr
    assert elapsed < 120, elapsed  # a guard against quadratic blow-ups; the 5 s goal is benchmarked
    if args[0] == "tree":
        assert read_back(out.stdout.replace("chain", "deep", 1))["j16000"] == ("l15999", 16000)
    if args[0] == "convert":
        assert (tmp_path / "out.urdf").stat().st_size > 2_000_000
