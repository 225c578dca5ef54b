"""Straight-line FK code generated per robot, with every constant folded in.

A URDF chain is mostly constants: joint origins, axes along +-x, +-y or +-z, zero offsets. The
generator walks the compiled tree symbolically. Each matrix entry is either a float constant or
the name of a local variable; products with 0 vanish, products with 1 are free, products of
constants are computed once here. What remains is emitted as Python source, one assignment per
non-trivial entry, and compiled with :func:`exec`.

The same source serves two paths: with ``cos``/``sin`` bound to :mod:`math` and q unpacked into
floats it is the single-configuration path (no numpy call per joint); with them bound to numpy and
q unpacked into (N,) arrays it is the batched path, a structure-of-arrays FK with no Python loop
over configurations.

For link L with parent P, joint origin (R_o, p_o) and motions M_1..M_k:

    R_L = R_P @ R_o @ M_1 ... M_k,      p_L = p_P + R_P @ p_o (+ R_cur @ axis * value for each P motion)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ModelError

if TYPE_CHECKING:
    from .compiled import CompiledRobot

__all__ = ["generate_fk"]

Sym = float | str   # a constant or the name of a generated local
_SNAP = 4 * np.finfo(float).eps


def _snap(x: float) -> float:
    """Round rotation constants within 4 eps of 0 or +-1 to them (cos(pi/2) = 6e-17 -> 0)."""
    if abs(x) < _SNAP:
        return 0.0
    if abs(abs(x) - 1.0) < _SNAP:
        return 1.0 if x > 0 else -1.0
    return float(x)


Term = tuple[float, tuple[str, ...]]   # coefficient, names multiplied


class _Emitter:
    """Collects definitions; folds constants; names every non-trivial expression.

    A definition is ``(var, expr)`` for raw Python (cos, sin, mimic values) or
    ``(var, (terms, const))`` for a sum of products, kept structured so that the batched code can
    compute it in place into the output buffer.
    """

    def __init__(self) -> None:
        self.defs: list[tuple[str, str | tuple[list[Term], float]]] = []
        self.joint: str | None = None   # the joint being emitted, named in overflow errors

    def _new(self, payload: str | tuple[list[Term], float]) -> str:
        var = f"t{len(self.defs) + 1}"
        self.defs.append((var, payload))
        return var

    def name(self, expr: str) -> str:
        return self._new(expr)

    @staticmethod
    def neg(a: Sym) -> Sym:
        """-a without emitting code: a name may carry one leading minus sign."""
        if isinstance(a, float):
            return -a
        return a[1:] if a.startswith("-") else f"-{a}"

    def dot(self, pairs: list[tuple[Sym, Sym]], const: float = 0.0) -> Sym:
        """sum(a * b for a, b in pairs) + const, folded; the result is a constant or a name."""
        terms: list[Term] = []
        for a, b in pairs:
            coef = 1.0
            names: list[str] = []
            for f in (a, b):
                if isinstance(f, float):
                    coef *= f
                elif f.startswith("-"):
                    coef, names = -coef, names + [f[1:]]
                else:
                    names.append(f)
            if coef == 0.0:
                continue
            if not names:
                const += coef
            else:
                terms.append((coef, tuple(names)))
        if not math.isfinite(const) or any(not math.isfinite(c) for c, _ in terms):
            raise ModelError(f"joint {self.joint!r}: composing the constant transforms up to it overflows to a "
                             "non-finite number (origins, axes or mimic factors too large); robokin refuses a model "
                             "whose kinematics cannot be computed in floating point")
        if not terms:
            return const
        if const == 0.0 and len(terms) == 1 and abs(terms[0][0]) == 1.0 and len(terms[0][1]) == 1:
            name = terms[0][1][0]
            return name if terms[0][0] > 0 else f"-{name}"
        # a positive term first: the expression then starts without a negation
        terms.sort(key=lambda t: t[0] < 0)
        return self._new((terms, const))


def _factors(coef: float, names: tuple[str, ...]) -> list[str]:
    return [*names, *([repr(abs(coef))] if abs(coef) != 1.0 else [])]


def _sum_text(terms: list[Term], const: float) -> str:
    parts = [("- " if c < 0 else "+ ") + "*".join(_factors(c, n)) for c, n in terms]
    if const != 0.0:
        parts.append(("- " if const < 0 else "+ ") + repr(abs(const)))
    text = " ".join(parts)
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def _render(defs: list, homes: dict[str, str]) -> list[str]:
    """Python statements of the definitions; a sum whose variable has a home (an ``out[k, e]``
    slot) is computed in place there instead of in a temporary that is copied afterwards."""
    lines = []
    for var, payload in defs:
        if isinstance(payload, str):
            lines.append(f"    {var} = {payload}")
            continue
        terms, const = payload
        if var not in homes:
            lines.append(f"    {var} = {_sum_text(terms, const)}")
            continue
        lines.append(f"    {var} = {homes[var]}")
        (coef, names), rest = terms[0], terms[1:]
        f = _factors(coef, names)
        lines.append(f"    multiply({f[0]}, {f[1]}, out={var})" if len(f) >= 2 else f"    {var}[...] = {f[0]}")
        lines += [f"    {var} *= {x}" for x in f[2:]]
        if coef < 0:
            lines.append(f"    negative({var}, out={var})")
        lines += [f"    {var} {'-' if c < 0 else '+'}= {'*'.join(_factors(c, n))}" for c, n in rest]
        if const != 0.0:
            lines.append(f"    {var} {'-' if const < 0 else '+'}= {abs(const)!r}")
    return lines


def _matmul(em: _Emitter, A: list[list[Sym]], B: list[list[Sym]]) -> list[list[Sym]]:
    return [[em.dot([(A[i][j], B[j][k]) for j in range(3)]) for k in range(3)] for i in range(3)]


def _matvec(em: _Emitter, A: list[list[Sym]], v: list[Sym], add: list[Sym]) -> list[Sym]:
    return [em.dot([(A[i][j], v[j]) for j in range(3)] + [(add[i], 1.0)]) for i in range(3)]


def _rotation(em: _Emitter, axis: tuple[float, float, float], c: str, s: str) -> list[list[Sym]]:
    """Rotation about a unit axis by the angle whose cos and sin are the locals c, s."""
    k = [i for i, a in enumerate(axis) if a != 0.0]
    if len(k) == 1:  # +-x, +-y or +-z: place cos and sin (Rodrigues with a one-hot axis)
        i = k[0]
        j, l = (i + 1) % 3, (i + 2) % 3  # (i, j, l) cyclic
        sin, minus_sin = (s, em.neg(s)) if axis[i] > 0 else (em.neg(s), s)
        R: list[list[Sym]] = [[0.0] * 3 for _ in range(3)]
        R[i][i] = 1.0
        R[j][j] = R[l][l] = c
        R[l][j], R[j][l] = sin, minus_sin
        return R
    omc = em.name(f"1.0 - {c}")
    x, y, z = axis
    K = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]]
    return [[em.dot([(c, 1.0 if r == q else 0.0), (s, K[r][q]), (omc, axis[r] * axis[q])])
             for q in range(3)] for r in range(3)]


def _fmt(v: Sym) -> str:
    return repr(v) if isinstance(v, float) else v


def _batch_stores(rows: list[list[Sym]], homes: dict[str, str]) -> list[str]:
    """Statements writing each row's entries into ``out[k, e]`` (shape (K, 16, N)), except the
    sums already computed in place at their home slot."""
    lines = []
    for k, row in enumerate(rows):
        for e, v in enumerate(row):
            slot = f"out[{k}, {e}]"
            if isinstance(v, str) and v.startswith("-"):
                lines.append(f"    negative({v[1:]}, out={slot})")
            elif homes.get(v) != slot:  # type: ignore[arg-type]
                lines.append(f"    {slot} = {_fmt(v)}")
    return lines


def _homes(rows: list[list[Sym]], defs: list) -> dict[str, str]:
    """The first output slot of each sum-of-products variable that is output as it is."""
    sums = {var for var, payload in defs if not isinstance(payload, str)}
    homes: dict[str, str] = {}
    for k, row in enumerate(rows):
        for e, v in enumerate(row):
            if isinstance(v, str) and v in sums and v not in homes:
                homes[v] = f"out[{k}, {e}]"
    return homes


def generate_fk(cr: CompiledRobot, targets: tuple[int, ...] | None, *, batch: bool,
                with_motions: bool = False) -> Callable:
    """Generate the FK function for the target links (None: all links, in order).

    Scalar: ``f(q) -> list`` takes q as a sequence of floats and returns, per target link, a tuple
    of the 12 entries of the top 3x4 of T_world_link, row-major, and, with
    ``with_motions``, per motion of the targets' ancestry: (axis_world (3), point_world (3)).
    Batched: ``f(q, out)`` takes q as a (dof, N) array and writes the same rows into ``out``,
    shape (rows, 12, N) (motion rows use their first 6 entries).
    """
    wanted = range(len(cr.links)) if targets is None else targets
    needed = cr.ancestry(wanted)
    em = _Emitter()
    # unpack q
    args = ", ".join(f"q{i}" for i in range(cr.dof))
    unpack = [f"    {args}{',' if cr.dof == 1 else ''} = q"] if cr.dof else []
    identity: list[list[Sym]] = [[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)]
    frames: dict[int, tuple[list[list[Sym]], list[Sym]]] = {0: (identity, [0.0, 0.0, 0.0])}
    motion_frames: dict[int, tuple[list[Sym], list[Sym]]] = {}
    for index in needed[1:]:
        link = cr.links[index]
        em.joint = link.joint.name if link.joint is not None else link.name
        R_p, p_p = frames[link.parent]
        T_o = link.T_parent_joint
        R_o = [[_snap(T_o[i, j]) for j in range(3)] for i in range(3)]
        p_o = [float(T_o[i, 3]) for i in range(3)]
        p = _matvec(em, R_p, p_o, p_p)
        R = _matmul(em, R_p, R_o)
        for m in link.motions:
            motion = cr.motions[m]
            value = f"q{motion.variable}"
            if motion.multiplier != 1.0 or motion.offset != 0.0:
                value = em.name(f"{motion.multiplier!r}*q{motion.variable} + {motion.offset!r}")
            if with_motions:
                axis_world = [em.dot([(R[i][j], motion.axis[j]) for j in range(3)]) for i in range(3)]
                motion_frames[m] = (axis_world, list(p))
            if motion.kind == "R":
                c, s = em.name(f"cos({value})"), em.name(f"sin({value})")
                R = _matmul(em, R, _rotation(em, motion.axis, c, s))
            else:
                step = [em.dot([(R[i][j], motion.axis[j]) for j in range(3)]) for i in range(3)]
                p = [em.dot([(step[i], value), (p[i], 1.0)]) for i in range(3)]
        frames[index] = (R, p)

    rows = [[*R[0], p[0], *R[1], p[1], *R[2], p[2]] for R, p in (frames[t] for t in wanted)]
    motion_rows = [[*motion_frames[m][0], *motion_frames[m][1]] for m in sorted(motion_frames)]
    if batch:
        homes = _homes(rows + motion_rows, em.defs)
        body = unpack + _render(em.defs, homes) + _batch_stores(rows + motion_rows, homes)
        source = "def _fk(q, out):\n" + "\n".join(body) + "\n"
    else:
        tuples = ", ".join("(" + ", ".join(_fmt(v) for v in row) + ")" for row in rows + motion_rows)
        body = unpack + _render(em.defs, {})
        source = "def _fk(q):\n" + "\n".join(body) + f"\n    return [{tuples}]\n"
    if batch:
        namespace = {"cos": np.cos, "sin": np.sin, "negative": np.negative, "multiply": np.multiply}
    else:
        import math

        namespace = {"cos": math.cos, "sin": math.sin}
    exec(compile(source, f"<robokin fk {cr.name}>", "exec"), namespace)  # noqa: S102 - our own generated code
    fn = namespace["_fk"]
    fn.source = source  # type: ignore[attr-defined]
    fn.motion_indices = tuple(sorted(motion_frames))  # type: ignore[attr-defined]
    return fn
