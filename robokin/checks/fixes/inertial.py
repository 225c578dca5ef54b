"""The inertia fixes as edits of a link's ``<inertial>``: from geometry (unsafe), the nearest
valid tensor (safe within rounding, else unsafe), and a floor for a numerically zero moment (unsafe).

Only the values that change are edited: an attribute whose written value reads back as the
number already there is left alone, so that a second ``--fix`` changes nothing. The tensor is
written in the inertial frame (an existing ``<origin rpy>`` is kept and the tensor turned into
it), at 6 significant digits, or more where 6 would break positive definiteness or the triangle
inequality (a flat plate sits on its boundary).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .inertia import MassProperties, combine, is_valid_tensor, link_solids, nearest_valid_tensor
from .model import FixProposal, InsertChild, SetAttr, number, vector

__all__ = ["geometry_fix", "nearest_fix", "conditioned_fix", "NEAREST_TOLERANCE", "INERTIA_ATTRS"]

INERTIA_ATTRS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
_INDEX = {"ixx": (0, 0), "ixy": (0, 1), "ixz": (0, 2), "iyy": (1, 1), "iyz": (1, 2), "izz": (2, 2)}
#: the largest change of a principal moment, relative to the largest, that counts as rounding
NEAREST_TOLERANCE = 1e-3


def _round(x: float, digits: int) -> float:
    return float(f"{x:.{digits}g}")


def _matrix(values: dict[str, float]) -> np.ndarray:
    return np.array([[values["ixx"], values["ixy"], values["ixz"]], [values["ixy"], values["iyy"], values["iyz"]],
                     [values["ixz"], values["iyz"], values["izz"]]])


def _tensor_values(I: np.ndarray, digits: int | None = None) -> dict[str, float]:
    """The six entries to write: products below 1e-12 of the largest moment written as 0, at
    ``digits`` significant digits, or the fewest (6, 9, 12, 17) that keep a valid tensor valid."""
    scale = float(np.abs(I).max()) or 1.0
    clean = np.where(np.abs(I) < 1e-12 * scale, 0.0, I)
    for n in (digits,) if digits is not None else (6, 9, 12, 17):
        values = {a: _round(clean[_INDEX[a]], n) for a in INERTIA_ATTRS}
        if is_valid_tensor(_matrix(values)) or not is_valid_tensor(I):
            return values
    return values


def _same(old: Any, new: float) -> bool:
    try:
        return old is not None and float(old) == new
    except (TypeError, ValueError):
        return False


def _inertia_changes(link: Any, values: dict[str, float]) -> list[Any]:
    inertia = link.inertial.inertia
    return [SetAttr(inertia.span, a, number(values[a])) for a in INERTIA_ATTRS
            if not _same(getattr(inertia, a), values[a])]


def _inertia_line(values: dict[str, float]) -> str:
    return "<inertia " + " ".join(f'{a}="{number(values[a])}"' for a in INERTIA_ATTRS) + "/>"


def _proposal_for(link: Any, props: MassProperties, *, set_mass: bool, message: str) -> FixProposal | None:
    """The edits that give ``link`` the mass properties ``props`` (mass only with ``set_mass``)."""
    inertial = link.inertial
    origin = inertial.origin if inertial is not None else None
    R = origin.rotation if origin is not None and (origin.rpy is not None or origin.quat_xyzw is not None) \
        else np.eye(3)
    values = _tensor_values(R.T @ props.inertia @ R)
    com = [_round(float(x), 6) for x in props.com]
    com = [0.0 if abs(x) < 1e-12 else x for x in com]
    mass = _round(props.mass, 6)
    if inertial is None:
        if link.span is None:
            return None
        lines = ("<inertial>", f'  <origin xyz="{vector(com)}" rpy="0 0 0"/>', f'  <mass value="{number(mass)}"/>',
                 f"  {_inertia_line(values)}", "</inertial>")
        return FixProposal(False, message, (InsertChild(link.span, lines),))
    if inertial.span is None:
        return None
    changes: list[Any] = []
    inserts: list[str] = []
    if origin is None:
        if any(com):
            inserts.append(f'<origin xyz="{vector(com)}" rpy="0 0 0"/>')
    elif origin.span is not None and (origin.xyz is None or any(not _same(a, b) for a, b in zip(origin.xyz, com))):
        if origin.xyz is not None or any(com):
            changes.append(SetAttr(origin.span, "xyz", vector(com)))
    if set_mass:
        if inertial.mass_span is not None:
            if not _same(inertial.mass, mass):
                changes.append(SetAttr(inertial.mass_span, "value", number(mass)))
        else:
            inserts.append(f'<mass value="{number(mass)}"/>')
    if inertial.inertia is not None and inertial.inertia.span is not None:
        changes.extend(_inertia_changes(link, values))
    else:
        inserts.append(_inertia_line(values))
    if inserts:
        changes.append(InsertChild(inertial.span, tuple(inserts)))
    return FixProposal(False, message, tuple(changes)) if changes else None


def geometry_fix(ctx: Any, link: Any, *, density: float | None = None) -> FixProposal | None:
    """Inertia from the link's geometry (unsafe): at the link's own mass, or at ``density``
    [kg/m^3] for a link without a positive mass; None when the geometry gives no volume."""
    from ..rules._util import is_finite, local_mesh_path

    mass = link.inertial.mass if link.inertial is not None else None
    has_mass = is_finite(mass) and float(mass) > 0
    if not has_mass and density is None:
        return None
    got = link_solids(link, lambda m: local_mesh_path(ctx, m.filename))
    if isinstance(got, str):
        return None
    solids, kind = got
    if sum(s.volume for s in solids) <= 0:
        return None
    props = combine(solids, mass=float(mass)) if has_mass else combine(solids, density=density)
    if not (np.isfinite(props.mass) and np.all(np.isfinite(props.com)) and np.all(np.isfinite(props.inertia))
            and is_valid_tensor(props.inertia)):
        return None
    what = f"at {number(_round(props.mass, 6))} kg" + ("" if has_mass else f" (--density {number(density)})")
    message = (f"inertia from the {kind} geometry, {props.how}, {what}; the centre of mass at "
               f"({vector([_round(float(x), 6) for x in props.com])}) m (review it: uniform density assumed)")
    return _proposal_for(link, props, set_mass=not has_mass, message=message)


def nearest_fix(link: Any, I: np.ndarray, tolerance: float = NEAREST_TOLERANCE, *, safe: bool = True
                ) -> FixProposal | None:
    """The nearest valid tensor when it moves no principal moment by more than ``tolerance`` of the
    largest; None otherwise (not a rounding matter). ``safe=False`` (with ``tolerance=inf``): the
    last resort of a link whose geometry gives no volume, to review."""
    if link.inertial is None or link.inertial.inertia is None or link.inertial.inertia.span is None:
        return None
    lam = np.linalg.eigvalsh(0.5 * (I + I.T))
    scale = float(np.abs(lam).max())
    for digits in (6, 9, 12, 17):  # a margin inside the valid set that the written digits can hold
        new, change = nearest_valid_tensor(I, 10.0 ** (1 - digits) * scale)
        values = _tensor_values(new, digits)
        if is_valid_tensor(_matrix(values)):
            break
    if change > tolerance:
        return None
    changes = _inertia_changes(link, values)
    if not changes:
        return None
    moments = ", ".join(f"{x:.6g}" for x in np.linalg.eigvalsh(new))
    message = (f"the nearest valid tensor: principal moments {moments} kg m^2 (each moved at most {change:.2g} "
               "of the largest)")
    if not safe:
        message += " (review it: more than rounding, and the link's geometry gives no volume to compute it from)"
    return FixProposal(safe, message, tuple(changes))


def conditioned_fix(link: Any, I: np.ndarray, max_ratio: float) -> FixProposal | None:
    """For a tensor whose smallest principal moment is numerically zero (within Drake's tolerance,
    which no real body has), that moment raised to the largest / ``max_ratio`` [kg m^2], the
    principal axes kept; unsafe: the value is a floor, not a measurement. None otherwise."""
    from .._geometry import drake_tolerance

    if link.inertial is None or link.inertial.inertia is None or link.inertial.inertia.span is None:
        return None
    I = 0.5 * (np.asarray(I, dtype=float) + np.asarray(I, dtype=float).T)
    lam, V = np.linalg.eigh(I)
    if lam[0] > drake_tolerance(I) or lam[2] <= 0 or not np.isfinite(max_ratio) or max_ratio <= 1:
        return None
    floor = float(lam[2]) / max_ratio
    new = V @ np.diag(np.maximum(lam, 1.01 * floor)) @ V.T
    for digits in (6, 9, 12, 17):  # enough digits that the written tensor keeps the ratio
        values = _tensor_values(new, digits)
        e = np.linalg.eigvalsh(_matrix(values))
        if e[0] > 0 and e[2] / e[0] <= max_ratio and is_valid_tensor(_matrix(values)):
            break
    else:
        return None
    changes = _inertia_changes(link, values)
    if not changes:
        return None
    return FixProposal(False, f"raise the smallest principal moment {lam[0]:.3g} kg m^2 to {e[0]:.3g} kg m^2 "
                              f"(the largest / {max_ratio:g}; review it: a floor, not a measurement)",
                       tuple(changes))
