"""What a rule is: a stable code, a kebab name, a default severity, options, and a check.

A rule is a subclass of :class:`Rule` whose docstring is its documentation (why it matters, a
failing snippet, a passing snippet); ``robokin rules CODE`` prints that docstring. Its
``check(ctx)`` yields :class:`Finding` objects; the engine adds the code, name, severity, path
and applies selection, configuration and suppressions. Codes are never reused.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, ClassVar

from ..model import Robot, SourceSpan
from .fixes.model import FixProposal

__all__ = ["Rule", "Finding", "CheckContext"]


@dataclass(frozen=True)
class Finding:
    """What a rule reports: a message at a place; severity None means the rule's (configured) one;
    ``fix`` the change that repairs it, if the rule has one (see :mod:`robokin.checks.fixes`)."""

    message: str
    span: SourceSpan | None = None
    severity: str | None = None
    fix: FixProposal | None = None


@dataclass
class CheckContext:
    """Everything a rule may look at for one file.

    Attributes:
        path: the file being checked, as given by the user.
        kind: ``"urdf"``, ``"xacro"`` or ``"dh"``.
        robot: the parsed model; None when the file could not be parsed (then only the
            file-level rules run).
        text: the (expanded, for xacro) XML text, or the table text for DH input.
        dh_table: the raw DH table mapping for DH input (None otherwise).
        error: the ParseError when the file could not be read at all (then ``robot`` is None).
        problems: value-level problems the lenient parser recorded (robokin.io.problems.ParseProblem).
        package_paths: extra package search roots from ``--package-path``.
        options: the rule's options (defaults merged with configuration).
        target: the consumer whose severities apply (``mujoco``, ``gazebo``, ...) or None.
        density: ``--density`` [kg/m^3] for fixes that must invent a mass (None: not given).
        srdf: the SRDF given with ``--srdf`` (None: the self-collision rules look for one by the
            ROS layout, ``../srdf/NAME.srdf``).
    """

    path: str
    kind: str
    robot: Robot | None
    text: str | None = None
    dh_table: Any = None
    error: Exception | None = None
    problems: list[Any] = field(default_factory=list)
    package_paths: tuple[str, ...] = ()
    options: dict[str, Any] = field(default_factory=dict)
    target: str | None = None
    density: float | None = None
    srdf: str | None = None


class Rule:
    """Base class of every rule. Subclasses set the class attributes and implement ``check``.

    Attributes:
        code: stable code such as ``IN02``; the letters are the group.
        name: kebab name such as ``inertia-not-positive-definite``.
        severity: default severity, ``"error"``, ``"warning"`` or ``"info"``.
        default_enabled: False for opt-in rules.
        kinds: the input kinds the rule applies to.
        options: option name -> default value (typed by the default).
        target_severity: consumer -> severity that applies under ``--target``.
        fix_kinds: the fixes the rule can propose: ``("safe",)``, ``("unsafe",)``, both, or none.
    """

    code: ClassVar[str]
    name: ClassVar[str]
    severity: ClassVar[str] = "error"
    default_enabled: ClassVar[bool] = True
    kinds: ClassVar[tuple[str, ...]] = ("urdf", "xacro")
    options: ClassVar[dict[str, Any]] = {}
    target_severity: ClassVar[dict[str, str]] = {}
    fix_kinds: ClassVar[tuple[str, ...]] = ()

    def check(self, ctx: CheckContext) -> Iterator[Finding]:  # pragma: no cover - abstract
        raise NotImplementedError
        yield
