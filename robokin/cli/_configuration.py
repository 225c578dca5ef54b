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
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from ._common import UsageError, report_notes

if TYPE_CHECKING:
    import numpy as np

    from ..kinematics import CompiledRobot
    from ..model import Robot


class Default(str, Enum):
    zero = "zero"
    mid = "mid"


DefaultOpt = Annotated[Default | None, typer.Option(
    "--default", help="Fill the joints given no value: zero, or mid (the middle of the limits; 0 where unbounded).")]
StateOpt = Annotated[str | None, typer.Option(
    "--state", help="Start from this SRDF group state (--joint overrides its values).")]
SrdfOpt = Annotated[Path | None, typer.Option(
    "--srdf", help="The SRDF (default: ../srdf/NAME.srdf beside a URDF in a ROS package).")]


def srdf_state(file: Path, srdf: Path | None, state: str | None, robot: Robot) -> dict[str, float] | None:
    """The joint values of ``--state`` (None without it) from ``--srdf`` or the SRDF beside ``file``."""
    if state is None:
        return None
    from ..io.srdf_groups import srdf_for, state_values

    found = srdf_for(file, srdf, needed_for=f"--state {state}")
    assert found is not None
    values, lacking = state_values(found, robot, state)
    if lacking:
        typer.echo(f"robokin: warning: {found.path}: group state {state!r} names joints {file} does not have, "
                   f"ignored: {', '.join(lacking)}", err=True)
    return values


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
                  default: Default | None = None, strict: bool = False,
                  state: dict[str, float] | None = None) -> np.ndarray:
    """The configuration (dof,) [rad, m] from positional values, an SRDF group state and
    ``--joint NAME=VALUE`` (which overrides the state).

    ``--deg`` converts the given angles; defaults and states are radians and metres already. Warnings
    about the values (limits, degrees taken as radians) go to stderr, or raise with ``strict``.

    Raises:
        UsageError: too many values, a value that is not a number, too few without ``default``.
        UnknownNameError: a ``--joint`` name that is not a joint variable.
    """
    import numpy as np

    from ..io.joint_values import configuration_notes

    if state is not None and values:
        raise UsageError("give joint values either as VALUEs or with --state, not both (--joint NAME=VALUE "
                         "changes a state's value)")
    if len(values) > cr.dof:
        raise UsageError(f"{len(values)} joint values given; {cr.name} has {cr.dof} "
                         f"({', '.join(cr.joint_names)})")
    typed = np.zeros(cr.dof)
    given = np.zeros(cr.dof, dtype=bool)
    typed[: len(values)] = [number(v, "joint value") for v in values]
    given[: len(values)] = True
    index = {n: i for i, n in enumerate(cr.joint_names)}
    preset = np.zeros(cr.dof, dtype=bool)
    for name, value in (state or {}).items():
        typed[index[name]], given[index[name]], preset[index[name]] = value, True, True
    for item in joints:
        name, sep, value = item.partition("=")
        if not sep:
            raise UsageError(f"--joint {item!r}: expected NAME=VALUE")
        if name not in index:
            from ..errors import UnknownNameError

            raise UnknownNameError("joint variable", name, cr.joint_names)
        typed[index[name]] = number(value, f"--joint {name}:")
        given[index[name]], preset[index[name]] = True, False
    if given.any() and not given.all() and default is None:
        raise missing_error(cr, [n for n, g in zip(cr.joint_names, given) if not g], int(given.sum()),
                            "name them with --joint NAME=VALUE")
    if deg:
        typed = np.where(cr.angular & ~preset, np.radians(typed), typed)
    q = np.where(given, typed, defaults(cr, default))
    report_notes(configuration_notes(cr, q, deg=deg, given=given), strict=strict)
    return q
