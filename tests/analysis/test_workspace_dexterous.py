"""The dexterous workspace and reachability map, and the orientation sets they test.

The planar 3R (l1, l2, l3 = 0.5, 0.4, 0.1 m, no limits) reaches the position p with heading phi
when its wrist w = p - l3 (cos phi, sin phi) lies in the 2R ring |l1 - l2| <= |w| <= l1 + l2.
Over all headings |w| runs through [| |p| - l3 |, |p| + l3], so p is dexterous exactly when
|p| + l3 <= l1 + l2 and | |p| - l3 | >= |l1 - l2|: the ring 0.2 <= |p| <= 0.8 m (Craig's
"dexterous workspace of a planar 3R"), of area pi (0.8^2 - 0.2^2) = 0.6 pi.

With K headings 2 pi k / K, a voxel centre just outside the ring may still reach all K: the
heading that fails is the one pointing back to the base (outer edge) or away from it (inner
edge), and the nearest tested heading is at most pi / K from it. At the outer edge that heading
fails when r^2 + l3^2 + 2 r l3 cos(pi / K) > (l1 + l2)^2, at the inner edge when
r < 2 l3 cos(pi / K) (for l1 - l2 = l3). Those are the radii the test holds the map to.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from robokin.analysis.workspace import workspace
from robokin.analysis.workspace_dexterous import orientation_set, super_fibonacci_quaternions
from robokin.analysis.workspace_sampling import Pilot

from ._robots import PlanarThreeRIK, shell, shell_wrist, three_r

L1, L2, L3 = 0.5, 0.4, 0.1


@pytest.fixture(scope="module")
def planar_map():
    ik = PlanarThreeRIK(L1, L2, L3)
    ws = workspace(three_r(L1, L2, L3), "tool", samples=400_000, voxel=0.02, dexterous=True, orientations=16,
                   ik=ik, manipulability_share=0.0)
    return ws, ik


def test_planar_three_r_dexterous_ring(planar_map):
    ws, _ = planar_map
    K = 16
    assert ws.rotation_rank == 1 and ws.orientations.shape == (K, 3, 3)
    exact = math.pi * ((L1 + L2 - L3) ** 2 - (abs(L1 - L2) + L3) ** 2)
    assert abs(ws.dexterous.value - exact) <= ws.dexterous.uncertainty
    assert ws.dexterous.uncertainty < 0.1 * exact
    assert ws.summary()["dexterous_area"] == pytest.approx(ws.dexterous.value)
    assert ws.summary()["dexterous_volume"] == 0.0  # a planar arm has no volume

    g = ws.grid
    X, Y = np.meshgrid(g.axis_centres(0), g.axis_centres(1), indexing="ij")
    R = np.hypot(X, Y)
    share = ws.share[:, :, 0]
    tested = np.isfinite(share)
    assert np.array_equal(tested, ws.counts[:, :, 0] > 0)  # every reachable voxel, and only those
    inside = (R >= abs(L1 - L2) + L3) & (R <= L1 + L2 - L3)
    assert np.all(share[inside] == 1.0)
    c = math.cos(math.pi / K)
    outer_fail = R ** 2 + L3 ** 2 + 2 * R * L3 * c > (L1 + L2) ** 2
    inner_fail = R < 2 * L3 * c
    assert np.all(share[tested & (outer_fail | inner_fail)] < 1.0)
    dexterous_r = R[share == 1.0]
    assert dexterous_r.max() == pytest.approx(L1 + L2 - L3, abs=0.02)
    assert dexterous_r.min() == pytest.approx(abs(L1 - L2) + L3, abs=0.02)


def test_every_reachable_voxel_is_asked_once_per_orientation(planar_map):
    ws, ik = planar_map
    assert ik.targets == int((ws.counts > 0).sum()) * len(ws.orientations)


def test_share_is_the_fraction_of_headings(planar_map):
    """A voxel at radius ~0.9 m (outside the dexterous ring) reaches only the headings whose
    wrist stays within 0.9 m: recount them here from the closed form for one voxel."""
    ws, _ = planar_map
    g = ws.grid
    i, j = np.argwhere(np.isfinite(ws.share[:, :, 0]) & (ws.share[:, :, 0] < 1))[0]
    p = np.array([g.axis_centres(0)[i], g.axis_centres(1)[j]])
    phi = np.arctan2(ws.orientations[:, 1, 0], ws.orientations[:, 0, 0])
    w = p[None, :] - L3 * np.stack([np.cos(phi), np.sin(phi)], -1)
    reach = np.linalg.norm(w, axis=1)
    expected = np.mean((reach >= abs(L1 - L2)) & (reach <= L1 + L2))
    assert ws.share[i, j, 0] == pytest.approx(expected)


def test_super_fibonacci_is_uniform_on_so3():
    """Haar measure on SO(3) has E[R] = 0 and E[R (x) R] = I/3 (x) I; a uniform set of 200
    orientations has a small mean and covers SO(3): every orientation of a random test set lies
    within 40 deg of one of them (200 random ones leave gaps of about 50 deg)."""
    q = super_fibonacci_quaternions(200)
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0)
    R = Rotation.from_quat(q)
    assert np.abs(R.as_matrix().mean(axis=0)).max() < 0.02
    probe = Rotation.random(2000, random_state=1)
    gap = np.array([np.min((R * p.inv()).magnitude()) for p in probe])
    assert np.degrees(gap.max()) < 40
    pairwise = np.array([np.sort((R * R[i].inv()).magnitude())[1] for i in range(len(q))])
    assert np.degrees(pairwise.min()) > 10  # no two nearly equal


def test_rank_one_set_turns_about_the_axis():
    axis = np.array([0.0, 0.6, 0.8])
    R0 = Rotation.from_euler("xyz", [0.3, -0.2, 1.0]).as_matrix()
    pilot = Pilot((False,) * 3, (0.0,) * 3, 3, 1, tuple(axis), R0)
    Rs = orientation_set(pilot, 8)
    relative = Rotation.from_matrix(Rs @ R0.T).as_rotvec()
    angles = np.linalg.norm(relative, axis=1)
    assert np.allclose(np.sort(np.mod(np.where(relative @ axis < 0, -angles, angles), 2 * np.pi)),
                       2 * np.pi * np.arange(8) / 8, atol=1e-9)
    mask = angles > 1e-9
    assert np.allclose(np.abs(relative[mask] / angles[mask, None] @ axis), 1.0)


def test_constant_orientation_set_is_one():
    R0 = Rotation.from_euler("z", 0.5).as_matrix()
    assert np.array_equal(orientation_set(Pilot((False,) * 3, (0.0,) * 3, 3, 0, None, R0), 50), R0[None])


def test_rank_two_arm_has_no_dexterous_voxel():
    """The shell arm (yaw, pitch, radial slider) turns its tip about two axes only: tested with
    orientations over SO(3), no voxel reaches all of them, and the result says why."""
    def ik(robot, T, tip, base):  # an oracle: reached when the tip's x axis points at the target
        p = T[:, :3, 3]
        r = np.linalg.norm(p, axis=1)
        return (r >= 0.3) & (r <= 0.8) & (np.einsum("ni,ni->n", T[:, :3, 0], p) > r * (1 - 1e-9))

    ws = workspace(shell(0.3, 0.8), "tip", samples=100_000, voxel=0.1, dexterous=True, orientations=20, ik=ik,
                   manipulability_share=0.0)
    assert ws.rotation_rank == 2
    assert ws.dexterous_volume == 0.0
    assert any("two independent axes" in n for n in ws.notes)


# -- the same maps on robokin's own batch IK ------------------------------------------------------

def _expected_share(ws, reachable_k) -> np.ndarray:
    """Per tested voxel, the share of the orientations reachable in closed form."""
    keys = np.flatnonzero(np.isfinite(ws.share.ravel()))
    centres = ws.grid.centres(keys)
    ok = np.stack([reachable_k(centres, R) for R in ws.orientations], axis=1)
    return keys, ok.mean(axis=1)


def _compare_with_closed_form(ws, reachable_k, missed_share):
    keys, expected = _expected_share(ws, reachable_k)
    got = ws.share.ravel()[keys]
    K = len(ws.orientations)
    # no orientation is reported reached that cannot be (every IK answer is verified by FK) ...
    assert np.all(got <= expected + 1e-12)
    # ... and few reachable ones are missed (numeric IK with a bounded number of restarts)
    missed = (expected - got).sum() * K
    assert missed <= missed_share * expected.sum() * K, (missed, expected.sum() * K)
    return keys, expected, got


def test_planar_three_r_map_by_batch_ik():
    """The planar 3R's map by ``robokin.ik``: every voxel's share against the closed form, and
    the dexterous ring of radii 0.2 and 0.8 m."""
    K = 12
    ws = workspace(three_r(L1, L2, L3), "tool", samples=200_000, voxel=0.05, dexterous=True, orientations=K,
                   manipulability_share=0.0)

    def reachable(p, R):
        phi = math.atan2(R[1, 0], R[0, 0])
        w = np.linalg.norm(p[:, :2] - L3 * np.array([math.cos(phi), math.sin(phi)]), axis=1)
        return (w >= abs(L1 - L2)) & (w <= L1 + L2)

    keys, expected, got = _compare_with_closed_form(ws, reachable, 0.002)
    exact = math.pi * ((L1 + L2 - L3) ** 2 - (abs(L1 - L2) + L3) ** 2)
    assert abs(ws.dexterous.value - exact) <= ws.dexterous.uncertainty < 0.25 * exact
    r = np.linalg.norm(ws.grid.centres(keys)[:, :2], axis=1)
    assert r[got == 1.0].max() <= L1 + L2 - L3 + 0.05 and r[got == 1.0].min() >= abs(L1 - L2) + L3 - 0.05


def test_spatial_six_dof_map_by_batch_ik():
    """A 6-dof arm over SO(3): the shell arm (wrist centre anywhere in a <= |w| <= b) with a
    spherical wrist and a tool lt beyond it. The tip reaches position p with orientation R when
    w = p - lt R e_z lies in the shell; over all R, w runs over the sphere of radius lt about p,
    so the dexterous workspace is the shell a + lt <= |p| <= b - lt, of volume
    4/3 pi ((b - lt)^3 - (a + lt)^3)."""
    a, b, lt = 0.3, 0.9, 0.1
    ws = workspace(shell_wrist(a, b, lt), "tool", samples=300_000, voxel=0.2, dexterous=True, orientations=12,
                   manipulability_share=0.0)
    assert ws.rotation_rank == 3 and ws.orientations.shape == (12, 3, 3)

    def reachable(p, R):
        w = np.linalg.norm(p - lt * R[:, 2], axis=1)
        return (w >= a) & (w <= b)

    keys, expected, got = _compare_with_closed_form(ws, reachable, 0.01)
    r = np.linalg.norm(ws.grid.centres(keys), axis=1)
    shell_of_dexterity = (r >= a + lt) & (r <= b - lt)
    assert shell_of_dexterity.sum() > 50 and np.all(expected[shell_of_dexterity] == 1.0)
    found = got == 1.0
    assert np.all(expected[found] == 1.0)
    assert found.sum() >= 0.95 * (expected == 1.0).sum()
    assert ws.dexterous.voxels == found.sum()
