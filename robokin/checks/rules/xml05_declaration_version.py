"""XML05 xml-declaration-version."""

from __future__ import annotations

import re
from collections.abc import Iterator

from ...text import excerpt
from ..fixes.locate import LineIndex, declaration_version_at
from ..fixes.model import FixProposal, TextEdit
from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["XmlDeclarationVersion"]


class XmlDeclarationVersion(Rule):
    """The XML declaration gives a version other than 1.0, or none.

    Why: ``<?xml version="0.0" ?>`` (found in simulator data) is not XML: libxml2, and so lxml,
    yourdfpy, Gazebo's and many converters' parsers, refuse the whole file ("Unsupported
    version"), while urdfdom's TinyXML2 ignores the declaration and loads it. robokin reads the
    file as urdfdom does and reports the declaration here. Any URDF version applies: this is
    about the XML, not about ``<robot version>``.

    Fails:
        <?xml version="0.0" ?>
        <robot name="r"><link name="base"/></robot>

    Passes:
        <?xml version="1.0"?>
        <robot name="r"><link name="base"/></robot>

    Fix (safe): the declaration's version is written as 1.0 (added when there is none); every
    other byte of the file stays. A declaration libxml2 would still refuse (``<?xml vertsion="1.0"?>``)
    is rewritten whole as ``<?xml version="1.0"?>``, with the encoding and standalone it gave. In a
    URDF only: a xacro file's declaration is not in its expansion.

    Options: none
    """

    code = "XML05"
    name = "xml-declaration-version"
    severity = "warning"
    fix_kinds = ("safe",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "xml-version":
                span = getattr(p, "span", None) or file_span(ctx, 1, 1)
                yield Finding(str(p.message), span, fix=_fix(ctx, span))


def _fix(ctx: CheckContext, span) -> FixProposal | None:  # type: ignore[no-untyped-def]
    """``version="1.0"`` in the declaration at ``span``, or None when it cannot be found. When the
    declaration would still be refused (``vertsion="1.0"``: libxml2 knows only version, encoding
    and standalone), it is rewritten whole, keeping the encoding and standalone it gives."""
    if ctx.kind != "urdf" or not ctx.text or not span.line:
        return None
    offset = LineIndex(ctx.text).offset(span.line, span.column or 1)
    found = declaration_version_at(ctx.text, offset) if offset is not None else None
    if found is None:
        return None
    start, end = found
    text = "1.0" if end > start or ctx.text[start - 1:start] in "\"'" else ' version="1.0"'
    close = ctx.text.find("?>", offset) + 2
    old = ctx.text[offset:close]
    if _accepted(old[:start - offset] + text + old[end - offset:]):
        return FixProposal(True, 'write the XML declaration\'s version as "1.0"', (TextEdit(start, end, text),))
    kept = "".join(f' {m.group(1)}="{m.group(3)}"' for m in _KEPT.finditer(old))
    new = f'<?xml version="1.0"{kept}?>'
    if not _accepted(new):
        new = '<?xml version="1.0"?>'
    return FixProposal(True, f"rewrite the XML declaration {excerpt(old)} as {new}", (TextEdit(offset, close, new),))


_KEPT = re.compile(r"""\b(encoding|standalone)\s*=\s*(["'])([^"'?<>]*)\2""")


def _accepted(declaration: str) -> bool:
    """Whether libxml2 (lxml) reads ``declaration`` followed by an element."""
    from lxml import etree

    try:
        etree.fromstring((declaration + "<r/>").encode("utf-8"), etree.XMLParser(resolve_entities=False))
    except etree.XMLSyntaxError:
        return False
    return True
