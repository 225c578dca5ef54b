"""``robokin check``: the rule engine, its rules, configuration, suppressions and output formats.

>>> import robokin.checks as checks
>>> diagnostics = checks.check("robots/puma560.urdf")      # list[Diagnostic], sorted
>>> report = checks.check_paths(["robots/"], strict=True)  # CheckReport with per-file results
"""

from __future__ import annotations

from .diagnostic import Diagnostic, Severity
from .engine import CheckReport, FileResult, check, check_paths, exit_code_of
from .registry import all_rules, get_rule, register
from .rule import CheckContext, Finding, Rule

__all__ = [
    "check", "check_paths", "CheckReport", "FileResult", "exit_code_of", "Diagnostic", "Severity",
    "Rule", "Finding", "CheckContext", "all_rules", "get_rule", "register",
]
