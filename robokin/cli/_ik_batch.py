"""Batched ``robokin ik --input poses.csv|.npy|.jsonl --output q.csv|q.jsonl``.

One target a row: 16 matrix entries (row-major T_base_tip), or x y z roll pitch yaw, or x y z
qx qy qz qw, or x y z (position only). The output has one row per target with its success flag
and verified errors, in radians and metres; it is written atomically.
"""

from __future__ import annotations

import csv
import io
import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ParseError
from ._common import UsageError

if TYPE_CHECKING:
    from ..model import Robot

CHUNK = 5_000
_WIDTHS = {16: "matrix", 6: "x y z roll pitch yaw", 7: "x y z qx qy qz qw", 3: "x y z"}


def _rows_from_jsonl(path: Path, text: str) -> list[list[float]]:
    rows = []
    for line_no, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as exc:
            raise ParseError(f"not JSON: {exc.msg}", str(path), line_no, exc.colno) from None
        if isinstance(obj, list):
            row = obj
        elif isinstance(obj, dict) and "matrix" in obj:
            row = [v for r in obj["matrix"] for v in r]
        elif isinstance(obj, dict) and "xyz" in obj:
            row = [*obj["xyz"], *obj.get("rpy", obj.get("quat_xyzw", []))]
        else:
            raise ParseError('expected a list of numbers or an object with "matrix", or "xyz" and "rpy" or '
                             '"quat_xyzw"', str(path), line_no)
        try:
            rows.append([float(v) for v in row])
        except (TypeError, ValueError):
            raise ParseError("a value is not a number", str(path), line_no) from None
    return rows


def _rows_from_csv(path: Path, text: str) -> list[list[float]]:
    rows = []
    for line_no, row in enumerate(csv.reader(text.splitlines()), 1):
        cells = [c.strip() for c in row if c.strip()]
        if not cells:
            continue
        try:
            rows.append([float(c) for c in cells])
        except ValueError:
            if not rows and line_no == 1:
                continue  # a header
            raise ParseError(f"{cells!r} holds a value that is not a number", str(path), line_no) from None
    return rows


def read_targets(path: Path, deg: bool) -> tuple[np.ndarray, bool]:
    """(T (N, 4, 4), position_only) from a targets file."""
    from ..kinematics.transforms import matrix_from_quat_xyzw, matrix_from_xyz_rpy

    if path.suffix == ".npy":
        try:
            A = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as exc:
            raise ParseError(f"cannot read targets: {exc}", str(path)) from None
        A = np.asarray(A, dtype=float)
        A = A.reshape(len(A), -1) if A.ndim == 3 else np.atleast_2d(A)
    elif path.suffix in (".csv", ".jsonl", ".json"):
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise ParseError(f"cannot read targets: {exc}", str(path)) from None
        rows = _rows_from_csv(path, text) if path.suffix == ".csv" else _rows_from_jsonl(path, text)
        widths = {len(r) for r in rows}
        if len(widths) > 1:
            line = next(i for i, r in enumerate(rows, 1) if len(r) != len(rows[0]))
            raise ParseError(f"rows have different numbers of values ({sorted(widths)}); the first row has "
                             f"{len(rows[0])} and target {line} has {len(rows[line - 1])}", str(path))
        A = np.array(rows, dtype=float).reshape(len(rows), -1)
    else:
        raise UsageError(f"--input {path}: expected a .csv, .npy or .jsonl file")
    if A.shape[0] == 0:
        raise ParseError("no targets in the file", str(path))
    width = A.shape[1]
    if width not in _WIDTHS:
        raise ParseError(f"{width} values a row; expected 16 (matrix), 6 (x y z roll pitch yaw), 7 (x y z qx qy qz "
                         "qw) or 3 (x y z)", str(path))
    bad = np.argwhere(~np.isfinite(A))
    if len(bad):
        raise ParseError(f"target {bad[0][0] + 1}: a value is not finite", str(path))
    if width == 16:
        return A.reshape(-1, 4, 4), False
    T = np.broadcast_to(np.eye(4), (len(A), 4, 4)).copy()
    T[:, :3, 3] = A[:, :3]
    if width == 6:
        rpy = np.radians(A[:, 3:]) if deg else A[:, 3:]
        T[:, :3, :3] = [matrix_from_xyz_rpy((0, 0, 0), r)[:3, :3] for r in rpy]
    elif width == 7:
        norms = np.linalg.norm(A[:, 3:], axis=1)
        if np.any(norms == 0):
            raise ParseError(f"target {int(np.argmax(norms == 0)) + 1}: a zero quaternion", str(path))
        T[:, :3, :3] = [matrix_from_quat_xyzw(tuple(qq / nn)) for qq, nn in zip(A[:, 3:], norms)]
    return T, width == 3


def solve_chunk(robot: Robot, kwargs: dict[str, Any], T: np.ndarray) -> Any:
    """One chunk of targets: the task run locally or on a Dask worker."""
    import robokin

    return robokin.ik(robot, T, **kwargs)


def run_batch(robot: Robot, input: Path | None, output: Path | None, *, tip: str, base: str | None, solver: str,
              seed: np.ndarray | None, deg: bool, all_solutions: bool, client: Any = None, **options: Any) -> None:
    """Solve every target of ``input`` and write ``output`` (JSON lines on stdout without it);
    the chunks run on ``client`` (a ``distributed.Client``) when one is given."""
    from ..analysis.distributed import map_ordered

    if input is None:
        raise UsageError("--output needs --input with the targets")
    kind = "jsonl" if output is None or output.suffix in (".jsonl", ".json") else output.suffix.lstrip(".")
    if kind not in ("jsonl", "csv"):
        raise UsageError(f"--output {output}: expected a .jsonl or .csv file")
    T, position_only = read_targets(input, deg)
    solved = 0
    buffer = io.StringIO() if output is not None else sys.stdout
    writer = csv.writer(buffer, lineterminator="\n") if kind == "csv" else None
    names: tuple[str, ...] = ()
    kwargs = dict(tip=tip, base=base, solver=solver, seed=seed, position_only=position_only,
                  all_solutions=all_solutions, **options)
    starts = range(0, len(T), CHUNK)
    results = map_ordered(solve_chunk, (T[i:i + CHUNK] for i in starts), client=client, shared=(robot, kwargs))
    for start, res in zip(_progress(starts, len(T)), results):
        chunk = T[start:start + CHUNK]
        index = {n: i for i, n in enumerate(res.joint_names)}
        cols = [index[n] for n in res.chain_joints]
        if writer is not None and start == 0:
            names = res.chain_joints
            writer.writerow(["row", "solution", "success", *names, "position_error", "rotation_error"])
        solved += int(np.sum(res.success))
        for i in range(len(chunk)):
            row = start + i
            one = res[i]
            if writer is not None:
                if not one.success:
                    writer.writerow([row, 0, 0, *[repr(float(v)) for v in one.q[cols]],
                                     repr(one.position_error), repr(one.rotation_error)])
                for k, q in enumerate(one.solutions):
                    writer.writerow([row, k, 1, *[repr(float(v)) for v in q[cols]],
                                     repr(float(one.solution_errors[k, 0])), repr(float(one.solution_errors[k, 1]))])
                continue
            item: dict[str, Any] = {"row": row, "success": one.success,
                                    "joints": {n: float(one.q[index[n]]) for n in res.chain_joints},
                                    "position_error": _finite(one.position_error),
                                    "rotation_error": _finite(one.rotation_error)}
            if all_solutions:
                item["solutions"] = [{n: float(q[index[n]]) for n in res.chain_joints} for q in one.solutions]
            if not one.success:
                item["reason"] = one.reason
            buffer.write(json.dumps(item) + "\n")
    if output is not None:
        from ..io.atomic import atomic_write_text

        atomic_write_text(output, buffer.getvalue(),  # type: ignore[union-attr]
                          protect=[input, *([robot.source] if robot.source else [])])
    print(f"robokin ik: {solved} of {len(T)} targets solved", file=sys.stderr)


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def _progress(chunks: range, total: int):  # type: ignore[no-untyped-def]
    """Iterate the chunks; a transient progress bar on stderr when there are several."""
    if len(chunks) <= 1 or not sys.stderr.isatty():
        yield from chunks
        return
    from rich.console import Console
    from rich.progress import Progress

    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("ik", total=total)
        for start in chunks:
            yield start
            bar.update(task, advance=min(CHUNK, total - start))
