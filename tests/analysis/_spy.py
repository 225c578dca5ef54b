"""A task for the cluster tests: what a worker sees of the shared robot (imported by the workers)."""

from __future__ import annotations

import os
import threading


def what_the_worker_sees(robot, task):  # type: ignore[no-untyped-def]
    """(process id, thread id, id of the robot object, whether it was compiled before this task)."""
    compiled_before = "compiled" in vars(robot)
    robot.compiled  # noqa: B018  (compile on first use, cached on the object)
    return os.getpid(), threading.get_ident(), id(robot), compiled_before, task
