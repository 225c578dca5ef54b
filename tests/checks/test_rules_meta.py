"""Every built-in rule is documented, uniquely coded, kebab-named and has a failing case."""

from __future__ import annotations

import inspect
import re
from pathlib import Path

import pytest

from robokin.checks.registry import all_rules, load_notes, rule_doc
from robokin.checks.rule import Rule

CASES = Path(__file__).parent / "cases"
#: the description rules (the engine's own RK codes, internal error and suppressions, are tested
#: with the engine)
BUILTIN = [r for r in all_rules() if r.__module__.startswith("robokin.checks.rules.")
           and not r.code.startswith("RK")]
SECTIONS = ("Why:", "Fails:", "Passes:", "Options:")


def test_rule_modules_load_without_notes() -> None:
    assert not [n for n in load_notes() if "robokin.checks.rules" in n]


def test_there_is_a_rule_for_every_group_of_the_issue() -> None:
    groups = {re.sub(r"\d+$", "", r.code) for r in BUILTIN}
    assert {"XML", "SC", "TP", "JL", "KN", "IN", "MS", "GE", "AS", "MT", "DH"} <= groups
    # the two codes fixed by the contract and design
    by_code = {r.code: r.name for r in BUILTIN}
    assert by_code["IN02"] == "inertia-not-positive-definite"
    assert by_code["JL02"] == "joint-limits-inverted"


def test_codes_and_names_are_unique() -> None:
    codes = [r.code for r in BUILTIN]
    names = [r.name for r in BUILTIN]
    assert len(codes) == len(set(codes))
    assert len(names) == len(set(names))


def test_one_rule_per_module() -> None:
    modules = [r.__module__ for r in BUILTIN]
    assert len(modules) == len(set(modules))


@pytest.mark.parametrize("rule", BUILTIN, ids=lambda r: r.code)
def test_rule_is_documented(rule: type[Rule]) -> None:
    assert re.fullmatch(r"[A-Z]{2,3}[0-9]{2}", rule.code)
    assert re.fullmatch(r"[a-z][a-z0-9]*(-[a-z0-9]+)+", rule.name)
    assert rule.severity in ("error", "warning", "info")
    doc = rule_doc(rule)
    summary = doc.split("\n", 1)[0]
    assert summary and summary.rstrip().endswith((".", ")")) and len(summary) < 200
    positions = [doc.find(s) for s in SECTIONS]
    assert all(p > 0 for p in positions), f"{rule.code}: needs {SECTIONS}"
    assert positions == sorted(positions), f"{rule.code}: sections out of order"
    fails = doc[positions[1]:positions[2]].removeprefix("Fails:").strip()
    passes = doc[positions[2]:positions[3]].removeprefix("Passes:").strip()
    assert fails and passes and fails != passes
    options = doc[positions[3]:].removeprefix("Options:").strip()
    if rule.options:
        for name, default in rule.options.items():
            assert default is not None
            assert re.search(rf"\b{name} \({type(default).__name__}, ", options), f"{rule.code}: {name} undocumented"
    else:
        assert options == "none"


@pytest.mark.parametrize("rule", BUILTIN, ids=lambda r: r.code)
def test_rule_has_a_fail_and_a_pass_case(rule: type[Rule]) -> None:
    folder = CASES / rule.code
    assert folder.is_dir(), f"no cases for {rule.code}"
    names = [p.name for p in folder.iterdir() if p.is_file()]
    assert any(n.startswith("fail") for n in names)
    assert any(n.startswith("pass") for n in names)


def test_every_case_folder_belongs_to_a_rule() -> None:
    codes = {r.code for r in BUILTIN} | {"srdf"}   # srdf: the CO04 cases' SRDFs, by the ROS layout (../srdf)
    assert {p.name for p in CASES.iterdir() if p.is_dir()} <= codes


@pytest.mark.parametrize("rule", BUILTIN, ids=lambda r: r.code)
def test_target_severity_only_raises(rule: type[Rule]) -> None:
    rank = {"info": 0, "warning": 1, "error": 2}
    for target, severity in rule.target_severity.items():
        assert target in ("mujoco", "gazebo", "drake", "pinocchio")
        assert rank[severity] > rank[rule.severity]


@pytest.mark.parametrize("rule", BUILTIN, ids=lambda r: r.code)
def test_check_is_a_generator_that_tolerates_no_robot(rule: type[Rule]) -> None:
    from robokin.checks.rule import CheckContext

    assert inspect.isgeneratorfunction(rule.check)
    for kind in rule.kinds:
        ctx = CheckContext(path="/nonexistent/x.urdf", kind=kind, robot=None, options=dict(rule.options))
        assert list(rule().check(ctx)) == []
