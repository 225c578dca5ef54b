"""SRDF files (MoveIt's Semantic Robot Description Format): reading, finding, writing.

Read with the hardened XML layer (:func:`robokin.io.xml.parse_xml`: no network, no DTD, no
entities, the caps on size and depth), from a regular file of at most :data:`MAX_SRDF_BYTES`.
What robokin uses:

- ``<group>``: links, joints, chains (``base_link`` -> ``tip_link``) and subgroups;
- ``<group_state>``: named joint values of a group (``robokin fk --state NAME``);
- ``<end_effector>``;
- ``<disable_collisions link1 link2 reason>``: the self-collision matrix.

Other elements (virtual and passive joints, sphere approximations, anything newer) are kept
verbatim by :func:`srdf_text` with ``update=``, which replaces only the collision matrix.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ParseError, UnknownNameError

__all__ = ["Srdf", "SrdfGroup", "GroupState", "EndEffector", "DisabledPair", "read_srdf", "parse_srdf",
           "find_srdf", "srdf_candidate", "srdf_text", "REASONS", "MAX_SRDF_BYTES"]

#: The largest SRDF robokin reads [bytes].
MAX_SRDF_BYTES = 16 << 20
#: The reasons the Setup Assistant writes, in its order.
REASONS = ("Adjacent", "Default", "Always", "Never")


@dataclass(frozen=True)
class SrdfGroup:
    """A ``<group>``: what it lists, as written (see :meth:`Srdf.group_links`).

    Attributes:
        chains: (base_link, tip_link) of each ``<chain>``.
        subgroups: names of the ``<group>`` elements inside it.
    """

    name: str
    links: tuple[str, ...] = ()
    joints: tuple[str, ...] = ()
    chains: tuple[tuple[str, str], ...] = ()
    subgroups: tuple[str, ...] = ()
    line: int | None = None


@dataclass(frozen=True)
class GroupState:
    """A ``<group_state>``: joint name -> its values (one for a 1-dof joint) [rad, m]; ``group`` is
    "" where the file names none (example-robot-data's z1.srdf)."""

    name: str
    group: str
    values: tuple[tuple[str, tuple[float, ...]], ...]
    line: int | None = None


@dataclass(frozen=True)
class EndEffector:
    """An ``<end_effector>``: its group, the link it is attached to, and the parent group (or None)."""

    name: str
    group: str
    parent_link: str
    parent_group: str | None = None
    line: int | None = None


@dataclass(frozen=True)
class DisabledPair:
    """A ``<disable_collisions>``: a link pair that is never checked, and why (as written)."""

    link1: str
    link2: str
    reason: str
    line: int | None = None
    column: int | None = None


@dataclass(frozen=True)
class Srdf:
    """A parsed SRDF.

    Attributes:
        path: the file, or None for text.
        robot: ``<robot name>``.
        groups, group_states, end_effectors, disabled: in document order.
    """

    path: str | None
    robot: str | None
    groups: tuple[SrdfGroup, ...] = ()
    group_states: tuple[GroupState, ...] = ()
    end_effectors: tuple[EndEffector, ...] = ()
    disabled: tuple[DisabledPair, ...] = ()
    text: str = field(default="", repr=False, compare=False)

    def group(self, name: str) -> SrdfGroup:
        """The group ``name``; UnknownNameError lists the groups."""
        for g in self.groups:
            if g.name == name:
                return g
        raise UnknownNameError("SRDF group", name, [g.name for g in self.groups], where=self.path)

    def state(self, name: str, group: str | None = None) -> GroupState:
        """The group state ``name`` (of ``group`` when given; states of several groups may share a
        name); UnknownNameError lists the states."""
        found = [s for s in self.group_states if s.name == name and (group is None or s.group == group)]
        if not found:
            raise UnknownNameError("SRDF group state", name, [s.name for s in self.group_states], where=self.path)
        return found[0]

    def disabled_pairs(self) -> dict[tuple[str, str], DisabledPair]:
        """(link, link) sorted -> its ``<disable_collisions>`` (the first, if written twice)."""
        out: dict[tuple[str, str], DisabledPair] = {}
        for d in self.disabled:
            out.setdefault((min(d.link1, d.link2), max(d.link1, d.link2)), d)
        return out


def read_srdf(path: str | os.PathLike[str]) -> Srdf:
    """Read the SRDF file ``path``.

    Raises:
        ParseError: not a regular file, over :data:`MAX_SRDF_BYTES`, not well-formed XML, a root
            that is not ``<robot>``, or an element without a required attribute (with its line).
    """
    from .bounded import read_bounded

    name = os.fspath(path)
    return parse_srdf(read_bounded(name, MAX_SRDF_BYTES, what="SRDF"), name)


def _required(doc, el, attr: str, path: str | None) -> str:  # type: ignore[no-untyped-def]
    value = el.get(attr)
    if value is None or not value.strip():
        line, column = doc.position(el)
        raise ParseError(f"<{el.tag}> has no {attr!r} attribute", path, line, column, kind="srdf")
    return value.strip()


def _values(doc, el, path: str | None) -> tuple[float, ...]:  # type: ignore[no-untyped-def]
    text = _required(doc, el, "value", path)
    try:
        values = tuple(float(v) for v in text.split())
    except ValueError:
        values = ()
    if not values or not all(math.isfinite(v) for v in values):
        line, column = doc.position(el)
        raise ParseError(f"<joint name={el.get('name')!r}> value {text!r} is not a list of finite numbers",
                         path, line, column, kind="srdf")
    return values


def parse_srdf(data: bytes | str, path: str | None = None) -> Srdf:
    """Parse SRDF text (see :func:`read_srdf`)."""
    from .xml import parse_xml

    doc = parse_xml(data, path, max_bytes=MAX_SRDF_BYTES)
    root = doc.root
    if doc.doctype is not None:
        raise ParseError("the SRDF declares a DOCTYPE: robokin reads no DTD and expands no entities (remove it)",
                         path, 1, kind="doctype")
    if root.tag != "robot":
        line, column = doc.position(root)
        raise ParseError(f"the root element is <{root.tag}>, not <robot>: not an SRDF", path, line, column, kind="root")
    groups, states, effectors, disabled = [], [], [], []
    for el in root:
        if not isinstance(el.tag, str):
            continue
        line, column = doc.position(el)
        if el.tag == "group":
            kids = [k for k in el if isinstance(k.tag, str)]
            groups.append(SrdfGroup(
                _required(doc, el, "name", path),
                links=tuple(_required(doc, k, "name", path) for k in kids if k.tag == "link"),
                joints=tuple(_required(doc, k, "name", path) for k in kids if k.tag == "joint"),
                chains=tuple((_required(doc, k, "base_link", path), _required(doc, k, "tip_link", path))
                             for k in kids if k.tag == "chain"),
                subgroups=tuple(_required(doc, k, "name", path) for k in kids if k.tag == "group"),
                line=line))
        elif el.tag == "group_state":
            values = tuple((_required(doc, k, "name", path), _values(doc, k, path))
                           for k in el if isinstance(k.tag, str) and k.tag == "joint")
            states.append(GroupState(_required(doc, el, "name", path), (el.get("group") or "").strip(), values,
                                     line))
        elif el.tag == "end_effector":
            parent_group = el.get("parent_group")
            effectors.append(EndEffector(_required(doc, el, "name", path), _required(doc, el, "group", path),
                                         _required(doc, el, "parent_link", path),
                                         parent_group.strip() if parent_group and parent_group.strip() else None,
                                         line))
        elif el.tag == "disable_collisions":
            disabled.append(DisabledPair(_required(doc, el, "link1", path), _required(doc, el, "link2", path),
                                         (el.get("reason") or "").strip(), line, column))
    return Srdf(path, root.get("name"), tuple(groups), tuple(states), tuple(effectors), tuple(disabled), doc.text)


def find_srdf(description: str | os.PathLike[str]) -> str | None:
    """The SRDF beside a description by the ROS layout (:func:`srdf_candidate`) when it is a
    file; else None."""
    candidate = srdf_candidate(description)
    return candidate if os.path.isfile(candidate) else None


def srdf_candidate(description: str | os.PathLike[str]) -> str:
    """Where the ROS layout puts a description's SRDF: ``PKG/urdf/NAME.urdf`` -> ``PKG/srdf/NAME.srdf``
    (``../srdf/NAME.srdf`` from the description's folder; NAME without ``.urdf``, ``.xacro`` or
    ``.urdf.xacro``)."""
    p = Path(os.path.abspath(os.fspath(description)))
    name = p.name
    for suffix in (".urdf.xacro", ".xacro", ".urdf", ".xml"):
        if name.endswith(suffix):
            name = name[: -len(suffix)]
            break
    return os.path.relpath(p.parent.parent / "srdf" / f"{name}.srdf")


def _pair_element(link1: str, link2: str, reason: str) -> str:
    from xml.sax.saxutils import quoteattr

    return f"<disable_collisions link1={quoteattr(link1)} link2={quoteattr(link2)} reason={quoteattr(reason)}/>"


def srdf_text(robot_name: str, pairs: Iterable[tuple[str, str, str]], *, update: Srdf | None = None,
              comment: str | None = None) -> str:
    """An SRDF whose collision matrix is ``pairs`` (link1, link2, reason).

    Without ``update``: a new file holding only the matrix. With ``update``: that SRDF's text with
    every ``<disable_collisions>`` removed and the new ones written where the first one was (or at
    the end), everything else (groups, states, end effectors, comments) kept as it was.
    """
    rows = list(pairs)
    lines = [f"    {_pair_element(a, b, r)}" for a, b, r in rows]
    if update is None:
        from xml.sax.saxutils import quoteattr

        head = ['<?xml version="1.0" encoding="utf-8"?>']
        if comment:
            head.append(f"<!-- {comment.replace('--', '- -')} -->")
        return "\n".join([*head, f"<robot name={quoteattr(robot_name)}>", *lines, "</robot>", ""])
    return _replace_matrix(update, lines, comment)


def _replace_matrix(srdf: Srdf, lines: Sequence[str], comment: str | None) -> str:
    from lxml import etree

    from .xml import parse_xml

    doc = parse_xml(srdf.text, srdf.path, max_bytes=MAX_SRDF_BYTES)
    root = doc.root
    old = [el for el in root if isinstance(el.tag, str) and el.tag == "disable_collisions"]
    anchor_index = root.index(old[0]) if old else len(root)
    for el in old:
        _remove_keeping_text(el)
    anchor_index = min(anchor_index, len(root))
    marker = etree.Comment("ROBOKIN-MATRIX")
    root.insert(anchor_index, marker)
    previous = marker.getprevious()
    before = previous.tail if previous is not None else root.text
    if not before or not before.endswith(" "):  # the block starts on a line of its own, indented
        if previous is not None:
            previous.tail = (before or "").rstrip(" \t") + "\n    "
        else:
            root.text = (before or "").rstrip(" \t") + "\n    "
    marker.tail = "\n" if anchor_index >= len(root) - 1 else "\n    "
    text = etree.tostring(root, encoding="unicode")
    block = "\n".join(([f"    <!-- {comment.replace('--', '- -')} -->"] if comment else []) + list(lines))
    text = text.replace("<!--ROBOKIN-MATRIX-->", block.lstrip(" "), 1)
    declaration = '<?xml version="1.0" encoding="utf-8"?>\n'
    return declaration + text + "\n"


def _remove_keeping_text(el) -> None:  # type: ignore[no-untyped-def]
    """Remove an element; its tail (the whitespace after it) goes with it unless it holds text."""
    parent = el.getparent()
    tail = el.tail
    if tail and tail.strip():
        previous = el.getprevious()
        if previous is not None:
            previous.tail = (previous.tail or "") + tail
        else:
            parent.text = (parent.text or "") + tail
    parent.remove(el)
