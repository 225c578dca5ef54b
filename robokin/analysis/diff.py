"""``robokin diff``: do two descriptions of a robot move the same way? The comparison as data.

Two descriptions (URDF, xacro, DH table) are compared on a chain base -> tip of each. Their joint
variables are matched by name, or by chain order (``by_order``). The FK relation between the chains
is identified (:mod:`robokin.analysis._diff_fit`): a constant base transform X, a constant tool
transform Y and per joint an axis sign and a zero offset, ``T_B(s q + o) = X T_A(q) Y``. What
differs is reported as :class:`Finding` objects with their numbers:

    base_transform, tool_transform    X or Y is not the identity
    axis_sign                         s = -1 (the joint turns the other way)
    zero_offset                       o != 0 (the joint's zero is elsewhere)
    limits                            the limits differ (compared through s and o)
    type                              revolute / continuous / prismatic differ
    joint_only_in, link_only_in       names present in one description only (the compared chain's
                                      variables count; fixed joints and links elsewhere are notes)
    fk                                FK still differs after everything above (geometry differs)

The two *move the same* when FK agrees to ``tol`` with no relation at all, or, with
``allow_base_offset``, after the base and tool transforms; and no joint finding remains.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..errors import UnknownNameError
from ._diff_params import chain_lines, variable_line
from ._diff_table import compare_parameters, guess_relation, one_motion_each, parameter_findings
from ._diff_tips import default_tips
from .diff_findings import clean_matrix, relation_findings
from .diff_types import MAX_FIT_JOINTS, TOLERANCE, DiffReport, Finding, JointMatch, ParameterRow

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["Finding", "JointMatch", "ParameterRow", "DiffReport", "diff", "TOLERANCE", "clean_matrix", "MAX_FIT_JOINTS"]


def _joint_of_variable(robot: Robot, name: str):  # type: ignore[no-untyped-def]
    """The URDF joint that owns variable ``name`` (a planar/floating joint's variables are NAME/x...)."""
    if robot.has_joint(name):
        return robot.joint(name)
    return robot.joint(name.rsplit("/", 1)[0]) if "/" in name and robot.has_joint(name.rsplit("/", 1)[0]) else None


def _chain_fk(robot: Robot, chain, base: str | None):  # type: ignore[no-untyped-def]
    from ._diff_fit import ChainFK

    cr = robot.compiled
    root_base = None if base == cr.links[0].name else base

    def full(q: np.ndarray) -> np.ndarray:
        Q = np.zeros((q.shape[0], cr.dof))
        Q[:, chain.variables] = q
        return Q

    def fk(q: np.ndarray) -> np.ndarray:
        return np.asarray(robot.fk(full(q), link=chain.tip, base=root_base)).reshape(-1, 4, 4)

    def jac(q: np.ndarray) -> np.ndarray:
        J = np.asarray(robot.jacobian(full(np.atleast_2d(q)), chain.tip, base=root_base))[..., chain.variables]
        return J.reshape(-1, 6, chain.n)[0] if q.ndim == 1 else J.reshape(-1, 6, chain.n)

    return ChainFK(fk, jac, chain.angular.copy(), chain.lower.copy(), chain.upper.copy())


def _structure(a: Robot, b: Robot, ca, cb, by_order: bool) -> list[Finding]:  # type: ignore[no-untyped-def]
    out: list[Finding] = []
    links_a, links_b = set(a.link_names), set(b.link_names)
    for side, names, others in (("A", a.link_names, links_b), ("B", b.link_names, links_a)):
        for name in names:
            if name not in others:
                out.append(Finding("link_only_in", f"link {name} is only in {side}", counts=False,
                                   data={"link": name, "in": side.lower()}))
    vars_a, vars_b = set(ca.names), set(cb.names)
    joints_a = {j.name for j in a.tree_joints}
    joints_b = {j.name for j in b.tree_joints}
    for side, only, variables in (("A", joints_a - joints_b, vars_a), ("B", joints_b - joints_a, vars_b)):
        for name in sorted(only):
            on_chain = name in variables and not by_order
            text = f"joint {name} is only in {side}" + (" (a variable of the chain)" if on_chain else "")
            out.append(Finding("joint_only_in", text, counts=on_chain,
                               data={"joint": name, "in": side.lower(), "on_chain": on_chain}))
    return out


def _pairs(ca, cb, by_order: bool) -> list[tuple[int, int]]:  # type: ignore[no-untyped-def]
    if by_order:
        return [(i, i) for i in range(min(ca.n, cb.n))]
    index_b = {n: i for i, n in enumerate(cb.names)}
    return [(i, index_b[n]) for i, n in enumerate(ca.names) if n in index_b]


def diff(a: Robot, b: Robot, *, base: str | None = None, tip: str | None = None, base_b: str | None = None,
         tip_b: str | None = None, by_order: bool = False, allow_base_offset: bool = False,
         tol: float = TOLERANCE, samples: int = 64, random_state: int = 0) -> DiffReport:
    """Compare how descriptions ``a`` and ``b`` move (see the module docstring).

    Args:
        base, tip: the chain's links in A (None: the root; the common link whose chain shares the most
            joints, else the leaf with the most joints); ``base_b``, ``tip_b``: in B (default: the same
            names as in A where B has them).
        by_order: match joint variables by their order along the chains instead of by name.
        allow_base_offset: constant base and tool transforms do not make the two differ.
        tol: FK agreement [m], [rad]; samples: random configurations compared.

    Raises:
        UnknownNameError: a link that does not exist. ModelError: a tip that is not below its base.
    """
    from ._diff_fit import fit_chains

    cra, crb = a.compiled, b.compiled
    for robot, name in ((a, base), (a, tip), (b, base_b), (b, tip_b)):
        if name is not None and name not in robot.compiled.link_index:
            raise UnknownNameError("link", name, robot.compiled.link_names)
    if base_b is None and base is not None and base in crb.link_index:
        base_b = base
    if tip_b is None and tip is not None and tip in crb.link_index:
        tip_b = tip
    if tip is None or tip_b is None:
        dta, dtb = default_tips(cra, crb, base, base_b, by_order)
        tip, tip_b = tip or dta, tip_b or dtb
    ca, cb = cra.chain(base, tip), crb.chain(base_b, tip_b)
    findings = _structure(a, b, ca, cb, by_order)
    pairs = _pairs(ca, cb, by_order)
    names = dict(robot_a=a.name or "A", robot_b=b.name or "B", base_a=ca.base, tip_a=ca.tip, base_b=cb.base,
                 tip_b=cb.tip, allow_base_offset=allow_base_offset, tolerance=tol)
    if by_order and ca.n != cb.n:
        findings.append(Finding("joint_count", f"the chains have {ca.n} (A) and {cb.n} (B) joint variables; matched by "
                                "order they cannot be compared", data={"a": ca.n, "b": cb.n}))
    kinds_a = [_kind(a, n) for n in ca.names]
    kinds_b = [_kind(b, n) for n in cb.names]
    motion = {"revolute": "R", "continuous": "R", "prismatic": "P"}
    type_clash = False
    for i, j in pairs:
        if kinds_a[i] != kinds_b[j]:
            kinematic = motion.get(kinds_a[i], kinds_a[i]) != motion.get(kinds_b[j], kinds_b[j])
            type_clash |= kinematic
            findings.append(Finding("type", f"joint {cb.names[j]}: {kinds_a[i]} in A, {kinds_b[j]} in B",
                                    counts=kinematic, data={"joint_a": ca.names[i], "joint_b": cb.names[j],
                                                            "a": kinds_a[i], "b": kinds_b[j]}))
    comparable = len(pairs) == ca.n == cb.n and not type_clash
    lines_a, lines_b = chain_lines(ca), chain_lines(cb)
    length = max(0.1, _reach(ca), _reach(cb))
    order_b = np.array([j for _, j in pairs], dtype=np.int64) if comparable else None
    table = compare_parameters(lines_a, lines_b, order_b, tol, length)
    rows = table.rows if table is not None else ()
    if not comparable:
        if not type_clash and not (by_order and ca.n != cb.n):
            hint = ("; if the joints are named differently, match them by their order along the chains with "
                    "--by-order" if not by_order and ca.n == cb.n else "")
            findings.append(Finding("fk", "FK cannot be compared: the chains do not have the same joint variables"
                                    + hint, data={"chain_a": list(ca.names), "chain_b": list(cb.names)}))
        return DiffReport(same=False, findings=tuple(findings), joints=(), X=None, Y=None,
                          position_error=math.inf, rotation_error=math.inf, raw_position_error=math.inf,
                          raw_rotation_error=math.inf, parameters=rows, **names)
    A = _chain_fk(a, ca, base)
    B = _reordered(_chain_fk(b, cb, base_b), order_b)
    long_chain = ca.n > MAX_FIT_JOINTS
    fit = fit_chains(A, B, tol=tol, samples=samples, random_state=random_state, length=length,
                     geometry_differs=table is not None and table.geometry_differs,
                     fixed_signs=table.fixed_signs if table is not None else None, fit=not long_chain,
                     guess=_guess(lines_a, lines_b, table, order_b, tol, length))
    joints = tuple(JointMatch(ca.names[i], cb.names[j], kinds_a[i], kinds_b[j], int(fit.signs[k]),
                              float(fit.offsets[k]), float(ca.lower[i]), float(ca.upper[i]), float(cb.lower[j]),
                              float(cb.upper[j]))
                   for k, (i, j) in enumerate(pairs))
    ends = ((variable_line(lines_b, int(order_b[0])), variable_line(lines_a, ca.n - 1, in_tip=True))
            if ca.n else (None, None))
    findings += relation_findings(fit, joints, ca, tol, ends, long_chain=long_chain,
                                  parameters_differ=any(r.differs for r in rows))
    if not fit.explained:
        findings += parameter_findings(rows)
    raw_same = fit.raw_position_error <= tol and fit.raw_rotation_error <= tol
    same = (raw_same or (fit.explained and allow_base_offset)) and not any(f.counts for f in findings
                                                                              if f.kind not in _TRANSFORMS)
    if not allow_base_offset and not raw_same:
        same = False
    return DiffReport(same=same, findings=tuple(findings), joints=joints, X=fit.X, Y=fit.Y,
                      position_error=fit.position_error, rotation_error=fit.rotation_error,
                      raw_position_error=fit.raw_position_error, raw_rotation_error=fit.raw_rotation_error,
                      parameters=rows, **names)


_TRANSFORMS = ("base_transform", "tool_transform")


def _guess(lines_a, lines_b, table, order_b: np.ndarray, tol: float, length: float):  # type: ignore[no-untyped-def]
    """(signs, offsets) per chain variable of A read from the axes, where each drives one motion."""
    if table is None or not one_motion_each(lines_a, lines_b, order_b):
        return None
    guess = guess_relation(lines_a, table.params_a, table.params_b, tol, length)
    signs, offsets = np.ones(len(order_b)), np.zeros(len(order_b))
    signs[lines_a.variables], offsets[lines_a.variables] = guess
    offsets[~lines_a.revolute[np.argsort(lines_a.variables)]] = 0.0   # a prismatic zero shows in d, not theta
    return signs, offsets


def _kind(robot: Robot, variable: str) -> str:
    joint = _joint_of_variable(robot, variable)
    return str(joint.type) if joint is not None else "unknown"


def _reach(chain) -> float:  # type: ignore[no-untyped-def]
    return float(np.linalg.norm(chain.pre[:, :, 3], axis=1).sum())


def _reordered(chain, order: np.ndarray):  # type: ignore[no-untyped-def]
    """Chain B's functions with its variables in the order of the matched pairs."""
    from ._diff_fit import ChainFK

    inverse = np.argsort(order)

    def fk(q: np.ndarray) -> np.ndarray:
        return chain.fk(q[:, inverse])

    def jac(q: np.ndarray) -> np.ndarray:
        return chain.jacobian(q[..., inverse])[..., order]

    return ChainFK(fk, jac, chain.angular[order], chain.lower[order], chain.upper[order])


