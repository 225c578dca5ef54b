"""The sampled workspace against workspaces known in closed form.

Each area or volume must lie within the uncertainty robokin reports, and that uncertainty must be
small (a few per cent), so that an estimate off by more than its discretisation cannot pass. The
limited 2R is also checked voxel by voxel against an independent membership test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import robokin
from robokin.analysis.workspace import workspace

from ..cli.conftest import ROBOTS
from ._robots import shell, two_r


def _check_measure(value: float, uncertainty: float, exact: float, max_relative: float) -> None:
    assert abs(value - exact) <= uncertainty, (value, uncertainty, exact)
    assert uncertainty <= max_relative * exact, f"uncertainty {uncertainty} too wide to mean anything"


@pytest.mark.parametrize("l1, l2", [(0.5, 0.3), (0.25, 0.6)])
def test_two_r_ring_area(l1, l2):
    """No joint limits: the ring between |l1 - l2| and l1 + l2 (the lecture),
    area pi ((l1 + l2)^2 - (l1 - l2)^2) = 4 pi l1 l2."""
    ws = workspace(two_r(l1, l2), "tool", samples=1_000_000, voxel=0.01, manipulability_share=0.0)
    exact = math.pi * ((l1 + l2) ** 2 - (l1 - l2) ** 2)
    assert ws.dimension == 2 and ws.grid.flat == (False, False, True)
    assert ws.volume == 0.0
    _check_measure(ws.area, ws.reachable.uncertainty, exact, 0.03)
    assert not ws.reachable.more_samples_would_change_it
    assert l1 + l2 - 1e-3 <= ws.reach_max <= l1 + l2 + 1e-12
    assert abs(l1 - l2) - 1e-12 <= ws.reach_min <= abs(l1 - l2) + 1e-3
    assert np.allclose(ws.bounds_min[:2], -(l1 + l2), atol=2e-3)
    assert np.allclose(ws.bounds_max[:2], l1 + l2, atol=2e-3)
    assert ws.bounds_min[2] == ws.bounds_max[2] == 0.0


def _in_limited_two_r(x: np.ndarray, y: np.ndarray, l1: float, l2: float) -> np.ndarray:
    """Whether (x, y) is reached with q1, q2 in [0, pi] (see the derivation in the test below)."""
    r = np.hypot(x, y)
    c2 = (r * r - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    ring = np.abs(c2) <= 1.0
    q2 = np.arccos(np.clip(c2, -1.0, 1.0))                       # the only solution in [0, pi]
    beta = np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2))     # angle of p from link 1
    q1 = np.mod(np.arctan2(y, x) - beta, 2 * math.pi)
    return ring & (q1 <= math.pi)


@pytest.mark.parametrize("l1, l2", [(0.5, 0.4), (0.3, 0.5)])
def test_two_r_limited_to_half_turns(l1, l2):
    """q1, q2 in [0, pi] (the lecture's question). Derivation of the area:

    The tip is p = l1 e(q1) + l2 e(q1 + q2) with e(a) = (cos a, sin a). Its distance from the
    base, r(q2) = sqrt(l1^2 + l2^2 + 2 l1 l2 cos q2), falls strictly from l1 + l2 at q2 = 0 to
    |l1 - l2| at q2 = pi, so q2 in [0, pi] <-> r in [|l1 - l2|, l1 + l2] one to one. The polar
    angle of p is q1 + beta(q2), with beta(q2) = atan2(l2 sin q2, l1 + l2 cos q2) fixed by q2.
    For a fixed r, q1 sweeping [0, pi] therefore traces the arc of angles [beta, beta + pi]: an
    arc of angular length pi at every radius, whatever beta is. In polar coordinates

        A = integral over r from |l1 - l2| to l1 + l2 of (pi) r dr
          = (pi / 2) ((l1 + l2)^2 - (l1 - l2)^2) = 2 pi l1 l2,

    exactly half of the unlimited ring, though the region is a twisted half ring (its ends are
    the arcs q1 = 0 and q1 = pi traced by q2, circles of radius l2 about the elbow).
    """
    v = 0.01
    ws = workspace(two_r(l1, l2, 0.0, math.pi), "tool", samples=1_000_000, voxel=v, manipulability_share=0.0)
    _check_measure(ws.area, ws.reachable.uncertainty, 2 * math.pi * l1 * l2, 0.05)
    # voxel by voxel: a voxel whose neighbourhood (a circle of 1.5 voxels about its centre, and
    # the centre) is inside must be occupied; an occupied voxel, widened by half a voxel on each
    # side, must touch the region: one of 21 x 21 points spread over it is inside, or it holds a
    # point of the region's boundary, the image of the edges of the square [0, pi]^2 (where an end
    # arc meets the outer circle the region is a sliver far thinner than the points' spacing)
    g = ws.grid
    X, Y = np.meshgrid(g.axis_centres(0), g.axis_centres(1), indexing="ij")
    ring = [(0.0, 0.0)] + [(1.5 * v * math.cos(a), 1.5 * v * math.sin(a))
                           for a in np.linspace(0, 2 * math.pi, 24, endpoint=False)]
    inside = np.stack([_in_limited_two_r(X + dx, Y + dy, l1, l2) for dx, dy in ring])
    occupied = ws.counts[:, :, 0] > 0
    assert np.all(occupied[inside.all(axis=0)])
    cx, cy = X[occupied], Y[occupied]
    offsets = np.linspace(-v, v, 21)
    touches = np.zeros(cx.shape, dtype=bool)
    for dx in offsets:
        for dy in offsets:
            touches |= _in_limited_two_r(cx + dx, cy + dy, l1, l2)
    t = np.linspace(0.0, math.pi, 20_001)
    edges = [(t, 0 * t), (t, 0 * t + math.pi), (0 * t, t), (0 * t + math.pi, t)]
    B = np.concatenate([np.stack([l1 * np.cos(a) + l2 * np.cos(a + b), l1 * np.sin(a) + l2 * np.sin(a + b)], -1)
                        for a, b in edges])
    for i in np.flatnonzero(~touches):
        chebyshev = np.max(np.abs(B - [cx[i], cy[i]]), axis=1)
        touches[i] = chebyshev.min() <= v
    assert np.all(touches)
    assert inside.all(axis=0).sum() > 0.8 * occupied.sum()


def test_shell_volume():
    """Yaw (continuous), pitch in [-pi/2, pi/2], then a prismatic joint r in [a, b] along the arm:
    every direction at every distance in [a, b], the spherical shell of volume 4/3 pi (b^3 - a^3)."""
    a, b = 0.3, 0.8
    ws = workspace(shell(a, b), "tip", samples=4_000_000, voxel=0.025, manipulability_share=0.0)
    assert ws.dimension == 3 and ws.area is None
    _check_measure(ws.volume, ws.reachable.uncertainty, 4 / 3 * math.pi * (b ** 3 - a ** 3), 0.08)
    assert b - 1e-3 <= ws.reach_max <= b + 1e-12
    assert a - 1e-12 <= ws.reach_min <= a + 1e-3


@pytest.mark.parametrize("samples", [10_000, 100_000])
def test_few_samples_say_more_would_change_it(samples):
    """The ring at a 1 cm voxel has about 18,800 voxels: 10^4 samples leave most of them empty,
    10^5 leave a few per cent. Either way the estimate is low and the result says that more
    samples would change it; at 10^5 the uncertainty (with Chao1's estimate of the voxels not
    yet hit) still covers the truth. (At 10^4 Chao1, a lower bound, cannot: the flag is then what
    tells the user.)"""
    l1, l2 = 0.5, 0.3
    ws = workspace(two_r(l1, l2), "tool", samples=samples, voxel=0.01, manipulability_share=0.0)
    exact = 4 * math.pi * l1 * l2
    assert ws.reachable.more_samples_would_change_it
    assert ws.area < exact
    if samples >= 100_000:
        assert ws.area + ws.reachable.uncertainty >= exact


def test_planar3r_robot_is_an_area_in_the_xy_plane():
    robot = robokin.load(ROBOTS / "planar3r.urdf")
    ws = workspace(robot, "tool", samples=200_000, manipulability_share=0.0)
    assert ws.grid.flat == (False, False, True) and ws.grid.shape[2] == 1
    assert ws.voxel == 0.02  # the reach bound 1.0 m over 50, a round number
    assert ws.summary()["volume"] == 0.0 and ws.summary()["area"] == pytest.approx(ws.area)
    # its limits (q1 +-170 deg, q2 +-150 deg, q3 +-170 deg) cannot reach the base: inner radius > 0
    assert 0.0 < ws.reach_min < 0.4 and 0.99 < ws.reach_max <= 1.0 + 1e-12


def test_relative_to_a_moving_link():
    """The planar 3R's tool relative to link1: joint1 no longer moves it; the tool is l1 = 0.5 m
    out along link1's x plus the 2R of l2 = 0.4 and 0.1 m, so at most 1.0 m from link1's origin
    (stretched, q2 = q3 = 0) and at least 0.5 - 0.4 - 0.1 = 0 m."""
    robot = robokin.load(ROBOTS / "planar3r.urdf")
    ws = workspace(robot, "tool", base="link1", samples=200_000, manipulability_share=0.0)
    assert ws.base == "link1"
    assert 1.0 - 1e-3 <= ws.reach_max <= 1.0 + 1e-12
    assert ws.bounds_max[0] == pytest.approx(1.0, abs=1e-3)
    # joint2 within +-150 deg keeps the elbow (link2's origin at 0.5 + 0.4 e(q2)) off the far side:
    # the tool's x never drops below 0.5 + 0.4 cos(150 deg) - 0.1 = 0.0536 m
    assert ws.bounds_min[0] >= 0.5 + 0.4 * math.cos(math.radians(150)) - 0.1 - 1e-9
