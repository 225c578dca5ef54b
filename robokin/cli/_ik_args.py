"""Parsing what ``robokin ik`` is given: the target (--pose, --matrix, --xyz, --quat) and the seed.

A vector option is one quoted string (``--pose "0.3 0 0.5 0 3.14 0"``, spaces or commas). Typed
unquoted (``--pose 0.3 0 0.5 ...``), the first number goes to the option and the rest arrive as
extra arguments; they are given back to the one vector option that is short of numbers.
"""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING

from ._common import UsageError

if TYPE_CHECKING:
    import numpy as np

_SPLIT = re.compile(r"[\s,]+")
#: numbers each vector option takes (the seed: the chain's variables, or all of the robot's)
SIZES = {"--pose": 6, "--matrix": 16, "--xyz": 3, "--quat": 4}


def numbers(text: str, option: str) -> list[float]:
    out = []
    for token in _SPLIT.split(text.strip()):
        if not token:
            continue
        try:
            value = float(token)
        except ValueError:
            raise UsageError(f"{option}: {token!r} is not a number") from None
        if not math.isfinite(value):
            raise UsageError(f"{option}: {token!r} is not a finite number")
        out.append(value)
    return out


def distribute_extras(given: dict[str, list[float] | None], seed: list[float] | None, seed_size: int,
                      extras: list[str]) -> tuple[dict[str, list[float] | None], list[float] | None]:
    """Give unquoted extra numbers back to the one short vector option; a clear error otherwise."""
    if not extras:
        return given, seed
    values = numbers(" ".join(extras), "arguments")
    short = [opt for opt, v in given.items() if v is not None and len(v) < SIZES[opt]]
    if seed is not None and len(seed) < seed_size:
        short.append("--seed")
    if len(short) != 1:
        raise UsageError(f"unexpected arguments {' '.join(extras)!r}; quote a vector option's numbers, "
                         'e.g. --pose "0.3 0 0.5 0 3.14 0"')
    if short[0] == "--seed":
        return given, [*seed, *values]  # type: ignore[list-item]
    given = dict(given)
    given[short[0]] = [*given[short[0]], *values]  # type: ignore[list-item]
    return given, seed


def target_matrix(pose: list[float] | None, matrix: list[float] | None, xyz: list[float] | None,
                  quat: list[float] | None, deg: bool) -> tuple[np.ndarray, bool]:
    """(T_base_tip (4, 4), position_only) from exactly one of --pose, --matrix, --xyz [--quat]."""
    import numpy as np

    from ..kinematics.transforms import matrix_from_quat_xyzw, matrix_from_xyz_rpy

    chosen = [name for name, v in (("--pose", pose), ("--matrix", matrix), ("--xyz", xyz)) if v is not None]
    if len(chosen) != 1:
        raise UsageError("give the target with exactly one of --pose \"X Y Z ROLL PITCH YAW\", --matrix \"16 "
                         "NUMBERS\" or --xyz \"X Y Z\" [--quat \"QX QY QZ QW\"]" +
                         (f" (got {', '.join(chosen)})" if chosen else ""))
    if quat is not None and xyz is None:
        raise UsageError("--quat goes with --xyz")
    for name, v in (("--pose", pose), ("--matrix", matrix), ("--xyz", xyz), ("--quat", quat)):
        if v is not None and len(v) != SIZES[name]:
            raise UsageError(f"{name} takes {SIZES[name]} numbers, got {len(v)}")
    if pose is not None:
        rpy = [math.radians(a) for a in pose[3:]] if deg else pose[3:]
        return matrix_from_xyz_rpy(pose[:3], rpy), False
    if matrix is not None:
        return np.array(matrix, dtype=float).reshape(4, 4), False
    T = np.eye(4)
    T[:3, 3] = xyz
    if quat is None:
        return T, True
    norm = math.sqrt(sum(c * c for c in quat))
    if norm == 0.0:
        raise UsageError("--quat: a zero quaternion is not a rotation")
    T[:3, :3] = matrix_from_quat_xyzw(tuple(c / norm for c in quat))  # type: ignore[arg-type]
    return T, False


def seed_vector(cr, chain_names: tuple[str, ...], values: list[float] | None, deg: bool,  # type: ignore[no-untyped-def]
                strict: bool = False):
    """The full robot seed from --seed: the chain's variables in tree order, or every variable. A
    value outside its limits, or an angle above 2 pi without --deg, is a warning (an error with strict)."""
    import numpy as np

    from ..io.joint_values import configuration_notes
    from ._common import report_notes

    if values is None:
        return None
    q = np.zeros(cr.dof)
    index = {n: i for i, n in enumerate(cr.joint_names)}
    if len(values) == len(chain_names):
        names = chain_names
    elif len(values) == cr.dof:
        names = cr.joint_names
    else:
        raise UsageError(f"--seed takes {len(chain_names)} values (the chain: {', '.join(chain_names)})"
                         + (f" or {cr.dof} (every joint variable)" if cr.dof != len(chain_names) else "")
                         + f", got {len(values)}")
    given = np.zeros(cr.dof, dtype=bool)
    for name, v in zip(names, values):
        i = index[name]
        q[i] = math.radians(v) if deg and cr.angular[i] else v
        given[i] = True
    report_notes(configuration_notes(cr, q, deg=deg, given=given, check_defaults=False, what="--seed joint"),
                 strict=strict)
    return q
