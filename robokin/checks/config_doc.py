"""The configuration reference ``robokin rules --config`` prints: every key, with an example.

:data:`CONFIG_REFERENCE` is valid configuration (a test loads it), so that the example cannot
drift from what :mod:`robokin.checks.config` accepts.
"""

from __future__ import annotations

from .config import DEFAULT_EXCLUDE

__all__ = ["CONFIG_REFERENCE"]

CONFIG_REFERENCE = f"""\
# robokin check reads [tool.robokin.check] in pyproject.toml, or [check] in robokin.toml (same
# keys). The nearest file walking up from each checked file applies (--config FILE: that file for
# every path); in one folder robokin.toml wins. An unknown key, option or rule is an error (exit 2).

[tool.robokin.check]
# Rules to run: codes (IN02), groups (code prefixes: IN), names (inertia-not-positive-definite)
# or "ALL". Default: every rule that is on by default (see `robokin rules`). --select overrides.
select = ["IN", "JL02", "kinematic-cycle"]
# Rules to skip, with the same selectors; --ignore adds to it. The most specific selector naming
# a rule decides (a code or name beats a group, a longer prefix a shorter one); ignore wins a tie.
ignore = ["JL05"]
# true: warnings fail the check too (exit 1), as --strict does.
strict = false
# The consumer whose severities apply: mujoco, gazebo, drake or pinocchio (as --target).
target = "mujoco"
# Globs a folder search skips, as ruff's exclude: a pattern without "/" matches a file or folder
# name anywhere, one with "/" the path relative to this file's folder. Setting it replaces the
# default, {list(DEFAULT_EXCLUDE)}.
exclude = [".*", "build", "install", "dist", "node_modules", "site-packages", "venv", "__pycache__"]
# Globs skipped besides exclude (the defaults stay): the key to use in most projects.
extend-exclude = ["robots/legacy/**", "generated"]
# true: exclude applies to files named on the command line too, as --force-exclude (the
# pre-commit hook passes it, so that the hook honours exclude).
force-exclude = false
# Rules whose fixes --fix applies (default: every rule), and rules whose fixes it never applies;
# selectors as in select / ignore (`robokin rules CODE` says whether a rule can fix, and how safely).
fixable = ["ALL"]
unfixable = ["JL02"]
# Rules whose unsafe fixes count as safe (applied by --fix without --unsafe-fixes), and rules
# whose safe fixes count as unsafe; the more specific selector wins, unsafe a tie.
extend-safe-fixes = ["KN02"]
extend-unsafe-fixes = ["XML05"]

# Glob (relative to this file's folder; without "/" it matches a file name anywhere) -> rules
# skipped in the files it matches.
[tool.robokin.check.per-file-ignores]
"robots/legacy/*.urdf" = ["IN", "KN03"]

# Rule selector -> the severity its findings get: error, warning or info.
[tool.robokin.check.severity]
KN03 = "warning"
AS = "error"

# A rule's options, typed like their defaults (`robokin rules CODE` lists them).
[tool.robokin.check.options.IN05]
factor = 10.0
min_mass = 0.05
"""
