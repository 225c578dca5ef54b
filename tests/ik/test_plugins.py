"""Backends from other packages: found through the entry-point group, listed, used; a broken one is
isolated. The example package under examples/ is made visible to importlib.metadata by a
.dist-info folder on sys.path, which is what `pip install` writes."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.ik import registry

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "robokin-ik-example"


def _install(tmp_path: Path, name: str, entry_points: str) -> None:
    dist = tmp_path / f"{name}-0.1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.1.0\n")
    (dist / "entry_points.txt").write_text(entry_points)


@pytest.fixture
def site(tmp_path, monkeypatch):  # type: ignore[no-untyped-def]
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.syspath_prepend(str(EXAMPLE / "src"))
    yield tmp_path
    sys.modules.pop("robokin_ik_example", None)
    sys.modules.pop("broken_plugin", None)
    registry.reload_plugins()


def test_an_entry_point_backend_is_listed_and_solves(site, run) -> None:  # type: ignore[no-untyped-def]
    _install(site, "robokin-ik-example", "[robokin.ik_solvers]\ndls = robokin_ik_example:DampedLeastSquares\n")
    registry.reload_plugins()
    listed = {s["name"]: s for s in run("solvers", "--format", "json").json()["solvers"]}
    assert listed["dls"]["available"] and listed["dls"]["origin"] == "plugin robokin-ik-example"
    robot = robokin.load(Path(__file__).resolve().parents[2] / "robots" / "puma560.urdf")
    q = np.array([0.4, -0.6, 0.3, 0.2, 0.5, -0.4])
    res = robokin.ik(robot, robot.fk(q, link="flange"), tip="flange", solver="dls", seed=q + 0.1,
                     tol_pos=1e-5, tol_rot=1e-5)
    assert res.success and res.solver == "dls"


def test_a_broken_plugin_is_reported_not_raised(site, run) -> None:  # type: ignore[no-untyped-def]
    (site / "broken_plugin.py").write_text("raise ImportError('this plugin is broken on purpose')\n")
    _install(site, "broken-plugin", "[robokin.ik_solvers]\nbroken = broken_plugin:Backend\n"
                                    "notabackend = json:dumps\n")
    registry.reload_plugins()
    result = run("solvers", "--format", "json")
    assert result.exit_code == 0
    listed = {s["name"]: s for s in result.json()["solvers"]}
    assert not listed["broken"]["available"] and "broken on purpose" in listed["broken"]["error"]
    assert not listed["notabackend"]["available"] and "not a robokin.ik.Backend" in listed["notabackend"]["error"]
    assert listed["lm"]["available"], "a broken plugin must not take the built-ins down"
    from robokin.errors import SolverUnavailableError

    with pytest.raises(SolverUnavailableError, match="broken on purpose"):
        robokin.ik.get_backend("broken")


def test_example_package_tests_pass(site) -> None:  # type: ignore[no-untyped-def]
    """The example's own test, run here so CI keeps the example working."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("example_test", EXAMPLE / "tests" / "test_dls.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.test_dls_solves_a_reachable_target_and_robokin_verifies_it()
