"""The json format: one object, exactly the contract's schema (plus ``kind`` per file).

::

    {"files": [{"path": ..., "robot": ..., "kind": "urdf",
                "diagnostics": [{"code", "name", "severity", "message", "line", "column",
                                 "element", "fix"}]}],
     "summary": {"files": 1, "errors": 1, "warnings": 0, "infos": 0}}

``fix`` is null or ``{"safe": bool, "message": ..., "edits": [{"path", "start": {"line", "column"},
"end": {"line", "column"}, "text"}]}`` (end exclusive, columns in code points; no edits: a fix to
make by hand, the message says where).

``line`` and ``column`` are 1-based (0: the whole file); for xacro input they point into the
expanded document while ``path`` names the xacro file.
"""

from __future__ import annotations

import json
from typing import Any

from ...text import utf8_safe_data
from ..engine import CheckReport

__all__ = ["format_json", "report_to_dict"]


def report_to_dict(report: CheckReport) -> dict[str, Any]:
    """The contract's JSON object as Python data."""
    files = []
    for f in report.files:
        files.append({
            "path": f.path,
            "robot": f.robot_name,
            "kind": f.kind,
            "diagnostics": [{"code": d.code, "name": d.name, "severity": d.severity,
                             "message": d.message, "line": d.line, "column": d.column,
                             "element": d.element, "fix": d.fix.to_dict() if d.fix is not None else None}
                            for d in f.diagnostics],
        })
    summary = report.summary()
    if report.fixed is not None:
        summary["fixed"] = report.fixed
    return {"files": files, "summary": summary}


def format_json(report: CheckReport) -> str:
    """The contract's JSON object, indented, with a final newline; valid UTF-8 whatever the file
    names (an undecodable byte of a name is written as the text ``\\xff``)."""
    return json.dumps(utf8_safe_data(report_to_dict(report)), indent=2, ensure_ascii=False) + "\n"
