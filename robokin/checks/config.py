"""Configuration of ``robokin check``: ``[tool.robokin.check]`` in pyproject.toml or ``[check]`` in robokin.toml.

The configuration of a file is the nearest one walking up from its folder; in one folder
``robokin.toml`` beats ``pyproject.toml``, and a ``pyproject.toml`` without ``[tool.robokin]`` is
skipped. Keys::

    select = ["IN", "JL02"]          # codes, code prefixes (groups) or rule names
    ignore = ["JL05"]
    strict = false                   # warnings fail the check too
    target = "mujoco"                # mujoco, gazebo, drake or pinocchio
    exclude = [".*", "build"]        # globs skipped in a folder search (replaces DEFAULT_EXCLUDE)
    extend-exclude = ["legacy/**"]   # globs skipped besides ``exclude``
    force-exclude = false            # exclude files named on the command line too
    fixable = ["ALL"]                # rules whose fixes --fix applies (default: all)
    unfixable = ["JL02"]             # rules whose fixes it never applies
    extend-safe-fixes = ["KN"]       # rules whose unsafe fixes count as safe
    extend-unsafe-fixes = ["XML05"]  # rules whose safe fixes count as unsafe
    [per-file-ignores]               # glob relative to the config file's folder -> selectors
    "robots/legacy/*.urdf" = ["IN"]
    [severity]                       # selector -> error, warning or info
    VI01 = "warning"
    [options.IN06]                   # a rule's options, typed by the rule's defaults
    factor = 10.0

Unknown keys, wrong types, unknown selectors and unknown targets raise :class:`ConfigError` naming
the file and the key. Exclusion follows ruff: a pattern without ``/`` matches a file or folder
name anywhere below the configuration's folder, one with ``/`` the path relative to it; a file
named on the command line is checked even when excluded, unless ``force-exclude``.

Selection: without ``select`` the default-enabled rules run; a rule is on
when the most specific selector naming it is in ``select`` (an exact code or name beats a group,
a longer prefix beats a shorter one, and ``ignore`` wins a tie).
"""

from __future__ import annotations

import fnmatch
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import ConfigError
from .registry import TARGETS, all_rules
from .rule import Rule
from .selectors import (
    EXACT,
    fix_allowed,
    fix_is_safe,
    match_selector,
    resolve_severity_override,
    select_rules,
    validate_selectors,
)

__all__ = [
    "CheckConfig", "load_config", "find_config", "match_selector", "validate_selectors",
    "select_rules", "resolve_severity_override", "fix_allowed", "fix_is_safe", "DEFAULT_EXCLUDE",
]

_KEYS = {"select", "ignore", "strict", "target", "per-file-ignores", "severity", "options",
         "exclude", "extend-exclude", "force-exclude", "fixable", "unfixable", "extend-safe-fixes",
         "extend-unsafe-fixes"}
#: the fix keys -> CheckConfig field
_FIX_KEYS = {"fixable": "fixable", "unfixable": "unfixable", "extend-safe-fixes": "extend_safe_fixes",
             "extend-unsafe-fixes": "extend_unsafe_fixes"}
#: What a folder search skips unless ``exclude`` says otherwise: hidden files and folders (.git,
#: .venv), build trees (colcon's build/ and install/ hold copies of the sources) and installed
#: Python packages (which ship URDFs of their own).
DEFAULT_EXCLUDE = (".*", "build", "install", "dist", "node_modules", "site-packages", "venv", "__pycache__")
_SEVERITIES = ("error", "warning", "info")


@dataclass(frozen=True)
class CheckConfig:
    """One configuration file's ``check`` table, validated.

    Attributes:
        path: the file it was read from (None for the built-in defaults).
        select, ignore: selectors; ``select`` None means the default-enabled rules.
        strict, target: None where the file does not say.
        per_file_ignores: (glob relative to ``path``'s folder, selectors) pairs.
        severity: selector -> severity overrides.
        options: rule code -> option name -> value.
        exclude: globs a folder search skips (``exclude`` or :data:`DEFAULT_EXCLUDE`, then
            ``extend-exclude``).
        force_exclude: None where the file does not say.
        fixable, unfixable: selectors of the rules whose fixes may / may not be applied (as
            select / ignore; ``fixable`` None means every rule).
        extend_safe_fixes, extend_unsafe_fixes: selectors of the rules whose unsafe fixes count
            as safe / whose safe fixes count as unsafe (the more specific wins, unsafe a tie).
    """

    path: Path | None = None
    select: tuple[str, ...] | None = None
    ignore: tuple[str, ...] = ()
    strict: bool | None = None
    target: str | None = None
    per_file_ignores: tuple[tuple[str, tuple[str, ...]], ...] = ()
    severity: dict[str, str] = field(default_factory=dict)
    options: dict[str, dict[str, Any]] = field(default_factory=dict)
    exclude: tuple[str, ...] = DEFAULT_EXCLUDE
    force_exclude: bool | None = None
    fixable: tuple[str, ...] | None = None
    unfixable: tuple[str, ...] = ()
    extend_safe_fixes: tuple[str, ...] = ()
    extend_unsafe_fixes: tuple[str, ...] = ()

    def excludes(self, path: str | os.PathLike[str]) -> bool:
        """True when ``path`` (a file or a folder) matches ``exclude``: by its name, or by its path
        relative to the configuration's folder (the working folder for the defaults)."""
        if not self.exclude:
            return False
        name = os.path.basename(os.path.normpath(os.fspath(path)))
        rel = _relative(path, self.path.parent if self.path is not None else Path.cwd())
        return any(_exclude_match(rel, name, p) for p in self.exclude)

    def ignores_for(self, file: str | os.PathLike[str]) -> tuple[str, ...]:
        """The selectors that ``per-file-ignores`` ignores for this file."""
        if not self.per_file_ignores:
            return ()
        rel = _relative(file, self.path.parent if self.path is not None else Path.cwd())
        out: list[str] = []
        for pattern, selectors in self.per_file_ignores:
            if _glob_match(rel, pattern):
                out.extend(selectors)
        return tuple(out)


def _relative(path: str | os.PathLike[str], root: Path) -> str:
    """``path`` relative to ``root``, with ``/`` (``..`` where it lies outside)."""
    return Path(os.path.relpath(Path(path).resolve(), root.resolve())).as_posix()


def _exclude_match(rel: str, name: str, pattern: str) -> bool:
    """A pattern without ``/`` matches the name; one with ``/`` the relative path, never a path
    outside the configuration's folder."""
    p = pattern.removeprefix("./").rstrip("/")
    if "/" not in p:
        return fnmatch.fnmatchcase(name, p)
    if rel == ".." or rel.startswith("../"):
        return False
    return fnmatch.fnmatchcase(rel, p) or (p.startswith("**/") and fnmatch.fnmatchcase(rel, p[3:]))


def _glob_match(rel: str, pattern: str) -> bool:
    pattern = pattern.removeprefix("./")
    candidates = {pattern, pattern.replace("**/", "")}
    if "/" not in pattern:
        candidates.add("**/" + pattern)
        if fnmatch.fnmatchcase(rel.rsplit("/", 1)[-1], pattern):
            return True
    return any(fnmatch.fnmatchcase(rel, p) for p in candidates)


# --- reading ---------------------------------------------------------------------------------

def _str_list(value: Any, where: str) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ConfigError(f"{where}: expected a list of strings, got {value!r}")
    return value


def _typed_option(default: Any, value: Any, where: str) -> Any:
    if default is None:
        return value
    if isinstance(default, bool):
        ok = isinstance(value, bool)
    elif isinstance(default, int):
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif isinstance(default, float):
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        value = float(value) if ok else value
    elif isinstance(default, (list, tuple)):
        ok = isinstance(value, list)
        value = type(default)(value) if ok else value
    else:
        ok = isinstance(value, type(default))
    if not ok:
        raise ConfigError(f"{where}: expected {type(default).__name__} like the default "
                          f"{default!r}, got {value!r}")
    return value


def _parse_options(table: Any, where: str, rules: Sequence[type[Rule]]) -> dict[str, dict[str, Any]]:
    if not isinstance(table, dict):
        raise ConfigError(f"{where}: expected a table of rule codes")
    out: dict[str, dict[str, Any]] = {}
    for key, opts in table.items():
        rule = next((r for r in rules if match_selector(key, r) == EXACT), None)
        if rule is None:
            raise ConfigError(f"{where}.{key}: unknown rule {key!r} (options are set per rule code or name)")
        if not isinstance(opts, dict):
            raise ConfigError(f"{where}.{key}: expected a table of options")
        for name, value in opts.items():
            if name not in rule.options:
                known = ", ".join(sorted(rule.options)) or "none"
                raise ConfigError(f"{where}.{key}: unknown option {name!r} of {rule.code} "
                                  f"{rule.name} (options: {known})")
            out.setdefault(rule.code, {})[name] = _typed_option(
                rule.options[name], value, f"{where}.{key}.{name}")
    return out


def _from_table(table: dict[str, Any], path: Path, prefix: str) -> CheckConfig:
    rules = all_rules()
    unknown = sorted(set(table) - _KEYS)
    if unknown:
        raise ConfigError(f"{path}: [{prefix}] unknown key {unknown[0]!r} "
                          f"(known: {', '.join(sorted(_KEYS))})")
    where = f"{path}: [{prefix}]"
    kw: dict[str, Any] = {"path": path}
    if "select" in table:
        kw["select"] = validate_selectors(_str_list(table["select"], f"{where} select"), f"{where} select", rules)
    if "ignore" in table:
        kw["ignore"] = validate_selectors(_str_list(table["ignore"], f"{where} ignore"), f"{where} ignore", rules)
    if "strict" in table:
        if not isinstance(table["strict"], bool):
            raise ConfigError(f"{where} strict: expected true or false, got {table['strict']!r}")
        kw["strict"] = table["strict"]
    if "target" in table:
        if table["target"] not in TARGETS:
            raise ConfigError(f"{where} target: unknown target {table['target']!r} "
                              f"(known: {', '.join(TARGETS)})")
        kw["target"] = table["target"]
    if "per-file-ignores" in table:
        pfi = table["per-file-ignores"]
        if not isinstance(pfi, dict):
            raise ConfigError(f"{where} per-file-ignores: expected a table of glob = [selectors]")
        kw["per_file_ignores"] = tuple(
            (glob, validate_selectors(_str_list(sel, f"{where} per-file-ignores.{glob!r}"),
                                      f"{where} per-file-ignores.{glob!r}", rules))
            for glob, sel in pfi.items())
    if "severity" in table:
        sev = table["severity"]
        if not isinstance(sev, dict):
            raise ConfigError(f"{where} severity: expected a table of selector = severity")
        validate_selectors(sev, f"{where} severity", rules)
        for key, value in sev.items():
            if value not in _SEVERITIES:
                raise ConfigError(f"{where} severity.{key}: expected one of {', '.join(_SEVERITIES)}, got {value!r}")
        kw["severity"] = dict(sev)
    for key, attr in _FIX_KEYS.items():
        if key in table:
            kw[attr] = validate_selectors(_str_list(table[key], f"{where} {key}"), f"{where} {key}", rules)
    if "options" in table:
        kw["options"] = _parse_options(table["options"], f"{where} options", rules)
    exclude = tuple(_str_list(table["exclude"], f"{where} exclude")) if "exclude" in table else DEFAULT_EXCLUDE
    if "extend-exclude" in table:
        exclude += tuple(_str_list(table["extend-exclude"], f"{where} extend-exclude"))
    kw["exclude"] = exclude
    if "force-exclude" in table:
        if not isinstance(table["force-exclude"], bool):
            raise ConfigError(f"{where} force-exclude: expected true or false, got {table['force-exclude']!r}")
        kw["force_exclude"] = table["force-exclude"]
    return CheckConfig(**kw)


#: size of a configuration file (robokin.toml, pyproject.toml)
MAX_CONFIG_BYTES = 1 << 20


def _read_toml(path: Path) -> dict[str, Any]:
    """The file's TOML: a regular file of at most 1 MiB, nesting and dotted keys bounded
    (:mod:`robokin.io.safe_toml`); a ConfigError naming the file otherwise."""
    from ..errors import ParseError
    from ..io.bounded import read_bounded_text
    from ..io.safe_toml import load_toml

    try:
        return load_toml(read_bounded_text(path, MAX_CONFIG_BYTES, what="configuration file"), str(path),
                         what="configuration file")
    except ParseError as exc:
        raise ConfigError(str(exc)) from None


def _table(path: Path) -> tuple[dict[str, Any], str] | None:
    """The check table of a config file and its displayed name, or None if the file has none."""
    data = _read_toml(path)
    if path.name == "pyproject.toml":
        tool = data.get("tool", {})
        if not isinstance(tool, dict) or "robokin" not in tool:
            return None
        robokin = tool["robokin"]
        prefix = "tool.robokin.check"
    else:
        robokin, prefix = data, "check"
    if not isinstance(robokin, dict):
        raise ConfigError(f"{path}: [{prefix.rsplit('.', 1)[0]}] must be a table")
    check = robokin.get("check", {})
    if not isinstance(check, dict):
        raise ConfigError(f"{path}: [{prefix}] must be a table")
    return check, prefix


def load_config(path: str | os.PathLike[str]) -> CheckConfig:
    """Read and validate one configuration file (robokin.toml or pyproject.toml).

    A pyproject.toml without ``[tool.robokin]`` gives the defaults (with ``path`` set).
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: configuration file not found")
    found = _table(path)
    if found is None:
        return CheckConfig(path=path)
    return _from_table(found[0], path, found[1])


def find_config(start: str | os.PathLike[str], cache: dict[Path, CheckConfig | None] | None = None
                ) -> CheckConfig | None:
    """The nearest configuration walking up from ``start`` (a file or a folder), or None.

    ``cache`` maps folders already looked at to their answer; pass one dict for a whole run.
    """
    cache = {} if cache is None else cache
    here = Path(start).resolve()
    if not here.is_dir():
        here = here.parent
    visited: list[Path] = []
    found: CheckConfig | None = None
    for folder in (here, *here.parents):
        if folder in cache:
            found = cache[folder]
            break
        visited.append(folder)
        config = _config_in(folder)
        if config is not None:
            found = config
            break
    for folder in visited:
        cache[folder] = found
    return found


def _config_in(folder: Path) -> CheckConfig | None:
    toml = folder / "robokin.toml"
    if toml.is_file():
        return load_config(toml)
    pyproject = folder / "pyproject.toml"
    found = _table(pyproject) if pyproject.is_file() else None
    return _from_table(found[0], pyproject, found[1]) if found is not None else None
