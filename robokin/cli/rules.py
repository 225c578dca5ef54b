"""``robokin rules [CODE]``: list every check rule, or print one rule's documentation."""

from __future__ import annotations

from enum import Enum
from typing import Annotated

import typer

from ..errors import RobokinError


class RulesFormat(str, Enum):
    text = "text"
    json = "json"


def _rule_dict(rule: type, with_doc: bool) -> dict[str, object]:
    from ..checks.registry import group_of, rule_doc, rule_summary

    out: dict[str, object] = {
        "code": rule.code, "name": rule.name, "group": group_of(rule.code), "severity": rule.severity,
        "default_enabled": bool(rule.default_enabled), "kinds": list(rule.kinds),
        "summary": rule_summary(rule), "options": dict(rule.options),
        "target_severity": dict(rule.target_severity), "fix": list(getattr(rule, "fix_kinds", ()))}
    if with_doc:
        out["doc"] = rule_doc(rule)
    return out


def _fix_text(rule: type) -> str:
    """What ``--fix`` can do for the rule: its fix kinds, in words."""
    kinds = tuple(getattr(rule, "fix_kinds", ()))
    if not kinds:
        return "none (robokin check --fix leaves its findings)"
    if kinds == ("safe",):
        return "safe (applied by --fix)"
    if kinds == ("unsafe",):
        return "unsafe (applied by --fix --unsafe-fixes; review it)"
    return "safe where the docstring says so (applied by --fix), else unsafe (--fix --unsafe-fixes)"


def rules(
    rule: Annotated[str | None, typer.Argument(help="A rule code (IN02) or name; omit to list all.",
                                               show_default=False)] = None,
    format: Annotated[RulesFormat, typer.Option("--format", "-f", help="Output format.")] = RulesFormat.text,
    config: Annotated[bool, typer.Option(
        "--config", help="Print every configuration key of robokin check, with an example.")] = False,
) -> None:
    """List every check rule (code, name, severity, on by default, summary), or document one."""
    from ..checks.registry import all_rules, get_rule, rule_doc
    from ._common import console, print_json

    if config:
        from ..checks.config_doc import CONFIG_REFERENCE

        typer.echo(CONFIG_REFERENCE, nl=False)
        return
    try:
        chosen = [get_rule(rule)] if rule is not None else all_rules()
    except RobokinError as exc:
        import difflib

        known = [x for r in all_rules() for x in (r.code, r.name)]
        close = difflib.get_close_matches(rule or "", known, n=3)
        hint = f"; did you mean {' or '.join(close)}?" if close else ""
        typer.echo(f"robokin: error: {exc}{hint}", err=True)
        raise typer.Exit(2) from None
    if format is RulesFormat.json:
        print_json({"rules": [_rule_dict(r, True) for r in chosen]} if rule is None
                   else _rule_dict(chosen[0], True))
        return
    from rich.table import Table
    from rich.text import Text

    if rule is not None:
        r = chosen[0]
        con = console()
        con.print(Text(f"{r.code} {r.name}", style="bold"))
        default = "on by default" if r.default_enabled else "opt-in (enable with --select)"
        con.print(Text(f"severity: {r.severity}; {default}; applies to: {', '.join(r.kinds)}", style="dim"))
        con.print(Text(f"fix: {_fix_text(r)}", style="dim"))
        if r.target_severity:
            raised = ", ".join(f"{t}: {s}" for t, s in r.target_severity.items())
            con.print(Text(f"with --target: {raised}", style="dim"))
        con.print()
        con.print(Text(rule_doc(r)), soft_wrap=True)
        return
    from ..checks.registry import rule_summary

    table = Table(box=None, pad_edge=False, show_edge=False)
    for column in ("code", "name", "severity", "default", "fix", "summary"):
        table.add_column(column, no_wrap=column != "summary")
    for r in chosen:
        kinds = getattr(r, "fix_kinds", ())
        table.add_row(r.code, r.name, r.severity, "on" if r.default_enabled else "off",
                      "/".join(kinds) if kinds else "-", Text(rule_summary(r)))
    console().print(table)


def register(app: typer.Typer) -> None:
    app.command("rules")(rules)
