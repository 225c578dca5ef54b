"""Shared fixtures of the check tests: the test-only ZZ rules, registered for one test."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

from ..cli.conftest import run  # noqa: F401 - the CLI fixture, for the tests that run `robokin check`

DATA = Path(__file__).parent / "data_engine"


def zz_module():
    """tests/checks/data_engine/zz_rules.py, imported once."""
    name = "robokin_test_zz_rules"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, DATA / "zz_rules.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


@pytest.fixture
def zz():
    """The ZZ test rules, registered for the duration of one test."""
    module = zz_module()
    with module.registered():
        yield module
