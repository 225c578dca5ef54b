"""Pure formatter functions: a :class:`~robokin.checks.engine.CheckReport` in, text out.

``concise``, ``json``, ``github`` and ``sarif`` live here; the rich ``text`` renderer lives in
:mod:`robokin.cli._check_text` because nothing below ``robokin.cli`` imports rich.
"""

from __future__ import annotations

from collections.abc import Callable

from ..engine import CheckReport
from .concise import format_concise
from .github import format_github
from .json_report import format_json, report_to_dict
from .sarif import format_sarif, report_to_sarif

__all__ = ["FORMATTERS", "format_report", "format_concise", "format_json", "report_to_dict",
           "format_github", "format_sarif", "report_to_sarif"]

#: format name -> formatter (the text format is the CLI's)
FORMATTERS: dict[str, Callable[[CheckReport], str]] = {
    "concise": format_concise,
    "json": format_json,
    "github": format_github,
    "sarif": format_sarif,
}


def format_report(report: CheckReport, fmt: str) -> str:
    """Render ``report`` in one of :data:`FORMATTERS`; KeyError lists nothing (the CLI validates)."""
    return FORMATTERS[fmt](report)
