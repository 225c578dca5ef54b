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
    from ..kinematics import CompiledRobot
    from ..model import Robot
    from ._configuration import Default

CHUNK = 20_000


def read_configurations(path: Path, cr: CompiledRobot, deg: bool,
                        default: Default | None = None) -> tuple[np.ndarray, list[int]]:
    """(Q (N, dof) [rad, m], the line of each row; empty for .npy) from a .npy array or a .csv with one
    configuration a row. A CSV header names the columns (joint variables); joints it leaves out are an
    error unless ``default`` fills them. ``deg`` converts the given angles."""
    from ..io.batch_files import read_npy

    dof = len(cr.joint_names)
    given = np.ones(dof, dtype=bool)
    lines: list[int] = []
    if path.suffix == ".npy":
        Q = np.atleast_2d(read_npy(path, "configuration file"))
        if Q.ndim != 2 or Q.shape[1] != dof:
            raise ParseError(f"array of shape {Q.shape}; expected (N, {dof}) for {', '.join(cr.joint_names)}",
                             str(path))
    elif path.suffix == ".csv":
        Q, given, lines = _read_csv(path, cr, default)
    else:
        raise UsageError(f"--input {path}: expected a .csv or .npy file")
    if len(Q) == 0:
        raise ParseError("no configurations in the file", str(path))
    bad = np.argwhere(~np.isfinite(Q))
    if len(bad):
        where = lines[bad[0][0]] if lines else None
        raise ParseError(f"row {bad[0][0] + 1}: value is not finite", str(path), where)
    if deg:
        Q = np.where(cr.angular & given, np.radians(Q), Q)
    if not given.all():
        from ._configuration import defaults

        Q[:, ~given] = defaults(cr, default)[~given]
    return Q, lines


def _read_csv(path: Path, cr: CompiledRobot, default: Default | None) -> tuple[np.ndarray, np.ndarray, list[int]]:
    from ..io.batch_files import csv_rows, is_number, read_batch_text

    joint_names = cr.joint_names
    rows = csv_rows(read_batch_text(path, "configuration file"), str(path))
    columns = list(range(len(joint_names)))
    given = np.ones(len(joint_names), dtype=bool)
    width = len(joint_names)
    header_line = None
    if rows and any(c and not is_number(c) for c in rows[0][1]):
        header_line, header = rows.pop(0)
        line = header_line
        unknown = [h for h in header if h not in joint_names]
        if unknown:
            raise ParseError(f"header names unknown joint variable {unknown[0]!r}; valid: {', '.join(joint_names)}",
                             str(path), line)
        twice = sorted({h for h in header if header.count(h) > 1})
        if twice:
            raise ParseError(f"header names {twice[0]!r} twice", str(path), line)
        given = np.array([n in header for n in joint_names])
        if not given.all() and default is None:
            from ._configuration import missing_error

            raise ParseError(str(missing_error(cr, [n for n, g in zip(joint_names, given) if not g],
                                               int(given.sum()), "add their columns")), str(path), line)
        columns = [header.index(n) if n in header else -1 for n in joint_names]
        width = len(header)
        if not rows:
            raise ParseError("the file has a header and no configurations", str(path), line)
    Q = np.zeros((len(rows), len(joint_names)))
    for r, (line, row) in enumerate(rows):
        if len(row) != width:
            expected = "one for each header column" if header_line else ", ".join(joint_names)
            raise ParseError(f"{len(row)} values; expected {width} ({expected})", str(path), line)
        for k, c in enumerate(columns):
            if c < 0:
                continue
            try:
                Q[r, k] = float(row[c])
            except ValueError:
                shown = row[c] if len(row[c]) <= 40 else row[c][:40] + "..."
                raise ParseError(f"column {c + 1}: {shown!r} is not a number", str(path), line) from None
    return Q, given, [line for line, _ in rows]


def run_batch(robot: Robot, input: Path | None, output: Path | None, links: list[str], base: str | None,
              deg: bool, *, default: Default | None = None, strict: bool = False) -> None:
    """FK of every configuration in ``input``, streamed to ``output`` (stdout JSON lines without it):
    JSON lines, CSV (one row per configuration and link) or .npy (N, links, 4, 4)."""
    from ..io.joint_values import batch_notes
    from ._common import report_notes

    if input is None:
        raise UsageError("--output needs --input with the configurations")
    kind = "jsonl" if output is None or output.suffix in (".jsonl", ".json") else output.suffix.lstrip(".")
    if kind not in ("jsonl", "csv", "npy"):
        raise UsageError(f"--output {output}: expected a .jsonl, .csv or .npy file")
    cr = robot.compiled
    Q, lines = read_configurations(input, cr, deg, default)
    report_notes(batch_notes(cr, Q, deg=deg, row_name=(lambda r: f"line {lines[r]}") if lines else None),
                 strict=strict, source=str(input))
    protect = [input, *([robot.source] if robot.source else [])]
    if kind == "npy":
        from ..io.atomic import atomic_write_bytes
        from ..io.batch_files import npy_bytes
        from .fk import poses_of

        poses = np.empty((len(Q), len(links), 4, 4))
        for start in _progress(range(0, len(Q), CHUNK), len(Q)):
            chunk = poses_of(robot, Q[start:start + CHUNK], links, base)
            for k, n in enumerate(links):
                poses[start:start + CHUNK, k] = chunk[n]
        atomic_write_bytes(output, npy_bytes(poses), protect=protect)  # type: ignore[arg-type]
        return
    if output is None:
        _write_text(robot, Q, links, base, kind, sys.stdout)  # type: ignore[arg-type]
        return
    from ..io.atomic import atomic_write_text

    buffer = io.StringIO()
    _write_text(robot, Q, links, base, kind, buffer)
    atomic_write_text(output, buffer.getvalue(), protect=protect)


def _write_text(robot: Robot, Q: np.ndarray, links: list[str], base: str | None, kind: str,
                out: io.TextIOBase) -> None:
    """JSON lines or CSV rows of the poses, radians and metres (what is written for programs)."""
    from ..io.batch_files import csv_text_cell
    from ..kinematics.transforms import quat_xyzw_from_matrix, rpy_from_matrix
    from .fk import poses_of

    cr = robot.compiled
    writer = csv.writer(out, lineterminator="\n") if kind == "csv" else None
    if writer:
        writer.writerow(["row", "link", "x", "y", "z", "roll", "pitch", "yaw", "qx", "qy", "qz", "qw"])
    cells = {n: csv_text_cell(n) for n in links}
    for start in _progress(range(0, len(Q), CHUNK), len(Q)):
        chunk = Q[start:start + CHUNK]
        poses = poses_of(robot, chunk, links, base)
        rpys = {n: rpy_from_matrix(T) for n, T in poses.items()}
        quats = {n: quat_xyzw_from_matrix(T) for n, T in poses.items()}
        for i in range(len(chunk)):
            row = start + i
            if writer:
                for n in links:
                    writer.writerow([row, cells[n], *map(repr, poses[n][i, :3, 3].tolist()),
                                     *map(repr, rpys[n][i].tolist()), *map(repr, quats[n][i].tolist())])
            else:
                joints = {j: float(v) for j, v in zip(cr.joint_names, chunk[i])}
                out.write(json.dumps({"row": row, "joints": joints, "poses": {
                    n: {"matrix": poses[n][i].tolist(), "xyz": poses[n][i, :3, 3].tolist(),
                        "rpy": rpys[n][i].tolist(), "quat_xyzw": quats[n][i].tolist()} for n in links}}) + "\n")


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
