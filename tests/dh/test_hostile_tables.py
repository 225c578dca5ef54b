"""DH tables from others: a row's type defaults to revolute (issue 17); aliases, duplicate keys, huge
numbers, deep nesting and big files are one clear error in every command (issue 22 items 10, 12,
20, 21), and ``check`` parses a table once."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.dh.parse import MAX_ROWS
from robokin.errors import ParseError
from robokin.io.dh import read_dh_table

GOOD = "{type: revolute, a: 0.3, alpha: 0, d: 0.1, theta: 0}"


def test_a_row_without_type_is_revolute(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    typed = tmp_path / "typed.dh.yaml"
    typed.write_text("convention: standard\njoints:\n  - {type: revolute, a: 0.3, alpha: 1.5, d: 0.1, theta: 0}\n"
                     "  - {type: revolute, a: 0.2, alpha: 0, d: 0, theta: 0.5}\n")
    plain = tmp_path / "plain.dh.yaml"
    plain.write_text(typed.read_text().replace("type: revolute, ", ""))
    a, b = robokin.load(typed), robokin.load(plain)
    assert [j.type for j in b.joints] == [j.type for j in a.joints]
    q = np.array([0.4, -0.7])
    np.testing.assert_array_equal(a.fk(q, link=a.link_names[-1]), b.fk(q, link=b.link_names[-1]))
    report = json.loads(run("check", plain, "--format", "json").stdout)
    assert not [d for d in report["files"][0]["diagnostics"] if d["code"] in ("DH03", "DH05")]
    csv_table = tmp_path / "plain.dh.csv"
    csv_table.write_text("a,alpha,d,theta\n0.3,1.5,0.1,0\n")
    assert read_dh_table(csv_table, convention="standard").rows[0].type.value == "revolute"


def _cases() -> list[tuple[str, str, str]]:
    """(file name, text, what the one error line says)."""
    head = "convention: standard\nunits: {length: m, angle: rad}\njoints:\n"
    laughs = 'x: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [{','.join(['*' + chr(97 + i)] * 9)}]\n" for i in range(8))
    return [
        ("laughs.dh.yaml", laughs + "convention: standard\njoints: *i\n", "YAML aliases (*a) are not allowed"),
        ("bigint.dh.yaml", head + "  - {type: revolute, a: " + "7" * 400 + ", alpha: 0, d: 0, theta: 0}\n",
         "is not a number"),
        ("minus.dh.yaml", head + '  - {type: revolute, a: "' + "-" * 100_000 + '1", alpha: 0, d: 0, theta: 0}\n',
         "is not a number"),
        ("dupkey.dh.yaml", head + f"  - {GOOD}\njoints:\n  - {GOOD}\n", "duplicate key 'joints' (first at line 3)"),
        ("merge.dh.yaml", "<<: {convention: standard}\njoints:\n  - " + GOOD + "\n", "merge keys (<<)"),
        ("typelist.dh.yaml", head + "  - {type: [revolute], a: 0, alpha: 0, d: 0, theta: 0}\n",
         "type a list of 1 is not revolute or prismatic"),
        ("deep.dh.toml", 'convention = "standard"\nx = ' + "[" * 5000 + "]" * 5000 + "\n", "nested too deeply"),
        ("dotted.dh.toml", 'convention = "standard"\na' + ".b" * 100_000 + " = 1\n", "more than 64 dotted parts"),
        ("deep.dh.yaml", "joints: " + "[" * 200 + "]" * 200 + "\n", "nested deeper than 32 levels"),
        ("rows.dh.yaml", head + f"  - {GOOD}\n" * (MAX_ROWS + 1), f"{MAX_ROWS + 1:,} rows; a DH table has at most"),
        ("big.dh.yaml", head + f"  - {GOOD}   # {'pad ' * 40}\n" * 8000, "over the 1 MiB limit"),
    ]


@pytest.mark.parametrize("name, text, message", _cases(), ids=[c[0] for c in _cases()])
def test_hostile_tables_are_one_clear_error_everywhere(run, tmp_path: Path, name: str, text: str,
                                                       message: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / name
    path.write_text(text)
    for command in (["info"], ["fk"], ["dh2urdf"]):
        start = time.perf_counter()
        r = run(*command, path)
        assert time.perf_counter() - start < 10
        assert r.exit_code == 2, (command, r.stdout[:300], r.stderr)
        assert r.stderr.count("\n") == 1 and "internal error" not in r.stderr, r.stderr
        assert message in r.stderr and str(path) in r.stderr, r.stderr
    report = json.loads(run("check", path, "--format", "json").stdout)
    diagnostics = report["files"][0]["diagnostics"]
    assert diagnostics and all(d["code"] != "RK00" for d in diagnostics), diagnostics  # never an internal error
    assert any(d["severity"] == "error" for d in diagnostics)


def test_check_parses_a_table_once(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """The reader and the DH rules share one parse of the file (the pure-Python loader parsed it three times)."""
    import robokin.io.dh as dh
    from robokin.checks import check

    path = tmp_path / "t.dh.yaml"
    path.write_text("convention: standard\njoints:\n" + f"  - {GOOD}\n" * 200)
    calls = []
    real = dh.parse_dh_text
    monkeypatch.setattr(dh, "parse_dh_text", lambda *a, **k: calls.append(a) or real(*a, **k))
    dh._document_cached.cache_clear()
    check(path)
    assert len(calls) == 1


def test_a_table_of_a_thousand_rows_reads_fast(tmp_path: Path) -> None:
    path = tmp_path / "t.dh.yaml"
    path.write_text("convention: standard\nunits: {length: m, angle: rad}\njoints:\n" + f"  - {GOOD}\n" * MAX_ROWS)
    start = time.perf_counter()
    assert len(read_dh_table(path).rows) == MAX_ROWS
    assert time.perf_counter() - start < 2.0


def test_messages_quote_a_bounded_excerpt(tmp_path: Path) -> None:
    path = tmp_path / "t.dh.yaml"
    path.write_text("convention: standard\njoints:\n  - {type: revolute, a: '" + "x" * 5000 + "', alpha: 0, d: 0, "
                    "theta: 0}\n")
    with pytest.raises(ParseError) as info:
        read_dh_table(path)
    assert len(str(info.value)) < 300
