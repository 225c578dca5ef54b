"""``analytic``: the closed-form backend (every solution, inside the limits, a compiled batch; one
target runs the same kernels interpreted)."""

from __future__ import annotations

import math
import weakref
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ....errors import ModelError, UnknownNameError
from ...backend import Backend, Candidates
from .detect import GENERAL6R, LEG3, PLANAR2, PLANAR3, Analysis, Family, analyse

if TYPE_CHECKING:
    from ...problem import IKProblem

__all__ = ["AnalyticBackend", "DEFAULT_FREE_STEP", "free_values", "branch_labels"]

#: spacing of the free joint's sweep [rad] unless ``free_step`` is given, and the finest allowed
DEFAULT_FREE_STEP = 0.1
MIN_FREE_STEP = 1e-4
_SIDES = (("left", "right"), ("up", "down"), ("no flip", "flip"))


def branch_labels(family: Family) -> np.ndarray:
    """The label of each branch code 0..7 (bit 0: first arm root, bit 1: second, bit 2: wrist), (8,) object."""
    if family.code == GENERAL6R:   # no named branches: the roots of one polynomial
        return np.full(8, "", dtype=object)
    if family.code == LEG3:
        return np.array([f"first {'+-'[b & 1]}, second {'+-'[(b >> 1) & 1]}" for b in range(8)], dtype=object)
    if family.code in (PLANAR2, PLANAR3):
        return np.array([f"elbow {_SIDES[1][(b >> 1) & 1]}" for b in range(8)], dtype=object)
    names = ("wrist", "elbow", "shoulder") if family.reversed else ("shoulder", "elbow", "wrist")
    out = []
    for b in range(8):
        parts = {names[k]: f"{names[k]} {_SIDES[k][(b >> k) & 1]}" for k in range(3)}
        out.append(", ".join(parts[w] for w in ("shoulder", "elbow", "wrist")))
    return np.array(out, dtype=object)


def free_values(lower: float, upper: float, step: float, period: float = 2 * math.pi) -> np.ndarray:
    """The sweep of a free joint [rad]: lower, lower + step, ... up to upper ([-pi, pi) where unbounded),
    and over one turn (``period``) at most: the kernels count the 2 pi copies within the limits."""
    if not (math.isfinite(lower) and math.isfinite(upper)):
        lower, upper = -math.pi, math.pi - 1e-12
    if math.isfinite(period) and period > 0 and upper - lower >= period:
        upper = lower + period * (1.0 - 1e-12)
    count = int(math.floor((upper - lower) / step + 1e-9)) + 1
    return lower + step * np.arange(count)


def _free_option(problem: IKProblem) -> int | None:
    """The motion index of the joint named by ``free_joint``, or None."""
    name = problem.options.get("free_joint")
    if name is None:
        return None
    ch = problem.chain
    if name not in ch.joints:
        raise UnknownNameError("joint of the chain (free_joint)", str(name), ch.joints)
    return ch.joints.index(name)


def _free_step(problem: IKProblem) -> float:
    step = problem.options.get("free_step")
    if step is None:
        return DEFAULT_FREE_STEP
    try:
        value = float(step)
    except (TypeError, ValueError):
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise ModelError(f"free_step must be a positive angle [rad], not {step!r}")
    if value < MIN_FREE_STEP:
        raise ModelError(f"free_step {value:g} rad is finer than the sweep allows: at least {MIN_FREE_STEP:g} rad "
                         f"({math.ceil(2 * math.pi / MIN_FREE_STEP):,} values a turn)")
    return value


class AnalyticBackend(Backend):
    """Closed forms chosen from the chain's geometry (see :mod:`.detect`), solved by compiled kernels."""

    name: ClassVar[str] = "analytic"
    kind: ClassVar[str] = "analytic"
    description: ClassVar[str] = ("closed forms found from the geometry: planar 2R/3R, spherical wrist (Pieper), "
                                  "three parallel axes (UR-type), any other 6R (degree-16 elimination), and one "
                                  "joint more with a free joint; every solution, within the limits; compiled batch")
    capabilities: ClassVar[frozenset[str]] = frozenset({"pose", "position", "batch", "all"})
    requires: ClassVar[tuple[str, ...]] = ("numba",)
    install: ClassVar[str | None] = "pip install numba"

    def analysis(self, problem: IKProblem) -> Analysis:
        return analyse(problem.chain, problem.position_only, _free_option(problem))

    def applies(self, problem: IKProblem) -> str | None:
        reason = super().applies(problem)
        if reason is not None:
            return reason
        if problem.position_only and not np.all(problem.weights[:3] > 0):
            return "analytic solves whole positions or poses, not per-axis weights"
        return self.analysis(problem).reason

    def solve(self, problem: IKProblem) -> Candidates:
        K = _Kernels(problem)
        analysis = self.analysis(problem)
        prep = _prepared(analysis, problem)
        family = prep.family
        ch = problem.chain
        N, n = problem.n_targets, ch.n
        seeds = problem.seed_chain
        geometry = (*prep.geometry, problem.lower, problem.upper, prep.period, problem.R_target, problem.p_target)
        tol = (problem.tol_pos, problem.tol_rot, problem.all_solutions and _copies_fit(problem, prep, family, N))
        sweep = _NO_SWEEP
        if family.free >= 0:
            v = ch.var[family.free]
            sweep = free_values(problem.lower[v], problem.upper[v], _free_step(problem), float(prep.period[v]))
        first = sweep if problem.all_solutions else _NO_SWEEP
        base_x, base_code, base_count = _pass1(K, geometry, seeds, first, tol, family, N, n)
        if family.free >= 0 and not problem.all_solutions:
            missing = np.flatnonzero(~np.any(base_count > 0, axis=1))
            if missing.size:  # the seed's value of the free joint has no solution: sweep it
                sub = (*geometry[:-2], np.ascontiguousarray(problem.R_target[missing]),
                       np.ascontiguousarray(problem.p_target[missing]))
                bx, bc, bn = _pass1(K, sub, seeds[missing], sweep, tol, family, missing.size, n)
                width = max(base_x.shape[1], bx.shape[1])
                base_x, base_code, base_count = (_widen(a, width, fill) for a, fill in
                                                 ((base_x, np.nan), (base_code, -1), (base_count, -1)))
                base_x[missing], base_code[missing], base_count[missing] = (
                    _widen(bx, width, np.nan), _widen(bc, width, -1), _widen(bn, width, -1))
        rows = K.rows_of(base_count)
        if int(rows.sum()) > _INTERPRETED_ROWS:   # many solutions to write and verify: compiled
            problem.kernels.escalate()
        width = max(int(rows.max()) if N else 0, 1)
        out_x = np.full((N, width, n), np.nan)
        out_code = np.full((N, width), 8, dtype=np.int64)
        K.ranges("write_solutions", N, problem.lower, problem.upper, prep.period, base_x, base_code, base_count,
                 out_x, out_code)
        zeros = np.zeros(N, dtype=np.int64)
        return Candidates(out_x, zeros, zeros, prep.labels[out_code])


_NO_SWEEP = np.zeros(0)
#: output rows beyond which pass 2 and the verification run compiled even for one target
_INTERPRETED_ROWS = 512
#: a batch lists the 2 pi copies of its solutions while N x solutions x copies stays below this many rows;
#: past it, each solution's copy nearest the seed (limits of +-10 rad on a 3-DOF leg give 64 copies a
#: solution: 10^6 targets would need 256 M rows, 6 GiB)
COPY_ROWS = 1 << 22
#: the copies counted per solution at most (the kernels' cap)
_MAX_COPIES = 256


def _copies_fit(problem: IKProblem, prep: _Prepared, family: Family, N: int) -> bool:
    """Whether the batch's rows with every 2 pi copy stay within COPY_ROWS (one target always lists them)."""
    if N == 1:
        return True
    span = problem.upper - problem.lower
    per = np.where(np.isfinite(span), np.floor(span / prep.period) + 1.0, 1.0)
    copies = min(float(np.prod(per)), float(_MAX_COPIES))
    sweep = 1 if family.free < 0 else int(round(2 * math.pi / DEFAULT_FREE_STEP)) + 1
    return N * family.base_solutions * sweep * copies <= COPY_ROWS


class _Kernels:
    """The closed-form kernels (:mod:`._kernel`) in the problem's form: interpreted for one target
    unless the process runs them compiled already (see robokin.ik.problem.kernel_form)."""

    def __init__(self, problem: IKProblem) -> None:
        self._call = problem.kernels.call

        self._ranges = problem.kernels.call_ranges

    def __getattr__(self, name: str):  # type: ignore[no-untyped-def]
        return lambda *args: self._call(_MODULE, name, *args)

    def ranges(self, name: str, n: int, *args) -> None:  # type: ignore[no-untyped-def]
        """A batch kernel ``name(lo, hi, *args)`` over targets 0 .. n-1."""
        self._ranges(_MODULE, name, n, *args)


_MODULE = "robokin.ik.backends.analytic._kernel"


class _Prepared:
    """What solve needs of an analysis, computed once: the kernels' geometry arguments, the period of each
    chain variable (2 pi / |mult|) and the branch labels (index 8: none)."""

    def __init__(self, analysis: Analysis, problem: IKProblem) -> None:
        family, s = analysis.family, analysis.screws
        if family is None or s is None:
            raise ModelError(f"solver 'analytic' cannot solve this problem: {analysis.reason}")
        ch = problem.chain
        self.family = family
        self.geometry = (*_groups(family.code), family.case, family.reversed, family.free, family.exact, s.h, s.c,
                         s.T_zero, ch.var, ch.mult, ch.off)
        self.period = np.empty(ch.n)
        self.period[ch.var] = 2.0 * math.pi / np.abs(ch.mult)
        self.labels = np.append(branch_labels(family), "")


def _groups(code: int) -> tuple[int | None, int | None]:
    """(arms, general): the family code in the kernels' argument of its group, the other one None. numba types a
    kernel per group and leaves out the other group's closed forms: the general 6R (its eigenvalue solver is
    about two thirds of the compile time) or the rest (planar, Pieper, UR-type, legs)."""
    return (None, code) if code == GENERAL6R else (code, None)


_PREPARED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _prepared(analysis: Analysis, problem: IKProblem) -> _Prepared:
    prep = _PREPARED.get(analysis)
    if prep is None:
        prep = _PREPARED[analysis] = _Prepared(analysis, problem)
    return prep


def _pass1(K, geometry, seeds, sweep, tol, family, N, n):  # type: ignore[no-untyped-def]
    """Pass 1 of the kernels: base solutions (N, B, n), their codes and counts (N, B)."""
    F = 1 if family.free < 0 else len(sweep) + 1
    B = F * family.base_solutions
    base_x = np.empty((N, B, n))
    base_code = np.empty((N, B), dtype=np.int64)
    base_count = np.empty((N, B), dtype=np.int64)
    K.ranges("solve_base", N, *geometry, seeds, sweep, True, *tol, base_x, base_code, base_count)
    return base_x, base_code, base_count


def _widen(a: np.ndarray, width: int, fill: float) -> np.ndarray:
    if a.shape[1] == width:
        return a
    out = np.full((a.shape[0], width, *a.shape[2:]), fill, dtype=a.dtype)
    out[:, :a.shape[1]] = a
    return out

