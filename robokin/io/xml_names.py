"""Names of parsed elements for people and for suppression comments: the tag as written and a
readable path such as ``link[@name='base']/inertial/inertia`` (the root ``<robot>`` left out)."""

from __future__ import annotations

from typing import Any

__all__ = ["qualified_tag", "path_segment", "element_path"]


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
