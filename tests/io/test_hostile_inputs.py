"""Issue 22 (items 10, 11, 12, 18, 20, 21): hostile goal files, DH tables, batch inputs and configuration.

A case holds when robokin ends within 30 s, under 1.5 GB, with exit 2 and one clear error line (no
"internal error", no traceback); ``check`` reports a hostile DH table as an error finding (exit 1),
never as an internal error (RK00). The small files are in tests/io/hostile_inputs/ (each names its
attack); the big ones, FIFOs and device links are made here. Each family of cases runs in a fresh
wrapper process that measures its wall time per case and its peak memory, as the xacro DoS tests do.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from ..measure_helpers import run_measured

CORPUS = Path(__file__).parent / "hostile_inputs"
ROBOTS = Path(__file__).resolve().parents[2] / "robots"
PANDA = str(ROBOTS / "panda.urdf")
LIMIT_S, LIMIT_MB = 30.0, 1536.0

_BODY = """
import contextlib, io, json, time
from robokin.cli.app import main
cases = json.loads({cases!r})
results = {{}}
for name, argv in cases.items():
    err = io.StringIO()
    start = time.perf_counter()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()) as out:
        try:
            main(argv)
            code = 0
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
    results[name] = {{"code": code, "stderr": err.getvalue(), "stdout": out.getvalue()[-4000:],
                     "seconds": time.perf_counter() - start}}
outcome["result"] = results
"""


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    """The corpus and what is made for it: FIFOs, /dev/zero links, files of hundreds of kilobytes."""
    root = tmp_path_factory.mktemp("hostile") / "corpus"
    shutil.copytree(CORPUS, root)
    for name in ("fifo.goals.yaml", "fifo.csv", "fifo.dh.yaml"):
        os.mkfifo(root / name)
    for name in ("zero.goals.yaml", "zero.csv", "zero.npy", "zero.dh.yaml"):
        (root / name).symlink_to("/dev/zero")
    (root / "many.goals.yaml").write_text("goals:\n" + "  - {type: joint_centre}\n" * 2000)
    (root / "laughs190k.goals.yaml").write_text(  # 190,000 aliased goals in a few hundred bytes
        "g: &g {type: joint_centre}\na: &a [" + ",".join(["*g"] * 100) + "]\ngoals: [" + ",".join(["*a"] * 1900) + "]\n")
    head = "convention: standard\nunits: {length: m, angle: rad}\njoints:\n"
    row = "  - {a: 0.1, alpha: 0, d: 0.05, theta: 0}\n"  # 16,000 rows: 670 KB
    (root / "rows16k.dh.yaml").write_text(head + row * 16_000)
    (root / "rows100k.dh.yaml").write_text(head + row * 100_000)
    (root / "minus.dh.yaml").write_text(head + '  - {a: "' + "-" * 100_000 + '1", alpha: 0, d: 0, theta: 0}\n')
    (root / "field.csv").write_text("x,y,z\n" + "1" * 140_000 + ",0,0\n")
    (root / "deep.jsonl").write_text("[" * 100_000 + "]" * 100_000 + "\n")
    header = b"{'descr': '<f8', 'fortran_order': False, 'shape': (274877906944, 7), }"
    header += b" " * (117 - len(header)) + b"\n"
    (root / "huge_header.npy").write_bytes(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header)
    np.save(root / "structured.npy", np.zeros(3, dtype=[("x", "f8"), ("y", "f8"), ("z", "f8")]))
    np.savez(root / "archive.npz", a=np.zeros((2, 7)))
    (root / "archive.npz").rename(root / "npz_named.npy")
    (root / "big.csv").write_bytes(b"0.4,0,0.5\n" * 7_000_000)  # 70 MB, over the 64 MiB cap
    for folder, config in (("deep_config", "[check]\nselect = " + "[" * 100_000 + "]" * 100_000 + "\n"),
                           ("dotted_config", "[check]\na" + ".b" * 100_000 + " = 1\n")):
        (root / folder).mkdir()
        (root / folder / "robokin.toml").write_text(config)
        shutil.copy(ROBOTS / "planar3r.urdf", root / folder / "robot.urdf")
    return root


def _ik_goals(name: str) -> list[str]:
    return ["ik", PANDA, "--goals", name]


def _ik_input(name: str) -> list[str]:
    return ["ik", PANDA, "--tip", "panda_link8", "--input", name, "-o", "out.csv"]


#: family -> case -> (argv builder, file, what the error line says)
CASES = {
    "goals": {
        "laughs": (_ik_goals, "laughs.goals.yaml", "YAML aliases (*a) are not allowed in a goal file"),
        "laughs_memory": (_ik_goals, "laughs_memory.goals.yaml", "YAML aliases (*a) are not allowed"),
        "aliased_goals": (_ik_goals, "aliased_goals.goals.yaml", "YAML aliases (*g) are not allowed"),
        "laughs190k": (_ik_goals, "laughs190k.goals.yaml", "YAML aliases (*g) are not allowed"),
        "many": (_ik_goals, "many.goals.yaml", "2,000 goals; robokin solves at most 1,000 goals at once"),
        "deep": (_ik_goals, "deep.goals.yaml", "nested deeper than 32 levels"),
        "merge": (_ik_goals, "merge.goals.yaml", "merge keys (<<) are not allowed"),
        "type_list": (_ik_goals, "type_list.goals.yaml", "unknown goal type a list of 2"),
        "base_list": (_ik_goals, "base_list.goals.yaml", "base must be a link name, not a list of 1"),
        "string_goal": (_ik_goals, "string_goal.goals.yaml", "a goal is a mapping with a type"),
        "string_goals": (_ik_goals, "string_goals.goals.yaml", "expected a mapping with a non-empty list 'goals:'"),
        "duplicate": (_ik_goals, "duplicate_goals.goals.yaml", "duplicate key 'goals' (first at line 1)"),
        "python_tag": (_ik_goals, "python_tag.goals.yaml", "is not allowed in a goal file"),
        "fifo": (_ik_goals, "fifo.goals.yaml", "not a regular file (a FIFO)"),
        "dev_zero": (_ik_goals, "zero.goals.yaml", "not a regular file (a device)"),
    },
    "dh": {
        "laughs": (lambda f: ["info", f], "laughs.dh.yaml", "YAML aliases (*a) are not allowed in a DH table"),
        "duplicate": (lambda f: ["info", f], "duplicate_joints.dh.yaml", "duplicate key 'joints' (first at line 2)"),
        "bigint": (lambda f: ["info", f], "bigint.dh.yaml", "is not a number"),
        "minus": (lambda f: ["info", f], "minus.dh.yaml", "is not a number"),
        "deep_toml": (lambda f: ["info", f], "deep.dh.toml", "nested too deeply"),
        "dotted_toml": (lambda f: ["info", f], "dotted.dh.toml", "more than 64 dotted parts"),
        "rows16k": (lambda f: ["info", f], "rows16k.dh.yaml", "16,000 rows; a DH table has at most 1,000"),
        "rows100k": (lambda f: ["info", f], "rows100k.dh.yaml", "over the 1 MiB limit"),
        "fifo": (lambda f: ["info", f], "fifo.dh.yaml", "not a regular file (a FIFO)"),
        "dev_zero": (lambda f: ["info", f], "zero.dh.yaml", "not a regular file (a device)"),
    },
    "check": {  # check reports an unreadable table as a finding: exit 1
        name: (lambda f: ["check", f, "--format", "concise"], file, message)
        for name, file, message in (
            ("laughs", "laughs.dh.yaml", "DH05 [error] the DH table cannot be read: YAML aliases (*a)"),
            ("duplicate", "duplicate_joints.dh.yaml", "DH05 [error] the DH table cannot be read: duplicate key"),
            ("bigint", "bigint.dh.yaml", "DH03 [error] row 1: a = 7777"),
            ("minus", "minus.dh.yaml", "... (100,001 characters) is not a number"),  # DH03: item 2's excerpt
            ("deep_toml", "deep.dh.toml", "DH05 [error] the DH table cannot be read: the DH table is nested too"),
            ("dotted_toml", "dotted.dh.toml", "DH05 [error] the DH table cannot be read: a line of the DH table has"),
            ("rows16k", "rows16k.dh.yaml", "DH05 [error] the DH table cannot be read: 16,000 rows"),
            ("rows100k", "rows100k.dh.yaml", "DH05 [error] the DH table cannot be read: the DH table is"))
    } | {
        "deep_config": (lambda f: ["check", f], "deep_config", "robokin.toml: the configuration file is nested too deeply"),
        "dotted_config": (lambda f: ["check", f], "dotted_config", "more than 64 dotted parts"),
    },
    "input": {
        "field": (_ik_input, "field.csv", "field larger than field limit"),
        "deep_jsonl": (_ik_input, "deep.jsonl", "nested too deeply"),
        "matrix5": (_ik_input, "matrix5.jsonl", '"matrix" must be 4 rows of 4 numbers'),
        "xyz5": (_ik_input, "xyz5.jsonl", '"xyz" must be a list of 3 numbers'),
        "bigint": (_ik_input, "bigint.jsonl", "a number has too many digits"),
        "huge_header": (_ik_input, "huge_header.npy", "the header claims shape (274877906944, 7)"),
        "structured": (_ik_input, "structured.npy", "is not plain numbers"),
        "npz_named_npy": (_ik_input, "npz_named.npy", "a zip archive (an .npz?), not an .npy array"),
        "header_only": (_ik_input, "header_only.csv", "the file has a header and no targets"),
        "unknown_header": (_ik_input, "unknown_header.csv", "unknown header column 'rx'"),
        "fifo": (_ik_input, "fifo.csv", "not a regular file (a FIFO)"),
        "dev_zero": (_ik_input, "zero.npy", "not a regular file (a device)"),
        "big": (_ik_input, "big.csv", "over the 64 MiB limit"),
        "fk_fifo": (lambda f: ["fk", PANDA, "--input", f], "fifo.csv", "not a regular file (a FIFO)"),
        "fk_dev_zero": (lambda f: ["fk", PANDA, "--input", f], "zero.csv", "not a regular file (a device)"),
        "fk_huge_header": (lambda f: ["fk", PANDA, "--input", f], "huge_header.npy", "the header claims shape"),
        "fk_field": (lambda f: ["fk", PANDA, "--input", f], "field.csv", "field larger than field limit"),
        "huge_origins": (lambda f: ["fk", f], "huge_origins.urdf", "add up to a distance that is not a finite number"),
    },
}


@pytest.mark.parametrize("family", list(CASES))
def test_hostile_inputs_end_quickly_small_and_clearly(corpus: Path, family: str) -> None:
    cases = {name: build(str(corpus / file)) for name, (build, file, _) in CASES[family].items()}
    import json

    m = run_measured(_BODY.format(cases=json.dumps(cases)), timeout_s=LIMIT_S * len(cases), cwd=str(corpus))
    assert m.error is None, m.error
    assert m.self_mb < LIMIT_MB, (family, m.self_mb)
    for name, (_, _, message) in CASES[family].items():
        got = m.result[name]
        lines = got["stderr"].splitlines()
        assert got["seconds"] < LIMIT_S, (name, got["seconds"])
        if family == "check" and not name.endswith("_config"):
            assert got["code"] == 1, (name, got)
            assert message in got["stdout"] and "RK00" not in got["stdout"], (name, got["stdout"])
            continue
        assert got["code"] == 2, (name, got)
        assert len(lines) == 1, (name, lines)
        assert "internal error" not in lines[0] and message in lines[0], (name, lines[0])
    assert not (corpus / "pwned").exists() and not (corpus / "out.csv").exists()
