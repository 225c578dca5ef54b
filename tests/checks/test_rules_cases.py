"""Every rule against its case files: the fail cases report it (at the marked lines), the pass
cases do not.

Run rule cases (data files under ``cases/``) and read their ``expect`` markers.

A case file is ``cases/<CODE>/fail*.<ext>`` or ``cases/<CODE>/pass*.<ext>``. A fail case may
mark the line where a finding is expected with a comment holding ``expect CODE`` (XML) or
``# expect CODE`` (DH tables) at the end of that line.

Cases run through the real engine (``robokin.checks.engine.check_paths``, selecting the rule).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

CASES = Path(__file__).parent / "cases"
_EXPECT = re.compile(r"expect\s+([A-Z]{2,4}[0-9]{2,3}(?:\s*,\s*[A-Z]{2,4}[0-9]{2,3})*)")
_SUFFIXES = (".urdf", ".xacro", ".dh.yaml", ".dh.yml", ".dh.toml", ".dh.csv")


def case_files() -> list[Path]:
    """Every case file, sorted."""
    return sorted(p for p in CASES.glob("*/*") if p.is_file() and p.name.startswith(("fail", "pass"))
                  and p.name.endswith(_SUFFIXES))


def expected_lines(path: Path) -> dict[str, set[int]]:
    """code -> the lines marked ``expect CODE`` in the file."""
    out: dict[str, set[int]] = {}
    text = path.read_text(encoding="utf-8", errors="replace")
    for i, line in enumerate(text.splitlines(), start=1):
        for m in _EXPECT.finditer(line):
            for code in re.split(r"\s*,\s*", m.group(1)):
                out.setdefault(code, set()).add(i)
    return out


def run(path: Path, code: str, **kwargs) -> list[tuple[str, int, str]]:
    """(code, line, message) of every finding of rule ``code`` on the file, through the engine."""
    from robokin.checks.engine import check_paths

    report = check_paths([str(path)], select=[code], **kwargs)
    return [(d.code, d.line, d.message) for d in report.diagnostics if d.code == code]


FILES = case_files()


def _id(p: Path) -> str:
    return f"{p.parent.name}/{p.name}"


@pytest.mark.parametrize("path", [p for p in FILES if p.name.startswith("fail")], ids=_id)
def test_fail_case_reports_its_code(path: Path) -> None:
    code = path.parent.name
    found = run(path, code)
    assert found, f"{code} not reported on {_id(path)}"
    assert all(message.strip() for _, _, message in found)
    marked = expected_lines(path).get(code)
    if marked:
        assert {line for _, line, _ in found} == marked, found


@pytest.mark.parametrize("path", [p for p in FILES if p.name.startswith("pass")], ids=_id)
def test_pass_case_does_not_report_its_code(path: Path) -> None:
    code = path.parent.name
    assert run(path, code) == []


def test_every_case_folder_has_a_fail_and_a_pass_case() -> None:
    for folder in sorted(p for p in CASES.iterdir() if p.is_dir() and p.name != "srdf"):   # srdf: CO04's SRDFs
        names = [p.name for p in FILES if p.parent == folder]
        assert any(n.startswith("fail") for n in names), folder.name
        assert any(n.startswith("pass") for n in names), folder.name
