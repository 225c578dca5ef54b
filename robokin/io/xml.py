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
_TAG_NAME = re.compile(r"[^\s/>]+")  # matched at one position, linear in the name's length
_XML_SPACE = " \t\r\n"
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
    found = _find_declaration(head)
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
                             f"(after {_describe_prefix(head[bom:start])}); XML allows nothing before it, "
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


def _find_declaration(head: str) -> tuple[int, int, dict[str, str]] | None:
    """(start, end, pseudo-attributes) of an XML declaration preceded only by a BOM, blank text
    and comments; None when there is none. A linear scan."""
    i = 1 if head.startswith("\ufeff") else 3 if head.startswith("\xef\xbb\xbf") else 0
    n = len(head)
    while i < n:
        if head[i] in _XML_SPACE:
            i += 1
        elif head.startswith("<!--", i):
            close = head.find("-->", i + 4)
            if close < 0:
                return None
            i = close + 3
        else:
            break
    if not head.startswith("<?xml", i) or head[i + 5:i + 6] not in (*_XML_SPACE, "?"):
        return None
    close = head.find("?>", i + 5)
    if close < 0:
        return None
    return i, close + 2, _pseudo_attributes(head[i + 5:close])


def _pseudo_attributes(body: str) -> dict[str, str]:
    """``version="1.0" encoding='utf-8'`` -> dict; stops at the first thing that is not one."""
    out: dict[str, str] = {}
    i, n = 0, len(body)
    while i < n:
        while i < n and body[i] in _XML_SPACE:
            i += 1
        j = i
        while j < n and body[j] not in _XML_SPACE and body[j] != "=":
            j += 1
        name = body[i:j]
        while j < n and body[j] in _XML_SPACE:
            j += 1
        if not name or j >= n or body[j] != "=":
            break
        j += 1
        while j < n and body[j] in _XML_SPACE:
            j += 1
        if j >= n or body[j] not in "\"'":
            break
        close = body.find(body[j], j + 1)
        if close < 0:
            break
        out[name] = body[j + 1:close]
        i = close + 1
    return out


def _describe_prefix(prefix: str) -> str:
    if "<!--" in prefix:
        return "a comment"
    lines = prefix.count("\n")
    return f"{lines} blank line{'s' * (lines != 1)}" if lines else f"{len(prefix)} space{'s' * (len(prefix) != 1)}"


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
    found = _find_declaration(text[:_DECLARATION_SCAN])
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
    starts, doctype, subset = _scan_start_tags(text)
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


def _scan_start_tags(text: str) -> tuple[list[tuple[int, str]], str | None, bool]:
    """Offsets and names of the start tags of ``text`` in document order, the DOCTYPE, and
    whether it has an internal subset.

    In well-formed XML every ``<`` outside comments, CDATA, processing instructions and the
    DOCTYPE opens a tag: it cannot appear in text or attribute values. One pass, no regular
    expression over the document (each character is looked at a bounded number of times).
    """
    out: list[tuple[int, str]] = []
    doctype: str | None = None
    subset = False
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
                found = _doctype_end(text, pos)
                if found is None:
                    return out, doctype, subset  # cannot happen for a document lxml accepted
                end, subset = found
                doctype = text[pos:end]
                pos = find("<", end)
            continue
        m = _TAG_NAME.match(text, pos + 1)
        out.append((pos, m.group(0) if m else ""))
        pos = find("<", pos + 1)
    return out, doctype, subset


def _doctype_end(text: str, pos: int) -> tuple[int, bool] | None:
    """(the offset just past the ``<!DOCTYPE ...>`` that starts at ``pos``, whether it has an
    internal subset), or None.

    A linear scan: quoted literals are skipped whole, and the internal subset ``[...]`` is read
    declaration by declaration (comments, processing instructions and quoted values skipped
    whole), so that no ``>`` or ``]`` inside them ends it early.
    """
    i, n = pos + 2, len(text)
    subset = False
    while i < n:
        c = text[i]
        if c in "\"'":
            close = text.find(c, i + 1)
            if close < 0:
                return None
            i = close + 1
        elif c == "[":
            end = _internal_subset_end(text, i + 1)
            if end is None:
                return None
            i, subset = end, True
        elif c == ">":
            return i + 1, subset
        else:
            i += 1
    return None


def _internal_subset_end(text: str, i: int) -> int | None:
    """The offset just past the ``]`` that closes an internal subset whose body starts at ``i``."""
    n = len(text)
    while i < n:
        c = text[i]
        if c == "]":
            return i + 1
        if text.startswith("<!--", i):
            close = text.find("-->", i + 4)
            if close < 0:
                return None
            i = close + 3
        elif text.startswith("<?", i):
            close = text.find("?>", i + 2)
            if close < 0:
                return None
            i = close + 2
        elif c == "<":
            i += 1
            while i < n and text[i] != ">":
                if text[i] in "\"'":
                    close = text.find(text[i], i + 1)
                    if close < 0:
                        return None
                    i = close + 1
                else:
                    i += 1
            i += 1
        else:
            i += 1
    return None


def _local(name: str) -> str:
    return name.rpartition(":")[2]


def _local_of(el: Any) -> str:
    return el.tag.rpartition("}")[2]
