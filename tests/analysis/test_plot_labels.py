"""robokin plot names its frames without overprinting (issue 17): Talos (example-robot-data) piled its
labels into one cluster and the Panda's finger labels were drawn over each other."""

from __future__ import annotations

import warnings
from pathlib import Path

import pytest

import robokin
from robokin.analysis.plot_skeleton import plot_skeleton

EXAMPLES = Path(__file__).resolve().parents[1] / "corpus/example-robot-data"


def _labels(fig, names):  # type: ignore[no-untyped-def]
    """The drawn text boxes [px] of the frame labels (the text alone, without a leader line)."""
    from matplotlib.text import Text

    renderer = fig.canvas.get_renderer()
    ax = fig.axes[0]
    return {t.get_text(): Text.get_window_extent(t, renderer) for t in ax.texts if t.get_text() in names}


@pytest.mark.parametrize("path", ["talos_data/robots/talos_reduced.urdf", "panda_description/urdf/panda.urdf"])
def test_frame_labels_do_not_overlap(path: str, tmp_path: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        robot = robokin.load(EXAMPLES / path)
    fig = plot_skeleton(robot, None, tmp_path / "skeleton.png")
    ax = fig.axes[0]
    boxes = _labels(fig, set(robot.link_names))
    drawn = {t.get_text() for t in ax.texts}
    expected = {robot.link_names[0]} | {n for n in robot.link_names
                                        if n not in {j.parent for j in robot.tree_joints}}
    assert drawn >= expected and len(boxes) == len(expected)
    items = sorted(boxes.items())
    for i, (a, A) in enumerate(items):
        for b, B in items[i + 1:]:
            overlap_w = min(A.x1, B.x1) - max(A.x0, B.x0)
            overlap_h = min(A.y1, B.y1) - max(A.y0, B.y0)
            assert overlap_w <= 0.5 or overlap_h <= 0.5, f"{a!r} and {b!r} overprint each other"
