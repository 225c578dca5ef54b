"""Batched ``robokin ik --input poses.csv|.npy|.jsonl --output q.csv|q.jsonl|q.npy``.

The targets are read by :mod:`._ik_targets`. The output has one row per target (one per solution
with ``--all``), in radians and metres, written atomically. A failed target's joint cells are
empty (``null`` in JSON lines, NaN in .npy) so that it cannot pass for an answer; its closest
attempt is in separate ``closest_*`` columns (CSV) or a ``closest`` object (JSON lines).

    CSV         row, solution, success, <chain joints>, position_error, rotation_error, [copies],
                closest_<chain joints>, closest_position_error, closest_rotation_error
    JSON lines  {"row", "success", "joints" | null, "position_error", "rotation_error",
                 ["solutions", "copies", "solutions_found"], ["closest", "reason"]}
    .npy        (N, n) of the chain's joints, NaN rows for failures; with --all (N, K, n), NaN-padded
"""

from __future__ import annotations

import csv
import io
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ._common import UsageError, report_notes

if TYPE_CHECKING:
    from ..ik import IKResult
    from ..model import Robot

CHUNK = 5_000


@dataclass(frozen=True)
class Shown:
    """With --all: whether the 2 pi copies are listed, and the cap per target."""

    copies: bool = False
    max_solutions: int | None = None


def solve_chunk(robot: Robot, kwargs: dict[str, Any], T: np.ndarray) -> Any:
    """One chunk of targets: the task run locally or on a Dask worker."""
    import robokin

    return robokin.ik(robot, T, **kwargs)


def _cells(values: np.ndarray) -> list[str]:
    return [repr(float(v)) for v in values]


class _Writer:
    """Rows of one output kind: ``csv``, ``jsonl`` or ``npy`` (collected, written at the end)."""

    def __init__(self, kind: str, out: Any, names: tuple[str, ...], shown: Shown | None) -> None:
        from ..io.batch_files import csv_text_cell

        self.kind, self.out, self.names, self.shown = kind, out, names, shown
        self.arrays: list[np.ndarray] = []
        self.csv = csv.writer(out, lineterminator="\n") if kind == "csv" else None
        if self.csv is not None:
            cells = [csv_text_cell(n) for n in names]
            self.csv.writerow(["row", "solution", "success", *cells, "position_error", "rotation_error",
                               *(["copies"] if shown else []), *[csv_text_cell(f"closest_{n}") for n in names],
                               "closest_position_error", "closest_rotation_error"])

    def target(self, row: int, one: IKResult, cols: list[int], angular: np.ndarray) -> None:
        from ..ik.solution_set import choose_solutions

        if self.shown is not None:
            keep, counts, _ = choose_solutions(one.solutions, angular, copies=self.shown.copies,
                                               max_solutions=self.shown.max_solutions)
        else:
            keep, counts = np.arange(len(one.solutions)), np.zeros(len(one.solutions), dtype=int)
        n = len(cols)
        if self.kind == "npy":
            picked = one.solutions[keep][:, cols] if len(keep) else np.full((1, n), np.nan)
            self.arrays.append(picked if self.shown is not None else picked[:1])
        elif self.csv is not None:
            blank = [""] * n
            if not one.success:
                self.csv.writerow([row, 0, 0, *blank, "", "", *([""] if self.shown else []), *_cells(one.q[cols]),
                                   repr(one.position_error), repr(one.rotation_error)])
            for j, k in enumerate(keep):
                self.csv.writerow([row, j, 1, *_cells(one.solutions[k][cols]),
                                   repr(float(one.solution_errors[k, 0])), repr(float(one.solution_errors[k, 1])),
                                   *([int(counts[j])] if self.shown else []), *blank, "", ""])
        else:
            item: dict[str, Any] = {"row": row, "success": one.success}
            if one.success:
                item.update(joints={m: float(one.q[c]) for m, c in zip(self.names, cols)},
                            position_error=_finite(one.position_error), rotation_error=_finite(one.rotation_error))
            else:
                item.update(joints=None, position_error=None, rotation_error=None)
            if self.shown is not None:
                item["solutions"] = [{m: float(one.solutions[k][c]) for m, c in zip(self.names, cols)} for k in keep]
                item["copies"] = [int(c) for c in counts]
                item["solutions_found"] = len(one.solutions)
            if not one.success:
                item["closest"] = {"joints": {m: float(one.q[c]) for m, c in zip(self.names, cols)},
                                   "position_error": _finite(one.position_error),
                                   "rotation_error": _finite(one.rotation_error)}
                item["reason"] = one.reason
            self.out.write(json.dumps(item) + "\n")

    def array(self) -> np.ndarray:
        """The .npy array: (N, n), or with --all (N, K, n) NaN-padded."""
        n = len(self.names)
        if self.shown is None:
            return np.concatenate(self.arrays, axis=0) if self.arrays else np.zeros((0, n))
        K = max((len(a) for a in self.arrays), default=0)
        out = np.full((len(self.arrays), K, n), np.nan)
        for i, a in enumerate(self.arrays):
            out[i, :len(a)] = a
        return out


def run_batch(robot: Robot, input: Path | None, output: Path | None, *, tip: str, base: str | None, solver: str,
              seed: np.ndarray | None, deg: bool, shown: Shown | None = None, strict: bool = False,
              client: Any = None, **options: Any) -> int:
    """Solve every target of ``input`` and write ``output`` (JSON lines on stdout without it); the
    chunks run on ``client`` (a ``distributed.Client``) when one is given. Returns the number of
    targets without a solution."""
    from ..analysis.distributed import map_ordered
    from ._ik_targets import read_targets, rpy_notes

    if input is None:
        raise UsageError("--output needs --input with the targets")
    kind = "jsonl" if output is None or output.suffix in (".jsonl", ".json") else output.suffix.lstrip(".")
    if kind not in ("jsonl", "csv", "npy"):
        raise UsageError(f"--output {output}: expected a .jsonl, .csv or .npy file")
    if kind == "npy" and output is None:
        raise UsageError("an .npy output needs --output")
    targets = read_targets(input, deg)
    report_notes(rpy_notes(targets, deg), strict=strict, source=str(input))
    T = targets.T
    solved = 0
    buffer = io.StringIO() if output is not None else sys.stdout
    writer: _Writer | None = None
    kwargs = dict(tip=tip, base=base, solver=solver, seed=seed, position_only=targets.position_only,
                  all_solutions=shown is not None, **options)
    starts = range(0, len(T), CHUNK)
    angular = robot.compiled.angular
    results = map_ordered(solve_chunk, (T[i:i + CHUNK] for i in starts), client=client, shared=(robot, kwargs))
    for start, res in zip(_progress(starts, len(T)), results):
        index = {n: i for i, n in enumerate(res.joint_names)}
        cols = [index[n] for n in res.chain_joints]
        if writer is None:
            writer = _Writer(kind, buffer, res.chain_joints, shown)
        solved += int(np.sum(res.success))
        for i in range(min(CHUNK, len(T) - start)):
            writer.target(start + i, res[i], cols, angular)
    if output is not None and writer is not None:
        protect = [input, *([robot.source] if robot.source else [])]
        if kind == "npy":
            from ..io.atomic import atomic_write_bytes
            from ..io.batch_files import npy_bytes

            atomic_write_bytes(output, npy_bytes(writer.array()), protect=protect)
        else:
            from ..io.atomic import atomic_write_text

            atomic_write_text(output, buffer.getvalue(), protect=protect)  # type: ignore[union-attr]
    failed = len(T) - solved
    tail = f"; {failed} without a solution" if failed else ""
    print(f"robokin ik: {solved} of {len(T)} targets solved{tail}", file=sys.stderr)
    return failed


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
