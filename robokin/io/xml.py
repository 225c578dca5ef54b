"""Hardened XML parsing with the exact line and column of every element.

Descriptions are untrusted input, so lxml is configured to never touch the network or the file
system on the document's behalf: no DTD loading, no entity resolution, no recovery mode (except
for a document whose only errors are namespace errors, see :func:`parse_xml`). Entity references
stay unexpanded (libxml2 also refuses amplification attacks), and a DOCTYPE is recorded for the
caller to report, never acted on; it is found by a linear scan, never by a regular expression
over the document (a backtracking one is a denial of service). Caps on size, depth and element
count bound the work.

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
from ._xml_scan import describe_prefix, find_declaration, scan_start_tags
from .xml_names import element_path, path_segment, qualified_tag

__all__ = [
    "XmlDocument", "XmlNote", "parse_xml", "element_path", "path_segment", "qualified_tag",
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
#: how far into the file the XML declaration is looked for (after blank text and comments) [chars]
_DECLARATION_SCAN = 65536


@dataclass(frozen=True)
class XmlNote:
    """Something the XML layer tolerated, for the reader to report (never a refusal).

    Attributes:
        kind: ``"xml-version"`` (a declaration whose version is not 1.0, or none),
            ``"xml-declaration-position"`` (text before the declaration) or ``"namespace"``
            (an undeclared prefix, or another namespace error that TinyXML2 never sees).
        message: what was found, and what to do about it.
        line, column: 1-based position (None when unknown).
        subject: the prefix of a namespace note, else None.
        element: the element it is about (the first use of a prefix), else None.
    """

    kind: str
    message: str
    line: int | None = None
    column: int | None = None
    subject: str | None = None
    element: Any = field(default=None, compare=False, repr=False)


@dataclass
class XmlDocument:
    """A parsed document with source positions.

    Attributes:
        root: the root element.
        text: the document as text (decoded; what the positions refer to).
        path: the file it came from, or None.
        positions: element -> (line, column), both 1-based; column at the ``<`` of the start tag.
        doctype: the DOCTYPE declaration as written, or None (never resolved).
        internal_subset: True when the DOCTYPE has an internal subset (``[...]``, where entities
            are declared).
        entities: names of the entities the DOCTYPE declares (never expanded).
        exact_columns: False when the positions fell back to lxml's line with column 1.
        notes: what was tolerated: a misplaced or non-1.0 XML declaration, undeclared namespace
            prefixes (their elements and attributes are kept with the prefix in the name).
    """

    root: Any
    text: str
    path: str | None
    positions: dict[Any, tuple[int, int]] = field(default_factory=dict, repr=False)
    doctype: str | None = None
    internal_subset: bool = False
    entities: tuple[str, ...] = ()
    exact_columns: bool = True
    notes: list[XmlNote] = field(default_factory=list)

    def position(self, el: Any) -> tuple[int, int]:
        """(line, column) of ``el``'s start tag, 1-based; lxml's line and column 1 if unknown."""
        pos = self.positions.get(el)
        if pos is None:
            return (el.sourceline or 1, 1)
        return pos


def parse_xml(data: bytes | str, path: str | None = None, *, max_bytes: int = MAX_BYTES,
              max_depth: int = MAX_DEPTH, max_elements: int = MAX_ELEMENTS) -> XmlDocument:
    """Parse untrusted XML safely and locate every element.

    What TinyXML2 (urdfdom's parser) reads and libxml2 would refuse is tolerated and reported in
    ``notes``: an XML declaration that is not at the very start or whose version is not 1.0 (it
    is blanked before lxml sees it, so positions do not move), and namespace errors such as an
    undeclared ``drake:`` prefix (told apart from well-formedness errors by libxml2's error
    domain; the document is then read in recovery mode, only after the strict pass found nothing
    but namespace errors).

    Args:
        data: the document, as bytes (any encoding XML allows) or text.
        path: the file name used in errors and spans, or None.
        max_bytes, max_depth, max_elements: the caps; exceeding one is a ParseError.

    Raises:
        ParseError: empty or binary input, malformed XML (with lxml's line and column), an entity
            reference, or a cap exceeded; ``kind`` says which (see
            :data:`robokin.errors.PARSE_ERROR_KINDS`).
    """
    raw = data if isinstance(data, bytes) else _encode_text(data, path)
    if len(raw) > max_bytes:
        raise ParseError(f"document is {len(raw):,} bytes, over the {max_bytes:,}-byte limit", path, kind="size")
    _reject_non_xml(raw, path)
    notes: list[XmlNote] = []
    feed, encoding = _tolerate_declaration(raw, notes)
    root, ns_errors = _parse(feed, encoding, path, raw)
    declared = encoding or root.getroottree().docinfo.encoding
    text = data if isinstance(data, str) else _decode(raw, declared, path)
    elements = [el for el in root.iter() if isinstance(el.tag, str)]
    if len(elements) > max_elements:
        raise ParseError(f"document has {len(elements):,} elements, over the limit of {max_elements:,}", path,
                         kind="elements")
    _check_depth(root, max_depth, path)
    doc = XmlDocument(root=root, text=text, path=path, notes=notes)
    _locate(doc, elements)
    if ns_errors:
        notes.extend(_namespace_notes(doc, elements, ns_errors))
    return doc


# --- helpers --------------------------------------------------------------------------------


def _parse(feed: bytes, encoding: str | None, path: str | None, raw: bytes) -> tuple[Any, list[Any]]:
    """(root, the namespace errors tolerated): strict first; recovery only when every error of the
    strict pass is in libxml2's namespace domain (the XML itself is well-formed)."""
    from lxml import etree

    parser = _parser(encoding, recover=False, path=path)
    try:
        return etree.fromstring(feed, parser), []
    except etree.XMLSyntaxError as exc:
        errors = [e for e in parser.error_log if e.level >= etree.ErrorLevels.ERROR]
        if not errors or any(e.domain != etree.ErrorDomains.NAMESPACE for e in errors):
            raise _syntax_error(exc, errors, path, raw) from None
        lenient = _parser(encoding, recover=True, path=path)
        try:
            root = etree.fromstring(feed, lenient)
        except etree.XMLSyntaxError:
            root = None
        again = [e for e in lenient.error_log if e.level >= etree.ErrorLevels.ERROR]
        if root is None or any(e.domain != etree.ErrorDomains.NAMESPACE for e in again):
            raise _syntax_error(exc, errors, path, raw) from None
        return root, errors
    except ValueError as exc:  # e.g. an encoding lxml does not know
        raise ParseError(f"cannot read XML: {exc}", path, kind="encoding") from None


def _parser(encoding: str | None, *, recover: bool, path: str | None) -> Any:
    from lxml import etree

    try:
        return etree.XMLParser(**{**_PARSER_OPTIONS, "recover": recover}, encoding=encoding)
    except LookupError:
        raise ParseError(f"the XML declaration names an unknown encoding {encoding!r}", path,
                         kind="encoding") from None


def _syntax_error(exc: Any, errors: list[Any], path: str | None, raw: bytes) -> ParseError:
    """The ParseError of a strict-pass failure, its kind from libxml2's error type (not its text)."""
    line, column = exc.position if exc.position else (None, None)
    first = next((e for e in errors if e.domain_name != "NAMESPACE"), errors[0] if errors else None)
    type_name = first.type_name if first is not None else ""
    message = exc.msg or str(exc)
    if first is not None and first.domain_name != "NAMESPACE" and errors and errors[0] is not first:
        # a namespace error came first: report the error that makes the XML unreadable
        line, column = first.line or None, first.column or None
        message = f"{first.message.strip()}, line {first.line}, column {first.column}"
    if "ENTITY" in type_name or "PEREF" in type_name:
        kind = "entity"
    elif type_name == "ERR_RESOURCE_LIMIT":
        kind = "entity" if b"<!ENTITY" in raw else "limit"  # amplification needs declared entities
    elif "ENCODING" in type_name:
        kind = "encoding"
    else:
        kind = "malformed"
    return ParseError(f"malformed XML: {message}", path, line or None, column or None, kind=kind)


def _tolerate_declaration(raw: bytes, notes: list[XmlNote]) -> tuple[bytes, str | None]:
    """(the bytes lxml should read, the encoding to impose or None).

    An XML declaration after blank text or comments, or one whose version is not 1.0 (``0.0``
    in simulator data) or missing, is refused by libxml2 and ignored by TinyXML2. It is replaced
    by spaces of the same length, so that lines and columns do not move, and its encoding is
    passed to the parser instead.
    """
    if raw[:2] in (codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE):
        return raw, None  # not an ASCII-compatible encoding: lxml handles its declaration
    head = raw[:_DECLARATION_SCAN].decode("latin-1")  # one char per byte: offsets are byte offsets
    found = find_declaration(head)
    if found is None:
        return raw, None
    start, end, attrs = found
    bom = 3 if head.startswith("\xef\xbb\xbf") else 0
    version = attrs.get("version")
    line = head.count("\n", 0, start) + 1
    column = start - (head.rfind("\n", 0, start) + 1) + 1
    if start > bom:
        notes.append(XmlNote("xml-declaration-position",
                             f"the XML declaration is not at the very start of the file "
                             f"(after {describe_prefix(head[bom:start])}); XML allows nothing before it, "
                             f"so strict parsers refuse the file: remove what precedes it", line, column))
    if version != "1.0":
        said = f"version {version!r}" if version is not None else "no version"
        notes.append(XmlNote("xml-version", f"the XML declaration says {said}; XML documents are version "
                             f"1.0 (libxml2 refuses others, TinyXML2 ignores the declaration): write "
                             f"<?xml version=\"1.0\"?>", line, column))
    if start == bom and version == "1.0":
        return raw, None
    blank = bytes(b if b in (10, 13) else 32 for b in raw[start:end])
    return raw[:start] + blank + raw[end:], attrs.get("encoding")


def _namespace_notes(doc: XmlDocument, elements: list[Any], errors: list[Any]) -> list[XmlNote]:
    """One note per undeclared prefix (at its first use), one per other namespace error."""
    uses: dict[str, list[tuple[Any, str]]] = {}
    for el in elements:
        tag = el.tag
        if tag[:1] != "{" and ":" in tag:
            uses.setdefault(tag.partition(":")[0], []).append((el, f"<{tag}>"))
        for key in el.attrib:
            if key[:1] != "{" and ":" in key:
                uses.setdefault(key.partition(":")[0], []).append((el, key))
    notes = []
    for prefix, found in uses.items():
        line, column = doc.position(found[0][0])
        names = list(dict.fromkeys(name for _, name in found))
        shown = ", ".join(names[:3]) + (f", ... ({len(names) - 3} more)" if len(names) > 3 else "")
        uri = _KNOWN_PREFIXES.get(prefix, "URI")
        notes.append(XmlNote(
            "namespace",
            f"namespace prefix {prefix!r} is used but never declared ({len(found)} use"
            f"{'s' * (len(found) != 1)}: {shown}); robokin keeps these verbatim, but namespace-aware "
            f"parsers refuse the file: declare it on <robot>, xmlns:{prefix}=\"{uri}\"",
            line, column, subject=prefix, element=found[0][0]))
    seen: set[str] = set()
    for e in errors:
        if e.type_name == "NS_ERR_UNDEFINED_NAMESPACE" and uses:
            continue
        message = e.message.strip()
        if message not in seen:
            seen.add(message)
            notes.append(XmlNote("namespace", f"namespace error: {message} (TinyXML2 and urdfdom ignore "
                                 f"namespaces; namespace-aware parsers refuse the file)",
                                 e.line or None, e.column or None))
    return notes


#: URIs suggested when a well-known prefix is used undeclared.
_KNOWN_PREFIXES = {"drake": "http://drake.mit.edu", "xacro": "http://www.ros.org/wiki/xacro"}


def _encode_text(text: str, path: str | None) -> bytes:
    """Bytes for lxml (which refuses text with an encoding declaration), in the declared encoding."""
    found = find_declaration(text[:_DECLARATION_SCAN])
    encoding = (found[2].get("encoding") if found else None) or "utf-8"
    try:
        return text.encode(encoding)
    except (LookupError, UnicodeEncodeError) as exc:
        raise ParseError(f"cannot encode the document as its declared encoding {encoding!r}: {exc}", path,
                         kind="encoding") from None


def _reject_non_xml(raw: bytes, path: str | None) -> None:
    if not raw.strip():
        raise ParseError("empty file: expected an XML document with a <robot> root", path, kind="empty")
    if raw[:2] in (codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE):
        return
    head = raw[:65536]
    if b"\x00" in head:
        raise ParseError("binary data, not an XML document (the file contains NUL bytes)", path, kind="binary")
    if not head.lstrip(b" \t\r\n\xef\xbb\xbf").startswith(b"<"):
        raise ParseError("not an XML document: it does not start with '<'", path, 1, 1, kind="not-xml")


def _decode(raw: bytes, encoding: str | None, path: str | None) -> str:
    enc = (encoding or "utf-8").lower()
    if enc.replace("-", "") == "utf8":
        enc = "utf-8-sig"
    try:
        text = raw.decode(enc)
    except (LookupError, UnicodeDecodeError) as exc:
        raise ParseError(f"cannot decode the document as {encoding}: {exc}", path, kind="encoding") from None
    return text[1:] if text[:1] == "\ufeff" else text


def _check_depth(root: Any, max_depth: int, path: str | None) -> None:
    from lxml import etree

    depth = 0
    for event, el in etree.iterwalk(root, events=("start", "end")):
        if event == "start":
            depth += 1
            if depth > max_depth:
                raise ParseError(f"elements nested deeper than {max_depth} levels", path,
                                 el.sourceline, None, kind="depth")
        else:
            depth -= 1


def _locate(doc: XmlDocument, elements: list[Any]) -> None:
    """Fill ``doc.positions``, ``doc.doctype`` and ``doc.entities`` by scanning ``doc.text``."""
    text = doc.text
    starts, doctype, subset = scan_start_tags(text)
    if doctype is not None:
        doc.doctype = doctype
        doc.internal_subset = subset
        doc.entities = _entity_names(doc.root)
    if len(starts) != len(elements) or any(
        _local(name) != _local(_local_of(el)) for (_, name), el in zip(starts, elements, strict=True)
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


def _entity_names(root: Any) -> tuple[str, ...]:
    """The entities the internal subset declares, from lxml's view of the DTD (never expanded)."""
    dtd = root.getroottree().docinfo.internalDTD
    if dtd is None:
        return ()
    return tuple(e.name for e in dtd.iterentities() if e.name)


def _local(name: str) -> str:
    return name.rpartition(":")[2]


def _local_of(el: Any) -> str:
    return el.tag.rpartition("}")[2]
