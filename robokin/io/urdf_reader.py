"""Read URDF into a :class:`robokin.model.Robot`: the whole element set, with source positions.

Lenient about meaning, strict about syntax. Dangling references, duplicate names, an unknown joint
type or a missing name are kept as written for ``robokin check`` to report. Malformed XML always
raises :class:`robokin.errors.ParseError`. A value outside URDF's grammar (``1_000``, ``0,5``,
``nan``, ``1e999``, a vector with the wrong count), xacro markup in a plain URDF, or a DOCTYPE with
declarations is a :class:`ParseProblem`: appended to ``problems`` when a list is given (the value
becomes None, its text is kept for writing back), raised as a ParseError with file:line:column
otherwise. A bare ``<!DOCTYPE robot>`` is only recorded. What TinyXML2 (urdfdom) reads and libxml2
would refuse (an XML declaration that is misplaced or not version 1.0, undeclared namespace
prefixes) is a problem of scope ``"document"`` in the list and never raises.

xacro markup means xacro elements (the ``xacro:`` prefix or a namespace whose URI names xacro)
and ``${...}`` or ``$(...)`` in attribute values or text. A declared ``xmlns:xacro`` is not
markup (xacro keeps it in the URDF it writes), and neither is anything inside a comment.

Transmissions, gazebo and sensor elements and anything unknown at the top level are kept verbatim
in ``Robot.other``; see :mod:`robokin.io._urdf_elements` for how the rest is kept.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..errors import ParseError
from ..model import Robot, SourceSpan
from ._urdf_elements import Context, local_tag, read_joint, read_link, read_material, read_raw, top_order_key
from .problems import ParseProblem
from .xml import MAX_BYTES, XmlDocument, element_path, parse_xml, qualified_tag

__all__ = ["robot_from_urdf_string", "read_urdf"]

def read_urdf(path: str | os.PathLike[str], *, problems: list[ParseProblem] | None = None) -> Robot:
    """Read the URDF file at ``path``; see :func:`robot_from_urdf_string`.

    Raises:
        ParseError: no such file, unreadable, over the size cap (checked before reading), or as
            robot_from_urdf_string.
    """
    name = os.fspath(path)
    data = _read_capped(name)
    return robot_from_urdf_string(data, name, problems=problems)


def robot_from_urdf_string(text: str | bytes, path: str | None = None, *,
                           problems: list[ParseProblem] | None = None,
                           source_format: str = "urdf",
                           origins: Sequence[tuple[str, int, int] | None] | None = None) -> Robot:
    """Parse URDF text into a Robot.

    Args:
        text: the document (bytes in any encoding XML allows, or text).
        path: the file it came from, used in spans and errors (None: ``<string>``).
        problems: a list to record value-level problems in (lenient), or None to raise on the first.
        source_format: ``"urdf"``, or ``"xacro"`` for the expansion of a xacro file (then xacro
            markup is not looked for).
        origins: for a xacro expansion, per element of ``text`` in document order, the
            ``(file, line, column)`` it was expanded from (see
            :func:`robokin.io.xacro_sandbox.expand_xacro_document`).

    Returns:
        The Robot, with ``source_text`` the document text and every element's span; with
        ``origins``, ``metadata["source_positions"]`` maps an element's ``(line, column)`` in
        ``text`` to its ``(file, line, column)`` (absent when the counts disagree).
    """
    doc = parse_xml(text, path)
    root = doc.root
    if local_tag(root) != "robot":
        line, column = doc.position(root)
        raise ParseError(f"the root element is <{local_tag(root)}>, expected <robot>", path, line, column,
                         kind="root")
    ctx = Context(doc, problems)
    span_root = ctx.span(root, "")
    _note_doctype(doc, ctx, span_root)
    if problems is not None:
        problems.extend(ParseProblem(n.kind, n.message, SourceSpan(
            path, n.line or 0, n.column or 0, element_path(n.element) if n.element is not None else ""),
            scope="document") for n in doc.notes)
    if source_format == "urdf":
        _note_xacro_markup(doc, ctx)
    values, extra_attrs = ctx.attributes(root, span_root, {"name": "str", "version": "str"})
    links, joints, materials, other, order = [], [], [], [], []
    for tag, el, el_path in ctx.children(root, ""):
        if tag == "link":
            item: Any = read_link(ctx, el, el_path)
            links.append(item)
        elif tag == "joint":
            item = read_joint(ctx, el, el_path)
            joints.append(item)
        elif tag == "material":
            item = read_material(ctx, el, el_path)
            materials.append(item)
        else:
            item = read_raw(ctx, el, el_path)
            other.append(item)
            order.append(top_order_key(item.tag, None))
            continue
        order.append(top_order_key(tag, item.name))
    metadata: dict[str, Any] = {}
    if doc.doctype is not None:
        metadata["doctype"] = doc.doctype
        metadata["entities"] = doc.entities
    if origins is not None:
        positions = _source_positions(doc, origins)
        if positions is not None:
            metadata["source_positions"] = positions
    return Robot(
        name=values.get("name"), version=values.get("version"), links=tuple(links),
        joints=tuple(joints), materials=tuple(materials), other=tuple(other),
        extra_attrs=tuple(extra_attrs), text=ctx.text(root), span=span_root, span_root=span_root,
        source=path, source_format=source_format, source_text=doc.text,
        namespaces=tuple(root.nsmap.items()), top_order=tuple(order), metadata=metadata,
    )


# --- helpers --------------------------------------------------------------------------------


def _source_positions(doc: XmlDocument, origins: Sequence[tuple[str, int, int] | None]
                      ) -> dict[tuple[int, int], tuple[str, int, int]] | None:
    """(line, column) of each element -> where it was expanded from; None when the document's
    elements and ``origins`` do not pair up one to one."""
    from lxml import etree

    elements = list(doc.root.iter(etree.Element))
    if len(elements) != len(origins):
        return None
    return {doc.position(el): origin for el, origin in zip(elements, origins, strict=True) if origin is not None}


def _read_capped(name: str) -> bytes:
    try:
        size = os.stat(name).st_size
    except FileNotFoundError:
        raise ParseError("no such file", name, kind="io") from None
    except OSError as exc:
        raise ParseError(f"cannot read: {exc.strerror}", name, kind="io") from None
    if Path(name).is_dir():
        raise ParseError("is a directory, not a file", name, kind="io")
    if size > MAX_BYTES:
        raise ParseError(f"file is {size:,} bytes, over the {MAX_BYTES:,}-byte limit", name, kind="size")
    try:
        with open(name, "rb") as fh:
            return fh.read(MAX_BYTES + 1)
    except OSError as exc:
        raise ParseError(f"cannot read: {exc.strerror}", name, kind="io") from None


def _report(ctx: Context, problem: ParseProblem, reason_if_raised: str) -> None:
    if ctx.problems is not None:
        ctx.problems.append(problem)
        return
    sp = problem.span
    raise ParseError(reason_if_raised, ctx.path, sp.line if sp else None, sp.column if sp else None,
                     kind=problem.kind)


def _note_doctype(doc: XmlDocument, ctx: Context, span_root: SourceSpan) -> None:
    """A DOCTYPE is recorded; one with an internal subset (entity declarations) raises without a list."""
    if doc.doctype is None:
        return
    offset = doc.text.find(doc.doctype)
    line = doc.text.count("\n", 0, offset) + 1
    column = offset - (doc.text.rfind("\n", 0, offset) + 1) + 1
    span = SourceSpan(ctx.path, line, column, "")
    entities = f" declaring entities {', '.join(doc.entities)}" if doc.entities else ""
    if doc.internal_subset:
        message = (f"DOCTYPE with an internal subset{entities}: URDF has no DTD and robokin never resolves "
                   f"entities; remove the DOCTYPE")
    else:
        message = "DOCTYPE ignored: URDF has no DTD and robokin never resolves entities"
    problem = ParseProblem("doctype", message, span, scope="hostile" if doc.internal_subset else "document")
    if doc.internal_subset:
        _report(ctx, problem, message)
    elif ctx.problems is not None:
        ctx.problems.append(problem)


def _note_xacro_markup(doc: XmlDocument, ctx: Context) -> None:
    found = _find_xacro_markup(doc)
    if found is None:
        return
    el, what = found
    span = ctx.span(el, element_path(el))
    message = f"xacro markup ({what}) in a URDF file; it is not expanded"
    _report(ctx, ParseProblem("xacro-markup", message, span, scope="document"),
            message + ": give the file a .xacro extension to expand it")


def _find_xacro_markup(doc: XmlDocument) -> tuple[Any, str] | None:
    """The first element showing xacro markup and what it is, or None.

    Markup is a xacro element (prefix ``xacro``, also undeclared, or a namespace URI naming
    xacro), or ``${...}`` / ``$(...)`` in an attribute value or in text (an element's text, or
    the text after any node). Namespace declarations and comments are not looked at.
    """
    text = doc.text
    if "xacro" not in text and "${" not in text and "$(" not in text and "&#" not in text:
        return None   # the common case, decided by scans of the text in C (a character reference
        #               such as &#36; could spell a $ that the text does not show)
    for node in doc.root.iter():
        el = node if isinstance(node.tag, str) else node.getparent()
        if isinstance(node.tag, str):
            if _is_xacro_element(node):
                return node, f"<{qualified_tag(node)}>"
            for key, value in node.attrib.items():
                if _has_substitution(value):
                    return node, f"{key}={value!r}"
            if node.text and _has_substitution(node.text):
                return node, f"text {node.text.strip()[:40]!r}"
        if node.tail and el is not None and _has_substitution(node.tail):
            return el, f"text {node.tail.strip()[:40]!r}"
    return None


def _is_xacro_element(el: Any) -> bool:
    tag = el.tag
    if tag[:1] == "{":
        uri = tag[1:].partition("}")[0]
        return el.prefix == "xacro" or "xacro" in uri.lower()
    return tag.startswith("xacro:")  # an undeclared xacro prefix


def _has_substitution(text: str) -> bool:
    """``${...}`` or ``$(...)`` in ``text``: an opening ``${`` or ``$(`` with its closing brace after it."""
    for opening, closing in (("${", "}"), ("$(", ")")):
        i = text.find(opening)
        if i >= 0 and text.find(closing, i + 2) >= 0:
            return True
    return False
