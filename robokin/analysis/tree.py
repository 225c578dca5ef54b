"""The link/joint tree and the summary of a robot as plain data and text (no CLI types here).

``tree_dict`` is the JSON of ``robokin tree --format json`` (see CONTRACT.md); ``urdfdom_tree``
reproduces urdfdom's ``check_urdf`` output byte for byte (it orders siblings by joint name,
since urdfdom builds the tree from a std::map of joints).

Names come from the file: every text form escapes their control characters
(:func:`robokin.text.printable`), so that a name is one line and cannot drive a terminal or start
a CI workflow command; ``dot`` and ``mermaid`` also escape what their own syntax gives meaning to.
"""

from __future__ import annotations

from collections import Counter
from typing import Any

from ..errors import ModelError
from ..kinematics.transforms import rpy_from_matrix
from ..model import Joint, Robot, variable_names_of
from ..text import printable as _p

__all__ = ["tree_dict", "info_dict", "urdfdom_tree", "dot_tree", "mermaid_tree", "require_root",
           "serial_chains", "tree_depth", "text_tree", "TEXT_INDENT_LEVELS"]

#: How many levels :func:`text_tree` indents; deeper lines keep that indentation and carry their
#: depth as ``[N]`` (so a line never grows with the depth of the tree).
TEXT_INDENT_LEVELS = 12

def require_root(robot: Robot) -> str:
    """The root link; ModelError when the description has none or several (run ``check``)."""
    if robot.root is None:
        found = ", ".join(robot.roots) or "none (every link is a child: a cycle)"
        raise ModelError(f"{robot.source or robot.name}: needs exactly one root link, found {found}; "
                         "run `robokin check` for details")
    return robot.root

def _origin_dict(joint: Joint) -> dict[str, list[float]]:
    o = joint.origin
    if o is None:
        return {"xyz": [0.0, 0.0, 0.0], "rpy": [0.0, 0.0, 0.0]}
    rpy = list(o.rpy) if o.quat_xyzw is None and o.rpy is not None else (
        rpy_from_matrix(o.rotation).tolist() if o.quat_xyzw is not None else [0.0, 0.0, 0.0])
    return {"xyz": list(o.translation.tolist()), "rpy": [float(v) for v in rpy]}

def joint_dict(joint: Joint) -> dict[str, Any]:
    """One joint as in ``tree --format json``."""
    lim = joint.limit
    mimic = joint.mimic
    has_axis = joint.type in ("revolute", "continuous", "prismatic", "planar")
    return {
        "name": joint.name,
        "type": joint.type,
        "parent": joint.parent,
        "child": joint.child,
        "axis": [float(v) for v in joint.effective_axis] if has_axis else None,
        "origin": _origin_dict(joint),
        "limits": None if lim is None else {"lower": lim.lower, "upper": lim.upper,
                                            "effort": lim.effort, "velocity": lim.velocity},
        "mimic": None if mimic is None else {"joint": mimic.joint, "multiplier": mimic.effective_multiplier,
                                             "offset": mimic.effective_offset},
    }

def tree_dict(robot: Robot) -> dict[str, Any]:
    """``{"robot", "root", "dof", "links", "joints"}``, links and joints in tree order."""
    root = require_root(robot)
    return {"robot": robot.name, "root": root, "dof": robot.dof, "links": list(robot.link_names),
            "joints": [joint_dict(j) for j in robot.tree_joints]}

def serial_chains(robot: Robot) -> list[list[Joint]]:
    """Every root-to-leaf path as its list of joints."""
    root = require_root(robot)
    chains: list[list[Joint]] = []
    stack: list[tuple[str, list[Joint]]] = [(root, [])]
    tree = {id(j) for j in robot.tree_joints}
    while stack:
        link, path = stack.pop()
        kids = [j for j in robot.child_joints.get(link, ()) if id(j) in tree]
        if not kids:
            chains.append(path)
        for j in reversed(kids):
            stack.append((j.child or "", [*path, j]))
    return chains

def info_dict(robot: Robot) -> dict[str, Any]:
    """The summary of ``robokin info``."""
    root = require_root(robot)
    mass = sum((link.inertial.mass or 0.0) for link in robot.links if link.inertial is not None)
    chains = [{"tip": path[-1].child if path else root, "joints": len(path),
               "dof": sum(len(variable_names_of(j)) for j in path)} for path in serial_chains(robot)]
    leaves = [c["tip"] for c in chains]
    return {
        "robot": robot.name,
        "source": robot.source,
        "format": robot.source_format,
        "root": root,
        "links": len(robot.links),
        "joints": len(robot.joints),
        "joints_by_type": dict(sorted(Counter(j.type or "?" for j in robot.joints).items())),
        "dof": robot.dof,
        "joint_variables": list(robot.joint_names),
        "total_mass": mass,
        "leaf_links": leaves,
        "chains": chains,
        "mimic_joints": [{"joint": j.name, "follows": j.mimic.joint, "multiplier": j.mimic.effective_multiplier,
                          "offset": j.mimic.effective_offset} for j in robot.joints if j.mimic is not None],
    }

def urdfdom_tree(robot: Robot) -> str:
    """check_urdf's tree: ``robot name is: ...``, the parsed banner, then the indented children."""
    root = require_root(robot)
    by_name = sorted((j for j in robot.tree_joints), key=lambda j: (j.name or "").encode())
    children: dict[str, list[str]] = {}
    for j in by_name:
        children.setdefault(j.parent or "", []).append(j.child or "")
    lines = [f"robot name is: {_p(robot.name)}", "---------- Successfully Parsed XML ---------------",
             f"root Link: {_p(root)} has {len(children.get(root, []))} child(ren)"]
    stack: list[tuple[str, int, int]] = [(c, 2, i + 1) for i, c in reversed(list(enumerate(children.get(root, []))))]
    while stack:
        link, level, number = stack.pop()
        lines.append("  " * level + f"child({number}):  {_p(link)}")
        stack += [(c, level + 2, i + 1) for i, c in reversed(list(enumerate(children.get(link, []))))]
    return "\n".join(lines) + "\n"

def _quote(s: str | None) -> str:
    """A DOT string: control characters escaped, then backslashes and quotes."""
    return '"' + _p(s or "").replace("\\", "\\\\").replace('"', '\\"') + '"'

def dot_tree(robot: Robot) -> str:
    """Graphviz: links as boxes, joints as labelled edges."""
    require_root(robot)
    lines = [f"digraph {_quote(robot.name)} {{", "  node [shape=box];"]
    lines += [f"  {_quote(name)};" for name in robot.link_names]
    for j in robot.tree_joints:
        lines.append(f"  {_quote(j.parent)} -> {_quote(j.child)} [label={_quote(f'{j.name} ({j.type})')}];")
    return "\n".join(lines) + "\n}\n"

#: what mermaid gives meaning to inside a quoted label, as its entity codes (``#`` first, so that
#: a name cannot spell an entity itself; a backtick would open a markdown string)
_MERMAID_ENTITIES = {"#": "#35;", '"': "#quot;", "<": "#lt;", ">": "#gt;", "&": "#amp;", "`": "#96;"}
_MERMAID_TABLE = str.maketrans(_MERMAID_ENTITIES)


def _mermaid_label(s: str | None) -> str:
    """A mermaid label's text: control characters (newlines too) escaped, then ``#"<>&` ``."""
    return _p(s or "").translate(_MERMAID_TABLE)


def mermaid_tree(robot: Robot) -> str:
    """Mermaid flowchart: node ids are l0, l1, ... and every label is quoted and escaped
    (:func:`_mermaid_label`), so that a name cannot add a statement (a newline and ``click``) or
    HTML to the chart."""
    require_root(robot)
    ids = {name: f"l{i}" for i, name in enumerate(robot.link_names)}
    esc = _mermaid_label
    lines = ["graph TD"] + [f'  {ids[n]}["{esc(n)}"]' for n in robot.link_names]
    for j in robot.tree_joints:
        lines.append(f'  {ids[j.parent or ""]} -->|"{esc(j.name)} ({esc(j.type)})"| {ids[j.child or ""]}')
    return "\n".join(lines) + "\n"

def tree_depth(robot: Robot) -> int:
    """The number of joints on the longest root-to-leaf path (0 for a lone link)."""
    depth = {robot.root: 0}
    deepest = 0
    for j in robot.tree_joints:  # parents come before their children
        d = depth.get(j.parent or "", 0) + 1
        depth[j.child or ""] = d
        deepest = max(deepest, d)
    return deepest


def text_tree(robot: Robot, indent_levels: int = TEXT_INDENT_LEVELS) -> str:
    """The link/joint tree as plain text, in time and size linear in the number of joints.

    Guides as ``tree`` draws them (``├──``, ``└──``, ``│``) for the first ``indent_levels``
    levels; below that every line keeps the indentation of the last level and starts with its
    depth, ``[N]``. Used for trees too deep for a rich tree (whose rendering is quadratic in the
    depth, and whose guides fill the terminal long before).
    """
    root = require_root(robot)
    kids: dict[str, list[Joint]] = {}
    for j in robot.tree_joints:
        kids.setdefault(j.parent or "", []).append(j)
    lines = [f"{_p(robot.name or '?')}  {robot.dof} dof   {_p(root)}"]
    # (joint, depth, guides of the ancestors, is the last child)
    stack: list[tuple[Joint, int, str, bool]] = [
        (j, 1, "", i == len(kids.get(root, [])) - 1) for i, j in enumerate(kids.get(root, []))][::-1]
    while stack:
        joint, depth, guides, last = stack.pop()
        mark = "└── " if last else "├── "
        label = f"{_p(joint.name or '?')} {joint_summary(joint)} -> {_p(joint.child or '?')}"
        if depth <= indent_levels:
            lines.append(f"{guides}{mark}{label}")
            below = guides + ("    " if last else "│   ") if depth < indent_levels else guides + "    "
        else:
            lines.append(f"{guides}{mark}[{depth}] {label}")
            below = guides
        children = kids.get(joint.child or "", [])
        stack.extend((c, depth + 1, below, i == len(children) - 1)
                     for i, c in reversed(list(enumerate(children))))
    return "\n".join(lines) + "\n"


def joint_summary(joint: Joint) -> str:
    """One line: ``revolute  axis [0 0 1]  [-2.79, 2.79] rad`` (names escaped)."""
    parts = [_p(joint.type or "?")]
    if joint.type in ("revolute", "continuous", "prismatic", "planar"):
        parts.append("axis [" + " ".join(f"{v:g}" for v in joint.effective_axis) + "]")
    lim = joint.limit
    unit = "m" if joint.type == "prismatic" else "rad"
    if lim is not None and joint.type in ("revolute", "prismatic") and (lim.lower is not None or lim.upper is not None):
        lo = "-" if lim.lower is None else f"{lim.lower:.6g}"
        hi = "-" if lim.upper is None else f"{lim.upper:.6g}"
        parts.append(f"[{lo}, {hi}] {unit}")
    if joint.mimic is not None:
        m = joint.mimic
        offset = f" {'-' if m.effective_offset < 0 else '+'} {abs(m.effective_offset):g}" if m.effective_offset else ""
        parts.append(f"= {m.effective_multiplier:g} * {_p(m.joint)}{offset}")
    return "  ".join(parts)
