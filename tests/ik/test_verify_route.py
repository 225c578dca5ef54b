"""Which form of the kernels the verification runs (robokin/ik/verify.py): one target's few candidates
interpreted (a single query needs no compiled code), many candidates (every copy of every solution, a
batch) compiled, where the machine code pays for itself. Both forms give the same bits
(test_kernel_forms.py); this pins the choice."""

from __future__ import annotations

import numpy as np

import robokin
from robokin import _jit
from robokin.ik.verify import _SERIAL_UP_TO

from ._guarantee_cases import CASES, robot
from ._proposing import NAME


def _escalations(monkeypatch, propose, count: int) -> tuple[list, robokin.IKResult]:  # type: ignore[no-untyped-def]
    """The form each escalation found (None: not yet decided; True once the process has spent enough time in
    interpreted kernels), verifying ``count`` copies of one candidate."""
    calls: list = []
    real = _jit.KernelRun.escalate

    def spy(self):  # type: ignore[no-untyped-def]
        calls.append(self.compiled)
        real(self)

    monkeypatch.setattr(_jit.KernelRun, "escalate", spy)
    case = CASES["puma"][0]
    propose.proposals = np.array([case.x] * count)
    res = robokin.ik(robot("puma"), case.target(), tip=case.tip, solver=NAME)
    return calls, res


def test_a_few_candidates_are_verified_without_compiled_code(monkeypatch, propose) -> None:  # type: ignore[no-untyped-def]
    calls, res = _escalations(monkeypatch, propose, _SERIAL_UP_TO)
    assert res.success and calls == []


def test_many_candidates_are_verified_by_the_compiled_kernel(monkeypatch, propose) -> None:  # type: ignore[no-untyped-def]
    calls, res = _escalations(monkeypatch, propose, _SERIAL_UP_TO + 1)
    assert res.success and len(calls) == 1
