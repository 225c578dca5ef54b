"""XML02 xml-doctype."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span
from .xml01_not_well_formed import is_entity_error

__all__ = ["XmlDoctype"]


class XmlDoctype(Rule):
    """A DOCTYPE or entity declaration: robokin never resolves it, other parsers might.

    Why: entities are how XML external-entity (XXE) reads and "billion laughs" bombs work, and
    parsers disagree on them: TinyXML (urdfdom) ignores declarations, lxml-based tools may expand
    them, so the same file means different robots to different consumers. URDF needs neither.

    Fails:
        <!DOCTYPE robot [<!ENTITY len "0.5">]>
        <robot name="r"><link name="base"/></robot>

    Passes:
        <robot name="r"><link name="base"/></robot>

    Fix: none: what the DOCTYPE's entities stood for is the author's; remove it by hand.

    Options: none
    """

    code = "XML02"
    name = "xml-doctype"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.kind in ("urdf", "xacro") and is_entity_error(ctx.error):
            error = ctx.error
            reason = str(getattr(error, "reason", None) or error).removeprefix("malformed XML: ")
            yield Finding(f"entity refused (robokin never resolves entities): {reason}",
                          file_span(ctx, getattr(error, "line", None), getattr(error, "column", None)))
            return
        found = False
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "doctype":
                found = True
                yield Finding(str(getattr(p, "message", "DOCTYPE or entity declaration")),
                              getattr(p, "span", None) or file_span(ctx, 1, 1))
        metadata = getattr(ctx.robot, "metadata", None) or {}
        doctype = metadata.get("doctype") if isinstance(metadata, dict) else None
        if not found and doctype:
            yield Finding(f"DOCTYPE declaration {doctype[:60]!r} (never resolved)", file_span(ctx, 1, 1))
