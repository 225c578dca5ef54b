"""DH05 dh-table-invalid."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._dh import dh_issues, raw_table
from ._util import file_span

__all__ = ["DHTableInvalid"]


class DHTableInvalid(Rule):
    """A DH table robokin's reader refuses for a reason no other DH rule names.

    A DH table that robokin's reader refuses for a reason no other DH rule names: YAML or
    TOML that does not parse, no ``joints`` list, a malformed base or tool pose, duplicate names.

    Why: the table cannot be loaded, so nothing can be computed from it (fk, ik, dh2urdf all
    fail). The message is the reader's, with the row and line where it knows them.

    Fails:
        convention: standard
        joints: []

    Passes:
        convention: standard
        joints:
          - {type: revolute, a: 0.3, alpha: 0, d: 0, theta: 0}

    Fix: none: the reader's refusal names no single value to change.

    Options: none
    """

    code = "DH05"
    name = "dh-table-invalid"
    severity = "error"
    kinds = ("dh",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        error = ctx.error
        if error is None:
            return
        if any((i.severity or "error") == "error" for i in dh_issues(ctx)):
            return  # another DH rule explains why the reader refused the table
        reason = str(getattr(error, "reason", None) or error)
        if str(ctx.path).lower().endswith(".csv") and reason.startswith("no DH convention"):
            return  # a CSV table cannot state its convention: DH01 says so (warning)
        line = getattr(error, "line", None)
        if line is None:  # the reader knows no line: point at the key the reason names, if any
            table = raw_table(ctx)
            keys = table.key_lines if table is not None else {}
            line = next((n for k, n in keys.items() if f"'{k}'" in reason or reason.startswith(f"{k}:")), None)
        yield Finding(f"the DH table cannot be read: {reason}",
                      file_span(ctx, line,
                                getattr(error, "column", None) if line == getattr(error, "line", None) else 1))
