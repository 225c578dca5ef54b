"""The check engine: files in, findings out, every file and every rule in one pass, never a crash.

For each file: find its configuration (walking up), choose the rules (select / ignore /
per-file-ignores), read it leniently (value problems are collected, a file that cannot be read
keeps the error), run the rules, resolve severities (rule default, then ``--target``, then the
configuration), apply inline suppressions and report the stale ones. An exception inside a rule
becomes an ``RK00 internal-error`` finding naming the rule; the other rules still run.

For xacro input the line and column of a finding point into the expanded document; ``path`` is
the xacro file. A xacro fragment (a file another checked file includes, or one that only defines
macros and properties) is checked through the files that include it, and a finding on an element
that came from another file is reported in that file, at its own line and column (see
:mod:`.fragments`).
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from ..errors import ConfigError, RobokinError
from ._engine_findings import (
    FILE_NOT_LOADED,
    INTERNAL_ERROR,
    SUPPRESSION_LIMIT,
    UNKNOWN_SUPPRESSION_CODE,
    UNUSED_SUPPRESSION,
)
from ._engine_findings import engine_diag as _engine_diag
from ._engine_findings import suppression_findings as _suppression_findings
from .config import (
    CheckConfig,
    find_config,
    fix_allowed,
    fix_is_safe,
    load_config,
    resolve_severity_override,
    select_rules,
    validate_selectors,
)
from .diagnostic import Diagnostic, Severity
from .discovery import discover, kind_of
from .fixes.resolve import FixContext, resolve
from .fragments import display_names, expansion_facts, find_fragments, relocate
from .registry import TARGETS, all_rules, load_notes
from .report import CheckReport, FileResult, exit_code_of
from .rule import CheckContext, Finding, Rule
from .suppressions import apply_suppressions, scan_suppressions

__all__ = ["FileResult", "CheckReport", "check_paths", "discover", "kind_of", "exit_code_of",
           "INTERNAL_ERROR", "UNUSED_SUPPRESSION", "UNKNOWN_SUPPRESSION_CODE", "FILE_NOT_LOADED",
           "SUPPRESSION_LIMIT"]

_ENGINE_CODES = {INTERNAL_ERROR, UNUSED_SUPPRESSION, UNKNOWN_SUPPRESSION_CODE, FILE_NOT_LOADED, SUPPRESSION_LIMIT}

#: how much of an unreadable file is searched for ``disable-file`` [bytes]
_RAW_SCAN_BYTES = 1 << 20
#: the longest message a finding carries [characters]
_MAX_MESSAGE = 2000


# --- settings per file -----------------------------------------------------------------------

@dataclass(frozen=True)
class _Settings:
    rules: tuple[type[Rule], ...]
    target: str | None
    strict: bool
    severity: Mapping[str, str]
    options: Mapping[str, Mapping[str, Any]]
    config: CheckConfig = field(default_factory=CheckConfig)


def _settings(config: CheckConfig, file: str, rules: Sequence[type[Rule]], select: Sequence[str] | None,
              ignore: Sequence[str], strict: bool | None, target: str | None) -> _Settings:
    chosen = select_rules(rules, select if select is not None else config.select,
                          (*config.ignore, *ignore, *config.ignores_for(file)))
    return _Settings(rules=tuple(chosen), target=target or config.target,
                     strict=strict if strict is not None else bool(config.strict),
                     severity=config.severity, options=config.options, config=config)


def _severity(rule: type[Rule], finding: Finding, settings: _Settings) -> str:
    sev = finding.severity or rule.severity
    raised = rule.target_severity.get(settings.target) if settings.target else None
    if raised is not None:
        sev = raised if finding.severity is None else max(sev, raised, key=lambda s: Severity(s).rank)
    return resolve_severity_override(dict(settings.severity), rule) or sev


# --- one file --------------------------------------------------------------------------------

def _load(path: str, package_paths: Sequence[str], xacro_args: Mapping[str, str] | None
          ) -> tuple[Any, list[Any], Exception | None]:
    """(robot or None, parse problems, the error that stopped reading or None)."""
    from ..io import load

    problems: list[Any] = []
    try:
        robot = load(path, package_paths=tuple(package_paths), xacro_args=xacro_args, problems=problems)
    except RobokinError as exc:
        return None, problems, exc
    return robot, problems, None


def _raw_text(path: str) -> str | None:
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return None  # a FIFO or a device would block or never end
        with open(path, "rb") as fh:
            return fh.read(_RAW_SCAN_BYTES).decode("utf-8", "replace")
    except OSError:
        return None


def _bounded(message: str) -> str:
    """A message cut at :data:`_MAX_MESSAGE` characters: a rule that quotes too much of its input
    (rules quote excerpts, robokin.text.excerpt) cannot flood the report."""
    return message if len(message) <= _MAX_MESSAGE else message[:_MAX_MESSAGE] + "... (cut)"


def _diag(path: str, rule: type[Rule], finding: Finding, severity: str, fix: Any = None) -> Diagnostic:
    span = finding.span
    return Diagnostic(path=path, line=max(int(span.line or 0), 0) if span else 0,
                      column=max(int(span.column or 0), 0) if span else 0, code=rule.code,
                      name=rule.name, severity=severity, message=_bounded(str(finding.message)),
                      element=(span.element or "") if span else "", fix=fix)


def _fix_of(rule: type[Rule], finding: Finding, ctx: CheckContext, settings: _Settings,
            fctx: FixContext | None) -> Any:
    """The finding's resolved fix under the configuration's fixable / unfixable / extend-*-fixes."""
    if finding.fix is None or fctx is None or not fix_allowed(settings.config, rule):
        return None
    fix = resolve(finding.fix, ctx, fctx)
    if fix is not None and fix_is_safe(settings.config, rule, fix.safe) != fix.safe:
        fix = replace(fix, safe=not fix.safe)
    return fix


def _run_rule(rule_cls: type[Rule], ctx: CheckContext, settings: _Settings, path: str,
              fctx: FixContext | None = None) -> list[Diagnostic]:
    ctx.options = {**rule_cls.options, **settings.options.get(rule_cls.code, {})}
    out: list[Diagnostic] = []
    try:
        for finding in rule_cls().check(ctx):
            out.append(_diag(path, rule_cls, finding, _severity(rule_cls, finding, settings),
                             _fix_of(rule_cls, finding, ctx, settings, fctx)))
    except Exception as exc:  # noqa: BLE001 - one rule's bug must not stop the others
        out.append(_engine_diag(path, INTERNAL_ERROR, f"rule {rule_cls.code} ({rule_cls.name}) failed: "
                                f"{type(exc).__name__}: {exc}"))
    return out


_Loaded = tuple[Any, list[Any], Exception | None]


def _check_file(path: str, settings: _Settings, all_: Sequence[type[Rule]], package_paths: Sequence[str],
                xacro_args: Mapping[str, str] | None, loaded: _Loaded | None = None,
                name: Any = None, fctx: FixContext | None = None, density: float | None = None,
                srdf: str | None = None
                ) -> tuple[FileResult, dict[str, list[Diagnostic]]]:
    """The file's findings, and those that belong to files its xacro expansion came from."""
    kind = kind_of(path)
    robot, problems, error = loaded if loaded is not None else _load(path, package_paths, xacro_args)
    text = getattr(robot, "source_text", None) if robot is not None else None
    if kind == "dh" and text is None:
        text = _raw_text(path)  # the table as written: its rules and ``#`` suppressions read it
    ctx = CheckContext(path=path, kind=kind, robot=robot, text=text,
                       dh_table=(getattr(robot, "metadata", None) or {}).get("dh_table"),
                       error=error, problems=problems, package_paths=tuple(package_paths),
                       target=settings.target, density=density, srdf=srdf)
    enabled = {r.code for r in settings.rules}
    # A file that could not be read: every rule looks (cheap, there is no model) so that the
    # fallback RK03 fires only when no rule at all explains the failure.
    candidates = all_ if error is not None else settings.rules
    diags: list[Diagnostic] = []
    explained = False
    for rule_cls in candidates:
        if kind not in rule_cls.kinds or rule_cls.code in _ENGINE_CODES:
            continue
        found = _run_rule(rule_cls, ctx, settings, path, fctx)
        explained = explained or any(d.code != INTERNAL_ERROR for d in found)
        diags.extend(d for d in found if d.code in enabled or d.code == INTERNAL_ERROR)
    if error is not None and not explained and FILE_NOT_LOADED in enabled:
        diags.append(_engine_diag(path, FILE_NOT_LOADED, f"cannot be read: {getattr(error, 'reason', error)}",
                                  getattr(error, "line", None) or 0, getattr(error, "column", None) or 0))
    if error is not None and text is None:
        text = _raw_text(path)  # only its disable-file comments can apply: there is no tree
    scan = scan_suppressions(text, kind)
    sups = scan.suppressions
    if error is not None and kind != "dh":
        sups = [s for s in sups if s.file_level]
    diags = apply_suppressions(diags, sups)
    diags.extend(_suppression_findings(path, sups, settings.rules, all_, scan.ignored))
    moved: dict[str, list[Diagnostic]] = {}
    if kind == "xacro" and name is not None:
        diags, moved = relocate(diags, path, robot, error, name)
    return FileResult(path=path, robot_name=getattr(robot, "name", None), diagnostics=sorted(diags),
                      kind=kind, strict=settings.strict, expanded=kind == "xacro" and robot is not None), moved


def _internal(path: str, exc: BaseException) -> FileResult:
    diag = Diagnostic(path, 0, 0, INTERNAL_ERROR, "internal-error", "error",
                      f"robokin failed on this file: {type(exc).__name__}: {exc}")
    return FileResult(path=path, robot_name=None, diagnostics=[diag], kind=kind_of(path))


# --- the run ---------------------------------------------------------------------------------

def check_paths(paths: Iterable[str | os.PathLike[str]], *, select: Sequence[str] | None = None,
                ignore: Sequence[str] | None = None, strict: bool | None = None,
                target: str | None = None, package_paths: Sequence[str | os.PathLike[str]] = (),
                xacro_args: Mapping[str, str] | None = None,
                config: str | os.PathLike[str] | None = None,
                force_exclude: bool | None = None, density: float | None = None,
                srdf: str | os.PathLike[str] | None = None) -> CheckReport:
    """Check files and folders; every problem of every file in one pass.

    Args:
        paths: files and folders (searched for ``*.urdf``, ``*.xacro``, ``*.dh.*``, skipping
            what the configuration's ``exclude`` names).
        select, ignore: selectors (codes, groups, rule names) that override / extend the
            configuration's.
        strict: warnings fail too (None: as configured).
        target: ``mujoco``, ``gazebo``, ``drake`` or ``pinocchio`` (None: as configured).
        package_paths: ``--package-path`` roots.
        xacro_args: ``--arg name:=value`` for xacro files.
        config: one configuration file for every path instead of the search upward.
        force_exclude: apply ``exclude`` to files named in ``paths`` too (None: as configured).
        density: [kg/m^3] for the fixes that give a massless link a mass from its geometry
            (None: those links get no such fix).
        srdf: the SRDF of the self-collision rules (CO01, CO04) for every file (None: each file's
            own by the ROS layout, ``../srdf/NAME.srdf``).

    Raises:
        ConfigError: a path that does not exist or has nothing to check, an unknown selector or
            target, a bad configuration file.
    """
    from ..io.meshes import new_run

    new_run()  # the meshes of this run share one budget (robokin.io.meshes)
    paths = list(paths)
    rules = all_rules()
    if select is not None:
        select = validate_selectors(select, "--select", rules)
    ignore = validate_selectors(ignore or (), "--ignore", rules)
    if target is not None and target not in TARGETS:
        raise ConfigError(f"--target: unknown target {target!r} (known: {', '.join(TARGETS)})")
    explicit = load_config(config) if config is not None else None
    cache: dict[Path, CheckConfig | None] = {}

    def config_for(path: str) -> CheckConfig:
        return explicit or find_config(path, cache) or CheckConfig()

    outside: list[str] = []
    files = discover(paths, config_for=config_for, force_exclude=force_exclude, outside=outside)
    pkgs = tuple(os.fspath(p) for p in package_paths)
    report = CheckReport(notes=load_notes())
    report.notes += [f"{p}: not read: it resolves outside the checked folder" for p in outside]
    settings_of = {p: _settings(config_for(p), p, rules, select, ignore, strict, target) for p in files}
    # xacro files first: what they include decides which are fragments
    loaded = {p: _preload(p, pkgs, xacro_args) for p in files if kind_of(p) == "xacro"}
    facts = {p: expansion_facts(*((None, v) if isinstance(v, Exception) else (v[0], v[2])))
             for p, v in loaded.items()}
    fragments = find_fragments(list(loaded), {p: f[0] for p, f in facts.items()},
                               {p: f[1] for p, f in facts.items()})
    name = display_names(files)
    fctx = FixContext(roots=tuple(os.path.realpath(os.fspath(p)) for p in paths), sources=report.sources,
                      name=name)
    results: dict[str, FileResult] = {}
    moved: dict[str, list[Diagnostic]] = {}  # file -> findings other files' expansions put there
    sources: dict[str, list[str]] = {}       # file -> the checked files those came from
    for path in files:
        if path in fragments:
            continue
        try:
            pre = loaded.pop(path, None)
            if isinstance(pre, BaseException):
                raise pre
            results[path], elsewhere = _check_file(path, settings_of[path], rules, pkgs, xacro_args, pre, name,
                                                   fctx, density, None if srdf is None else os.fspath(srdf))
        except Exception as exc:  # noqa: BLE001 - never a traceback: the file gets RK00
            results[path], elsewhere = _internal(path, exc), {}
        for where, found in elsewhere.items():
            moved.setdefault(where, []).extend(found)
            sources.setdefault(where, []).append(path)
    for path in [*files, *sorted(p for p in moved if p not in settings_of)]:
        if path in results:
            results[path].diagnostics = sorted(set(results[path].diagnostics) | set(moved.get(path, ())))
            report.files.append(results[path])
        else:
            settings = settings_of.get(path) or _settings(config_for(path), path, rules, select, ignore,
                                                          strict, target)
            report.files.append(_fragment_result(path, moved.get(path, ()), settings,
                                                 fragments.get(path, sources.get(path, []))))
    return report


def _fragment_result(path: str, found: Iterable[Diagnostic], settings: _Settings,
                     included_by: list[str]) -> FileResult:
    """A fragment's result: what the files including it found there, once each, less the rules
    its own configuration turns off."""
    enabled = {r.code for r in settings.rules} | {INTERNAL_ERROR}
    return FileResult(path=path, robot_name=None, diagnostics=sorted({d for d in found if d.code in enabled}),
                      kind=kind_of(path), strict=settings.strict, included_by=included_by)


def _preload(path: str, package_paths: Sequence[str], xacro_args: Mapping[str, str] | None
             ) -> _Loaded | Exception:
    """:func:`_load`, with a crash kept for the file's RK00 instead of raised."""
    try:
        return _load(path, package_paths, xacro_args)
    except Exception as exc:  # noqa: BLE001 - reported as the file's internal error
        return exc


def check(path_or_paths: str | os.PathLike[str] | Iterable[str | os.PathLike[str]],
          **kwargs: Any) -> list[Diagnostic]:
    """Check one path or several and return every finding, sorted; keywords as :func:`check_paths`."""
    if isinstance(path_or_paths, (str, os.PathLike)):
        path_or_paths = [path_or_paths]
    return check_paths(path_or_paths, **kwargs).diagnostics
