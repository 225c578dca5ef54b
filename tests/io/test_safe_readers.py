"""The hardened readers every user file goes through: bounded regular files, YAML without aliases or
duplicate keys, TOML with bounded nesting, batch files checked before allocation."""

from __future__ import annotations

import os
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.errors import ParseError
from robokin.io.batch_files import csv_rows, csv_text_cell, jsonl_values, read_npy
from robokin.io.bounded import read_bounded
from robokin.io.safe_toml import load_toml
from robokin.io.safe_yaml import load_yaml

# --- bounded regular files ---------------------------------------------------------------------


def test_only_regular_files_within_the_cap_are_read(tmp_path: Path) -> None:
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    zero = tmp_path / "zero"
    zero.symlink_to("/dev/zero")
    big = tmp_path / "big"
    big.write_bytes(b"x" * 1025)
    small = tmp_path / "small"
    small.write_bytes(b"x" * 1024)
    start = time.perf_counter()
    for path, why in ((fifo, "a FIFO"), (zero, "a device"), (tmp_path, "directory"), (tmp_path / "none", "no such"),
                      (big, "1,025 bytes, over the 1 KiB limit")):
        with pytest.raises(ParseError, match=why):
            read_bounded(path, 1024, what="test file")
    assert time.perf_counter() - start < 5  # nothing blocked on the FIFO
    assert read_bounded(small, 1024) == b"x" * 1024


# --- YAML --------------------------------------------------------------------------------------

_scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=False),
                     st.text(st.characters(codec="utf-8", exclude_categories=("Cs", "Cc")), max_size=8))
_documents = st.recursive(_scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text("abcxyz_", min_size=1, max_size=4), inner, max_size=4)),
    max_leaves=20)


@settings(max_examples=200, deadline=None)
@given(_documents, st.sampled_from([None, False, True]))
def test_what_passes_reads_exactly_as_safe_load(doc, flow) -> None:  # type: ignore[no-untyped-def]
    text = yaml.safe_dump(doc, default_flow_style=flow, allow_unicode=True)
    assert load_yaml(text).data == yaml.safe_load(text)


def test_lines_of_the_top_keys_and_of_list_items() -> None:
    doc = load_yaml("name: x\njoints:\n  - {a: 1}\n  -\n    a: 2\n    b: 3\n")
    assert doc.line("name") == 1 and doc.line("joints") == 2
    assert doc.line("joints", 0) == 3 and doc.line("joints", 1) == 5 and doc.line("joints", 1, "b") == 6


@pytest.mark.parametrize("text, message", [
    ("a: &x [1]\nb: *x\n", "YAML aliases (*x)"),
    ("<<: {a: 1}\n", "merge keys (<<)"),
    ("a: 1\nb: 2\na: 3\n", "duplicate key 'a' (first at line 1)"),
    ("{1: a, 1.0: b}\n", "duplicate key 1.0"),
    ("? [1]\n: 2\n", "a mapping key must be a plain value"),
    ("a: !!binary aGk=\n", "the YAML tag"),
    ("a: !!python/name:os.system\n", "the YAML tag"),
    ("a: !!omap [{b: 1}]\n", "the YAML tag"),
    ("a: !custom 1\n", "the YAML tag"),
    ("a: 1\n---\nb: 2\n", "more than one YAML document"),
    ("a: " + "1" * 5000 + "\n", "too many digits"),
    ("a: [\n", "not valid YAML"),
    ("- " * 40 + "x\n", "nested deeper than 32 levels"),
])
def test_refused_constructs_name_the_line(text: str, message: str) -> None:
    with pytest.raises(ParseError) as info:
        load_yaml(text, "f.yaml")
    assert message in str(info.value) and str(info.value).startswith("f.yaml:")


def test_the_value_cap(tmp_path: Path) -> None:
    with pytest.raises(ParseError, match="more than 100 values"):
        load_yaml("[" + ", ".join(["1"] * 200) + "]", max_nodes=100)


# --- TOML --------------------------------------------------------------------------------------


def test_toml_nesting_and_dotted_keys_are_bounded_and_strings_are_not_counted() -> None:
    start = time.perf_counter()
    for text, message in (("a = " + "[" * 100_000 + "]" * 100_000, "nested too deeply"),
                          ("a" + ".b" * 100_000 + " = 1", "more than 64 dotted parts"),
                          ("[" + "a." * 100_000 + "b]\n", "more than 64 dotted parts"),
                          ("a = " + "[" * 40 + "]" * 40, "nested deeper than 32 levels"),
                          ("a = [", "not valid TOML")):
        with pytest.raises(ParseError, match=message):
            load_toml(text, "f.toml")
    assert time.perf_counter() - start < 5  # tomllib alone ran out of memory on the dotted key
    text = 'x = "a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.."\n' \
           "y = '''\n" + "." * 200 + "\n'''\n# " + "." * 200 + "\nz = [1.5, 2.5]\n"
    assert load_toml(text) == {"x": "a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z." * 2 + ".",
                               "y": "." * 200 + "\n", "z": [1.5, 2.5]}


# --- batch files -------------------------------------------------------------------------------


def _npy(tmp_path: Path, array: np.ndarray) -> Path:
    path = tmp_path / "a.npy"
    np.save(path, array)
    return path


def test_npy_reads_plain_numbers_in_any_layout(tmp_path: Path) -> None:
    A = np.arange(12, dtype=">f4").reshape(3, 4)
    np.testing.assert_array_equal(read_npy(_npy(tmp_path, A), "t"), A.astype(float))
    F = np.asfortranarray(np.arange(6, dtype=np.int16).reshape(2, 3))
    np.testing.assert_array_equal(read_npy(_npy(tmp_path, F), "t"), F.astype(float))


def test_npy_headers_that_lie_and_dtypes_that_are_not_numbers(tmp_path: Path) -> None:
    huge = tmp_path / "huge.npy"
    header = b"{'descr': '<f8', 'fortran_order': False, 'shape': (274877906944,), }"
    header += b" " * (117 - len(header)) + b"\n"
    huge.write_bytes(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header + bytes(64))
    with pytest.raises(ParseError, match="claims shape"):  # 2 TiB claimed: never allocated
        read_npy(huge, "t")
    with pytest.raises(ParseError, match="not plain numbers"):
        read_npy(_npy(tmp_path, np.zeros(3, dtype=[("x", "f8"), ("y", "i4")])), "t")
    with pytest.raises(ParseError, match="not plain numbers"):
        read_npy(_npy(tmp_path, np.array(["a", "b"])), "t")
    obj = tmp_path / "obj.npy"
    np.save(obj, np.array([1, None], dtype=object), allow_pickle=True)
    with pytest.raises(ParseError, match="not plain numbers"):
        read_npy(obj, "t")
    npz = tmp_path / "x.npy"
    with zipfile.ZipFile(npz, "w") as z:
        z.writestr("a.npy", b"")
    with pytest.raises(ParseError, match=r"zip archive \(an .npz\?\)"):
        read_npy(npz, "t")
    (tmp_path / "text.npy").write_text("0.1, 0.2\n")
    with pytest.raises(ParseError, match="not a readable .npy"):
        read_npy(tmp_path / "text.npy", "t")


def test_csv_and_jsonl_errors_name_the_line() -> None:
    with pytest.raises(ParseError) as info:
        csv_rows("1,2\n3,4\n" + "x" * 140_000 + "\n", "f.csv")
    assert info.value.line == 3 and "field larger than field limit" in str(info.value)
    assert csv_rows('1,2\n\n"a\nb",3\n', "f.csv") == [(1, ["1", "2"]), (3, ["a\nb", "3"])]
    for text, message, line in (("[1]\n" + "[" * 100_000 + "]" * 100_000, "nested too deeply", 2),
                                ("[1]\n[" + "9" * 5000 + "]", "too many digits", 2),
                                ("\n\n[1,", "not JSON", 3)):
        with pytest.raises(ParseError, match=message) as info:
            jsonl_values(text, "f.jsonl")
        assert info.value.line == line


def test_csv_text_cells() -> None:
    assert [csv_text_cell(s) for s in ("=1+1", "+A1", "-2", "@SUM(A1)", "\tx", "link_1", "")] == [
        "'=1+1", "'+A1", "'-2", "'@SUM(A1)", "'\tx", "link_1", ""]
