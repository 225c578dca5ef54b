"""The github format: GitHub Actions workflow commands that become annotations on the diff.

``::error file=PATH,line=L,col=C,title=CODE name::message`` (``warning`` and ``notice`` for the
other severities). Values are escaped as the Actions toolkit does: ``%``, CR and LF in the message;
also ``:`` and ``,`` in properties. A xacro finding carries no line (its position is in the
expansion, not in the file GitHub shows): the message says where instead.
"""

from __future__ import annotations

from ...text import utf8_safe
from ..engine import CheckReport

__all__ = ["format_github", "escape_data", "escape_property"]

_LEVEL = {"error": "error", "warning": "warning", "info": "notice"}


def escape_data(text: str) -> str:
    """Escape a command's message: ``%`` -> ``%25``, CR -> ``%0D``, LF -> ``%0A`` (and an
    undecodable byte of a file name as the text ``\\xff``, so that the line is valid UTF-8)."""
    return utf8_safe(text).replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def escape_property(text: str) -> str:
    """Escape a command property value: as :func:`escape_data`, plus ``:`` and ``,``."""
    return escape_data(text).replace(":", "%3A").replace(",", "%2C")


def format_github(report: CheckReport) -> str:
    """One workflow command a finding; empty when there are none."""
    lines = []
    for f in report.files:
        for d in f.diagnostics:
            props = [f"file={escape_property(d.path.replace(chr(92), '/'))}"]
            message = d.message
            if f.kind == "xacro" and d.line > 0:
                message += f" (at {d.line}:{d.column} of the xacro expansion)"
            elif d.line > 0:
                props.append(f"line={d.line}")
                if d.column > 0:
                    props.append(f"col={d.column}")
            props.append(f"title={escape_property(f'{d.code} {d.name}')}")
            lines.append(f"::{_LEVEL[d.severity]} {','.join(props)}::{escape_data(message)}")
    return "\n".join(lines) + ("\n" if lines else "")
