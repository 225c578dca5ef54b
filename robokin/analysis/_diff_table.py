"""Two chains' DH-like parameters side by side (:mod:`._diff_params`): the rows, which entries differ,
and what that tells the fit (no relation can exist; signs the offsets along the axes fix).

Entries are compared folded (whatever the axis directions) to the FK tolerance: ``tol`` [rad] for
angles, ``tol * max(1, length)`` [m] for lengths. Only a difference of an invariant entry (see
:func:`._diff_params.invariant`) by more than 1e-7 (times the length) rules a relation out, the
threshold below which the fit is left to decide.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._diff_params import PARALLEL, ChainLines, DHParameters, dh_parameters, folded, invariant
from .diff_types import Finding, ParameterRow

__all__ = ["Comparison", "compare_parameters", "parameter_findings", "guess_relation", "one_motion_each", "NAMES"]

#: the parameters of a row, in order; the tool row has d and theta only
NAMES = ("d", "theta", "a", "alpha")
_LENGTHS = ("d", "a")
_GEOMETRY = 1e-7
_SIGN_FROM_OFFSET = 1e-6


@dataclass(frozen=True)
class Comparison:
    """The table of both chains and what it tells.

    Attributes:
        rows: one per line (base, each motion, tool). params_a, params_b: the signed parameters.
        geometry_differs: an entry that no relation changes differs: the axes are placed differently.
        fixed_signs: chain variable (A's order) -> +-1, the sign of the relation q_B = s q_A + o that
            the offsets along a middle axis tell (d_B = s d_A), where every motion is one variable's.
    """

    rows: tuple[ParameterRow, ...]
    params_a: DHParameters
    params_b: DHParameters
    geometry_differs: bool = False
    fixed_signs: dict[int, int] = field(default_factory=dict)


def _entries(p: DHParameters, k: int, last: int) -> dict[str, float]:
    names = NAMES if k < last else NAMES[:2]
    return {name: float(getattr(p, name)[k]) + 0.0 for name in names}


def _label(k: int, last: int, lines_a: ChainLines, lines_b: ChainLines) -> tuple[str, str | None, str | None]:
    if k == 0:
        return "base", None, None
    if k == last:
        return "tool", None, None
    ja, jb = lines_a.joints[k - 1], lines_b.joints[k - 1]
    return (ja if ja == jb else f"{ja}={jb}"), ja, jb


def one_motion_each(lines_a: ChainLines, lines_b: ChainLines, order_b: np.ndarray | None) -> bool:
    """Every chain variable drives one motion (multiplier 1) in both, and B's motion e is driven by
    the variable paired with A's motion e: then per-motion signs and offsets are per variable."""
    E = len(lines_a.axes)
    return bool(order_b is not None and len(set(lines_a.variables.tolist())) == E == len(order_b)
                and len(lines_b.axes) == E and np.all(lines_a.multipliers == 1.0)
                and np.all(lines_b.multipliers == 1.0)
                and np.array_equal(lines_b.variables, order_b[lines_a.variables]))


def _fixed_signs(lines_a: ChainLines, lines_b: ChainLines, pa: DHParameters, pb: DHParameters,
                 mask: DHParameters, order_b: np.ndarray | None, length: float) -> dict[int, int]:
    E = len(lines_a.axes)
    if not one_motion_each(lines_a, lines_b, order_b):
        return {}
    out: dict[int, int] = {}
    for k in range(1, E + 1):
        da, db = pa.d[k], pb.d[k]
        if mask.d[k] and min(abs(da), abs(db)) > _SIGN_FROM_OFFSET * length:
            out[int(lines_a.variables[k - 1])] = 1 if da * db > 0 else -1
    return out


def compare_parameters(lines_a: ChainLines, lines_b: ChainLines, order_b: np.ndarray | None, tol: float,
                       length: float) -> Comparison | None:
    """The comparison, or None when the chains have different numbers of motions.

    Args:
        order_b: B's chain variable paired with each of A's (None: the variables are not paired).
        tol: the FK tolerance; length: a characteristic length of the chains [m].
    """
    E = len(lines_a.axes)
    if E != len(lines_b.axes):
        return None
    pa, pb = dh_parameters(lines_a), dh_parameters(lines_b)
    fa, fb = folded(pa), folded(pb)
    ma, mb = invariant(lines_a), invariant(lines_b)
    mask = DHParameters(*(getattr(ma, n) * getattr(mb, n) for n in NAMES))
    scale = max(1.0, length)
    rows, geometry = [], False
    for k in range(E + 2):
        entries_a, entries_b = _entries(pa, k, E + 1), _entries(pb, k, E + 1)
        differs = []
        for name in entries_a:
            gap = abs(float(getattr(fa, name)[k] - getattr(fb, name)[k]))
            unit = scale if name in _LENGTHS else 1.0
            if gap > tol * unit:
                differs.append(name)
                geometry |= bool(getattr(mask, name)[k]) and gap > _GEOMETRY * unit
        label, ja, jb = _label(k, E + 1, lines_a, lines_b)
        rows.append(ParameterRow(k, label, ja, jb, entries_a, entries_b, tuple(differs)))
    signs = {} if geometry else _fixed_signs(lines_a, lines_b, pa, pb, mask, order_b, length)
    return Comparison(tuple(rows), pa, pb, geometry, signs)


def _value(name: str, v: float) -> str:
    return f"{math.degrees(v):.6g} deg" if name not in _LENGTHS else f"{v:.6g} m"


def parameter_findings(rows: tuple[ParameterRow, ...]) -> list[Finding]:
    """One finding per entry that differs: ``d4 (wrist_1_joint): 0.10915 m in A, 0.1333 m in B``."""
    out: list[Finding] = []
    for row in rows:
        for name in row.differs:
            where = f"{row.label} {name}" if row.joint_a is None else f"{name}{row.index} ({row.label})"
            va, vb = row.a[name], row.b[name]
            out.append(Finding("parameter", f"{where}: {_value(name, va)} in A, {_value(name, vb)} in B",
                               data={"row": row.index, "joint_a": row.joint_a, "joint_b": row.joint_b,
                                     "parameter": name, "a": va, "b": vb}))
    return out


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _row_cost(k: int, s: int, s_next: int, sigma_prev: int, sigma: int, pa: DHParameters, pb: DHParameters,
              E: int, tol_len: float, tol: float) -> tuple[int, float]:
    """(mismatches, zero offset) of row k if line k's axis is multiplied by s, line k+1's by s_next,
    and normals k-1 and k by sigma_prev and sigma (see :func:`guess_relation`)."""
    cost = 0
    if abs(s * pa.d[k] - pb.d[k]) > tol_len:
        cost += 2
    # B's zero angle is A's (turned by the flips) plus delta about z_B: q_B = s q_A - delta
    delta = _wrap(pb.theta[k] - s * (pa.theta[k] + (math.pi if sigma_prev != sigma else 0.0)))
    if abs(delta) > tol:
        cost += 1
    if k <= E:
        if abs(sigma * pa.a[k] - pb.a[k]) > tol_len:
            cost += 2
        alpha = _wrap(sigma * (pa.alpha[k] + (math.pi if s != s_next else 0.0)))
        if abs(_wrap(alpha - pb.alpha[k])) > tol:
            cost += 2
    return cost, -delta


def guess_relation(lines_a: ChainLines, pa: DHParameters, pb: DHParameters, tol: float, length: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """The axis signs s (E,) and zero offsets o (E,) per motion (q_B = s q_A + o) that turn A's signed
    parameters ``pa`` into B's ``pb`` with the fewest mismatches.

    Multiplying axis k by s_k multiplies d_k by s_k, a normal x_k = z_k x z_{k+1} by s_k s_{k+1}
    (a normal between parallel axes keeps its direction, one between coincident axes is carried
    over), turns alpha_k about x_k and theta_k about z_k accordingly; what theta still differs by
    is the motion's zero offset. Each row depends on two neighbouring signs and the previous
    normal's factor, so the best signs are found by dynamic programming over (s_k, sigma_{k-1}) in
    O(E); the base's and the tip's z axes keep their signs.
    """
    E = len(lines_a.axes)
    tol_len = max(tol, 1e-9) * max(1.0, length)
    tol = max(tol, 1e-9)
    zs = [np.array([0.0, 0.0, 1.0]), *lines_a.axes, lines_a.T_tip[:3, 2]]
    parallel = [float(np.linalg.norm(np.cross(zs[k], zs[k + 1]))) <= PARALLEL for k in range(E + 1)]
    coincident = [parallel[k] and abs(pa.a[k]) <= PARALLEL for k in range(E + 1)]
    # best[(s_k, sigma_{k-1})] = (cost, signs so far, offsets so far)
    best: dict[tuple[int, int], tuple[int, list[int], list[float]]] = {(1, 1): (0, [1], [])}
    for k in range(E + 1):
        nxt: dict[tuple[int, int], tuple[int, list[int], list[float]]] = {}
        for (s, sigma_prev), (cost, signs, offsets) in best.items():
            for s_next in ((1, -1) if k < E else (1,)):
                sigma = sigma_prev if coincident[k] else (1 if parallel[k] else s * s_next)
                c, o = _row_cost(k, s, s_next, sigma_prev, sigma, pa, pb, E, tol_len, tol)
                key = (s_next, sigma)
                if key not in nxt or cost + c < nxt[key][0]:
                    nxt[key] = (cost + c, [*signs, s_next], [*offsets, o])
        best = nxt
    final = {}
    for (s, sigma_prev), (cost, signs, offsets) in best.items():   # the tool row: d and theta only
        c, o = _row_cost(E + 1, s, s, sigma_prev, 1, pa, pb, E, tol_len, tol)
        final[cost + c] = (signs, offsets)
    signs, offsets = final[min(final)]
    return np.array(signs[1:E + 1], dtype=float), np.array(offsets[1:E + 1])
