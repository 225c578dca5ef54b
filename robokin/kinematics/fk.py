"""Forward kinematics: the pose of every link, or of one, for one or N configurations."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError, UnknownNameError
from .transforms import invert_transform

if TYPE_CHECKING:
    from ..model import Robot
    from .compiled import CompiledRobot

__all__ = ["fk", "link_poses", "as_configuration", "use_kernel", "kernel_poses", "KERNEL_BATCH", "KERNEL_LINKS"]

_BOTTOM = (0.0, 0.0, 0.0, 1.0)
#: configurations per pass of the batched code: (N,) temporaries of 16 KiB stay in L1/L2 cache
_CHUNK = 4096


def as_configuration(cr: CompiledRobot, q: Any) -> np.ndarray:
    """q as a float array of shape (dof,) or (N, dof).

    Accepts None (all zeros), a sequence or array, or a mapping joint-variable name -> value
    (variables not given are 0).
    """
    if q is None:
        return np.zeros(cr.dof)
    if isinstance(q, Mapping):
        out = np.zeros(cr.dof)
        index = {n: i for i, n in enumerate(cr.joint_names)}
        for name, value in q.items():
            if name not in index:
                raise UnknownNameError("joint variable", name, cr.joint_names)
            out[index[name]] = float(value)
        return out
    arr = np.asarray(q, dtype=float)
    if arr.ndim not in (1, 2) or arr.shape[-1] != cr.dof:
        raise ModelError(f"q has shape {arr.shape}; robot {cr.name!r} has {cr.dof} joint variables "
                         f"({', '.join(cr.joint_names)}), so q must be ({cr.dof},) or (N, {cr.dof})")
    if not np.all(np.isfinite(arr)):
        raise ModelError("q holds a value that is not finite")
    return arr


def _index(cr: CompiledRobot, link: str) -> int:
    try:
        return cr.link_index[link]
    except KeyError:
        raise UnknownNameError("link", link, cr.link_index) from None


#: configurations from which a batch runs on the compiled kernel: at 2,048 Panda configurations the
#: generated code takes about 2 ms and the kernel under half of it; a process pays numba's import and
#: the kernel's loading (about 0.5 s; compiling it, once per installation, 10-20 s) on the first such
#: call only, and a smaller batch never pays it
KERNEL_BATCH = 2_048
#: links from which FK runs on the tree kernel (generated code grows with the tree): compiled for a
#: batch, interpreted for one configuration (no compile for a one-off query of a huge tree)
KERNEL_LINKS = 1_000
#: batches up to this size run on the calling thread (waking the thread pool costs more)
_SERIAL_UP_TO = 256


def use_kernel(cr: CompiledRobot, n: int | None) -> bool:
    """Whether FK of ``n`` configurations (None: one) runs on the tree kernel rather than the
    generated code: for trees of KERNEL_LINKS links and more, and for batches of KERNEL_BATCH
    configurations and more. The choice depends on the inputs alone (the robot and the shape of
    q), never on what the process has loaded, so the same call gives the same bits every time."""
    if len(cr.links) >= KERNEL_LINKS:
        return True
    return n is not None and n >= KERNEL_BATCH


def kernel_plan(cr: CompiledRobot, targets: tuple[int, ...] | None) -> tuple[np.ndarray, np.ndarray]:
    """(target link indices, the links the kernel must compute for them: their ancestries in
    order, the root left out), cached per robot."""
    key = ("kernel targets", targets)
    cached = cr._functions.get(key)
    if cached is None:
        if targets is None:
            index = np.arange(len(cr.links), dtype=np.int64)
            needed = index[1:]
        else:
            index = np.array(targets, dtype=np.int64)
            needed = np.array([i for i in cr.ancestry(targets) if i > 0], dtype=np.int64)
        cached = cr._functions[key] = (index, needed)
    return cached


def kernel_poses(cr: CompiledRobot, q: np.ndarray, targets: tuple[int, ...] | None) -> np.ndarray:
    """T_world_link by the tree kernel: (K, 4, 4) for q (dof,), (K, N, 4, 4) for q (N, dof).

    One configuration runs the kernel interpreted (no compile; the same bits as compiled, see
    :mod:`robokin._jit`), a batch compiled."""
    from .._jit import KernelRun

    index, needed = kernel_plan(cr, targets)
    args = cr.arrays().kernel_args()
    if q.ndim == 1:
        out = np.empty((len(index), 4, 4))
        KernelRun(False).call(_TREE, "tree_fk_one", np.ascontiguousarray(q, dtype=float), *args, index, needed, out)
        return out
    out = np.empty((len(index), q.shape[0], 4, 4))
    from ._tree_kernels import block_count

    KernelRun(True).call_ranges(_TREE, "tree_fk_blocks", block_count(q.shape[0]),
                                np.ascontiguousarray(q, dtype=float), *args, index, needed, out,
                                grain=_SERIAL_UP_TO // 64)
    return out


_TREE = "robokin.kinematics._tree_kernels"


def _world_poses(cr: CompiledRobot, q: np.ndarray, targets: tuple[int, ...] | None,
                 compiled: bool | None = None) -> np.ndarray:
    """T_world_link for the targets: shape (L, 4, 4) for q (dof,), (L, N, 4, 4) for q (N, dof).

    Generated straight-line code, or the compiled kernel (see :func:`use_kernel`). The batched
    generated result is a view of an entry-major buffer (each matrix entry contiguous over N),
    which is how the generated code writes it fastest.
    """
    if compiled or (compiled is None and use_kernel(cr, None if q.ndim == 1 else q.shape[0])):
        return kernel_poses(cr, q, targets)
    if q.ndim == 1:
        rows = cr.function(targets, batch=False)(q.tolist())
        return np.array([r + _BOTTOM for r in rows]).reshape(len(rows), 4, 4)
    return batch_rows(cr, q, targets)[0].reshape(-1, 4, 4, q.shape[0]).transpose(0, 3, 1, 2)


def link_poses(cr: CompiledRobot, q: np.ndarray, links: tuple[int, ...]) -> np.ndarray:
    """T_root_link of the links ``links`` (indices into ``cr.links``) as one array: shape
    (L, 4, 4) for q (dof,), (L, N, 4, 4) for q (N, dof); the same code as :func:`fk` without its
    dictionary (for callers that want a few links of many configurations, or one fast)."""
    return _world_poses(cr, q, links)


def batch_rows(cr: CompiledRobot, q: np.ndarray, targets: tuple[int, ...] | None,
               motions: bool = False) -> tuple[np.ndarray, Any]:
    """Run the batched generated FK: (rows, 16, N) with each link row a row-major 4x4 (motion
    rows, with ``motions``, hold axis and point in entries 0..5), and the function used."""
    fn = cr.function(targets, batch=True, motions=motions)
    count = (len(cr.links) if targets is None else len(targets)) + (len(fn.motion_indices) if motions else 0)
    n = q.shape[0]
    out = np.empty((count, 16, n))
    out[:, 12:15] = 0.0
    out[:, 15] = 1.0
    qT = np.ascontiguousarray(q.T)
    for start in range(0, n, _CHUNK):  # chunks keep the generated code's temporaries in cache
        fn(qT[:, start:start + _CHUNK], out[:, :, start:start + _CHUNK])
    return out, fn


def fk(robot: Robot | CompiledRobot, q: Any = None, link: str | None = None,
       base: str | None = None, compiled: bool | None = None) -> np.ndarray | dict[str, np.ndarray]:
    """Poses of links, T_base_link.

    Args:
        robot: a Robot (compiled on first use) or a CompiledRobot.
        q: joint variables in ``robot.joint_names`` order, shape (dof,) or (N, dof) [rad, m];
            a mapping name -> value; or None for the zero configuration.
        link: one link name; None for every link of the tree.
        base: the frame the poses are expressed in; None for the root link.
        compiled: True for the tree kernel, False for the generated code, None to choose from
            the inputs (:func:`use_kernel`: the kernel for trees of 1,000 links and more and for
            batches of 2,048 configurations and more).

    Returns:
        For ``link``: T_base_link, shape (4, 4), or (N, 4, 4) for batched q.
        Without ``link``: a dict link name -> that array, in tree order.

    The maths: T_world_child = T_world_parent @ T_origin @ M_1(q) ... M_k(q) per joint (see
    :mod:`robokin.kinematics.compiled`), computed by generated straight-line code.
    """
    cr = robot.compiled if hasattr(robot, "compiled") else robot  # type: ignore[union-attr]
    q = as_configuration(cr, q)
    if link is not None:
        targets: tuple[int, ...] | None = (_index(cr, link),)
    else:
        targets = None
    base_index = _index(cr, base) if base is not None else 0
    if base_index != 0 and targets is not None:
        targets = (*targets, base_index)
    poses = _world_poses(cr, q, targets, compiled)
    if base_index != 0:
        T_base_world = invert_transform(poses[-1] if targets is not None else poses[base_index])
        poses = np.matmul(T_base_world, poses)
    if link is not None:
        return poses[0]
    return {name: poses[i] for i, name in enumerate(cr.link_names)}
