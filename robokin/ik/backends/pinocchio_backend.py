"""``pinocchio``: Pinocchio's kinematics (``pin`` on PyPI) behind robokin's interface.

The chain's FK and frame Jacobian come from Pinocchio, the iteration is Pinocchio's documented
closed-loop IK (CLIK): the SE(3) error ``log6(T_tip^-1 T_target)``, its Jacobian through ``Jlog6``,
a damped least-squares step, ``integrate``; here with a full step, clamping to the limits, and the
same seeding and restarts as robokin's own backends. Joints off the chain stay at the seed.

It reads the model from the robot's URDF text, so it needs a URDF-representable chain of revolute,
continuous and prismatic joints without mimic joints (Pinocchio's URDF reader has no mimic).
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

import numpy as np

from ..backend import Backend

if TYPE_CHECKING:
    from ..problem import IKProblem

__all__ = ["PinocchioBackend"]

_DAMPING = 1e-6
_ITERATIONS = 60


class _Model:
    """Pinocchio's model of the robot with the map from robokin's variables to Pinocchio's q."""

    def __init__(self, problem: IKProblem) -> None:
        import pinocchio as pin

        from ...io.urdf_writer import urdf_from_robot

        robot = problem.robot
        text = robot.source_text if robot.source_format == "urdf" and robot.source_text else urdf_from_robot(robot)
        self.pin = pin
        self.model = pin.buildModelFromXML(text)
        self.data = self.model.createData()
        self.tip = self.model.getFrameId(problem.tip)
        self.base = self.model.getFrameId(problem.base)
        self.slots: list[tuple[int, int, int]] = []   # (robot variable, idx_q, nq) per robot variable
        for v, name in enumerate(problem.compiled.joint_names):
            jid = self.model.getJointId(name)
            joint = self.model.joints[jid]
            self.slots.append((v, joint.idx_q, joint.nq))
        chain_vars = set(problem.chain.variables.tolist())
        self.chain_v = [self.model.joints[self.model.getJointId(problem.compiled.joint_names[v])].idx_v
                        for v in problem.chain.variables]
        self.chain = [s for s in self.slots if s[0] in chain_vars]

    def to_pin(self, q: np.ndarray) -> np.ndarray:
        out = self.pin.neutral(self.model)
        for v, iq, nq in self.slots:
            if nq == 2:  # a continuous joint: (cos, sin)
                out[iq], out[iq + 1] = np.cos(q[v]), np.sin(q[v])
            else:
                out[iq] = q[v]
        return out

    def from_pin(self, qp: np.ndarray, q: np.ndarray) -> np.ndarray:
        q = q.copy()
        for v, iq, nq in self.slots:
            q[v] = np.arctan2(qp[iq + 1], qp[iq]) if nq == 2 else qp[iq]
        return q


class PinocchioBackend(Backend):
    """Pinocchio's FK and frame Jacobians in a CLIK loop with restarts."""

    name = "pinocchio"
    kind = "numeric"
    description = ("Pinocchio's kinematics in a damped least-squares CLIK loop with restarts (a third-party library "
                   "behind the same interface)")
    capabilities = frozenset({"pose", "position"})
    requires = ("pinocchio",)
    install = 'pip install "robokin[pinocchio]"'

    def __init__(self) -> None:
        self._models: dict[tuple[int, str, str], _Model] = {}

    def applies(self, problem: IKProblem) -> str | None:
        reason = super().applies(problem)
        if reason:
            return reason
        joints = {link.joint.name: link.joint for link in problem.compiled.links if link.joint is not None}
        for name in problem.chain.joints:
            joint = joints[name]
            if joint.mimic is not None:
                return f"Pinocchio's URDF reader has no mimic joints ({name!r} is one)"
            if joint.type not in ("revolute", "continuous", "prismatic"):
                return f"the chain has a {joint.type} joint ({name!r})"
        return None

    def _model(self, problem: IKProblem) -> _Model:
        key = (id(problem.robot), problem.base, problem.tip)
        if key not in self._models:
            self._models[key] = _Model(problem)
        return self._models[key]

    def solve_one(self, problem: IKProblem, i: int) -> tuple[np.ndarray, int, int]:
        m = self._model(problem)
        pin = m.pin
        SE3 = pin.SE3
        T_target = SE3(problem.R_target[i], problem.p_target[i])
        seed_full = problem.seed[i].copy()
        ch = problem.chain
        seed_full[ch.variables] = np.clip(seed_full[ch.variables], problem.lower, problem.upper)
        lo_s, hi_s = problem.sample_bounds()
        best: tuple[float, Any] = (np.inf, seed_full[ch.variables])
        iterations = 0
        deadline = time.perf_counter() + problem.timeout
        for attempt in range(problem.max_attempts):
            q = seed_full.copy()
            if attempt > 0:
                u = np.array([problem.kernels.call("robokin.ik._kernel", "uniform01", problem.random_state,
                                                   problem.target_keys[i], attempt, k) for k in range(ch.n)])
                q[ch.variables] = np.where(lo_s < hi_s, lo_s + (hi_s - lo_s) * u, seed_full[ch.variables])
            for _ in range(_ITERATIONS):
                qp = m.to_pin(q)
                pin.framesForwardKinematics(m.model, m.data, qp)
                oMb, oMt = m.data.oMf[m.base], m.data.oMf[m.tip]
                bMt = oMb.actInv(oMt)
                tMd = bMt.actInv(T_target)
                if problem.position_only:  # the target's origin in the tip frame
                    err = bMt.rotation.T @ (T_target.translation - bMt.translation)
                    ep, er = float(np.linalg.norm(err)), 0.0
                else:
                    err = pin.log6(tMd).vector
                    ep, er = float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))
                score = ep / problem.tol_pos + er / problem.tol_rot
                if score < best[0]:
                    best = (score, q[ch.variables].copy())
                if ep <= 0.5 * problem.tol_pos and er <= 0.5 * problem.tol_rot:
                    return q[ch.variables][None, :], iterations, attempt
                iterations += 1
                J_tip = pin.computeFrameJacobian(m.model, m.data, qp, m.tip, pin.LOCAL)
                J_base = pin.computeFrameJacobian(m.model, m.data, qp, m.base, pin.LOCAL)
                # relative twist of the tip w.r.t. the base, in the tip frame
                J = J_tip - bMt.inverse().action @ J_base
                J = (J[:3] if problem.position_only else pin.Jlog6(tMd.inverse()) @ J)[:, m.chain_v]
                step = J.T @ np.linalg.solve(J @ J.T + _DAMPING * np.eye(J.shape[0]), err)
                q[ch.variables] = np.clip(q[ch.variables] + step, problem.lower, problem.upper)
            if time.perf_counter() > deadline:
                break
        return best[1][None, :], iterations, problem.max_attempts - 1
