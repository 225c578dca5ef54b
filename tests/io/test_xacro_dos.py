"""Denial of service through a xacro file: the main process keeps its memory and its time.

Each case runs ``expand_xacro`` in a wrapper process and measures the wrapper's peak memory (the
main process of a real run) and its children's (the worker, which has its own limits). The time
thresholds are generous guards against hangs, not benchmarks.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from ..measure_helpers import baseline_mb, run_measured


@pytest.fixture(scope="module")
def base_mb() -> float:
    return baseline_mb()


def _xacro(folder: Path, body: str) -> Path:
    path = folder / "flood.urdf.xacro"
    path.write_text('<?xml version="1.0"?>\n<robot name="flood" '
                    f'xmlns:xacro="http://www.ros.org/wiki/xacro">\n{body}\n</robot>\n')
    return path


def _expand(path: Path, **kwargs) -> str:
    return (f"from robokin.io.xacro_sandbox import expand_xacro\n"
            f"outcome['result'] = len(expand_xacro({str(path)!r}, **{kwargs!r}))")


@pytest.mark.parametrize("body", [
    # the payload (200 bytes, 5.7 GB in the main process before): refused by the guard
    "<link name=\"${len(list(map(xacro.message, ['x'*10**8]*30)))}\"/>",
    # the same flood without map
    "<link name=\"${xacro.message('x'*10**8) + xacro.message('x'*10**8)}\"/>",
    "<link name=\"${xacro.warning('w'*10**8)}\"/>",
    # many small messages from a macro that calls itself twice (2^11 leaves)
    '<xacro:macro name="spam" params="n"><xacro:if value="${n > 0}">'
    "<xacro:property name=\"m\" value=\"${xacro.message('y' * 2000)}\"/>${m}"
    '<xacro:spam n="${n - 1}"/><xacro:spam n="${n - 1}"/></xacro:if></xacro:macro>'
    '<link name="a"/><xacro:spam n="11"/>',
])
def test_a_message_flood_is_stopped_at_the_cap(tmp_path, base_mb, body):
    m = run_measured(_expand(_xacro(tmp_path, body)))
    assert m.error is not None and m.error.startswith("ParseError"), m
    assert "the builtin 'map'" in m.error or "more than 1 MiB of messages" in m.error, m.error
    assert m.self_mb < base_mb + 64, (m.self_mb, base_mb)  # the pipe is read, not hoarded
    assert m.children_mb < 1100  # the worker stayed inside its own 1 GiB
    assert m.seconds < 30


def test_a_huge_answer_is_stopped_at_the_cap(tmp_path, base_mb):
    # a generous clock: on a loaded machine building the 90 MB answer takes longer than the default 10 s,
    # and this test is about the size cap, not the deadline
    m = run_measured(_expand(_xacro(tmp_path, "<link name=\"${'x' * 90 * 10**6}\"/>"), timeout_s=120))
    assert m.error is not None and "larger than 80 MiB" in m.error, m.error
    assert m.self_mb < base_mb + 2 * 80 + 32, (m.self_mb, base_mb)
    assert m.seconds < 150


def test_memory_exhaustion_stays_in_the_worker(tmp_path, base_mb):
    m = run_measured(_expand(_xacro(tmp_path, "<link name=\"${'a' * 10**10}\"/>"), memory_mb=512))
    assert m.error is not None and "memory limit (512 MiB)" in m.error, m.error
    assert m.self_mb < base_mb + 64
    assert m.children_mb < 600
    assert m.seconds < 30


def test_a_busy_loop_is_stopped_by_the_deadline(tmp_path, base_mb):
    m = run_measured(_expand(_xacro(tmp_path, '<link name="${9**9**9}"/>'), timeout_s=1.5))
    assert m.error == "ParseError: xacro expansion exceeded 1.5 s", m.error
    assert m.seconds < 10
    assert m.self_mb < base_mb + 64
