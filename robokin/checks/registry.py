"""The rule registry: built-in rules and third-party plugins, registered through one ``register``.

Built-in rules are the :class:`~robokin.checks.rule.Rule` subclasses of the modules in
:mod:`robokin.checks.rules` (one rule a module). Plugins arrive through the entry-point group
``robokin.checks``; an entry point may name a Rule subclass, a module holding Rule subclasses, or
a callable returning an iterable of Rule subclasses. A distribution found in the current folder
(a repository under check can ship a ``*.dist-info``) is never loaded (robokin._plugins).
Everything loads lazily on first use, and each module and plugin is isolated: one that fails to
import or holds an invalid rule becomes a note in :func:`load_notes` (the CLI prints it on
stderr) and never takes the others down.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
from collections.abc import Iterable
from types import ModuleType
from typing import Any

from ..errors import RobokinError, UnknownNameError
from .diagnostic import Severity
from .rule import Rule

__all__ = [
    "ENTRY_POINT_GROUP", "TARGETS", "KINDS", "RuleRegistrationError", "register", "unregister",
    "all_rules", "get_rule", "load_notes", "group_of", "rule_summary", "rule_doc",
]

ENTRY_POINT_GROUP = "robokin.checks"
#: consumers whose severities ``--target`` applies
TARGETS = ("mujoco", "gazebo", "drake", "pinocchio")
#: input kinds a rule may apply to
KINDS = ("urdf", "xacro", "dh")

_CODE_RE = re.compile(r"^[A-Z]{2,4}[0-9]{2,3}$")
_NAME_RE = re.compile(r"^[a-z][a-z0-9]*(-[a-z0-9]+)*$")
_SEVERITIES = {s.value for s in Severity}

_by_code: dict[str, type[Rule]] = {}
_by_name: dict[str, type[Rule]] = {}
_notes: list[str] = []
_loaded = False


class RuleRegistrationError(RobokinError, ValueError):
    """A rule class that cannot be registered (bad code or name, no docstring, a duplicate)."""


def group_of(code: str) -> str:
    """The letters of a code: ``"IN"`` for ``"IN02"``."""
    return code.rstrip("0123456789")


def rule_doc(rule_cls: type[Rule]) -> str:
    """The rule's documentation: its docstring, dedented, with the shared passages it names put in
    (see :mod:`robokin.checks.rules._docs`) and RST's ``code`` shown as `code`."""
    import textwrap

    from .rules._docs import SHARED

    paragraphs = inspect.cleandoc(rule_cls.__doc__ or "").split("\n\n")
    for k, paragraph in enumerate(paragraphs):
        filled = paragraph
        for name, passage in SHARED.items():
            filled = filled.replace("{" + name + "}", passage)
        if filled != paragraph:   # reflowed as the docstrings are, to 100 columns
            paragraphs[k] = textwrap.fill(" ".join(filled.split()), 100)
    return "\n\n".join(paragraphs).replace("``", "`")


def rule_summary(rule_cls: type[Rule]) -> str:
    """The first line of the rule's documentation."""
    return rule_doc(rule_cls).split("\n", 1)[0].strip()


def _validate(rule_cls: Any) -> None:
    where = getattr(rule_cls, "__qualname__", repr(rule_cls))
    if not (inspect.isclass(rule_cls) and issubclass(rule_cls, Rule)) or rule_cls is Rule:
        raise RuleRegistrationError(f"{where}: not a subclass of robokin.checks.Rule")
    code, name = getattr(rule_cls, "code", None), getattr(rule_cls, "name", None)
    if not isinstance(code, str) or not _CODE_RE.match(code):
        raise RuleRegistrationError(f"{where}: code {code!r} is not 2-4 capitals and 2-3 digits (like 'IN02')")
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise RuleRegistrationError(f"{where} ({code}): name {name!r} is not kebab-case (like 'joint-limits-inverted')")
    if not (rule_cls.__doc__ or "").strip():
        raise RuleRegistrationError(f"{where} ({code}): a rule needs a docstring (its documentation)")
    if rule_cls.severity not in _SEVERITIES:
        raise RuleRegistrationError(
            f"{where} ({code}): severity {rule_cls.severity!r} is not one of {sorted(_SEVERITIES)}")
    bad_kinds = set(rule_cls.kinds) - set(KINDS)
    if bad_kinds:
        raise RuleRegistrationError(f"{where} ({code}): unknown kinds {sorted(bad_kinds)}; known: {list(KINDS)}")
    for target, sev in dict(rule_cls.target_severity).items():
        if target not in TARGETS or sev not in _SEVERITIES:
            raise RuleRegistrationError(f"{where} ({code}): bad target_severity entry {target!r}: {sev!r}")
    if not isinstance(rule_cls.options, dict) or not all(isinstance(k, str) for k in rule_cls.options):
        raise RuleRegistrationError(f"{where} ({code}): options must map option names to default values")
    for other in (_by_code.get(code), _by_name.get(name)):
        if other is not None and other is not rule_cls:
            raise RuleRegistrationError(
                f"{where}: {code} {name} clashes with {other.code} {other.name} "
                f"from {other.__module__}; codes and names are unique and never reused")


def register(rule_cls: type[Rule]) -> type[Rule]:
    """Add a rule class to the registry (usable as a class decorator); the same path for all rules.

    Raises:
        RuleRegistrationError: the class is not a valid rule or its code or name is taken.
    """
    _validate(rule_cls)
    _by_code[rule_cls.code] = rule_cls
    _by_name[rule_cls.name] = rule_cls
    return rule_cls


def unregister(code: str) -> None:
    """Remove the rule with this code (for tests and plugin hosts); unknown codes are ignored."""
    rule_cls = _by_code.pop(code, None)
    if rule_cls is not None:
        _by_name.pop(rule_cls.name, None)


def _rules_of_module(module: ModuleType) -> list[type[Rule]]:
    return [obj for obj in vars(module).values()
            if inspect.isclass(obj) and issubclass(obj, Rule) and obj is not Rule
            and obj.__module__ == module.__name__ and "code" in vars(obj)]


def _register_all(rule_classes: Iterable[Any], source: str) -> None:
    for rule_cls in rule_classes:
        try:
            register(rule_cls)
        except RuleRegistrationError as exc:
            _notes.append(f"{source}: rule skipped: {exc}")


def _load_builtins() -> None:
    from . import rules as package

    for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        source = f"{package.__name__}.{info.name}"
        try:
            module = importlib.import_module(source)
        except Exception as exc:  # noqa: BLE001 - a broken rule module must not stop the others
            _notes.append(f"{source}: rule module failed to import: {type(exc).__name__}: {exc}")
            continue
        _register_all(_rules_of_module(module), source)


def _load_plugins() -> None:
    from .._plugins import trusted_entry_points

    try:
        found_eps, skipped = trusted_entry_points(ENTRY_POINT_GROUP)
    except Exception as exc:  # noqa: BLE001 - broken metadata of some installed distribution
        _notes.append(f"plugins: cannot read entry points: {exc}")
        return
    for ep, why in skipped:  # a distribution in the checked folder: never imported
        _notes.append(f"plugin {ep.name!r} ({ep.value}): {why}")
    for ep in sorted(found_eps, key=lambda ep: ep.name):
        source = f"plugin {ep.name!r} ({ep.value})"
        try:
            obj = ep.load()
            if isinstance(obj, ModuleType):
                found: Iterable[Any] = _rules_of_module(obj)
            elif inspect.isclass(obj):
                found = [obj]
            elif callable(obj):
                found = list(obj())
            else:
                raise TypeError(f"entry point gives {type(obj).__name__}, not a Rule class, module or callable")
        except Exception as exc:  # noqa: BLE001 - a broken plugin must not take the CLI down
            _notes.append(f"{source}: failed to load: {type(exc).__name__}: {exc}")
            continue
        _register_all(found, source)


def _ensure_loaded() -> None:
    global _loaded
    if not _loaded:
        _loaded = True
        _load_builtins()
        _load_plugins()


def all_rules() -> list[type[Rule]]:
    """Every registered rule class, sorted by code."""
    _ensure_loaded()
    return [_by_code[c] for c in sorted(_by_code)]


def get_rule(code_or_name: str) -> type[Rule]:
    """The rule with this code (any case) or kebab name.

    Raises:
        UnknownNameError: no such rule; the message lists the valid codes.
    """
    _ensure_loaded()
    rule_cls = _by_code.get(code_or_name.upper()) or _by_name.get(code_or_name.lower())
    if rule_cls is None:
        raise UnknownNameError("rule", code_or_name, sorted(_by_code))
    return rule_cls


def load_notes() -> list[str]:
    """Problems met while loading rule modules and plugins (each one line)."""
    _ensure_loaded()
    return list(_notes)
