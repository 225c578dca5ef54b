"""URDF elements -> model dataclasses, one function per compound element.

The reader's rules, applied everywhere:

- An absent attribute is ``None`` (URDF's defaults are properties of the model, never invented).
- An attribute robokin does not model goes to ``extra_attrs``, and so does the text of a modeled
  attribute whose value is outside URDF's grammar (the model holds None; writing it back keeps
  the text) (namespaced ones in Clark notation,
  ``{uri}local``); an unknown child element, or a second copy of a singular one, goes to ``extra``
  as a :class:`RawElement`.
- Elements that hold one value for their parent (``<mass value>``, ``<parent link>``,
  ``<child link>``, ``<axis xyz>``, ``<color rgba>``, ``<texture filename>``) have no dataclass of
  their own; anything unusual on them is kept on the parent: an attribute ``a`` of ``<mass>`` as
  ``extra_attrs`` key ``"mass/a"``, a child element ``<c>`` as a RawElement with tag ``"mass/c"``.
- Every element gets ``span`` with its line, column and :func:`element_path`, and ``text``: the
  text inside it (before, between and after its children), whitespace-normalized, so that
  ``convert`` writes it back (pybullet's racecar.urdf has a word inside a ``<collision>``).
- A value problem inside a joint's origin, parent, child, axis, limit (bounds, effort, velocity)
  or mimic gets scope ``"kinematics"``: the commands that compute kinematics refuse it.
- Verbatim elements are lxml's serialization of the element, declaring only the namespaces it
  uses; unresolved entity references (``&name;``) are dropped from them, so what is written back
  is always well-formed without the DOCTYPE.
"""

from __future__ import annotations

import copy
import dataclasses
from typing import Any

from ..model import (
    Box,
    Calibration,
    Capsule,
    Collision,
    Cylinder,
    Dynamics,
    Geometry,
    Inertia,
    Inertial,
    Joint,
    JointLimit,
    Link,
    Material,
    Mesh,
    Mimic,
    Pose,
    RawElement,
    SafetyController,
    SourceSpan,
    Sphere,
    Visual,
)
from .numbers import read_number, read_vector
from .problems import ParseProblem
from .xml import XmlDocument, path_segment, qualified_tag

__all__ = ["Context", "read_link", "read_joint", "read_material", "read_raw", "top_order_key"]

# attribute kinds
_STR, _NUM, _V3, _V4 = "str", "num", "v3", "v4"

#: Elements whose attributes are all their content: tag -> (class, {attribute: kind}).
_SIMPLE: dict[str, tuple[type, dict[str, str]]] = {
    "origin": (Pose, {"xyz": _V3, "rpy": _V3, "quat_xyzw": _V4}),
    "box": (Box, {"size": _V3}),
    "cylinder": (Cylinder, {"radius": _NUM, "length": _NUM}),
    "sphere": (Sphere, {"radius": _NUM}),
    "mesh": (Mesh, {"filename": _STR, "scale": _V3}),
    "inertia": (Inertia, {k: _NUM for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}),
    "capsule": (Capsule, {"radius": _NUM, "length": _NUM}),
    "limit": (JointLimit, {k: _NUM for k in (
        "lower", "upper", "effort", "velocity", "acceleration", "deceleration", "jerk")}),
    "dynamics": (Dynamics, {"damping": _NUM, "friction": _NUM}),
    "calibration": (Calibration, {"rising": _NUM, "falling": _NUM, "reference_position": _NUM}),
    "mimic": (Mimic, {"joint": _STR, "multiplier": _NUM, "offset": _NUM}),
    "safety_controller": (SafetyController, {k: _NUM for k in (
        "soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity")}),
}
_SHAPES = ("box", "cylinder", "sphere", "mesh", "capsule")
#: ``<limit>`` attributes that are not kinematics (URDF 1.2's, ignored by urdfdom below 1.2)
_DYNAMIC_LIMITS = ("acceleration", "deceleration", "jerk")


def top_order_key(kind: str, name: str | None) -> str:
    """The key of a top-level element in ``Robot.top_order``: ``link:NAME``, ``joint:NAME``,
    ``material:NAME`` (``link`` alone when unnamed), ``<TAG>`` for a kept-verbatim element."""
    if kind in ("link", "joint", "material"):
        return kind if name is None else f"{kind}:{name}"
    return f"<{kind}>"


def local_tag(el: Any) -> str:
    """The tag robokin dispatches on: the local name of an unprefixed element (also under a
    default namespace), ``prefix:local`` for a prefixed one (never a URDF element)."""
    return el.tag.rpartition("}")[2] if el.prefix is None else qualified_tag(el)


class Context:
    """What the element readers share: the document, the problem list, span and number helpers."""

    def __init__(self, doc: XmlDocument, problems: list[ParseProblem] | None) -> None:
        self.doc = doc
        self.path = doc.path
        self.problems = problems

    def span(self, el: Any, el_path: str) -> SourceSpan:
        line, column = self.doc.position(el)
        return SourceSpan(self.path, line, column, el_path)

    def attributes(self, el: Any, span: SourceSpan, schema: dict[str, str], prefix: str = ""
                   ) -> tuple[dict[str, Any], list[tuple[str, str]]]:
        """Parse the attributes in ``schema``; the rest come back as (key, text) extras."""
        values: dict[str, Any] = {}
        extra: list[tuple[str, str]] = []
        tag = local_tag(el)
        for key, text in el.attrib.items():
            kind = schema.get(key)
            if kind is None:
                extra.append((prefix + key, text))
            elif kind == _STR:
                values[key] = text
            elif kind == _NUM:
                values[key] = read_number(text, element=tag, attribute=key, span=span, problems=self.problems)
            else:
                n = 3 if kind == _V3 else 4
                values[key] = read_vector(text, n, element=tag, attribute=key, span=span,
                                          problems=self.problems)
            if kind not in (None, _STR) and values[key] is None:
                extra.append((prefix + key, text))  # outside the grammar: kept as written
        return values, extra

    @staticmethod
    def text(el: Any) -> str | None:
        """The text inside ``el`` around its children, whitespace-normalized; None when blank."""
        words = " ".join(" ".join([el.text or "", *(c.tail or "" for c in el)]).split())
        return words or None

    def mark_scope(self, since: int, scope: str, except_attributes: tuple[str, ...] = ()) -> None:
        """Give the problems recorded after index ``since`` the scope ``scope``."""
        if self.problems is None:
            return
        for i in range(since, len(self.problems)):
            p = self.problems[i]
            if p.attribute not in except_attributes:
                self.problems[i] = dataclasses.replace(p, scope=scope)

    def children(self, el: Any, el_path: str) -> list[tuple[str, Any, str]]:
        """(tag, element, path) of the child elements, comments and PIs left out."""
        base = el_path + "/" if el_path else ""
        return [(local_tag(c), c, base + path_segment(c)) for c in el if isinstance(c.tag, str)]

    def value(self, el: Any, el_path: str, attribute: str, kind: str,
              extra_attrs: list[tuple[str, str]], extra: list[RawElement]) -> tuple[Any, SourceSpan]:
        """The one value of a value element such as ``<mass value>``; oddities go to the owner."""
        sp = self.span(el, el_path)
        tag = local_tag(el)
        values, rest = self.attributes(el, sp, {attribute: kind}, prefix=tag + "/")
        extra_attrs.extend(rest)
        for ctag, child, cpath in self.children(el, el_path):
            extra.append(read_raw(self, child, cpath, tag=f"{tag}/{ctag}"))
        return values.get(attribute), sp

    def simple(self, el: Any, el_path: str) -> Any:
        """An element of :data:`_SIMPLE` as its dataclass."""
        cls, schema = _SIMPLE[local_tag(el)]
        sp = self.span(el, el_path)
        values, extra_attrs = self.attributes(el, sp, schema)
        extra = tuple(read_raw(self, c, p) for _, c, p in self.children(el, el_path))
        return cls(span=sp, extra_attrs=tuple(extra_attrs), extra=extra, text=self.text(el), **values)


def _canonical(extra_attrs: list[tuple[str, str]], extra: list[RawElement], order: tuple[str, ...]
               ) -> tuple[tuple[tuple[str, str], ...], tuple[RawElement, ...]]:
    """The owner's own extras first (as read), then those kept for its value elements in the
    writer's order of those elements, so that a written and re-read model compares equal."""
    def owner_of(key: str) -> str | None:
        return None if key.startswith("{") or "/" not in key else key.partition("/")[0]

    def rank(owner: str | None) -> int:
        return -1 if owner is None else order.index(owner) if owner in order else len(order)

    attrs = sorted(extra_attrs, key=lambda kv: rank(owner_of(kv[0])))
    kids = sorted(extra, key=lambda r: rank(owner_of(r.tag)))
    return tuple(attrs), tuple(kids)


def read_raw(ctx: Context, el: Any, el_path: str, tag: str | None = None) -> RawElement:
    """An element kept verbatim: its XML with only the namespace declarations it uses."""
    from lxml import etree

    clone = copy.deepcopy(el)
    clone.tail = None
    for ref in list(clone.iter(etree.Entity)):  # never resolved: dropped, so the XML stays well-formed
        _remove_keeping_tail(ref)
    etree.cleanup_namespaces(clone)
    xml = etree.tostring(clone, encoding="unicode", with_tail=False)
    return RawElement(tag or qualified_tag(el), xml, span=ctx.span(el, el_path))


def _remove_keeping_tail(node: Any) -> None:
    parent = node.getparent()
    if node.tail:
        prev = node.getprevious()
        if prev is not None:
            prev.tail = (prev.tail or "") + node.tail
        else:
            parent.text = (parent.text or "") + node.tail
    parent.remove(node)


def read_material(ctx: Context, el: Any, el_path: str) -> Material:
    sp = ctx.span(el, el_path)
    values, extra_attrs = ctx.attributes(el, sp, {"name": _STR})
    extra: list[RawElement] = []
    color = texture = color_span = None
    seen: set[str] = set()
    for tag, child, cpath in ctx.children(el, el_path):
        if tag == "color" and tag not in seen:
            color, color_span = ctx.value(child, cpath, "rgba", _V4, extra_attrs, extra)
        elif tag == "texture" and tag not in seen and child.get("filename") is not None:
            texture, _ = ctx.value(child, cpath, "filename", _STR, extra_attrs, extra)
        else:
            extra.append(read_raw(ctx, child, cpath))
        seen.add(tag)
    attrs, kids = _canonical(extra_attrs, extra, ("color", "texture"))
    return Material(span=sp, extra_attrs=attrs, extra=kids, text=ctx.text(el), color=color,
                    texture=texture, color_span=color_span, **values)


def _read_geometry(ctx: Context, el: Any, el_path: str) -> Geometry:
    sp = ctx.span(el, el_path)
    _, extra_attrs = ctx.attributes(el, sp, {})
    shapes, extra = [], []
    for tag, child, cpath in ctx.children(el, el_path):
        if tag in _SHAPES:
            shapes.append(ctx.simple(child, cpath))
        else:
            extra.append(read_raw(ctx, child, cpath))
    return Geometry(span=sp, extra_attrs=tuple(extra_attrs), extra=tuple(extra), text=ctx.text(el),
                    shapes=tuple(shapes))


def _read_visual_or_collision(ctx: Context, el: Any, el_path: str, cls: type) -> Any:
    sp = ctx.span(el, el_path)
    values, extra_attrs = ctx.attributes(el, sp, {"name": _STR})
    wanted = ("origin", "geometry", "material") if cls is Visual else ("origin", "geometry")
    extra: list[RawElement] = []
    for tag, child, cpath in ctx.children(el, el_path):
        if tag not in wanted or tag in values:
            extra.append(read_raw(ctx, child, cpath))
        elif tag == "origin":
            values["origin"] = ctx.simple(child, cpath)
        elif tag == "geometry":
            values["geometry"] = _read_geometry(ctx, child, cpath)
        else:
            values["material"] = read_material(ctx, child, cpath)
    return cls(span=sp, extra_attrs=tuple(extra_attrs), extra=tuple(extra), text=ctx.text(el), **values)


def _read_inertial(ctx: Context, el: Any, el_path: str) -> Inertial:
    sp = ctx.span(el, el_path)
    _, extra_attrs = ctx.attributes(el, sp, {})
    values: dict[str, Any] = {}
    extra: list[RawElement] = []
    for tag, child, cpath in ctx.children(el, el_path):
        if tag not in ("origin", "mass", "inertia") or tag in values:
            extra.append(read_raw(ctx, child, cpath))
        elif tag == "mass":
            values["mass"], values["mass_span"] = ctx.value(child, cpath, "value", _NUM, extra_attrs, extra)
        else:
            values[tag] = ctx.simple(child, cpath)
    attrs, kids = _canonical(extra_attrs, extra, ("mass",))
    return Inertial(span=sp, extra_attrs=attrs, extra=kids, text=ctx.text(el), **values)


def read_link(ctx: Context, el: Any, el_path: str) -> Link:
    sp = ctx.span(el, el_path)
    values, extra_attrs = ctx.attributes(el, sp, {"name": _STR})
    visuals, collisions, extra = [], [], []
    for tag, child, cpath in ctx.children(el, el_path):
        if tag == "inertial" and "inertial" not in values:
            values["inertial"] = _read_inertial(ctx, child, cpath)
        elif tag == "visual":
            visuals.append(_read_visual_or_collision(ctx, child, cpath, Visual))
        elif tag == "collision":
            collisions.append(_read_visual_or_collision(ctx, child, cpath, Collision))
        else:
            extra.append(read_raw(ctx, child, cpath))
    return Link(span=sp, extra_attrs=tuple(extra_attrs), extra=tuple(extra), text=ctx.text(el),
                visuals=tuple(visuals), collisions=tuple(collisions), **values)


_JOINT_SIMPLE = ("origin", "limit", "dynamics", "calibration", "mimic", "safety_controller")
#: the joint children that kinematics reads (their first copy; later ones are kept verbatim)
_KINEMATIC = ("origin", "parent", "child", "axis", "limit", "mimic")


def read_joint(ctx: Context, el: Any, el_path: str) -> Joint:
    sp = ctx.span(el, el_path)
    values, extra_attrs = ctx.attributes(el, sp, {"name": _STR, "type": _STR})
    extra: list[RawElement] = []
    seen: set[str] = set()
    for tag, child, cpath in ctx.children(el, el_path):
        since = len(ctx.problems) if ctx.problems is not None else 0
        if tag in seen:
            extra.append(read_raw(ctx, child, cpath))
        elif tag in _JOINT_SIMPLE:
            values[tag] = ctx.simple(child, cpath)
        elif tag in ("parent", "child"):
            values[tag], values[f"{tag}_span"] = ctx.value(child, cpath, "link", _STR, extra_attrs, extra)
        elif tag == "axis":
            values["axis"], values["axis_span"] = ctx.value(child, cpath, "xyz", _V3, extra_attrs, extra)
        else:
            extra.append(read_raw(ctx, child, cpath))
        if tag in _KINEMATIC and tag not in seen:
            ctx.mark_scope(since, "kinematics", _DYNAMIC_LIMITS if tag == "limit" else ())
        seen.add(tag)
    attrs, kids = _canonical(extra_attrs, extra, ("parent", "child", "axis"))
    return Joint(span=sp, extra_attrs=attrs, extra=kids, text=ctx.text(el), **values)
