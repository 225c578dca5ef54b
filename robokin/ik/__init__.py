"""Inverse kinematics: one interface, pluggable backends, answers verified by robokin's own FK.

``robokin.ik(robot, T_target, tip=...)`` builds an :class:`IKProblem`, asks a backend for candidate
configurations and returns an :class:`IKResult` (or :class:`IKBatchResult` for N targets) whose
every solution lies within the joint limits and whose errors were recomputed by robokin's FK.

Backends by name (``available_solvers()``): ``lm``, ``newton``, ``trac``, ``pinocchio``, and those
that other packages register through the entry-point group ``robokin.ik_solvers``.
"""

from __future__ import annotations

import sys
import types
from typing import Any

from .backend import Backend, Candidates, StepBackend
from .problem import DEFAULTS, IKProblem, IKTargetError, build_problem
from .registry import SolverEntry, get_backend, register, solver_entries, unregister
from .result import IKBatchResult, IKResult
from .solve import ik

__all__ = ["ik", "IKProblem", "IKResult", "IKBatchResult", "IKTargetError", "build_problem", "DEFAULTS",
           "Backend", "StepBackend", "Candidates", "register", "unregister", "get_backend", "available_solvers",
           "SolverEntry"]


def available_solvers() -> list[SolverEntry]:
    """Every registered backend (built-ins, then plugins), with ``available`` and ``install``."""
    return solver_entries()


class _CallableModule(types.ModuleType):
    """``robokin.ik`` is this package and also the function: ``robokin.ik(robot, T, tip=...)``."""

    def __call__(self, robot: Any, target: Any = None, **options: Any) -> IKResult | IKBatchResult:
        return ik(robot, target, **options)


sys.modules[__name__].__class__ = _CallableModule
