"""The rich text format of ``robokin check``: findings grouped by file, a count per rule, then a
summary line."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rich.text import Text

from ..text import printable

if TYPE_CHECKING:
    from rich.console import Console

    from ..checks.engine import CheckReport

__all__ = ["render_text"]

_STYLE = {"error": "bold red", "warning": "yellow", "info": "cyan"}


def _plural(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def render_text(report: CheckReport, console: Console) -> None:
    """Print each file with findings (its robot name; for xacro a note that positions are in the
    expansion, for a fragment the files it was checked through), one finding a line as
    ``line:col  severity  CODE  message  [name]`` (``[*]``/``[-]`` before the message: a safe /
    unsafe fix; a fix to make by hand on the next line), then the count of each rule's findings and the
    totals. Paths, names and messages have their control characters escaped."""
    for f in report.files:
        if not f.diagnostics:
            continue
        head = Text(printable(f.path), style="bold underline")
        if f.robot_name:
            head.append(f"  robot '{printable(f.robot_name)}'", style="dim")
        if f.fragment:
            head.append(f"  (xacro fragment, {_through(f.included_by or [])})", style="dim italic")
        elif f.expanded:
            head.append("  (positions in the xacro expansion)", style="dim italic")
        console.print(head)
        width = max(len(f"{d.line}:{d.column}") for d in f.diagnostics)
        for d in f.diagnostics:
            line = Text("  ")
            line.append(f"{d.line}:{d.column}".ljust(width), style="dim")
            line.append("  ")
            line.append(d.severity.ljust(7), style=_STYLE.get(d.severity, ""))
            line.append(" ")
            line.append(d.code.ljust(5), style="bold")
            line.append(" ")
            if d.fix is not None and d.fix.edits:
                line.append("[*] " if d.fix.safe else "[-] ", style="cyan")
            line.append(printable(d.message))
            line.append(f"  [{printable(d.name)}]", style="dim")
            console.print(line)
            if d.fix is not None and not d.fix.edits:  # a fix to make by hand: where and what to write
                console.print(Text(f"  {' ' * width}  {printable(d.fix.message)}", style="dim"))
        console.print()
    _render_rule_counts(report, console)
    s = report.summary()
    counts = f"{_plural(s['errors'], 'error')}, {_plural(s['warnings'], 'warning')}, {_plural(s['infos'], 'info')}"
    style = "bold red" if s["errors"] else "yellow" if s["warnings"] else "green"
    verdict = "no problems" if not (s["errors"] or s["warnings"] or s["infos"]) else counts
    files = _plural(s["files"], "file")
    fragments = len(report.fragments)
    if fragments:
        files += f" ({_plural(fragments, 'xacro fragment')} among them, checked through the files that include them)"
    console.print(Text(f"Checked {files}: {verdict}", style=style))
    remain = len(report.diagnostics)
    if report.fixed is not None:
        console.print(Text(f"Fixed {_plural(report.fixed, 'finding')}; {remain} remain.", style="bold"))
    safe = sum(1 for d in report.diagnostics if d.fix is not None and d.fix.edits and d.fix.safe)
    unsafe = sum(1 for d in report.diagnostics if d.fix is not None and d.fix.edits and not d.fix.safe)
    if safe or unsafe:
        more = f" ({unsafe} more with --fix --unsafe-fixes)" if unsafe else ""
        console.print(Text(f"[*] {safe} fixable with --fix{more}; [-] marks an unsafe fix; "
                           "--diff shows the changes.", style="dim"))


def _through(includers: list[str]) -> str:
    if not includers:
        return "only definitions, included by no checked file"
    more = f" and {len(includers) - 2} more" if len(includers) > 2 else ""
    return f"checked through {', '.join(printable(p) for p in includers[:2])}{more}"


def _render_rule_counts(report: CheckReport, console: Console) -> None:
    """``count  severity  CODE  name`` per rule that found something, most severe first."""
    rows = report.rule_counts()
    if not rows:
        return
    console.print(Text("Findings per rule:", style="bold"))
    width = max(len(str(n)) for *_, n in rows)
    for code, name, severity, n in rows:
        line = Text(f"  {str(n).rjust(width)}  ")
        line.append(severity.ljust(7), style=_STYLE.get(severity, ""))
        line.append(" ")
        line.append(code.ljust(5), style="bold")
        line.append(f" {name}", style="dim")
        console.print(line)
    console.print()
