"""The error hierarchy: one root, typed subclasses that carry the offending values.

Every error a user can cause is a :class:`RobokinError`; the CLI prints its message on one line
and exits 2. Third-party exceptions (lxml, yaml, xacro) are wrapped here, never leaked.
"""

from __future__ import annotations

from collections.abc import Iterable

__all__ = [
    "RobokinError",
    "ParseError",
    "UnknownNameError",
    "JointLimitError",
    "ConversionError",
    "SolverUnavailableError",
    "ConfigError",
    "ModelError",
    "MissingDependencyError",
    "PARSE_ERROR_KINDS",
]


class RobokinError(Exception):
    """Root of every error robokin raises on purpose."""


#: ParseError.kind values of the XML layer -> meaning.
PARSE_ERROR_KINDS = {
    "io": "the file cannot be read (missing, a folder, permissions)",
    "empty": "the file is empty or only whitespace",
    "binary": "binary data (NUL bytes), not text",
    "not-xml": "text that is not XML (it does not start with '<')",
    "encoding": "bytes that are not valid in the declared encoding",
    "malformed": "XML that is not well-formed (libxml2's parser domain)",
    "entity": "an entity reference or declaration robokin refuses (XXE, bombs, undeclared entities)",
    "size": "over robokin's byte cap",
    "depth": "over robokin's nesting cap",
    "elements": "over robokin's element-count cap",
    "limit": "over one of libxml2's own resource limits (depth 256, a text node over 10 MB)",
    "root": "the root element is not <robot>",
}


class ParseError(RobokinError):
    """A description that cannot be read: bad XML, a number outside URDF's grammar, a bad table.

    Attributes:
        path: the file, or None for text parsed from memory.
        line: 1-based line, or None when unknown.
        column: 1-based column, or None when unknown.
        reason: what is wrong, without the location.
        kind: what sort of failure, for programs that sort them (None: unclassified). The XML
            layer uses :data:`PARSE_ERROR_KINDS`; a value problem raised by the URDF reader
            carries its problem kind (``"number"``, ``"count"``, ``"doctype"``, ...).
    """

    def __init__(self, reason: str, path: str | None = None, line: int | None = None,
                 column: int | None = None, *, kind: str | None = None) -> None:
        self.reason = reason
        self.path = path
        self.line = line
        self.column = column
        self.kind = kind
        super().__init__(self._format())

    def _format(self) -> str:
        where = self.path or "<string>"
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        return f"{where}: {self.reason}"


def _name_list(names: Iterable[str], limit: int = 20) -> str:
    names = list(names)
    shown = ", ".join(names[:limit])
    return shown + (f", ... ({len(names) - limit} more)" if len(names) > limit else "")


class UnknownNameError(RobokinError, KeyError):
    """A link, joint or solver name that does not exist; the message lists the valid names."""

    def __init__(self, kind: str, name: str, valid: Iterable[str], *, where: str | None = None) -> None:
        self.kind = kind
        self.name = name
        self.valid = tuple(valid)
        prefix = f"{where}: " if where else ""
        super().__init__(f"{prefix}unknown {kind} {name!r}; valid {kind}s: {_name_list(self.valid) or '(none)'}")

    def __str__(self) -> str:  # KeyError would add quotes around the message
        return self.args[0]


class JointLimitError(RobokinError, ValueError):
    """A joint value outside its limits."""

    def __init__(self, joint: str, value: float, lower: float, upper: float) -> None:
        self.joint, self.value, self.lower, self.upper = joint, value, lower, upper
        super().__init__(f"joint {joint!r}: value {value:g} outside its limits [{lower:g}, {upper:g}]")


class ModelError(RobokinError, ValueError):
    """A model that cannot be used for the asked operation (a cycle, no root, bad shape of q)."""


class ConversionError(RobokinError):
    """A conversion that cannot be made exactly (for example a planar joint in a DH table)."""


class SolverUnavailableError(RobokinError):
    """A solver backend whose dependency is not installed; the message is the pip line."""


class ConfigError(RobokinError):
    """A bad configuration file or option."""


class MissingDependencyError(RobokinError):
    """An optional dependency that is not installed; the message is the pip line that installs it.

    Attributes:
        package: the missing distribution (``distributed``).
        extra: robokin's extra that brings it (``dask``).
        feature: what needs it (``--dask``).
    """

    def __init__(self, package: str, extra: str, feature: str) -> None:
        self.package, self.extra, self.feature = package, extra, feature
        super().__init__(f'{feature} needs {package}, which is not installed: pip install "robokin[{extra}]"')
