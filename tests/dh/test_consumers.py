"""The committed URDFs generated from robots/*.dh.yaml load in urdf_parser_py, yourdfpy and
Pinocchio, and every one of them has the DH table's FK."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robokin.dh import fk_dh
from robokin.io.dh import read_dh_table

from ..references import require_pinocchio
from ._tables import configurations

ROBOTS = Path(__file__).resolve().parents[2] / "robots"
TABLES = sorted(ROBOTS.glob("*.dh.yaml"))
IDS = [p.name for p in TABLES]


def _urdf(table_path: Path) -> Path:
    return table_path.with_name(table_path.name.replace(".dh.yaml", "_dh.urdf"))


def _clip(table, q):  # type: ignore[no-untyped-def]
    lo = np.array([r.lower if r.lower is not None else -np.pi for r in table.rows])
    hi = np.array([r.upper if r.upper is not None else np.pi for r in table.rows])
    return np.clip(q, lo, hi)


def test_there_are_five_tables() -> None:
    assert len(TABLES) >= 5


@pytest.mark.parametrize("path", TABLES, ids=IDS)
def test_pinocchio_fk_equals_table(path: Path) -> None:
    pin = require_pinocchio()
    table = read_dh_table(path)
    model = pin.buildModelFromUrdf(str(_urdf(path)))
    data = model.createData()
    assert model.nq == table.dof
    names = [model.names[i] for i in range(1, model.njoints)]
    order = [names.index(r.name) for r in table.rows]  # pinocchio's q order is its joint order
    tool = model.getFrameId(table.tool_link or "tool")
    for q in _clip(table, configurations(table.dof, seed=4)):
        q_pin = np.zeros(model.nq)
        q_pin[order] = q
        pin.framesForwardKinematics(model, data, q_pin)
        np.testing.assert_allclose(data.oMf[tool].homogeneous, fk_dh(table, q), rtol=0, atol=1e-12)


@pytest.mark.parametrize("path", TABLES, ids=IDS)
def test_yourdfpy_fk_equals_table(path: Path) -> None:
    import yourdfpy  # a dependency of robokin itself
    table = read_dh_table(path)
    urdf = yourdfpy.URDF.load(str(_urdf(path)), load_meshes=False, build_scene_graph=True)
    root = urdf.base_link
    for q in _clip(table, configurations(table.dof, seed=5)):
        urdf.update_cfg({r.name: v for r, v in zip(table.rows, q)})
        T = urdf.get_transform(table.tool_link or "tool", root)
        np.testing.assert_allclose(T, fk_dh(table, q), rtol=0, atol=1e-12)


@pytest.mark.parametrize("path", TABLES, ids=IDS)
def test_urdf_parser_py_reads_limits_and_chain(path: Path) -> None:
    from urdf_parser_py.urdf import URDF

    table = read_dh_table(path)
    robot = URDF.from_xml_string(_urdf(path).read_text().encode())
    chain = robot.get_chain(robot.get_root(), table.tool_link or "tool", links=False)
    movable = [robot.joint_map[n] for n in chain if robot.joint_map[n].type != "fixed"]
    assert [j.name for j in movable] == [r.name for r in table.rows]
    for j, row in zip(movable, table.rows):
        assert j.type == row.type.value
        assert j.limit.effort > 0 and j.limit.velocity > 0
        if row.lower is not None:
            assert (j.limit.lower, j.limit.upper) == pytest.approx((row.lower, row.upper), abs=1e-15)
