"""Batched ``robokin fk --input q.csv|q.npy --output poses.jsonl|poses.csv``."""

from __future__ import annotations

import csv
import io
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ParseError
from ._common import UsageError

if TYPE_CHECKING:
    from ..model import Robot

CHUNK = 20_000


def read_configurations(path: Path, joint_names: tuple[str, ...]) -> np.ndarray:
    """(N, dof) from a .npy array or a .csv with one configuration a row (header of names optional)."""
    dof = len(joint_names)
    if path.suffix == ".npy":
        try:
            Q = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as exc:
            raise ParseError(f"cannot read configurations: {exc}", str(path)) from None
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        if Q.ndim != 2 or Q.shape[1] != dof:
            raise ParseError(f"array of shape {Q.shape}; expected (N, {dof}) for {', '.join(joint_names)}", str(path))
    elif path.suffix == ".csv":
        Q = _read_csv(path, joint_names)
    else:
        raise UsageError(f"--input {path}: expected a .csv or .npy file")
    bad = np.argwhere(~np.isfinite(Q))
    if len(bad):
        raise ParseError(f"row {bad[0][0] + 1}: value is not finite", str(path))
    return Q


def _read_csv(path: Path, joint_names: tuple[str, ...]) -> np.ndarray:
    try:
        rows = list(csv.reader(path.read_text(encoding="utf-8").splitlines()))
    except (OSError, UnicodeDecodeError) as exc:
        raise ParseError(f"cannot read configurations: {exc}", str(path)) from None
    rows = [r for r in rows if r and any(c.strip() for c in r)]
    columns = list(range(len(joint_names)))
    start = 0
    if rows and not _is_number(rows[0][0]):
        header = [c.strip() for c in rows[0]]
        unknown = [h for h in header if h not in joint_names]
        if unknown:
            raise ParseError(f"header names unknown joint variable {unknown[0]!r}; valid: {', '.join(joint_names)}",
                             str(path), 1)
        columns = [header.index(n) if n in header else -1 for n in joint_names]
        start = 1
    Q = np.zeros((len(rows) - start, len(joint_names)))
    for r, row in enumerate(rows[start:]):
        line = r + start + 1
        if start == 0 and len(row) != len(joint_names):
            raise ParseError(f"{len(row)} values; expected {len(joint_names)} ({', '.join(joint_names)})",
                             str(path), line)
        for k, c in enumerate(columns):
            if c < 0:
                continue
            try:
                Q[r, k] = float(row[c])
            except (ValueError, IndexError):
                text = row[c] if c < len(row) else ""
                raise ParseError(f"column {c + 1}: {text!r} is not a number", str(path), line) from None
    return Q


def _is_number(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


def run_batch(robot: Robot, input: Path | None, output: Path | None, links: list[str], base: str | None,
              deg: bool) -> None:
    """FK of every configuration in ``input``, streamed to ``output`` (stdout JSON lines without it)."""
    from ..kinematics.transforms import quat_xyzw_from_matrix, rpy_from_matrix
    from .fk import poses_of

    if input is None:
        raise UsageError("--output needs --input with the configurations")
    cr = robot.compiled
    Q = read_configurations(input, cr.joint_names)
    if deg:
        Q = np.where(cr.angular, np.radians(Q), Q)
    kind = "jsonl" if output is None or output.suffix in (".jsonl", ".json") else output.suffix.lstrip(".")
    if kind not in ("jsonl", "csv"):
        raise UsageError(f"--output {output}: expected a .jsonl or .csv file")
    angle = 1.0  # what is written for programs is radians, whatever --deg says of the input

    def write_all(out: io.TextIOBase) -> None:
        writer = csv.writer(out, lineterminator="\n") if kind == "csv" else None
        if writer:
            writer.writerow(["row", "link", "x", "y", "z", "roll", "pitch", "yaw", "qx", "qy", "qz", "qw"])
        for start in _progress(range(0, len(Q), CHUNK), len(Q)):
            chunk = Q[start:start + CHUNK]
            poses = poses_of(robot, chunk, links, base)
            rpys = {n: rpy_from_matrix(T) * angle for n, T in poses.items()}
            quats = {n: quat_xyzw_from_matrix(T) for n, T in poses.items()}
            for i in range(len(chunk)):
                row = start + i
                if writer:
                    for n in links:
                        writer.writerow([row, n, *map(repr, poses[n][i, :3, 3].tolist()),
                                         *map(repr, rpys[n][i].tolist()), *map(repr, quats[n][i].tolist())])
                else:
                    joints = {j: float(v * (angle if a else 1.0))
                              for j, v, a in zip(cr.joint_names, chunk[i], cr.angular)}
                    out.write(json.dumps({"row": row, "joints": joints, "poses": {
                        n: {"matrix": poses[n][i].tolist(), "xyz": poses[n][i, :3, 3].tolist(),
                            "rpy": rpys[n][i].tolist(), "quat_xyzw": quats[n][i].tolist()} for n in links}}) + "\n")

    if output is None:
        write_all(sys.stdout)  # type: ignore[arg-type]
        return
    from ..io.atomic import atomic_write_text

    buffer = io.StringIO()
    write_all(buffer)
    atomic_write_text(output, buffer.getvalue(), protect=[input, *([robot.source] if robot.source else [])])


def _progress(chunks: range, total: int):  # type: ignore[no-untyped-def]
    """Iterate the chunks; a transient progress bar on stderr when there are several."""
    if len(chunks) <= 2 or not sys.stderr.isatty():
        yield from chunks
        return
    from rich.console import Console
    from rich.progress import Progress

    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("fk", total=total)
        for start in chunks:
            yield start
            bar.update(task, advance=min(CHUNK, total - start))
