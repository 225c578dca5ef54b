"""XML07 namespace-prefix-undeclared."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["NamespacePrefixUndeclared"]


class NamespacePrefixUndeclared(Rule):
    """A namespace prefix used without its ``xmlns:`` declaration (or another namespace error).

    Why: Drake-ready URDFs often write ``<drake:collision_filter_group>`` or
    ``<limit drake:acceleration="...">`` without declaring ``xmlns:drake``. urdfdom's TinyXML2
    knows no namespaces and loads the file (ignoring the unknown elements); every
    namespace-aware parser (libxml2, lxml, yourdfpy, Python's ElementTree) refuses it as not
    namespace-well-formed. robokin keeps the prefixed elements and attributes verbatim (``convert``
    writes them back) and reports one finding per prefix, at its first use. Declare the prefix
    on ``<robot>``; for Drake it is ``xmlns:drake="http://drake.mit.edu"``. Applies to every URDF
    version.

    Fails:
        <robot name="r">
          <link name="base"><collision><drake:proximity_properties/></collision></link>
        </robot>

    Passes:
        <robot name="r" xmlns:drake="http://drake.mit.edu">
          <link name="base"><collision><drake:proximity_properties/></collision></link>
        </robot>

    Fix: none: the URI a prefix stands for is the author's.

    Options: none
    """

    code = "XML07"
    name = "namespace-prefix-undeclared"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "namespace":
                yield Finding(str(p.message), getattr(p, "span", None) or file_span(ctx))
