"""Mutation testing of the modules that carry robokin's IK guarantee (issue 23): would the tests notice?

Run: ``python benchmarks/mutation.py`` (every module, about an hour on two cores with ``--jobs 2``);
``python benchmarks/mutation.py verify_kernel assemble`` for some; ``--list`` prints the mutants without
running them; ``--jobs N`` runs N mutants at once. It prints the kill rate per module and every survivor,
and exits 1 when a module's rate (equivalent mutants left out) is below ``--target`` (90 %).

Mutants. Each is one small change of a module's source, made on the AST and written back as the changed
span only: an arithmetic operator swapped (+ -, * /, ...), a comparison flipped or its boundary moved
(< <=, < >=, == !=), a conjunct or disjunct dropped, ``and`` <-> ``or``, a ``not`` or a unary minus
dropped, a bare condition negated, a number changed (an int + 1, a float x 10), ``range`` off by one at
either end, ``min`` <-> ``max``, ``break`` <-> ``continue``, and a write (an assignment to an array
element, a re-assignment, an augmented assignment, a call statement) dropped. ``MODULES`` names the
modules, the functions (or spans) mutated and the tests run against each.

Runs. The parent process imports numpy, scipy, numba, hypothesis and pytest but not robokin, then forks
a child per mutant. The child serves the mutated source in place of the module's file through an import
hook (the worktree is never written) and runs the module's tests with ``pytest -x``; hypothesis is
derandomized and keeps no example database, so every mutant meets the same examples. A mutant is killed
when a test fails or errors or the run exceeds its time limit (5 x the unmutated run, at least 60 s).

numba. Every run has ``NUMBA_DISABLE_JIT=1``: the kernels run as the Python they are written in. With
the JIT each mutant would have to compile from an empty cache (20-60 s), because ``cache=True`` keys a
kernel's machine code on its own file only: a mutated ``_tree_kernels.py`` would leave the cached
verification kernel, which has ``_frames`` compiled in, unchanged and the mutant would never run. The
arithmetic is the same either way; a kill by an exception (a Python float division by zero, which
compiled code with ``error_model="numpy"`` turns into inf) is counted apart in the output.

Equivalent mutants (changes no test can see because the behaviour does not change) are listed in
``EQUIVALENT`` with the reason; they are reported but left out of the rate.
"""

from __future__ import annotations

import argparse
import ast
import copy
import json
import os
import signal
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Module:
    """A module under mutation: ``path`` (from the repository root), the functions mutated (``None``:
    every function and the module's numeric constants), spans within functions given as
    (function, first line marker, last line marker) with the markers' text, and its tests in stages: a
    mutant that passes one stage meets the next (the quick tests that kill most mutants come first)."""

    name: str
    path: str
    stages: tuple[tuple[str, ...], ...]
    functions: tuple[str, ...] | None = None
    spans: tuple[tuple[str, str, str], ...] = ()
    constants: tuple[str, ...] | None = None   # module-level names whose number is mutated (None: every one)

    @property
    def dotted(self) -> str:
        return self.path[:-3].replace("/", ".")


_TABLE = ("tests/ik/test_guarantee.py",)
#: the single-target cases of the table, from the root and from a base link: most mutants fail here first
_ONE = ("tests/ik/test_guarantee.py::test_one_target",
        "tests/ik/test_guarantee.py::test_one_target_relative_to_a_base_link")
_PATHS = ("tests/ik/test_guarantee_backends.py", "tests/ik/test_guarantee_cli.py")
_KERNELS = ("tests/ik/test_guarantee_kernels.py",)
_ANALYTIC = tuple(f"tests/ik/test_analytic.py::test_{name}" for name in (
    "solutions_two_pi_apart_are_distinct_where_the_limits_allow_both", "continuous_joints_give_one_copy_near_the_seed",
    "a_batch_gives_the_same_solutions_as_single_calls_and_a_validity_mask",
    "the_workspace_boundary_merges_the_elbows_into_one_exact_solution",
    "the_wrist_singularity_keeps_the_seeds_wrist_angle", "the_shoulder_singularity_keeps_the_seeds_first_angle",
    "an_unreachable_target_fails_with_a_reason_and_no_nan", "the_free_joint_takes_the_seeds_value_then_the_sweep"))
MODULES = {
    "verify": Module("verify", "robokin/ik/verify.py", (_KERNELS, _TABLE, (*_PATHS, "tests/ik/test_kernels.py",
                                                                          "tests/ik/test_verify_route.py"))),
    "verify_kernel": Module("verify_kernel", "robokin/ik/_verify_kernel.py",
                            (_ONE, _TABLE, (*_PATHS, "tests/ik/test_kernels.py"))),
    "assemble": Module("assemble", "robokin/ik/assemble.py",
                       (_TABLE, ("tests/ik/test_guarantee_assembly.py", *_PATHS, "tests/ik/test_behaviour.py",
                                 _ANALYTIC[2], "tests/ik/test_kernel_forms.py::test_the_result_time_leaves_out_loading",
                                 *(f"tests/collision/test_cli.py::test_{name}" for name in (
                                     "ik_collision_free_rejects_and_restarts", "ik_reason_names_the_pair",
                                     "ik_batch_collision_free"))))),
    "tree_kernels": Module("tree_kernels", "robokin/kinematics/_tree_kernels.py",
                           (("tests/kinematics/test_tree_kernel_paths.py",),
                            (*_TABLE, "tests/kinematics/test_tree_kernel.py", *_PATHS))),
    "chain_kernels": Module("chain_kernels", "robokin/kinematics/_chain_kernels.py",
                            (_KERNELS, ("tests/ik/test_kernels.py", *_TABLE, *_PATHS))),
    "analytic_writer": Module(
        "analytic_writer", "robokin/ik/backends/analytic/_kernel.py",
        (("tests/ik/test_guarantee_analytic.py",), (*_ANALYTIC, "tests/ik/test_guarantee_backends.py",
         "tests/ik/test_analytic_free_sweep.py::test_the_copy_budget_goes_joint_by_joint_nearest_the_seed")),
        functions=("_copies", "rows_of", "_write_target", "write_solutions"),
        spans=(("_one_target", "cv, kv = _copies(", "base_count[i, nb] = count"),),
        constants=("LIMIT_SLACK", "SAME")),
}

_SCRATCH = "a scratch buffer made larger than it needs to be"
_BOUNDARY_TOL = ("the boundary moved from <= to < (or back) at exactly the tolerance or the limit plus its slack: "
                 "an error or a value equal to it to the last bit is not something the contract distinguishes")
_SAME_AXIS = "axis -1 -> 1 names the same (last) axis of the 2-D arrays this line sees"
_PERIOD = "x - ref + pi and x - ref - pi differ by 2 pi, which the % 2 pi removes"
_ROUTE = "chooses between two kernels (or paths) that compute the same answer: only which one runs changes"
_BLOCKS = "one more block, which is empty, or blocks that overlap and write the same values"
_SERIES = ("the series 1 + theta^2 / 6 is used only for sin(theta) < 1e-8, where theta^2 / 6 < 2e-17 is below "
           "the rounding of 1.0: any change to the term, or to where the series starts below 1e-7, is invisible")
_RODRIGUES = ("a rotation about -x (code 3) then takes the general Rodrigues formula with the axis (-1, 0, 0), "
              "which gives the same rotation to rounding: the shortcut only saves work")
_PIVOT = ("the largest diagonal entry picks the component the axis is solved from; between two equal ones "
          "either gives the same axis")
_UNIT = ("the axis solved from the symmetric part is a unit vector already (its squared components are the "
         "d's, which sum to 1): the normalisation only removes rounding")
_ROOTS = ("the repeated-root test compares configurations both moved to the copy nearest the same seed: a "
          "double root differs by rounding (1e-15 to 1e-12), distinct roots by far more than 1e-8 in some "
          "variable, so the threshold, the scaling by the period and the rounding to whole periods do not "
          "change which are duplicates")
_SENTINEL = "a sentinel for an unbounded range of k: any huge number"
_FINITE = ("a candidate is picked only for a score below the starting inf, so its errors are finite; and success "
           "implies errors within the tolerances")
_ONE_ROW = "the one-target path has one seed row and one target: a longer slice or index array reads the same"
_PADDING = ("the width of the NaN padding of a batch's solutions and valid mask (at least 2 instead of 1), which "
            "the contract leaves open")
_CLIP = ("clip only removes rounding beyond [-1, 1] from cos(theta); theta comes from arctan2(sin, cos), which "
         "does not need it")

#: mutants that change nothing a caller can observe: "module:function:description" -> why
EQUIVALENT: dict[str, str] = {
    # robokin/ik/_verify_kernel.py
    **{f"verify_kernel:check_range:constant: `{a}` -> `{b}`{n}": _SCRATCH
       for a, b, n in [(12, 13, ""), (3, 4, ""), (3, 4, " #2"), (3, 4, " #3"), (3, 4, " #4"), (3, 4, " #5"),
                       (3, 4, " #6")]},
    "verify_kernel:check_range:off by one: `range(q.shape[0])` -> `range(q.shape[0] - 1)`":
        "joints off the chain (filled from the seed) move the base and the tip alike: the tip's pose relative to "
        "the base, which is all that is measured, depends on the chain variables only",
    "verify_kernel:check_range:drop the write: `q[j] = q_seed[t, j]`":
        "joints off the chain (filled from the seed) move the base and the tip alike: the tip's pose relative to "
        "the base, which is all that is measured, depends on the chain variables only (the buffer's initial "
        "content would matter only if it held NaN or inf)",
    "verify_kernel:check_range:operator: `x - ref + math.pi` -> `x - ref - math.pi`": _PERIOD,
    "verify_kernel:check_range:boundary: `x < lower[j] - slack` -> `x <= lower[j] - slack`": _BOUNDARY_TOL,
    "verify_kernel:check_range:boundary: `x > upper[j] + slack` -> `x >= upper[j] + slack`": _BOUNDARY_TOL,
    "verify_kernel:check_range:boundary: `e_pos <= tol_pos` -> `e_pos < tol_pos`": _BOUNDARY_TOL,
    "verify_kernel:check_range:boundary: `e_rot <= tol_rot` -> `e_rot < tol_rot`": _BOUNDARY_TOL,
    "verify_kernel:choose_one:constant: `0.0` -> `1.0`":
        "every squared distance to the seed grows by the same 1.0: the order is the same",
    "verify_kernel:choose_one:constant: `0` -> `1` #5":
        "kept = 1 compares the nearest solution with itself, finds it a duplicate and leaves it in idx[0], "
        "counted: the same solutions",
    "verify_kernel:choose_one:boundary: `abs(x[k, v] - x[j, v]) > tol` -> `abs(x[k, v] - x[j, v]) >= tol`":
        "two solutions exactly DEDUP_TOL apart in their farthest variable, to the last bit (DEDUP_TOL's docstring "
        "says 'closer than', the mutant's side)",
    "verify_kernel:choose_one:`break` -> `continue`": "the loop goes on after the answer is known: the same answer",
    "verify_kernel:choose_one:`break` -> `continue` #2": "the loop goes on after the answer is known: the same answer",
    "verify_kernel:choose_one:boundary: `score < best` -> `score <= best`":
        "of candidates with equal scores to the last bit the last is chosen instead of the first; the contract "
        "names the least, not which of equals",
    # robokin/ik/verify.py
    "verify:<module>:constant: `512` -> `513`": _ROUTE,
    # robokin/ik/assemble.py
    "assemble:_assemble_single:drop a term: `success or not explain` -> `success`":
        "explain is False only in the first assembly of a collision-free search (robokin/ik/solve.py), which is "
        "assembled again whenever a target has no solution: the reason it would compute is never returned",
    "verify:verify:negate: `base != 0` -> `base == 0`":
        "the links the kernel computes for (tip, base) and for (tip,) are the same: the base is an ancestor of the tip",
    "verify:verify:constant: `0` -> `1`":
        "the links the kernel computes for (tip, base) and for (tip,) are the same: the base is an ancestor of the tip",
    **{f"verify:rotation_vectors:{d}": _SERIES for d in [
        "boundary: `s < 1e-08` -> `s <= 1e-08`", "constant: `1e-08` -> `1e-07`",
        "operator: `1.0 + theta ** 2 / 6.0` -> `1.0 - theta ** 2 / 6.0`",
        "operator: `theta ** 2 / 6.0` -> `theta ** 2 * 6.0`", "operator: `theta ** 2` -> `theta * 2`",
        "constant: `2` -> `3` #6", "constant: `6.0` -> `60.0`", "boundary: `s < 1e-08` -> `s <= 1e-08` #2",
        "constant: `1e-08` -> `1e-07` #2"]},
    "verify:rotation_vectors:constant: `1.0` -> `10.0` #5":
        "the divisor of the branch np.where does not take (sin(theta) < 1e-8): never used",
    "verify:rotation_vectors:constant: `1.0` -> `10.0` #2": _CLIP,
    "verify:rotation_vectors:constant: `1.0` -> `10.0` #3": _CLIP,
    "verify:rotation_vectors:boundary: `c <= -0.9` -> `c < -0.9`":
        "where the near-pi formula takes over (cos = -0.9 exactly) both formulas are exact",
    "verify:rotation_vectors:drop the unary operator: `-0.9` -> `0.9`":
        "the axis from the symmetric part is exact for every angle away from 0; it is needed only near pi, and "
        "using it from 0.45 rad on gives the same vectors",
    "verify:rotation_vectors:drop the unary operator: `-1` -> `1` #6": _SAME_AXIS,
    "verify:rotation_vectors:drop the unary operator: `-1` -> `1` #8": _SAME_AXIS,
    "verify:rotation_vectors:drop the unary operator: `-1` -> `1` #9": _SAME_AXIS,
    "verify:rotation_vectors:operator: `a *= np.where(np.sum(a * vn, axis=-1) < 0, -1.0, 1.0)[:, None]` -> "
    "`a /= np.where(np.sum(a * vn, axis=-1) < 0, -1.0, 1.0)[:, None]`": "dividing by +-1 is multiplying by it",
    "verify:rotation_vectors:boundary: `np.sum(a * vn, axis=-1) < 0` -> `np.sum(a * vn, axis=-1) <= 0`":
        "the sign is free where the antisymmetric part vanishes (an angle of exactly pi): axis * pi and -axis * pi "
        "are the same rotation",
    "verify:residuals:drop the unary operator: `-1` -> `1` #2": _SAME_AXIS,
    "verify:residuals:drop the unary operator: `-1` -> `1` #3": _SAME_AXIS,
    "verify:wrap_near:operator: `d + np.pi` -> `d - np.pi`": _PERIOD,
    # robokin/kinematics/_tree_kernels.py
    "tree_kernels:<module>:constant: `64` -> `65`": "the number of configurations per block",
    "tree_kernels:block_count:operator: `configurations + _BLOCK - 1` -> `configurations + _BLOCK + 1`":
        _BLOCKS + " (at most one block past the end, where _block's nb = min(_BLOCK, N - n0) <= 0 empties every "
        "loop)",
    "tree_kernels:_block:constant: `12` -> `13`": _SCRATCH,
    "tree_kernels:tree_fk_one:constant: `12` -> `13`": _SCRATCH,
    "tree_kernels:_block:constant: `0.0` -> `1.0` #2":
        "the largest |angle| of the block starting at 1.0 instead of 0.0 changes nothing below the 1e5 switch",
    "tree_kernels:_block:boundary: `big < SINCOS_LIMIT` -> `big <= SINCOS_LIMIT`":
        "at exactly 1e5 rad the block sin/cos is as exact as libm",
    "tree_kernels:_block:boundary: `code >= 3` -> `code > 3`": _RODRIGUES,
    "tree_kernels:_block:constant: `3` -> `4` #9": _RODRIGUES,
    "tree_kernels:_block:boundary: `code < 3` -> `code <= 3`":
        "the codes that reach this test are 0, 1, 2 (after the -3 of a negative axis) and 6",
    "tree_kernels:_block:constant: `3` -> `4` #11":
        "the codes that reach this test are 0, 1, 2 (after the -3 of a negative axis) and 6",
        # robokin/kinematics/_chain_kernels.py
    "chain_kernels:chain_fk:constant: `1` -> `2`":
        "the loop leaves at e == E by its break: a longer range is never reached",
    "chain_kernels:chain_fk:`break` -> `continue`":
        "e == E is the range's last value: continue ends the loop as break does",
    "chain_kernels:rotation_log:boundary: `cos_t > -0.9` -> `cos_t >= -0.9`":
        "where the near-pi formula takes over (cos = -0.9 exactly) both formulas are exact",
    "chain_kernels:rotation_log:drop the unary operator: `-0.9` -> `0.9`":
        "the axis from the symmetric part is exact for every angle away from 0; it is needed only near pi, and "
        "using it from 0.45 rad on gives the same vectors",
    **{f"chain_kernels:rotation_log:{d}": _SERIES for d in [
        "boundary: `sin_t < 1e-08` -> `sin_t <= 1e-08`", "constant: `1e-08` -> `1e-07`",
        "operator: `1.0 + theta * theta / 6.0` -> `1.0 - theta * theta / 6.0`",
        "operator: `theta * theta / 6.0` -> `theta * theta * 6.0`", "constant: `6.0` -> `60.0`"]},
    "chain_kernels:rotation_log:constant: `1.0` -> `10.0` #3":
        "1 - cos replaced by 10 - cos scales every axis component by the same factor, which the normalisation "
        "of the axis removes",
    **{f"chain_kernels:rotation_log:boundary: `{a} >= {b}` -> `{a} > {b}`": _PIVOT
       for a, b in (("d0", "d1"), ("d0", "d2"), ("d1", "d2"))},
    **{f"chain_kernels:rotation_log:{d}": _UNIT for d in [
        "drop the write: `a0, a1, a2 = (a0 / norm, a1 / norm, a2 / norm)`", "operator: `a0 / norm` -> `a0 * norm`",
        "operator: `a1 / norm` -> `a1 * norm`", "operator: `a2 / norm` -> `a2 * norm`"]},
    "chain_kernels:rotation_log:boundary: `a0 * v0 + a1 * v1 + a2 * v2 < 0.0` -> `a0 * v0 + a1 * v1 + a2 * v2 <= 0.0`":
        "the sign is free where the antisymmetric part vanishes (an angle of exactly pi): axis * pi and -axis * pi "
        "are the same rotation",
    # robokin/ik/assemble.py
    "assemble:_reason:boundary: `distance > reach` -> `distance >= reach`":
        "a target exactly at the reach bound, to the last bit, gets the note too",
    "assemble:_assemble_single:drop a term: `pick >= 0 and (success or np.isfinite(pos[pick]))` -> `pick >= 0`":
        _FINITE,
    "assemble:_assemble_single:drop a term: `success or np.isfinite(pos[pick])` -> `np.isfinite(pos[pick])`":
        _FINITE,
    "assemble:_assemble_single:constant: `1` -> `2` #2": _ONE_ROW,
    "assemble:_assemble_single:constant: `1` -> `2` #4": _ONE_ROW,
    "assemble:assemble:constant: `1` -> `2` #6": _ONE_ROW,
    "assemble:assemble:drop a term: `N == 1 and (not problem.batched) and (not np.isnan(candidates.x).an...` -> "
    "`not problem.batched and (not np.isnan(candidates.x).any())`": "a target that is not a batch is one target",
    "assemble:assemble:negate: `N == 1` -> `N != 1`": _ROUTE,
    "assemble:assemble:constant: `1` -> `2`": _ROUTE,
    "assemble:assemble:constant: `1` -> `2` #4": _PADDING,
    "assemble:assemble:constant: `1` -> `2` #5": _PADDING,
    # robokin/ik/backends/analytic/_kernel.py: the writer and the duplicate bookkeeping
    "analytic_writer:<module>:constant: `1e-09` -> `1e-08`": _ROOTS,
    "analytic_writer:_one_target:constant: `0` -> `1`":
        "a joint with one copy (cv == 1) skips the window, which would list that one copy and leave the budget "
        "as it was",
    "analytic_writer:_one_target:operator: `budget // cv` -> `budget / cv`":
        "pass 1 uses only the window's count, int(total) or int(budget), and floor(floor(a / b) / c) = "
        "floor(a / (b c)): the float budget gives the same counts joint after joint (pass 2's start of the "
        "window, which a fraction would move, is killed by the copy-budget test)",
    "analytic_writer:_copies:constant: `1e+300` -> `1e+301`": _SENTINEL,
    "analytic_writer:_copies:constant: `1e+300` -> `1e+301` #2": _SENTINEL,
    "analytic_writer:_copies:boundary: `abs(k_lo - k_near) < abs(k_hi - k_near)` -> `abs(k_lo - k_near) <= "
    "abs(k_hi - k_near)`": "of two copies equally near the seed the other is taken; the rule names the nearest",
    "analytic_writer:_one_target:off by one: `range(n)` -> `range(n - 1)` #2":
        "two base solutions of one target that agree in every variable but the last agree in the last too: given "
        "the others the target fixes it (or, position only, the seed does)",
    "analytic_writer:_one_target:operator: `(x[v] - base_x[i, q, v]) / period[v]` -> "
    "`(x[v] - base_x[i, q, v]) * period[v]`": _ROOTS,
    "analytic_writer:_one_target:boundary: `abs(d - round(d)) * period[v] > SAME` -> "
    "`abs(d - round(d)) * period[v] >= SAME`": _ROOTS,
    "analytic_writer:_one_target:operator: `abs(d - round(d)) * period[v]` -> `abs(d - round(d)) / period[v]`": _ROOTS,
    "analytic_writer:_one_target:operator: `d - round(d)` -> `d + round(d)`": _ROOTS,
    "analytic_writer:_one_target:`break` -> `continue`": "the loop goes on after the answer is known: the same answer",
    "analytic_writer:_one_target:`break` -> `continue` #2":
        "the loop goes on after the answer is known: the same answer",
    "analytic_writer:_one_target:operator: `code[s_] + 8 * f` -> `code[s_] - 8 * f`":
        "the writer keeps the branch bits only (code & 7), which a multiple of 8 does not change",
    "analytic_writer:rows_of:boundary: `base_count[i, q] > 0` -> `base_count[i, q] >= 0`":
        "adds the counts of zero-row base solutions: zero",
    "analytic_writer:_write_target:drop a term: `cnt < 0 or (any_good and cnt == 0)` -> `cnt < 0`":
        "a base solution standing for zero rows then reaches the copy loop, which writes zero rows",
}

_BINOPS = {ast.Add: ast.Sub, ast.Sub: ast.Add, ast.Mult: ast.Div, ast.Div: ast.Mult, ast.FloorDiv: ast.Div,
           ast.Mod: ast.FloorDiv, ast.Pow: ast.Mult, ast.BitAnd: ast.BitOr, ast.BitOr: ast.BitAnd,
           ast.RShift: ast.LShift, ast.LShift: ast.RShift}
_BOUNDARY = {ast.Lt: ast.LtE, ast.LtE: ast.Lt, ast.Gt: ast.GtE, ast.GtE: ast.Gt}
_NEGATION = {ast.Lt: ast.GtE, ast.LtE: ast.Gt, ast.Gt: ast.LtE, ast.GtE: ast.Lt, ast.Eq: ast.NotEq,
             ast.NotEq: ast.Eq, ast.Is: ast.IsNot, ast.IsNot: ast.Is, ast.In: ast.NotIn, ast.NotIn: ast.In}
_SYMBOL = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.FloorDiv: "//", ast.Mod: "%", ast.Pow: "**",
           ast.BitAnd: "&", ast.BitOr: "|", ast.RShift: ">>", ast.LShift: "<<", ast.Lt: "<", ast.LtE: "<=",
           ast.Gt: ">", ast.GtE: ">=", ast.Eq: "==", ast.NotEq: "!=", ast.Is: "is", ast.IsNot: "is not",
           ast.In: "in", ast.NotIn: "not in"}


@dataclass(frozen=True)
class Mutant:
    module: str
    function: str
    line: int
    description: str
    start: int        # byte offsets of the replaced span in the source
    end: int
    text: str

    @property
    def key(self) -> str:
        return f"{self.module}:{self.function}:{self.description}"

    def source(self, original: bytes) -> bytes:
        return original[:self.start] + self.text.encode() + original[self.end:]


def _short(node: ast.AST, limit: int = 70) -> str:
    text = ast.unparse(node).replace("\n", " ")
    return text if len(text) <= limit else text[:limit - 3] + "..."


class _Sites(ast.NodeVisitor):
    """Collects the mutants of one module (see the module docstring for the operators)."""

    def __init__(self, module: Module, source: bytes) -> None:
        self.module, self.source = module, source
        self.lines = source.splitlines(keepends=True)
        self.starts = [0]
        for line in self.lines:
            self.starts.append(self.starts[-1] + len(line))
        self.mutants: list[Mutant] = []
        self.function: str | None = None
        self.assigned: set[str] = set()
        self.seen: dict[str, int] = {}
        self.ranges = self._spans()

    def _offset(self, line: int, col: int) -> int:
        return self.starts[line - 1] + col

    def _spans(self) -> dict[str, tuple[int, int]]:
        out = {}
        text = self.source.decode().splitlines()
        for function, first, last in self.module.spans:
            a = next(i for i, t in enumerate(text, 1) if first in t)
            b = next(i for i, t in enumerate(text, 1) if last in t and i >= a)
            out[function] = (a - 1, b)   # the loop header above the first marker
        return out

    def _active(self, node: ast.AST) -> bool:
        if self.function is None:
            return False
        if self.function in self.ranges:
            a, b = self.ranges[self.function]
            return a <= node.lineno <= b
        return self.module.functions is None or self.function in self.module.functions

    def _add(self, node: ast.AST, text: str, description: str) -> None:
        key = f"{self.function}:{description}"
        self.seen[key] = self.seen.get(key, 0) + 1
        if self.seen[key] > 1:
            description += f" #{self.seen[key]}"
        self.mutants.append(Mutant(self.module.name, self.function or "<module>", node.lineno, description,
                                   self._offset(node.lineno, node.col_offset),
                                   self._offset(node.end_lineno, node.end_col_offset), text))

    def _expr(self, old: ast.AST, new: ast.AST, what: str) -> None:
        self._add(old, f"({ast.unparse(new)})", f"{what}: `{_short(old)}` -> `{_short(new)}`")

    # -- structure ---------------------------------------------------------------------------------------------

    def visit_Module(self, node: ast.Module) -> None:
        for stmt in node.body:
            if isinstance(stmt, ast.Assign) and len(stmt.targets) == 1 and isinstance(stmt.targets[0], ast.Name) \
                    and isinstance(stmt.value, ast.Constant) and type(stmt.value.value) in (int, float):
                name = stmt.targets[0].id
                wanted = self.module.constants
                if (wanted is None and self.module.functions is None) or (wanted is not None and name in wanted):
                    self.function = "<module>"
                    self._constant(stmt.value, force=True)
                    self.function = None
            elif isinstance(stmt, ast.FunctionDef):
                self.visit(stmt)

    def visit_FunctionDef(self, node: ast.FunctionDef) -> None:
        outer, outer_assigned = self.function, self.assigned
        self.function = node.name
        self.assigned = {a.arg for a in node.args.args}
        body = node.body
        if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
            body = body[1:]   # the docstring
        for stmt in body:
            self.visit(stmt)
        self.function, self.assigned = outer, outer_assigned

    # -- statements --------------------------------------------------------------------------------------------

    def _drop(self, node: ast.stmt, what: str) -> None:
        if self._active(node):
            self._add(node, "pass", f"drop {what}: `{_short(node)}`")

    def visit_Assign(self, node: ast.Assign) -> None:
        names = {n.id for t in node.targets for n in ast.walk(t) if isinstance(n, ast.Name)
                 and isinstance(n.ctx, ast.Store)}
        writes_element = any(isinstance(n, ast.Subscript) for t in node.targets for n in ast.walk(t))
        if writes_element or (names and names <= self.assigned):
            self._drop(node, "the write")
        self.assigned |= names
        self.generic_visit(node)

    def visit_AnnAssign(self, node: ast.AnnAssign) -> None:
        if node.value is not None:   # the annotation is not behaviour
            self.visit(node.value)

    def visit_AugAssign(self, node: ast.AugAssign) -> None:
        if self._active(node) and type(node.op) in _BINOPS:
            new = copy.deepcopy(node)
            new.op = _BINOPS[type(node.op)]()
            self._add(node, ast.unparse(new), f"operator: `{_short(node)}` -> `{_short(new)}`")
        self._drop(node, "the update")
        self.generic_visit(node)

    def visit_Expr(self, node: ast.Expr) -> None:
        if isinstance(node.value, ast.Call):
            self._drop(node, "the call")
        self.generic_visit(node)

    def visit_For(self, node: ast.For) -> None:
        self.assigned |= {n.id for n in ast.walk(node.target) if isinstance(n, ast.Name)}
        self.generic_visit(node)

    def visit_Break(self, node: ast.Break) -> None:
        if self._active(node):
            self._add(node, "continue", "`break` -> `continue`")

    def visit_Continue(self, node: ast.Continue) -> None:
        if self._active(node):
            self._add(node, "break", "`continue` -> `break`")

    def _condition(self, test: ast.expr) -> None:
        if self._active(test) and isinstance(test, (ast.Name, ast.Subscript, ast.Call, ast.Attribute)):
            self._expr(test, ast.UnaryOp(ast.Not(), copy.deepcopy(test)), "negate")

    def visit_If(self, node: ast.If) -> None:
        self._condition(node.test)
        self.generic_visit(node)

    def visit_While(self, node: ast.While) -> None:
        self._condition(node.test)
        self.generic_visit(node)

    def visit_IfExp(self, node: ast.IfExp) -> None:
        self._condition(node.test)
        self.generic_visit(node)

    def visit_Assert(self, node: ast.Assert) -> None:
        pass   # not behaviour

    # -- expressions -------------------------------------------------------------------------------------------

    def visit_BinOp(self, node: ast.BinOp) -> None:
        if self._active(node) and type(node.op) in _BINOPS:
            new = copy.deepcopy(node)
            new.op = _BINOPS[type(node.op)]()
            self._expr(node, new, "operator")
        self.generic_visit(node)

    def visit_Compare(self, node: ast.Compare) -> None:
        if self._active(node):
            for i, op in enumerate(node.ops):
                for table, what in ((_BOUNDARY, "boundary"), (_NEGATION, "negate")):
                    if type(op) in table:
                        new = copy.deepcopy(node)
                        new.ops[i] = table[type(op)]()
                        self._expr(node, new, what)
        self.generic_visit(node)

    def visit_BoolOp(self, node: ast.BoolOp) -> None:
        if self._active(node):
            new = copy.deepcopy(node)
            new.op = ast.Or() if isinstance(node.op, ast.And) else ast.And()
            self._expr(node, new, "and/or")
            for i in range(len(node.values)):
                rest = [copy.deepcopy(v) for k, v in enumerate(node.values) if k != i]
                new = rest[0] if len(rest) == 1 else ast.BoolOp(copy.deepcopy(node.op), rest)
                self._expr(node, new, "drop a term")
        self.generic_visit(node)

    def visit_UnaryOp(self, node: ast.UnaryOp) -> None:
        if self._active(node) and isinstance(node.op, (ast.Not, ast.USub)):
            self._expr(node, copy.deepcopy(node.operand), "drop the unary operator")
        self.generic_visit(node)

    def visit_Call(self, node: ast.Call) -> None:
        if self._active(node) and isinstance(node.func, ast.Name):
            name = node.func.id
            if name in ("min", "max") and len(node.args) >= 2:
                new = copy.deepcopy(node)
                new.func = ast.Name("max" if name == "min" else "min", ast.Load())
                self._expr(node, new, "min/max")
            if name in ("range", "prange") and 1 <= len(node.args) <= 2:
                ends = [len(node.args) - 1] + ([0] if len(node.args) == 2 else [])
                for k in ends:
                    new = copy.deepcopy(node)
                    shift = ast.Sub() if k == len(node.args) - 1 else ast.Add()
                    new.args[k] = ast.BinOp(new.args[k], shift, ast.Constant(1))
                    self._expr(node, new, "off by one")
        self.generic_visit(node)

    def _constant(self, node: ast.Constant, force: bool = False) -> None:
        if not (force or self._active(node)):
            return
        v = node.value
        if isinstance(v, bool):
            new: object = not v
        elif isinstance(v, int):
            new = v + 1
        elif isinstance(v, float):
            new = v * 10.0 if v != 0.0 else 1.0
        else:
            return
        self._add(node, repr(new), f"constant: `{v!r}` -> `{new!r}`")

    def visit_Constant(self, node: ast.Constant) -> None:
        self._constant(node)


def mutants_of(module: Module) -> tuple[bytes, list[Mutant]]:
    source = (ROOT / module.path).read_bytes()
    sites = _Sites(module, source)
    sites.visit(ast.parse(source))
    return source, sites.mutants


# -- running -----------------------------------------------------------------------------------------------------


def _preload() -> None:
    """What every child needs, imported once in the parent (robokin itself is left to the child)."""
    os.environ["NUMBA_DISABLE_JIT"] = "1"
    import importlib

    for name in ("numpy", "numpy.testing", "scipy.linalg", "scipy.optimize", "scipy.spatial.transform", "numba",
                 "hypothesis", "hypothesis.strategies", "_hypothesis_pytestplugin", "pytest", "lxml.etree", "yaml",
                 "rich.console", "rich.table", "typer", "typer.testing", "xml.etree.ElementTree"):
        try:
            importlib.import_module(name)
        except ImportError:
            pass


#: robokin modules the per-module parent imports before forking the mutants, where that does not import
#: the mutated module (checked in a throwaway child)
_ROBOKIN_PRELOAD = ("robokin", "robokin.errors", "robokin.model", "robokin.io.urdf_reader",
                    "robokin.kinematics.compiled", "robokin.kinematics.fk", "robokin.kinematics.jacobian",
                    "robokin.kinematics._chain_kernels", "robokin.kinematics._tree_kernels", "robokin.ik",
                    "robokin.ik.goals", "robokin.ik.backends.bio_model", "robokin.ik.backends.analytic.detect",
                    "robokin.cli.app")


def _preload_robokin(module: Module) -> list[str]:
    import importlib

    loaded = []
    for name in _ROBOKIN_PRELOAD:
        pid = os.fork()
        if pid == 0:
            try:
                importlib.import_module(name)
                os._exit(1 if module.dotted in sys.modules else 0)
            except BaseException:  # noqa: BLE001
                os._exit(2)
        _, status = os.waitpid(pid, 0)
        if os.waitstatus_to_exitcode(status) == 0:
            importlib.import_module(name)
            loaded.append(name)
    assert module.dotted not in sys.modules
    return loaded


def _child(module: Module, source: bytes | None, tests: tuple[str, ...], report: str) -> int:
    """In the forked child: serve ``source`` for the module, run its tests, write the first failure."""
    import importlib.abc
    import importlib.util

    import pytest
    from hypothesis import settings

    if source is not None:
        path = str(ROOT / module.path)

        class Mutated(importlib.abc.MetaPathFinder, importlib.abc.Loader):
            def find_spec(self, fullname, target_path=None, target=None):  # type: ignore[no-untyped-def]
                if fullname != module.dotted:
                    return None
                return importlib.util.spec_from_file_location(fullname, path, loader=self)

            def create_module(self, spec):  # type: ignore[no-untyped-def]
                return None

            def get_source(self, fullname):  # type: ignore[no-untyped-def]
                return source.decode()

            def get_code(self, fullname):  # type: ignore[no-untyped-def]
                return compile(source, path, "exec")

            def exec_module(self, mod) -> None:  # type: ignore[no-untyped-def]
                exec(self.get_code(mod.__name__), mod.__dict__)

        sys.meta_path.insert(0, Mutated())
        # robokin/_jit.py runs a kernel module interpreted from a copy it executes itself (the loader's
        # get_code): it meets the mutant too; a copy made before the fork would not
        jit = sys.modules.get("robokin._jit")
        if jit is not None:
            jit._interpreted.clear()  # type: ignore[attr-defined]
    settings.register_profile("mutation", derandomize=True, database=None, deadline=None,
                              print_blob=False)
    settings.load_profile("mutation")

    class First:
        def pytest_runtest_logreport(self, report):  # type: ignore[no-untyped-def]
            if report.failed and not os.path.exists(report_path):
                kind = "error"
                if report.longrepr is not None and "AssertionError" in str(report.longrepr)[-4000:]:
                    kind = "assertion"
                with open(report_path, "w") as fh:
                    fh.write(f"{kind} {report.nodeid}")

    report_path = report
    os.chdir(ROOT)
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    # in this process only: pyproject's addopts start xdist workers, fresh interpreters that would import
    # the unmutated module from disk (every mutant would survive)
    return int(pytest.main(["-o", "addopts=", "-p", "no:xdist", "-x", "-q", "--assert=plain", "-p", "no:randomly",
                            "-p", "no:cacheprovider", "-p", "no:anyio", "-p", "no:platformdirs", "-W", "ignore",
                            *tests], plugins=[First()]))


@dataclass
class Outcome:
    mutant: Mutant | None
    status: str          # killed, survived, timeout, baseline-failed
    how: str = ""
    seconds: float = 0.0


def _start(module: Module, source: bytes | None, tests: tuple[str, ...], report: str) -> int:
    pid = os.fork()
    if pid == 0:
        try:
            code = _child(module, source, tests, report)
        except BaseException:  # noqa: BLE001 - a child that cannot run counts as a failed run
            code = 3
        os._exit(code)
    return pid


def run(module: Module, mutants: list[Mutant], original: bytes, jobs: int, limit: float | None,
        log=print, journal: str | None = None) -> tuple[float, list[Outcome]]:  # type: ignore[no-untyped-def]
    """In a per-module parent (forked, with the robokin modules that are safe to share imported): the unmutated
    run (it must pass), then every mutant. Returns (the unmutated run's seconds, outcomes). Each outcome is
    appended to ``journal`` (JSON lines) as it is known, so that a run cut short keeps what it found."""
    work = tempfile.mkdtemp(prefix="robokin-mutation-")
    results = os.path.join(work, "results.json")
    pid = os.fork()
    if pid == 0:
        code = 0
        try:
            _preload_robokin(module)
            baseline, outcomes = _run_all(module, mutants, original, jobs, limit, work, log, journal)
            with open(results, "w") as fh:
                json.dump({"baseline": baseline, "outcomes": [
                    [None if o.mutant is None else mutants.index(o.mutant), o.status, o.how, o.seconds]
                    for o in outcomes]}, fh)
        except BaseException as exc:  # noqa: BLE001 - reported by the parent
            with open(results + ".error", "w") as fh:
                fh.write(repr(exc))
            code = 1
        os._exit(code)
    os.waitpid(pid, 0)
    if not os.path.exists(results):
        error = open(results + ".error").read() if os.path.exists(results + ".error") else "no result"
        return 0.0, [Outcome(None, "baseline-failed", error)]
    with open(results) as fh:
        data = json.load(fh)
    return data["baseline"], [Outcome(None if i is None else mutants[i], status, how, seconds)
                              for i, status, how, seconds in data["outcomes"]]


def _run_all(module: Module, mutants: list[Mutant], original: bytes, jobs: int, limit: float | None, work: str,
             log, journal: str | None = None) -> tuple[float, list[Outcome]]:  # type: ignore[no-untyped-def]
    """Every stage of the tests unmutated, then each mutant stage by stage until one fails."""
    t0 = time.perf_counter()
    for k, stage in enumerate(module.stages):
        report = os.path.join(work, f"baseline{k}")
        _, status = os.waitpid(_start(module, None, stage, report), 0)
        if os.waitstatus_to_exitcode(status) != 0:
            how = open(report).read() if os.path.exists(report) else f"exit {os.waitstatus_to_exitcode(status)}"
            return time.perf_counter() - t0, [Outcome(None, "baseline-failed", how, time.perf_counter() - t0)]
    baseline = time.perf_counter() - t0
    # a canary: the module raising on import must fail the first stage, or the mutants do not reach the tests
    report = os.path.join(work, "canary")
    canary = original + b"\nraise RuntimeError('mutation canary')\n"
    _, status = os.waitpid(_start(module, canary, module.stages[0], report), 0)
    if os.waitstatus_to_exitcode(status) == 0:
        return baseline, [Outcome(None, "baseline-failed", "the canary mutant (the module raising on import) "
                                  "passed the tests: the mutants do not reach them", baseline)]
    limit = limit or max(60.0, 5.0 * baseline)
    outcomes: list[Outcome | None] = [None] * len(mutants)
    spent = [0.0] * len(mutants)
    running: dict[int, tuple[int, int, float, str]] = {}
    todo = [(i, 0) for i in range(len(mutants))]
    done = 0
    logged: set[str] = set()
    while todo or running:
        while todo and len(running) < jobs:
            i, k = todo.pop(0)
            report = os.path.join(work, f"m{i}")
            pid = _start(module, mutants[i].source(original), module.stages[k], report)
            running[pid] = (i, k, time.perf_counter(), report)
        time.sleep(0.02)
        for pid, (i, k, started, report) in list(running.items()):
            elapsed = spent[i] + time.perf_counter() - started
            waited, status = os.waitpid(pid, os.WNOHANG)
            if waited == 0:
                if elapsed > limit:
                    os.kill(pid, signal.SIGKILL)
                    os.waitpid(pid, 0)
                    outcomes[i] = Outcome(mutants[i], "timeout", f"over {limit:.0f} s", elapsed)
                    del running[pid]
                continue
            del running[pid]
            spent[i] = elapsed
            code = os.waitstatus_to_exitcode(status)
            if code != 0:
                how = open(report).read() if os.path.exists(report) else f"exit {code}"
                outcomes[i] = Outcome(mutants[i], "killed", how, elapsed)
            elif k + 1 < len(module.stages):
                todo.insert(0, (i, k + 1))
            else:
                outcomes[i] = Outcome(mutants[i], "survived", "", elapsed)
        finished = sum(o is not None for o in outcomes)
        if finished != done and journal:
            with open(journal, "a") as fh:
                for o in outcomes:
                    if o is not None and o.mutant.key not in logged:
                        logged.add(o.mutant.key)
                        fh.write(json.dumps({"module": module.name, "key": o.mutant.key, "line": o.mutant.line,
                                             "status": o.status, "how": o.how, "seconds": round(o.seconds, 1)})
                                 + "\n")
        if finished != done:
            done = finished
            if done % 25 == 0 or done == len(mutants):
                log(f"  {module.name}: {done}/{len(mutants)}")
    return baseline, [o for o in outcomes if o is not None]


def summarize(module: Module, baseline: float, outcomes: list[Outcome], log=print) -> float | None:  # type: ignore[no-untyped-def]
    if outcomes and outcomes[0].status == "baseline-failed":
        log(f"{module.name}: the unmutated tests fail ({outcomes[0].how}); no mutant run")
        return None
    killed = [o for o in outcomes if o.status in ("killed", "timeout")]
    survivors = [o for o in outcomes if o.status == "survived"]
    equivalent = [o for o in survivors if o.mutant.key in EQUIVALENT]
    live = [o for o in survivors if o.mutant.key not in EQUIVALENT]
    by_error = sum(1 for o in killed if o.how.startswith("error"))
    timeouts = sum(1 for o in killed if o.status == "timeout")
    counted = len(outcomes) - len(equivalent)
    rate = 100.0 * len(killed) / counted if counted else 100.0
    log(f"{module.name} ({module.path}): {len(outcomes)} mutants, {len(killed)} killed ({by_error} by an exception, "
        f"{timeouts} by the time limit), {len(equivalent)} equivalent, {len(live)} survived: "
        f"{rate:.1f} % killed of the non-equivalent ({100.0 * len(killed) / max(len(outcomes), 1):.1f} % of all); "
        f"tests {baseline:.1f} s unmutated")
    for o in live:
        log(f"  SURVIVED line {o.mutant.line}: {o.mutant.key}")
    for o in equivalent:
        log(f"  equivalent line {o.mutant.line}: {o.mutant.key}  ({EQUIVALENT[o.mutant.key]})")
    return rate


def _journal_outcomes(journal: str | None, name: str, mutants: list[Mutant]) -> list[Outcome]:
    """The outcomes a journal holds for this module's mutants (the last line of each key wins)."""
    if not journal or not os.path.exists(journal):
        return []
    by_key = {m.key: m for m in mutants}
    found: dict[str, Outcome] = {}
    with open(journal) as fh:
        for line in fh:
            row = json.loads(line)
            if row["module"] == name and row["key"] in by_key:
                found[row["key"]] = Outcome(by_key[row["key"]], row["status"], row["how"], row["seconds"])
    return list(found.values())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("modules", nargs="*", help=f"modules to mutate: {', '.join(MODULES)} (default: all)")
    parser.add_argument("--list", action="store_true", help="print the mutants and exit")
    parser.add_argument("--jobs", type=int, default=1, help="mutants run at once (default 1)")
    parser.add_argument("--target", type=float, default=90.0, help="kill rate [%%] each module must reach")
    parser.add_argument("--limit", type=float, default=None, help="seconds per mutant (default 5x the unmutated run)")
    parser.add_argument("--only", default=None, help="run only mutants whose key contains this text")
    parser.add_argument("--verbose", action="store_true", help="print every mutant's outcome")
    parser.add_argument("--journal", default=None,
                        help="append each outcome to this file (JSON lines) as it is known")
    parser.add_argument("--resume", action="store_true",
                        help="with --journal: run only the mutants the journal does not hold, and count those it does")
    args = parser.parse_args(argv)
    unknown = [n for n in args.modules if n not in MODULES]
    if unknown:
        parser.error(f"unknown module(s) {', '.join(unknown)}; known: {', '.join(MODULES)}")
    names = args.modules or list(MODULES)
    if args.list:
        for name in names:
            _, mutants = mutants_of(MODULES[name])
            print(f"{name}: {len(mutants)} mutants")
            for m in mutants:
                print(f"  line {m.line}: {m.key}")
        return 0
    _preload()
    print(f"robokin mutation run, {time.strftime('%Y-%m-%d')}, {args.jobs} job(s), NUMBA_DISABLE_JIT=1, load "
          f"{os.getloadavg()[0]:.1f}", flush=True)
    failed = False
    summaries = []
    for name in names:
        module = MODULES[name]
        original, mutants = mutants_of(module)
        if args.only:
            mutants = [m for m in mutants if args.only in m.key]
        known = _journal_outcomes(args.journal, name, mutants) if args.resume else []
        done = {o.mutant.key for o in known}
        started = time.perf_counter()
        print(f"{name}: {len(mutants)} mutants, {len(done)} from the journal ...", flush=True)
        todo = [m for m in mutants if m.key not in done]
        baseline, outcomes = run(module, todo, original, args.jobs, args.limit,
                                 log=lambda s: print(s, flush=True), journal=args.journal)
        if outcomes and outcomes[0].status != "baseline-failed":
            outcomes = sorted(known + outcomes, key=lambda o: mutants.index(o.mutant))
        lines: list[str] = []
        rate = summarize(module, baseline, outcomes, log=lines.append)
        if args.verbose:
            lines += [f"  {o.status} {o.seconds:.1f} s line {o.mutant.line}: {o.mutant.key}: {o.how}"
                      for o in outcomes if o.mutant is not None]
        lines.append(f"  ({time.perf_counter() - started:.0f} s)")
        print("\n".join(lines), flush=True)
        summaries.append(lines[0])
        failed |= rate is None or rate < args.target
    print("\nsummary:\n" + "\n".join(summaries))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
