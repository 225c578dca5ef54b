"""Inside the xacro worker: where each element of the expansion came from, and which include failed.

Loaded by :mod:`._xacro_worker` by file path (it must stay importable on its own, with nothing but
the standard library and xacro).

Every element xacro parses is stamped, as it is parsed, with its file, line and column: a plain
element in an attribute (:data:`ATTRIBUTE`), which xacro copies with the element into every macro
expansion and block insertion; a ``xacro:*`` element, whose attributes xacro checks, in a Python
attribute. :meth:`Positions.collect` takes the stamps off the expanded document, in document
order, so that the parent can pair them with the elements it parses from the text.

A failed ``xacro:include`` (no such file) is annotated with the include's position and the path
xacro looked for, so that the error names the include, its line and the path searched.
"""

from __future__ import annotations

import os
import xml.dom
import xml.dom.minidom
from xml.dom import expatbuilder

#: the attribute that carries ``"FILE_INDEX:LINE:COLUMN"`` through the expansion
ATTRIBUTE = "robokin-source-position.3f1c"
_PY_ATTRIBUTE = "_robokin_position"


class Positions:
    """The files read (index -> path) and the stamping parser; one per expansion."""

    def __init__(self) -> None:
        self.files: list[str] = []
        self._ids: dict[str, int] = {}
        self._current: int | None = None

    def _file_id(self, path: str) -> int:
        path = os.path.abspath(path)
        if path not in self._ids:
            self._ids[path] = len(self.files)
            self.files.append(path)
        return self._ids[path]

    def install(self, xacro) -> None:  # type: ignore[no-untyped-def]
        """Route xacro's file parsing through the stamping builder and annotate failed includes."""
        positions = self
        original_parse = xacro.parse
        original_include = xacro.process_include

        def parse(inp, filename=None):  # type: ignore[no-untyped-def]
            previous = positions._current
            positions._current = positions._file_id(os.path.join(xacro.root_dir, filename)) \
                if inp is None and filename else None
            try:
                return original_parse(inp, filename)
            finally:
                positions._current = previous

        def minidom_parse(file, parser=None, bufsize=None):  # type: ignore[no-untyped-def]
            if positions._current is None or parser is not None or bufsize is not None:
                return original_minidom_parse(file, parser, bufsize)
            return _StampingBuilder(positions._current).parseFile(file)

        def process_include(elt, macros, symbols, func):  # type: ignore[no-untyped-def]
            try:
                return original_include(elt, macros, symbols, func)
            except xacro.XacroException as exc:
                cause = getattr(exc, "exc", None)
                if isinstance(cause, OSError) and not hasattr(exc, "robokin_include"):
                    exc.robokin_include = positions._include_failure(elt, cause, xacro)
                raise

        original_minidom_parse = xml.dom.minidom.parse
        xml.dom.minidom.parse = minidom_parse
        xacro.parse = parse
        xacro.process_include = process_include

    def _include_failure(self, elt, cause: OSError, xacro) -> dict:  # type: ignore[no-untyped-def]
        written = elt.getAttribute("filename")
        where = getattr(elt, _PY_ATTRIBUTE, None)
        looked = os.fsdecode(cause.filename) if cause.filename is not None else None
        reason = "no such file" if isinstance(cause, FileNotFoundError) else (cause.strerror or str(cause))
        message = f"xacro:include of {written!r}"
        if where is not None:
            message += f" (line {where[1]})"
        message += f": {reason}"
        if looked is not None:
            message += f" (searched {looked})"
        if "package://" in written:
            message += "; xacro does not resolve package:// in an include: write $(find PKG)/..."
        failure = {"message": message, "file": None, "line": None, "column": None}
        if where is not None:
            failure.update(file=self.files[where[0]], line=where[1], column=where[2])
        elif xacro.filestack:
            failure["file"] = xacro.filestack[-1]
        return failure

    def collect(self, doc) -> list[list[int] | None]:  # type: ignore[no-untyped-def]
        """``[file index, line, column]`` (or None) of every element of ``doc`` in document order,
        with the stamps removed from the document."""
        out: list[list[int] | None] = []
        stack = [doc.documentElement]
        while stack:
            node = stack.pop()
            stamp = node.getAttribute(ATTRIBUTE) if node.hasAttribute(ATTRIBUTE) else None
            if stamp is not None:
                node.removeAttribute(ATTRIBUTE)
                out.append([int(v) for v in stamp.split(":")])
            else:
                where = getattr(node, _PY_ATTRIBUTE, None)
                out.append(list(where) if where is not None else None)
            stack.extend(reversed([c for c in node.childNodes if c.nodeType == xml.dom.Node.ELEMENT_NODE]))
        return out


class _StampingBuilder(expatbuilder.ExpatBuilderNS):
    """minidom's namespace-aware builder that stamps each element with where its start tag is."""

    def __init__(self, file_id: int) -> None:
        super().__init__()
        self._file_id = file_id

    def start_element_handler(self, name, attributes):  # type: ignore[no-untyped-def]
        parser = self._parser
        line, column = parser.CurrentLineNumber, parser.CurrentColumnNumber + 1
        super().start_element_handler(name, attributes)
        node = self.curNode
        if node.tagName.startswith("xacro:"):
            setattr(node, _PY_ATTRIBUTE, (self._file_id, line, column))
        else:
            node.setAttribute(ATTRIBUTE, f"{self._file_id}:{line}:{column}")
