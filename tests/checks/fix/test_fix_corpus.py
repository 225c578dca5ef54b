"""``--fix --unsafe-fixes`` over the real corpus (tests/corpus), verified against independent readers:
robokin's own loader and FK, urdfdom's ``check_urdf``, and MuJoCo (see corpus_fix.py and
mujoco_corpus.py, which also print the counts)."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from tests.references import require_check_urdf, require_module

from .corpus_fix import verify_corpus
from .mujoco_corpus import before_after

REPO = Path(__file__).resolve().parents[3]
UNFIXABLE = ["example-robot-data/human_description/robots/human.urdf",
             "example-robot-data/icub_description/robots/icub.urdf",
             "mit-manipulation/models/floating_joint.urdf",
             "pybullet_data/laikago/laikago.urdf",
             "pybullet_data/laikago/laikago_toes.urdf",
             "pybullet_data/laikago/laikago_toes_limits.urdf"]


def test_fixed_corpus_files_load_parse_keep_fk_lose_the_fixed_findings_and_change_only_the_spans(tmp_path):
    verdicts = verify_corpus(tmp_path, require_check_urdf())
    problems = [f"{v.path}: {p}" for v in verdicts for p in v.problems]
    assert problems == []
    fixed = Counter()
    for v in verdicts:
        fixed.update(v.fixed)
    # the corpus has published tensors that break the triangle inequality, are not positive
    # definite, zero, or implausible for their geometry: each kind must be among the repairs
    assert len(verdicts) >= 80, len(verdicts)  # 84 files, 368 findings when this was written
    assert {"IN01", "IN02", "IN03", "IN04", "IN05", "JL02", "SC11", "XML05"} <= set(fixed), fixed


def test_mujoco_loads_every_corpus_file_it_refused_for_its_inertias_after_the_fixes(tmp_path, monkeypatch):
    require_module("mujoco", "mujoco", "MuJoCo")
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT to the working folder
    before, still, errors = before_after(tmp_path, density=1000.0)
    assert len(before) >= 30, before  # 32 when this was written
    # what remains needs what the files do not hold: a mass (MS02 needs geometry for --density),
    # or geometry for a zero tensor (IN03), where the only geometry is a mesh the corpus lacks
    assert still == sorted(UNFIXABLE), errors
    assert not (REPO / "MUJOCO_LOG.TXT").exists()  # MuJoCo's log went to tmp_path


def test_the_span_check_sees_a_change_outside_the_spans():
    from .corpus_fix import only_spans_changed

    before = '<a x="1"/> <b y="2"/>'
    assert only_spans_changed(before, '<a x="10"/> <b y="2"/>', [(6, 7)])
    assert only_spans_changed(before, '<a x="10"/> <b y="3"/>', [(6, 7), (17, 18)])
    assert not only_spans_changed(before, '<a x="10"/>  <b y="2"/>', [(6, 7)])  # a space added elsewhere
    assert not only_spans_changed(before, '<a x="10"/> <b y="3"/>', [(6, 7)])
    assert only_spans_changed(before, before, [])
