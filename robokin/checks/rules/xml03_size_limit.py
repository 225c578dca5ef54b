"""XML03 xml-size-limit."""

from __future__ import annotations

import os
from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span
from .xml01_not_well_formed import is_cap_error

__all__ = ["XmlSizeLimit"]


class XmlSizeLimit(Rule):
    """The file is larger or nested deeper than a robot description has any reason to be.

    Why: a multi-megabyte or deeply nested URDF is almost always generated garbage, an inlined
    mesh or an attack; parsers slow down or refuse it (lxml stops at depth 256 without
    ``huge_tree``), and editors and CI logs choke on it. robokin's reader stops at its caps and
    reports them here instead of crashing.

    Fails:
        a 60 MB robot.urdf, or <a><a><a>... nested 1000 deep

    Passes:
        <robot name="r"><link name="base"/></robot>

    Fix: none: the file is too large to read, so nothing in it can be placed.

    Options: max_size_mb (float, 10.0): files larger than this many megabytes are reported
    """

    code = "XML03"
    name = "xml-size-limit"
    severity = "error"
    options = {"max_size_mb": 10.0}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.kind not in ("urdf", "xacro"):
            return
        if is_cap_error(ctx.error):
            reason = str(getattr(ctx.error, "reason", None) or ctx.error)
            yield Finding(f"file exceeds a reader cap: {reason}",
                          file_span(ctx, getattr(ctx.error, "line", None), getattr(ctx.error, "column", None)))
            return
        limit_mb = float(ctx.options.get("max_size_mb", self.options["max_size_mb"]))
        size = len(ctx.text.encode("utf-8", "replace")) if isinstance(ctx.text, str) else None
        if size is None:
            try:
                size = os.path.getsize(ctx.path)
            except (OSError, TypeError, ValueError):
                return
        if size > limit_mb * 1e6:
            yield Finding(f"file is {size / 1e6:.1f} MB, above the {limit_mb:g} MB limit", file_span(ctx))
