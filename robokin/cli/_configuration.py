"""One configuration from the command line: positional VALUEs, ``--joint NAME=VALUE``, ``--default``.

Positional values are the joint variables in tree order. A command given some values must be
given all of them (positional or ``--joint``), or told how to fill the rest with ``--default
zero|mid``: a forgotten value silently read as 0 is a wrong answer. A command given no value at
all computes the zero configuration. Every value is then checked (limits; angles above 2 pi
without ``--deg``) and the notes printed as warnings, or raised under ``--strict``.
"""

from __future__ import annotations

import math
from enum import Enum
from typing import TYPE_CHECKING, Annotated

import typer

from ._common import UsageError, report_notes

if TYPE_CHECKING:
    import numpy as np

    from ..kinematics import CompiledRobot


class Default(str, Enum):
    zero = "zero"
    mid = "mid"


DefaultOpt = Annotated[Default | None, typer.Option(
    "--default", help="Fill the joints given no value: zero, or mid (the middle of the limits; 0 where unbounded).")]


def number(text: str, what: str) -> float:
    """A finite float from ``text``; a UsageError naming ``what`` otherwise."""
    try:
        value = float(text)
    except ValueError:
        hint = " (an unknown option?)" if text.startswith("--") else ""
        raise UsageError(f"{what} {text!r} is not a number{hint}") from None
    if not math.isfinite(value):
        raise UsageError(f"{what} {text!r} is not a finite number")
    return value


def defaults(cr: CompiledRobot, default: Default | None) -> np.ndarray:
    """The fill values (dof,) [rad, m]: zeros, or the middle of each bounded variable's limits."""
    import numpy as np

    if default is Default.mid:
        bounded = np.isfinite(cr.lower) & np.isfinite(cr.upper)
        return np.where(bounded, 0.5 * (np.where(bounded, cr.lower, 0) + np.where(bounded, cr.upper, 0)), 0.0)
    return np.zeros(cr.dof)


def missing_error(cr: CompiledRobot, missing: list[str], given: int, how: str) -> UsageError:
    """The usage error for joints left without a value."""
    shown = ", ".join(missing[:12]) + (f", ... ({len(missing) - 12} more)" if len(missing) > 12 else "")
    return UsageError(f"{given} of {cr.dof} joint values given; no value for {shown}: give every joint "
                      f"variable ({', '.join(cr.joint_names[:12])}{', ...' if cr.dof > 12 else ''}), {how}, "
                      "or fill the rest with --default zero|mid")


def configuration(cr: CompiledRobot, values: list[str], joints: list[str], deg: bool,
                  default: Default | None = None, strict: bool = False) -> np.ndarray:
    """The configuration (dof,) [rad, m] from positional values and ``--joint NAME=VALUE``.

    ``--deg`` converts the given angles; defaults are radians and metres already. Warnings about the
    values (limits, degrees taken as radians) go to stderr, or raise with ``strict``.

    Raises:
        UsageError: too many values, a value that is not a number, too few without ``default``.
        UnknownNameError: a ``--joint`` name that is not a joint variable.
    """
    import numpy as np

    from ..io.joint_values import configuration_notes

    if len(values) > cr.dof:
        raise UsageError(f"{len(values)} joint values given; {cr.name} has {cr.dof} "
                         f"({', '.join(cr.joint_names)})")
    typed = np.zeros(cr.dof)
    given = np.zeros(cr.dof, dtype=bool)
    typed[: len(values)] = [number(v, "joint value") for v in values]
    given[: len(values)] = True
    index = {n: i for i, n in enumerate(cr.joint_names)}
    for item in joints:
        name, sep, value = item.partition("=")
        if not sep:
            raise UsageError(f"--joint {item!r}: expected NAME=VALUE")
        if name not in index:
            from ..errors import UnknownNameError

            raise UnknownNameError("joint variable", name, cr.joint_names)
        typed[index[name]] = number(value, f"--joint {name}:")
        given[index[name]] = True
    if given.any() and not given.all() and default is None:
        raise missing_error(cr, [n for n, g in zip(cr.joint_names, given) if not g], int(given.sum()),
                            "name them with --joint NAME=VALUE")
    if deg:
        typed = np.where(cr.angular, np.radians(typed), typed)
    q = np.where(given, typed, defaults(cr, default))
    report_notes(configuration_notes(cr, q, deg=deg, given=given), strict=strict)
    return q
