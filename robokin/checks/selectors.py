"""Rule selectors of ``robokin check`` and its configuration: a code (``IN02``, any case), a rule
name, a code prefix (``IN``, ``IN0``) or ``ALL``, and what the most specific one decides (which
rules run, which fixes apply and how safely, a severity override)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

from ..errors import ConfigError
from .registry import all_rules
from .rule import Rule

if TYPE_CHECKING:
    from .config import CheckConfig

__all__ = ["match_selector", "validate_selectors", "select_rules", "fix_allowed", "fix_is_safe",
           "resolve_severity_override", "EXACT"]

EXACT = 1000  # specificity of a selector that names one rule exactly


def match_selector(selector: str, rule: type[Rule]) -> int:
    """How specifically ``selector`` names ``rule``: 0 not at all, else larger is more specific.

    A selector is a code (``IN02``, any case), a rule name (``inertia-not-positive-definite``),
    a code prefix (``IN`` or ``IN0``), or ``ALL``.
    """
    s = selector.strip()
    if s.upper() == rule.code or s.lower() == rule.name:
        return EXACT
    if s.upper() == "ALL":
        return 1
    if s.isalnum() and rule.code.startswith(s.upper()):
        return 1 + len(s)
    return 0


def validate_selectors(selectors: Iterable[str], where: str,
                       rules: Sequence[type[Rule]] | None = None) -> tuple[str, ...]:
    """Check that every selector names at least one rule; ConfigError names ``where`` otherwise."""
    rules = all_rules() if rules is None else rules
    out = []
    for s in selectors:
        if not isinstance(s, str) or not s.strip():
            raise ConfigError(f"{where}: {s!r} is not a rule code, group or name")
        if not any(match_selector(s, r) for r in rules):
            raise ConfigError(f"{where}: unknown rule code, group or name {s!r} "
                              "(see `robokin rules` for the list)")
        out.append(s.strip())
    return tuple(out)


def _best(selectors: Iterable[str], rule: type[Rule]) -> int:
    return max((match_selector(s, rule) for s in selectors), default=0)


def select_rules(rules: Sequence[type[Rule]], select: Sequence[str] | None,
                 ignore: Sequence[str]) -> list[type[Rule]]:
    """The rules that run: the most specific selector wins, ``ignore`` wins a tie.

    Without ``select`` each default-enabled rule counts as selected at the lowest specificity, so
    any ``ignore`` naming it turns it off.
    """
    out = []
    for rule in rules:
        chosen = _best(select, rule) if select is not None else (1 if rule.default_enabled else 0)
        dropped = _best(ignore, rule)
        if chosen and chosen > dropped:
            out.append(rule)
    return out


def fix_allowed(config: CheckConfig, rule: type[Rule]) -> bool:
    """Whether ``fixable`` / ``unfixable`` let the rule's fixes be applied (most specific wins,
    ``unfixable`` a tie)."""
    chosen = _best(config.fixable, rule) if config.fixable is not None else 1
    return chosen > 0 and chosen > _best(config.unfixable, rule)


def fix_is_safe(config: CheckConfig, rule: type[Rule], safe: bool) -> bool:
    """A fix's safety after ``extend-safe-fixes`` / ``extend-unsafe-fixes``."""
    promote, demote = _best(config.extend_safe_fixes, rule), _best(config.extend_unsafe_fixes, rule)
    if promote or demote:
        return promote > demote
    return safe


def resolve_severity_override(overrides: dict[str, str], rule: type[Rule]) -> str | None:
    """The severity the most specific matching selector of ``overrides`` gives, or None."""
    best, sev = 0, None
    for selector, value in overrides.items():
        score = match_selector(selector, rule)
        if score > best:
            best, sev = score, value
    return sev
