"""XML01 xml-not-well-formed."""

from __future__ import annotations

import re
from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["XmlNotWellFormed", "is_cap_error", "is_root_error", "is_entity_error"]

#: How robokin.io.xml words its cap errors (size, element count, nesting depth).
_CAP = re.compile(r"over the [^.]*limit|nested deeper than|too large|too deep|excessive depth|xml_parse_huge")


def is_root_error(error: BaseException | None) -> bool:
    """True when a read error says the root element is not ``<robot>`` (SC01 reports it)."""
    return error is not None and str(getattr(error, "reason", error)).startswith("the root element is")


def is_entity_error(error: BaseException | None) -> bool:
    """True when a read error is about entities (an XXE probe, an entity bomb): XML02 reports it."""
    return error is not None and "entit" in str(getattr(error, "reason", error)).lower()


def is_cap_error(error: BaseException | None) -> bool:
    """True when a read error is a size or depth cap rather than broken XML (see XML03)."""
    if error is None:
        return False
    if getattr(error, "kind", None) in ("size", "depth", "cap", "limit"):
        return True
    text = str(getattr(error, "reason", error)).lower()
    return bool(_CAP.search(text))


class XmlNotWellFormed(Rule):
    """The file cannot be read as XML (or, for xacro, cannot be expanded).

    Why: every consumer (urdfdom, Gazebo, MuJoCo, Drake, Pinocchio) refuses the whole file, so
    nothing else in it can be checked. robokin reports the parser's reason at its line and column.

    Fails:
        <robot name="r">
          <link name="base">
        </robot>

    Passes:
        <robot name="r">
          <link name="base"/>
        </robot>

    Options: none
    """

    code = "XML01"
    name = "xml-not-well-formed"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        error = ctx.error
        if error is None or ctx.kind not in ("urdf", "xacro") or is_cap_error(error) or is_root_error(error) \
                or is_entity_error(error):
            return
        reason = str(getattr(error, "reason", None) or error).removeprefix("malformed XML: ")
        what = "cannot be expanded" if ctx.kind == "xacro" else "is not well-formed XML"
        yield Finding(f"file {what}: {reason}",
                      file_span(ctx, getattr(error, "line", None), getattr(error, "column", None)))
