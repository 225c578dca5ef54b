"""The batch kernels' serial and parallel variants as the tests name them, in one place.

Most guarantee tests go through robokin's public functions (robokin.ik, robot.fk, verify). The few that
must force or call one variant of a batch kernel (the verification's serial and parallel checks, the
all-links tree FK, the analytic backend's solution writer) do it through this module only, so that a
change of how robokin runs a batch in parallel (prange today) is adapted here and nowhere else.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

#: how a batch's verification path is forced: (the candidate count up to which verify checks on the calling
#: thread, the kernel of robokin/ik/_verify_kernel.py that must then run); add a path when verify gets one
VERIFY_PATHS = {"serial": (10**9, "check_serial"), "parallel": (0, "check_parallel")}


def _spy(monkeypatch, module, names) -> list[str]:  # type: ignore[no-untyped-def]
    """Wrap module.<name> for each name so that its calls are recorded (by name) in the returned list."""
    calls: list[str] = []
    for name in names:
        real = getattr(module, name)

        def wrapped(*args, _real=real, _name=name):  # type: ignore[no-untyped-def]
            calls.append(_name)
            return _real(*args)

        monkeypatch.setattr(module, name, wrapped)
    return calls


def force_verify_path(monkeypatch, path: str) -> Callable[[], None]:  # type: ignore[no-untyped-def]
    """Make every batch verification of the test take ``path`` (a key of VERIFY_PATHS); the returned
    function asserts that it did (and that no other path ran)."""
    from robokin.ik import _verify_kernel as VK
    from robokin.ik import verify

    threshold, name = VERIFY_PATHS[path]
    monkeypatch.setattr(verify, "_SERIAL_UP_TO", threshold)
    calls = _spy(monkeypatch, VK, sorted({n for _, n in VERIFY_PATHS.values()}))

    def ran_it() -> None:
        assert calls and set(calls) == {name}, f"forced {name}, ran {calls}"

    return ran_it


def tree_fk_serial(Q: np.ndarray, args: tuple, index: np.ndarray, needed: np.ndarray, out: np.ndarray) -> None:
    """The all-links tree FK kernel on the calling thread: out (K, N, 4, 4) for Q (N, dof), ``args`` the
    robot's ``compiled.arrays().kernel_args()``, index/needed from ``kinematics.fk.kernel_plan``."""
    from robokin.kinematics import _tree_kernels as TK

    TK.tree_fk_serial(Q, *args, index, needed, out)


def tree_fk_parallel(Q: np.ndarray, args: tuple, index: np.ndarray, needed: np.ndarray, out: np.ndarray) -> None:
    """The same over the batch in parallel."""
    from robokin.kinematics import _tree_kernels as TK

    TK.tree_fk_batch(Q, *args, index, needed, out)


def analytic_writer(batch: bool) -> Callable[..., Any]:
    """The analytic backend's pass 2 (the solution writer): the batch's (parallel over targets) or the one
    for one target, called (lower, upper, period, base_x, base_code, base_count, out_x, out_code)."""
    from robokin.ik.backends.analytic import _kernel as AK

    return AK.write_solutions if batch else AK.write_solutions_one
