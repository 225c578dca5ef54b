"""XML01 xml-not-well-formed."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["XmlNotWellFormed", "is_cap_error", "is_root_error", "is_entity_error"]

#: ParseError kinds of the caps: robokin's (size, nesting depth, element count) and libxml2's own.
_CAP_KINDS = ("size", "depth", "elements", "limit")


def is_root_error(error: BaseException | None) -> bool:
    """True when a read error says the root element is not ``<robot>`` (SC01 reports it)."""
    return getattr(error, "kind", None) == "root"


def is_entity_error(error: BaseException | None) -> bool:
    """True when a read error is about entities (an XXE probe, an entity bomb): XML02 reports it."""
    return getattr(error, "kind", None) == "entity"


def is_cap_error(error: BaseException | None) -> bool:
    """True when a read error is a size or depth cap rather than broken XML (see XML03).

    Told by the error's ``kind`` (set from libxml2's error domain and code by robokin.io.xml),
    never by its wording.
    """
    return getattr(error, "kind", None) in _CAP_KINDS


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

    Fix: none: the file cannot be read, so nothing in it can be placed.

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
