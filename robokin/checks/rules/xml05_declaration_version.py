"""XML05 xml-declaration-version."""

from __future__ import annotations

from collections.abc import Iterator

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

    Options: none
    """

    code = "XML05"
    name = "xml-declaration-version"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "xml-version":
                yield Finding(str(p.message), getattr(p, "span", None) or file_span(ctx, 1, 1))
