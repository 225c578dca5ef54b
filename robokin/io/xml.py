"""Hardened XML parsing with the exact line and column of every element.

Descriptions are untrusted input, so lxml is configured to never touch the network or the file
system on the document's behalf: no DTD loading, no entity resolution, no recovery mode. Entity
references stay unexpanded (libxml2 also refuses amplification attacks), and a DOCTYPE is recorded
for the caller to report, never acted on. Caps on size, depth and element count bound the work.

lxml only knows the line on which a start tag *ends*; :func:`parse_xml` finds the ``<`` of every
start tag in the raw text and pairs them with the parsed elements in document order, so each
element gets its true 1-based line and column.

:func:`element_path` names an element for humans and for suppression comments, e.g.
``link[@name='base']/inertial/inertia`` (the root ``<robot>`` is left out).
"""

from __future__ import annotations

import bisect
import codecs
import re
from dataclasses import dataclass, field
from typing import Any

from ..errors import ParseError

__all__ = [
    "XmlDocument", "parse_xml", "element_path", "path_segment", "qualified_tag",
    "MAX_BYTES", "MAX_DEPTH", "MAX_ELEMENTS",
]

#: Largest accepted document, in bytes (32 MiB).
MAX_BYTES = 32 * 1024 * 1024
#: Deepest accepted element nesting (the root is depth 1).
MAX_DEPTH = 64
#: Most elements accepted in one document.
MAX_ELEMENTS = 200_000

_PARSER_OPTIONS = dict(
    resolve_entities=False, no_network=True, load_dtd=False, dtd_validation=False,
    recover=False, huge_tree=False, remove_comments=False, remove_pis=False,
)
_XML_DECL_ENCODING = re.compile(r"""\A\s*<\?xml[^>]*?encoding\s*=\s*["']([A-Za-z0-9._-]+)["']""")
_TAG_NAME = re.compile(r"[^\s/>]+")
_DOCTYPE = re.compile(
    r"""<!DOCTYPE(?:[^\[>"']|"[^"]*"|'[^']*')*"""      # name and external id
    r"""(?:\[(?:[^\]"'<]|"[^"]*"|'[^']*'|<!--.*?-->|<[^"'>]*(?:(?:"[^"]*"|'[^']*')[^"'>]*)*>)*\]\s*)?>""",
    re.S,
)
_ENTITY_DECL = re.compile(r"<!ENTITY\s+(?:%\s+)?([^\s\"'>]+)")


@dataclass
class XmlDocument:
    """A parsed document with source positions.

    Attributes:
        root: the root element.
        text: the document as text (decoded; what the positions refer to).
        path: the file it came from, or None.
        positions: element -> (line, column), both 1-based; column at the ``<`` of the start tag.
        doctype: the DOCTYPE declaration as written, or None (never resolved).
        entities: names of the entities the DOCTYPE declares (never expanded).
        exact_columns: False when the positions fell back to lxml's line with column 1.
    """

    root: Any
    text: str
    path: str | None
    positions: dict[Any, tuple[int, int]] = field(default_factory=dict, repr=False)
    doctype: str | None = None
    entities: tuple[str, ...] = ()
    exact_columns: bool = True

    def position(self, el: Any) -> tuple[int, int]:
        """(line, column) of ``el``'s start tag, 1-based; lxml's line and column 1 if unknown."""
        pos = self.positions.get(el)
        if pos is None:
            return (el.sourceline or 1, 1)
        return pos


def qualified_tag(el: Any) -> str:
    """The tag as written: ``link``, or ``xacro:macro`` for a prefixed element."""
    tag = el.tag
    if tag[:1] != "{":
        return tag
    local = tag.rpartition("}")[2]
    return f"{el.prefix}:{local}" if el.prefix else local


def path_segment(el: Any) -> str:
    """One step of :func:`element_path`: ``tag[@name='x']``, ``tag[n]`` for a later unnamed
    sibling of the same tag (n 1-based), else ``tag``."""
    tag = qualified_tag(el)
    name = el.get("name")
    if name is not None:
        quote = '"' if "'" in name else "'"
        return f"{tag}[@name={quote}{name}{quote}]"
    n = 1 + sum(1 for _ in el.itersiblings(el.tag, preceding=True))
    return f"{tag}[{n}]" if n > 1 else tag


def element_path(el: Any) -> str:
    """A readable path to ``el`` from the document root, the root itself left out.

    ``link[@name='base']/inertial/inertia``; the root element gives ``""``. A child with a
    ``name`` attribute is named by it; an unnamed element that is not the first of its tag among
    its siblings gets its 1-based position, ``visual[2]``.
    """
    parts: list[str] = []
    while el is not None and el.getparent() is not None:
        parts.append(path_segment(el))
        el = el.getparent()
    return "/".join(reversed(parts))


def parse_xml(data: bytes | str, path: str | None = None, *, max_bytes: int = MAX_BYTES,
              max_depth: int = MAX_DEPTH, max_elements: int = MAX_ELEMENTS) -> XmlDocument:
    """Parse untrusted XML safely and locate every element.

    Args:
        data: the document, as bytes (any encoding XML allows) or text.
        path: the file name used in errors and spans, or None.
        max_bytes, max_depth, max_elements: the caps; exceeding one is a ParseError.

    Raises:
        ParseError: empty or binary input, malformed XML (with lxml's line and column), or a cap
            exceeded.
    """
    from lxml import etree

    raw = data if isinstance(data, bytes) else _encode_text(data, path)
    if len(raw) > max_bytes:
        raise ParseError(f"document is {len(raw):,} bytes, over the {max_bytes:,}-byte limit", path)
    _reject_non_xml(raw, path)
    parser = etree.XMLParser(**_PARSER_OPTIONS)
    try:
        root = etree.fromstring(raw, parser)
    except etree.XMLSyntaxError as exc:
        line, column = exc.position if exc.position else (None, None)
        raise ParseError(f"malformed XML: {exc.msg or exc}", path, line or None, column or None) from None
    except ValueError as exc:  # e.g. an encoding lxml does not know
        raise ParseError(f"cannot read XML: {exc}", path) from None
    text = data if isinstance(data, str) else _decode(raw, root.getroottree().docinfo.encoding, path)
    elements = [el for el in root.iter() if isinstance(el.tag, str)]
    if len(elements) > max_elements:
        raise ParseError(f"document has {len(elements):,} elements, over the limit of {max_elements:,}", path)
    _check_depth(root, max_depth, path)
    doc = XmlDocument(root=root, text=text, path=path)
    _locate(doc, elements)
    return doc


# --- helpers --------------------------------------------------------------------------------


def _encode_text(text: str, path: str | None) -> bytes:
    """Bytes for lxml (which refuses text with an encoding declaration), in the declared encoding."""
    m = _XML_DECL_ENCODING.match(text)
    encoding = m.group(1) if m else "utf-8"
    try:
        return text.encode(encoding)
    except (LookupError, UnicodeEncodeError) as exc:
        raise ParseError(f"cannot encode the document as its declared encoding {encoding!r}: {exc}", path) from None


def _reject_non_xml(raw: bytes, path: str | None) -> None:
    if not raw.strip():
        raise ParseError("empty file: expected an XML document with a <robot> root", path)
    if raw[:2] in (codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE):
        return
    head = raw[:65536]
    if b"\x00" in head:
        raise ParseError("binary data, not an XML document (the file contains NUL bytes)", path)
    if not head.lstrip(b" \t\r\n\xef\xbb\xbf").startswith(b"<"):
        raise ParseError("not an XML document: it does not start with '<'", path, 1, 1)


def _decode(raw: bytes, encoding: str | None, path: str | None) -> str:
    enc = (encoding or "utf-8").lower()
    if enc.replace("-", "") == "utf8":
        enc = "utf-8-sig"
    try:
        text = raw.decode(enc)
    except (LookupError, UnicodeDecodeError) as exc:
        raise ParseError(f"cannot decode the document as {encoding}: {exc}", path) from None
    return text[1:] if text[:1] == "\ufeff" else text


def _check_depth(root: Any, max_depth: int, path: str | None) -> None:
    from lxml import etree

    depth = 0
    for event, el in etree.iterwalk(root, events=("start", "end")):
        if event == "start":
            depth += 1
            if depth > max_depth:
                raise ParseError(f"elements nested deeper than {max_depth} levels", path,
                                 el.sourceline, None)
        else:
            depth -= 1


def _locate(doc: XmlDocument, elements: list[Any]) -> None:
    """Fill ``doc.positions``, ``doc.doctype`` and ``doc.entities`` by scanning ``doc.text``."""
    text = doc.text
    starts, doctype = _scan_start_tags(text)
    if doctype is not None:
        doc.doctype = doctype
        doc.entities = tuple(_ENTITY_DECL.findall(doctype))
    if len(starts) != len(elements) or any(
        _local(name) != _local_of(el) for (_, name), el in zip(starts, elements, strict=True)
    ):
        doc.exact_columns = False
        doc.positions = {el: (el.sourceline or 1, 1) for el in elements}
        return
    line_starts = [0]
    line_starts.extend(m.end() for m in re.finditer("\n", text))
    positions: dict[Any, tuple[int, int]] = {}
    for (offset, _), el in zip(starts, elements, strict=True):
        i = bisect.bisect_right(line_starts, offset) - 1
        positions[el] = (i + 1, offset - line_starts[i] + 1)
    doc.positions = positions


def _scan_start_tags(text: str) -> tuple[list[tuple[int, str]], str | None]:
    """Offsets and names of the start tags of ``text`` in document order, and the DOCTYPE.

    In well-formed XML every ``<`` outside comments, CDATA, processing instructions and the
    DOCTYPE opens a tag: it cannot appear in text or attribute values.
    """
    out: list[tuple[int, str]] = []
    doctype: str | None = None
    find = text.find
    pos = find("<")
    while pos >= 0:
        nxt = text[pos + 1:pos + 2]
        if nxt == "/":
            pos = find("<", pos + 2)
            continue
        if nxt == "?":
            end = find("?>", pos + 2)
            pos = find("<", end + 2) if end >= 0 else -1
            continue
        if nxt == "!":
            if text.startswith("<!--", pos):
                end = find("-->", pos + 4)
                pos = find("<", end + 3) if end >= 0 else -1
            elif text.startswith("<![CDATA[", pos):
                end = find("]]>", pos + 9)
                pos = find("<", end + 3) if end >= 0 else -1
            else:
                m = _DOCTYPE.match(text, pos)
                if m is None:
                    return out, doctype  # cannot happen for a document lxml accepted
                doctype = m.group(0)
                pos = find("<", m.end())
            continue
        m = _TAG_NAME.match(text, pos + 1)
        out.append((pos, m.group(0) if m else ""))
        pos = find("<", pos + 1)
    return out, doctype


def _local(name: str) -> str:
    return name.rpartition(":")[2]


def _local_of(el: Any) -> str:
    return el.tag.rpartition("}")[2]
