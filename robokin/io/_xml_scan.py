"""Linear scans of a document's raw text, for what lxml does not report: the XML declaration
(before lxml reads the bytes), the offset of every start tag, and the DOCTYPE with its internal
subset.

Each character is looked at a bounded number of times; no regular expression runs over the
document (a backtracking one over attacker-controlled text is a denial of service).
"""

from __future__ import annotations

import re

__all__ = ["XML_SPACE", "find_declaration", "pseudo_attributes", "describe_prefix", "scan_start_tags",
           "doctype_end", "internal_subset_end"]

XML_SPACE = " \t\r\n"
TAG_NAME = re.compile(r"[^\s/>]+")  # matched at one position, linear in the name's length


def find_declaration(head: str) -> tuple[int, int, dict[str, str]] | None:
    """(start, end, pseudo-attributes) of an XML declaration preceded only by a BOM, blank text
    and comments; None when there is none. A linear scan."""
    i = 1 if head.startswith("\ufeff") else 3 if head.startswith("\xef\xbb\xbf") else 0
    n = len(head)
    while i < n:
        if head[i] in XML_SPACE:
            i += 1
        elif head.startswith("<!--", i):
            close = head.find("-->", i + 4)
            if close < 0:
                return None
            i = close + 3
        else:
            break
    if not head.startswith("<?xml", i) or head[i + 5:i + 6] not in (*XML_SPACE, "?"):
        return None
    close = head.find("?>", i + 5)
    if close < 0:
        return None
    return i, close + 2, pseudo_attributes(head[i + 5:close])


def pseudo_attributes(body: str) -> dict[str, str]:
    """``version="1.0" encoding='utf-8'`` -> dict; stops at the first thing that is not one."""
    out: dict[str, str] = {}
    i, n = 0, len(body)
    while i < n:
        while i < n and body[i] in XML_SPACE:
            i += 1
        j = i
        while j < n and body[j] not in XML_SPACE and body[j] != "=":
            j += 1
        name = body[i:j]
        while j < n and body[j] in XML_SPACE:
            j += 1
        if not name or j >= n or body[j] != "=":
            break
        j += 1
        while j < n and body[j] in XML_SPACE:
            j += 1
        if j >= n or body[j] not in "\"'":
            break
        close = body.find(body[j], j + 1)
        if close < 0:
            break
        out[name] = body[j + 1:close]
        i = close + 1
    return out


def describe_prefix(prefix: str) -> str:
    if "<!--" in prefix:
        return "a comment"
    lines = prefix.count("\n")
    return f"{lines} blank line{'s' * (lines != 1)}" if lines else f"{len(prefix)} space{'s' * (len(prefix) != 1)}"


def scan_start_tags(text: str) -> tuple[list[tuple[int, str]], str | None, bool]:
    """Offsets and names of the start tags of ``text`` in document order, the DOCTYPE, and
    whether it has an internal subset.

    In well-formed XML every ``<`` outside comments, CDATA, processing instructions and the
    DOCTYPE opens a tag: it cannot appear in text or attribute values. One pass, no regular
    expression over the document (each character is looked at a bounded number of times).
    """
    out: list[tuple[int, str]] = []
    doctype: str | None = None
    subset = False
    find = text.find
    pos = find("<")
    while pos >= 0:
        nxt = text[pos + 1:pos + 2]
        if nxt == "/":
            pos = find("<", pos + 2)
            continue
        if nxt == "?":
            end = find("?>", pos + 2)
            pos = find("<", end + 2) if end >= 0 else -1
            continue
        if nxt == "!":
            if text.startswith("<!--", pos):
                end = find("-->", pos + 4)
                pos = find("<", end + 3) if end >= 0 else -1
            elif text.startswith("<![CDATA[", pos):
                end = find("]]>", pos + 9)
                pos = find("<", end + 3) if end >= 0 else -1
            else:
                found = doctype_end(text, pos)
                if found is None:
                    return out, doctype, subset  # cannot happen for a document lxml accepted
                end, subset = found
                doctype = text[pos:end]
                pos = find("<", end)
            continue
        m = TAG_NAME.match(text, pos + 1)
        out.append((pos, m.group(0) if m else ""))
        pos = find("<", pos + 1)
    return out, doctype, subset


def doctype_end(text: str, pos: int) -> tuple[int, bool] | None:
    """(the offset just past the ``<!DOCTYPE ...>`` that starts at ``pos``, whether it has an
    internal subset), or None.

    A linear scan: quoted literals are skipped whole, and the internal subset ``[...]`` is read
    declaration by declaration (comments, processing instructions and quoted values skipped
    whole), so that no ``>`` or ``]`` inside them ends it early.
    """
    i, n = pos + 2, len(text)
    subset = False
    while i < n:
        c = text[i]
        if c in "\"'":
            close = text.find(c, i + 1)
            if close < 0:
                return None
            i = close + 1
        elif c == "[":
            end = internal_subset_end(text, i + 1)
            if end is None:
                return None
            i, subset = end, True
        elif c == ">":
            return i + 1, subset
        else:
            i += 1
    return None


def internal_subset_end(text: str, i: int) -> int | None:
    """The offset just past the ``]`` that closes an internal subset whose body starts at ``i``."""
    n = len(text)
    while i < n:
        c = text[i]
        if c == "]":
            return i + 1
        if text.startswith("<!--", i):
            close = text.find("-->", i + 4)
            if close < 0:
                return None
            i = close + 3
        elif text.startswith("<?", i):
            close = text.find("?>", i + 2)
            if close < 0:
                return None
            i = close + 2
        elif c == "<":
            i += 1
            while i < n and text[i] != ">":
                if text[i] in "\"'":
                    close = text.find(text[i], i + 1)
                    if close < 0:
                        return None
                    i = close + 1
                else:
                    i += 1
            i += 1
        else:
            i += 1
    return None
