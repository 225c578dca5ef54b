"""Labels of points in a 3-D matplotlib plot that do not overprint each other.

Each label's point is projected to the screen at the final view; labels are placed one by one,
from the top of the picture down, at the first of a ring of candidate offsets (right, left, above,
below, the diagonals; nearer rings first) whose text box meets no label already placed nor any
labelled point, and joined to their point by a thin leader when they sit away from it. Where every
candidate collides, the one that overlaps least is taken. Text boxes are measured by the
renderer that draws them, with a margin.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["place_labels"]

_RINGS = (6.0, 16.0, 30.0, 48.0, 70.0, 96.0)               # offset radii [pt]
_ANGLES = (0.0, 180.0, 30.0, -30.0, 150.0, -150.0, 90.0, -90.0, 60.0, -60.0, 120.0, -120.0)   # [deg]
_DOT = 3.0                                                 # half size of a labelled point [pt]
_GAP = 2.0                                                 # kept between two labels' text [pt]


def _box(x: float, y: float, w: float, h: float, angle: float) -> tuple[float, float, float, float]:
    """(x0, y0, x1, y1) of a text box whose anchor side faces the point at offset (x, y)."""
    c = math.cos(math.radians(angle))
    if c > 0.3:
        x0 = x - _GAP
    elif c < -0.3:
        x0 = x - w + _GAP
    else:
        x0 = x - w / 2
    y0 = y - h / 2
    if abs(c) <= 0.3:
        y0 = y if math.sin(math.radians(angle)) > 0 else y - h
    return x0, y0, x0 + w, y0 + h


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    return max(0.0, min(a[2], b[2]) - max(a[0], b[0])) * max(0.0, min(a[3], b[3]) - max(a[1], b[1]))


def place_labels(fig: Any, ax: Any, items: Sequence[tuple[str, np.ndarray]], fontsize: float = 7.0) -> list[Any]:
    """Annotate ``ax`` (a 3-D axes whose view and limits are final) with (text, point (3,) [data])
    pairs; returns the annotations."""
    from matplotlib.font_manager import FontProperties
    from mpl_toolkits.mplot3d import proj3d

    fig.draw_without_rendering()   # the layout (constrained) and the projection of the final picture
    M = ax.get_proj()
    per_point = 72.0 / fig.dpi
    renderer = fig.canvas.get_renderer()
    font = FontProperties(size=fontsize)
    anchors = []
    for text, p in items:
        x2, y2, _ = proj3d.proj_transform(float(p[0]), float(p[1]), float(p[2]), M)
        sx, sy = ax.transData.transform((x2, y2)) * per_point     # screen position [pt]
        anchors.append((text, (x2, y2), float(sx), float(sy)))
    taken = [(sx - _DOT, sy - _DOT, sx + _DOT, sy + _DOT) for _, _, sx, sy in anchors]
    out = []
    for text, xy, sx, sy in sorted(anchors, key=lambda a: (-a[3], a[2])):
        w, h, _ = renderer.get_text_width_height_descent(text, font, ismath=False)
        w, h = w * per_point + 2 * _GAP, h * per_point + 2 * _GAP    # [pt], with a gap all round
        best = None
        for radius in _RINGS:
            for angle in _ANGLES:
                dx, dy = radius * math.cos(math.radians(angle)), radius * math.sin(math.radians(angle))
                box = _box(sx + dx, sy + dy, w, h, angle)
                own = (sx - _DOT, sy - _DOT, sx + _DOT, sy + _DOT)
                cost = sum(_overlap(box, other) for other in taken if other != own)
                if best is None or cost < best[0]:
                    best = (cost, dx, dy, box, angle)
                if cost == 0.0:
                    break
            if best is not None and best[0] == 0.0:
                break
        assert best is not None
        _, dx, dy, box, angle = best
        taken.append(box)
        c = math.cos(math.radians(angle))
        ha = "left" if c > 0.3 else ("right" if c < -0.3 else "center")
        va = "center" if abs(c) > 0.3 else ("bottom" if dy > 0 else "top")
        leader = {"arrowstyle": "-", "color": "0.45", "linewidth": 0.5, "shrinkA": 0.0, "shrinkB": 1.5}
        out.append(ax.annotate(text, xy=xy, xycoords="data", xytext=(dx, dy), textcoords="offset points",
                               fontsize=fontsize, ha=ha, va=va, annotation_clip=False, in_layout=False,
                               bbox={"boxstyle": "square,pad=0.05", "facecolor": "white", "edgecolor": "none",
                                     "alpha": 0.75},
                               arrowprops=leader if math.hypot(dx, dy) > _RINGS[0] + 1 else None))
    return out
