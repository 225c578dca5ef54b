"""The sarif format: SARIF 2.1.0, the interchange format of code-scanning tools.

One run whose ``tool.driver.rules`` lists every registered rule (id, name, short and full
description, the documentation as ``help``, the default level) and whose ``results`` carry the
rule id and index, the level (error, warning, note), the message and a location: the file as a
URI relative to the working folder and, for URDF and DH files, the start line and column. A xacro
finding's position is in the expansion, so it goes in the message, not in the region. A finding
with a fix carries it as ``fixes``: its message and ``artifactChanges`` whose ``replacements``
give the deleted region and the inserted text (a fix to make by hand has no changes and is left out).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any
from urllib.parse import quote

from ...text import utf8_safe_data
from ..engine import CheckReport
from ..registry import all_rules, group_of, rule_doc, rule_summary

__all__ = ["format_sarif", "report_to_sarif", "SARIF_SCHEMA"]

SARIF_SCHEMA = "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json"
_LEVEL = {"error": "error", "warning": "warning", "info": "note"}


def _uri(path: str) -> str:
    """The file as a URI: relative to the working folder where it is below it, else ``file://``.
    Built from the name's bytes (``os.fsencode``), percent-escaped, so that a name that is not
    UTF-8 is still a valid URI naming exactly that file."""
    rel = os.path.relpath(os.path.abspath(path))
    if rel.startswith(".."):
        return "file://" + quote(os.fsencode(Path(path).resolve().as_posix()))
    return quote(os.fsencode(Path(rel).as_posix()))


def _first_paragraph(text: str) -> str:
    return " ".join(text.split("\n\n", 1)[0].split())


def _rule_descriptor(rule: Any) -> dict[str, Any]:
    doc = rule_doc(rule)
    return {
        "id": rule.code,
        "name": rule.name,
        "shortDescription": {"text": rule_summary(rule) or rule.name},
        "fullDescription": {"text": _first_paragraph(doc) or rule.name},
        "help": {"text": doc or rule.name},
        "defaultConfiguration": {"level": _LEVEL[rule.severity], "enabled": bool(rule.default_enabled)},
        "properties": {"tags": [group_of(rule.code)]},
    }


def report_to_sarif(report: CheckReport) -> dict[str, Any]:
    """The SARIF log as Python data."""
    from ... import __version__

    rules = all_rules()
    index = {r.code: i for i, r in enumerate(rules)}
    results = []
    for f in report.files:
        for d in f.diagnostics:
            message = d.message
            location: dict[str, Any] = {"artifactLocation": {"uri": _uri(d.path)}}
            if d.line > 0 and f.kind == "xacro":
                message += f" (at {d.line}:{d.column} of the xacro expansion)"
            elif d.line > 0:
                region = {"startLine": d.line}
                if d.column > 0:
                    region["startColumn"] = d.column
                location["region"] = region
            result: dict[str, Any] = {"ruleId": d.code, "level": _LEVEL[d.severity],
                                      "message": {"text": message},
                                      "locations": [{"physicalLocation": location}]}
            if d.code in index:
                result["ruleIndex"] = index[d.code]
            if d.fix is not None and d.fix.edits:
                result["fixes"] = [_sarif_fix(d.fix)]
            if d.element:
                result["locations"][0]["logicalLocations"] = [
                    {"fullyQualifiedName": d.element, "kind": "element"}]
            results.append(result)
    driver = {"name": "robokin", "version": __version__, "rules": [_rule_descriptor(r) for r in rules]}
    return {"$schema": SARIF_SCHEMA, "version": "2.1.0",
            "runs": [{"tool": {"driver": driver}, "columnKind": "unicodeCodePoints", "results": results}]}


def _sarif_fix(fix: Any) -> dict[str, Any]:
    """A SARIF ``fix``: one ``artifactChange`` per file, its ``replacements`` in order."""
    changes: dict[str, list[dict[str, Any]]] = {}
    for e in fix.edits:
        region = {"startLine": e.start.line, "startColumn": e.start.column,
                  "endLine": e.end.line, "endColumn": e.end.column}
        changes.setdefault(e.path, []).append({"deletedRegion": region, "insertedContent": {"text": e.text}})
    return {"description": {"text": fix.message + ("" if fix.safe else " (unsafe)")},
            "artifactChanges": [{"artifactLocation": {"uri": _uri(p)}, "replacements": r}
                                for p, r in changes.items()]}


def format_sarif(report: CheckReport) -> str:
    """The SARIF log as indented JSON with a final newline."""
    return json.dumps(utf8_safe_data(report_to_sarif(report)), indent=2, ensure_ascii=False) + "\n"
