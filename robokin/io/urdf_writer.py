"""Write a :class:`robokin.model.Robot` as URDF, losing nothing the reader kept.

Every modeled element and attribute is written, with ``extra_attrs`` and ``extra`` (mimic,
calibration, safety_controller, transmissions, gazebo, unknown elements: all of it), so that
``robot_from_urdf_string(urdf_from_robot(robot)) == robot``. Floats are written in the shortest
form that reads back to the same double (``repr``), integral values without a fraction (``0``,
``10``). Top-level elements follow ``Robot.top_order`` (the order they were read in); elements
it does not name follow: materials, links, joints, then the verbatim ones. An element's ``text``
is written on its own line right after its start tag.
"""

from __future__ import annotations

import os
from collections import deque
from collections.abc import Iterable, Sequence
from typing import Any

from ..model import Collision, Geometry, Inertial, Joint, Link, Material, RawElement, Robot, Visual
from ._urdf_elements import _SIMPLE, top_order_key
from .atomic import atomic_write_text

__all__ = ["urdf_from_robot", "write_urdf", "format_number"]

_INDENT = "  "
_ESCAPES = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;",
                          "\n": "&#10;", "\r": "&#13;", "\t": "&#9;"})
_TEXT_ESCAPES = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;"})
_KNOWN_NAMESPACES = {"http://www.w3.org/XML/1998/namespace": "xml"}


def format_number(value: float) -> str:
    """The shortest text that reads back to ``value``: ``repr``, integral values as integers."""
    if value.is_integer() and abs(value) < 1e16:
        return str(int(value))
    return repr(float(value))


def urdf_from_robot(robot: Robot) -> str:
    """The robot as a URDF document (text, ending in a newline)."""
    return _Writer(robot).document()


def write_urdf(robot: Robot, path: str | os.PathLike[str], *,
               protect: Iterable[str | os.PathLike[str]] = ()) -> None:
    """Write the robot as URDF to ``path`` atomically, refusing to overwrite any file in ``protect``
    (pass the inputs); see :func:`robokin.io.atomic.atomic_write_text`."""
    atomic_write_text(path, urdf_from_robot(robot), protect=protect)


class _Writer:
    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self.prefixes: dict[str, str] = {uri: p for p, uri in robot.namespaces if p is not None}
        self.declarations: list[tuple[str | None, str]] = list(robot.namespaces)
        self.lines: list[str] = []

    # -- document ------------------------------------------------------------------------------

    def document(self) -> str:
        r = self.robot
        for kind, item in self._top_level():
            if kind == "link":
                self._link(item, 1)
            elif kind == "joint":
                self._joint(item, 1)
            elif kind == "material":
                self._material(item, 1)
            else:
                self._raw(item, 1)
        for raw in r.extra:
            self._raw(raw, 1)
        body = self.lines
        if r.text:
            body.insert(0, _INDENT + r.text.translate(_TEXT_ESCAPES))
        attrs = self._attrs([("name", r.name), ("version", r.version)], r.extra_attrs)
        ns = "".join(f' xmlns="{_esc(uri)}"' if p is None else f' xmlns:{p}="{_esc(uri)}"'
                     for p, uri in self.declarations)
        head = ['<?xml version="1.0"?>']
        if not body:
            return "\n".join(head + [f"<robot{attrs}{ns}/>"]) + "\n"
        return "\n".join(head + [f"<robot{attrs}{ns}>", *body, "</robot>"]) + "\n"

    def _top_level(self) -> list[tuple[str, Any]]:
        """(kind, element) in the order of ``top_order``, the elements it does not name after."""
        r = self.robot
        kinds: list[tuple[str, Sequence[Any]]] = [
            ("material", r.materials), ("link", r.links), ("joint", r.joints), ("other", r.other)]
        pools: dict[str, deque[tuple[str, int]]] = {}
        for kind, items in kinds:
            for i, item in enumerate(items):
                key = top_order_key(item.tag, None) if kind == "other" else top_order_key(kind, item.name)
                pools.setdefault(key, deque()).append((kind, i))
        done: set[tuple[str, int]] = set()
        out: list[tuple[str, Any]] = []
        by_kind = dict(kinds)
        for key in r.top_order:
            pool = pools.get(key)
            if pool:
                kind, i = pool.popleft()
                done.add((kind, i))
                out.append((kind, by_kind[kind][i]))
        for kind, items in kinds:
            out.extend((kind, item) for i, item in enumerate(items) if (kind, i) not in done)
        return out

    # -- elements --------------------------------------------------------------------------------

    def _link(self, link: Link, depth: int) -> None:
        self._open("link", [("name", link.name)], link.extra_attrs, depth)
        mark = len(self.lines)
        if link.inertial is not None:
            self._inertial(link.inertial, depth + 1)
        for visual in link.visuals:
            self._visual(visual, depth + 1)
        for collision in link.collisions:
            self._visual(collision, depth + 1)
        self._close("link", link.extra, depth, mark, link.text)

    def _inertial(self, inertial: Inertial, depth: int) -> None:
        extra_attrs, extra = _split_owned(inertial.extra_attrs, inertial.extra)
        self._open("inertial", [], extra_attrs, depth)
        mark = len(self.lines)
        if inertial.origin is not None:
            self._simple("origin", inertial.origin, depth + 1)
        self._value("mass", "value", inertial.mass, inertial.mass_span, inertial, depth + 1)
        if inertial.inertia is not None:
            self._simple("inertia", inertial.inertia, depth + 1)
        self._close("inertial", extra, depth, mark, inertial.text)

    def _visual(self, item: Visual | Collision, depth: int) -> None:
        tag = "visual" if isinstance(item, Visual) else "collision"
        self._open(tag, [("name", item.name)], item.extra_attrs, depth)
        mark = len(self.lines)
        if item.origin is not None:
            self._simple("origin", item.origin, depth + 1)
        if item.geometry is not None:
            self._geometry(item.geometry, depth + 1)
        if isinstance(item, Visual) and item.material is not None:
            self._material(item.material, depth + 1)
        self._close(tag, item.extra, depth, mark, item.text)

    def _geometry(self, geometry: Geometry, depth: int) -> None:
        self._open("geometry", [], geometry.extra_attrs, depth)
        mark = len(self.lines)
        for shape in geometry.shapes:
            self._simple(type(shape).__name__.lower(), shape, depth + 1)
        self._close("geometry", geometry.extra, depth, mark, geometry.text)

    def _material(self, material: Material, depth: int) -> None:
        extra_attrs, extra = _split_owned(material.extra_attrs, material.extra)
        self._open("material", [("name", material.name)], extra_attrs, depth)
        mark = len(self.lines)
        self._value("color", "rgba", material.color, material.color_span, material, depth + 1)
        self._value("texture", "filename", material.texture, None, material, depth + 1)
        self._close("material", extra, depth, mark, material.text)

    def _joint(self, joint: Joint, depth: int) -> None:
        extra_attrs, extra = _split_owned(joint.extra_attrs, joint.extra)
        self._open("joint", [("name", joint.name), ("type", joint.type)], extra_attrs, depth)
        mark = len(self.lines)
        if joint.origin is not None:
            self._simple("origin", joint.origin, depth + 1)
        self._value("parent", "link", joint.parent, joint.parent_span, joint, depth + 1)
        self._value("child", "link", joint.child, joint.child_span, joint, depth + 1)
        self._value("axis", "xyz", joint.axis, joint.axis_span, joint, depth + 1)
        for tag in ("limit", "dynamics", "calibration", "mimic", "safety_controller"):
            value = getattr(joint, tag)
            if value is not None:
                self._simple(tag, value, depth + 1)
        self._close("joint", extra, depth, mark, joint.text)

    def _simple(self, tag: str, item: Any, depth: int) -> None:
        _, schema = _SIMPLE[tag]
        known = [(attr, getattr(item, attr)) for attr in schema]
        self._open(tag, known, item.extra_attrs, depth)
        self._close(tag, item.extra, depth, len(self.lines), item.text)

    def _value(self, tag: str, attribute: str, value: Any, span: Any, owner: Any, depth: int) -> None:
        """A value element such as ``<mass value>``, with what the owner keeps for it."""
        prefix = tag + "/"
        attrs = tuple((k[len(prefix):], v) for k, v in owner.extra_attrs if k.startswith(prefix))
        kids = tuple(RawElement(r.tag[len(prefix):], r.xml) for r in owner.extra if r.tag.startswith(prefix))
        if value is None and span is None and not attrs and not kids:
            return
        self._open(tag, [(attribute, value)], attrs, depth)
        self._close(tag, kids, depth, len(self.lines))

    def _raw(self, raw: RawElement, depth: int) -> None:
        """The element's XML as kept, less namespace declarations the root already makes."""
        xml = raw.xml
        if self.declarations and " xmlns" in xml:
            end = xml.find(">")
            head = xml[:end]
            for prefix, uri in self.declarations:
                decl = f' xmlns="{_esc(uri)}"' if prefix is None else f' xmlns:{prefix}="{_esc(uri)}"'
                head = head.replace(decl, "", 1)
            xml = head + xml[end:]
        self.lines.append(_INDENT * depth + xml)

    # -- output primitives -----------------------------------------------------------------------

    def _open(self, tag: str, known: list[tuple[str, Any]], extra_attrs: Iterable[tuple[str, str]],
              depth: int) -> None:
        self.lines.append(f"{_INDENT * depth}<{tag}{self._attrs(known, extra_attrs)}>")

    def _close(self, tag: str, extra: Iterable[RawElement], depth: int, mark: int,
               text: str | None = None) -> None:
        """Write ``text`` (after the start tag), ``extra`` and the end tag; an element with no
        content becomes ``<tag .../>``."""
        if text:
            self.lines.insert(mark, _INDENT * (depth + 1) + text.translate(_TEXT_ESCAPES))
        for raw in extra:
            self._raw(raw, depth + 1)
        if len(self.lines) == mark:
            self.lines[-1] = self.lines[-1][:-1] + "/>"
        else:
            self.lines.append(f"{_INDENT * depth}</{tag}>")

    def _attrs(self, known: list[tuple[str, Any]], extra_attrs: Iterable[tuple[str, str]]) -> str:
        parts = [f' {k}="{_esc(_text(v))}"' for k, v in known if v is not None]
        parts.extend(f' {self._qname(k)}="{_esc(v)}"' for k, v in extra_attrs)
        return "".join(parts)

    def _qname(self, key: str) -> str:
        """``{uri}local`` -> ``prefix:local``, declaring a prefix on the root when needed."""
        if not key.startswith("{"):
            return key
        uri, _, local = key[1:].partition("}")
        prefix = _KNOWN_NAMESPACES.get(uri) or self.prefixes.get(uri)
        if prefix is None:  # a fresh prefix, never one the document already declares
            used = {p for p, _ in self.declarations if p is not None} | set(_KNOWN_NAMESPACES.values())
            n = len(self.prefixes)
            while f"ns{n}" in used:
                n += 1
            prefix = f"ns{n}"
            self.prefixes[uri] = prefix
            self.declarations.append((prefix, uri))
        return f"{prefix}:{local}"


def _split_owned(extra_attrs: tuple[tuple[str, str], ...], extra: tuple[RawElement, ...]
                 ) -> tuple[list[tuple[str, str]], list[RawElement]]:
    """The owner's own extras, without those kept for its value elements (``"mass/..."``)."""
    attrs = [(k, v) for k, v in extra_attrs if k.startswith("{") or "/" not in k]
    kids = [r for r in extra if "/" not in r.tag]
    return attrs, kids


def _text(value: Any) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, tuple):
        return " ".join(format_number(float(v)) for v in value)
    return format_number(float(value))


def _esc(text: str) -> str:
    return text.translate(_ESCAPES)

