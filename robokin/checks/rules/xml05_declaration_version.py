"""XML05 xml-declaration-version."""

from __future__ import annotations

from collections.abc import Iterator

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
    other byte of the file stays. In a URDF only: a xacro file's declaration is not in its expansion.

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
    """``version="1.0"`` in the declaration at ``span``, or None when it cannot be found."""
    if ctx.kind != "urdf" or not ctx.text or not span.line:
        return None
    offset = LineIndex(ctx.text).offset(span.line, span.column or 1)
    found = declaration_version_at(ctx.text, offset) if offset is not None else None
    if found is None:
        return None
    start, end = found
    text = "1.0" if end > start or ctx.text[start - 1:start] in "\"'" else ' version="1.0"'
    return FixProposal(True, 'write the XML declaration\'s version as "1.0"', (TextEdit(start, end, text),))
