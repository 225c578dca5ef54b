"""The concise format: one finding a line, ``path:line:col: CODE [severity] message``.

The shape compilers and linters use, so editors' problem matchers read it. A finding about a whole
file (line 0) is shown at ``1:1``. For xacro files the position is in the expanded document.
Control characters in the path and the message are escaped (:func:`robokin.text.printable`), so
that a finding is always one line and never drives the terminal.
"""

from __future__ import annotations

from ...text import printable
from ..engine import CheckReport

__all__ = ["format_concise"]


def format_concise(report: CheckReport) -> str:
    """Every finding of ``report`` on its own line, files in order; empty when there are none."""
    lines = []
    for f in report.files:
        for d in f.diagnostics:
            line, col = (d.line, max(d.column, 1)) if d.line > 0 else (1, 1)
            lines.append(f"{printable(d.path)}:{line}:{col}: {d.code} [{d.severity}] {printable(d.message)}")
    return "\n".join(lines) + ("\n" if lines else "")
