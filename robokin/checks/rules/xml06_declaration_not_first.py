"""XML06 xml-declaration-not-first."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["XmlDeclarationNotFirst"]


class XmlDeclarationNotFirst(Rule):
    """Blank lines, spaces or a comment before the XML declaration.

    Why: XML allows nothing before ``<?xml ...?>``, not even a newline. libxml2 (lxml, yourdfpy,
    Gazebo's parsers) refuses the file ("XML declaration allowed only at the start of the
    document"); urdfdom's TinyXML2 skips the blank text and loads it. Usually a generator wrote
    a newline first; delete it (or the declaration, which URDF does not need). Applies to every
    URDF version: this is about the XML.

    Fails:
        (a blank first line)
        <?xml version="1.0"?>
        <robot name="r"><link name="base"/></robot>

    Passes:
        <?xml version="1.0"?>
        <robot name="r"><link name="base"/></robot>

    Fix: none: moving the declaration may move comments that belong to the file header; do it by
    hand.

    Options: none
    """

    code = "XML06"
    name = "xml-declaration-not-first"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "xml-declaration-position":
                yield Finding(str(p.message), getattr(p, "span", None) or file_span(ctx, 1, 1))
