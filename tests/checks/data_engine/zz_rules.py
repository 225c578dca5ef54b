"""Test-only rules (group ZZ) for the engine tests; they depend on nothing but link and joint names.

Load with :func:`load` (by file path, so the tests need no package layout) and register with
:func:`registered` for the duration of a test.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from robokin.checks import registry
from robokin.checks.rule import CheckContext, Finding, Rule


class BadLink(Rule):
    """Test rule: a link whose name starts with the prefix option.

    Why: tests. Fails: <link name="bad1"/>. Passes: <link name="good"/>.
    Options: prefix (str, "bad").
    """

    code = "ZZ01"
    name = "test-bad-link"
    severity = "error"
    options = {"prefix": "bad", "limit": 100}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        prefix, limit = ctx.options["prefix"], ctx.options["limit"]
        for link in ctx.robot.links[:limit]:
            if (link.name or "").startswith(prefix):
                yield Finding(f"link {link.name!r} is bad", link.span)


class WarnJoint(Rule):
    """Test rule: a joint whose name starts with ``warn``."""

    code = "ZZ02"
    name = "test-warn-joint"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for joint in ctx.robot.joints if ctx.robot is not None else ():
            if (joint.name or "").startswith("warn"):
                yield Finding(f"joint {joint.name!r} warns", joint.span)


class Crash(Rule):
    """Test rule: raises on a link named ``crash`` (an engine must survive it)."""

    code = "ZZ03"
    name = "test-crash"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is not None and any(link.name == "crash" for link in ctx.robot.links):
            raise ZeroDivisionError("boom")
        return iter(())


class OptIn(Rule):
    """Test rule, off by default: an info on every link named ``note``."""

    code = "ZZ04"
    name = "test-opt-in"
    severity = "info"
    default_enabled = False

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for link in ctx.robot.links if ctx.robot is not None else ():
            if link.name == "note":
                yield Finding("a note", link.span)


class Massless(Rule):
    """Test rule: a warning on links named ``massless``, an error under --target mujoco."""

    code = "ZZ05"
    name = "test-massless"
    severity = "warning"
    target_severity = {"mujoco": "error"}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for link in ctx.robot.links if ctx.robot is not None else ():
            if link.name == "massless":
                yield Finding("massless", link.span)


RULES = (BadLink, WarnJoint, Crash, OptIn, Massless)


@contextlib.contextmanager
def registered() -> Iterator[None]:
    """Register the ZZ rules for the duration of the block."""
    registry.all_rules()  # load the built-ins first
    for rule in RULES:
        registry.register(rule)
    try:
        yield
    finally:
        for rule in RULES:
            registry.unregister(rule.code)
