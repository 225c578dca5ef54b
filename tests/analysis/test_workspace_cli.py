"""``robokin workspace`` and ``robokin plot`` through robokin's own main(): the contract's JSON, the
files they write, and one-line errors with exit 2."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ..cli.conftest import ROBOTS

SHELL = """<robot name="shell"><link name="base"/><link name="yaw"/><link name="pitch"/><link name="tip"/>
<joint name="q1" type="continuous"><parent link="base"/><child link="yaw"/><axis xyz="0 0 1"/></joint>
<joint name="q2" type="revolute"><parent link="yaw"/><child link="pitch"/><axis xyz="0 1 0"/>
  <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/></joint>
<joint name="r" type="prismatic"><parent link="pitch"/><child link="tip"/><axis xyz="1 0 0"/>
  <limit lower="0.3" upper="0.8" effort="1" velocity="1"/></joint></robot>"""


@pytest.fixture
def shell_urdf(tmp_path):
    path = tmp_path / "shell.urdf"
    path.write_text(SHELL)
    return path


def test_json_holds_the_contract(run, shell_urdf):
    r = run("workspace", shell_urdf, "--tip", "tip", "--samples", "1e6", "--voxel", "0.04", "--format", "json")
    assert r.exit_code == 0, r.stderr
    d = r.json()
    assert list(d)[:8] == ["robot", "tip", "samples", "voxel", "bounds", "reach", "volume", "dexterous_volume"]
    assert (d["robot"], d["tip"], d["samples"], d["voxel"]) == ("shell", "tip", 1_000_000, 0.04)
    assert set(d["bounds"]) == {"min", "max"} and set(d["reach"]) == {"max", "min"}
    assert np.allclose(d["bounds"]["min"], [-0.8, -0.8, -0.8], atol=0.01)
    assert np.allclose(d["bounds"]["max"], [0.8, 0.8, 0.8], atol=0.01)
    assert d["reach"]["max"] == pytest.approx(0.8, abs=1e-3) and d["reach"]["min"] == pytest.approx(0.3, abs=1e-3)
    exact = 4 / 3 * math.pi * (0.8 ** 3 - 0.3 ** 3)
    assert abs(d["volume"] - exact) <= d["volume_uncertainty"] < 0.15 * exact
    assert d["dexterous_volume"] is None
    assert d["dimension"] == 3 and d["base"] == "base"


def test_text_reports_figures_and_when_to_sample_more(run, shell_urdf):
    r = run("workspace", shell_urdf, "--tip", "tip", "--samples", "20000", "--voxel", "0.02")
    assert r.exit_code == 0, r.stderr
    out = r.stdout
    assert "20,000 samples" in out and "voxel 0.02 m" in out
    assert "reach      max 0.7999" in out and "min 0.3000" in out
    assert "volume" in out and "m³" in out and "±" in out
    # 20,000 samples for ~140,000 voxels: most are not reached yet, so ten times as many
    assert "more samples would change it" in out and "--samples 200000" in out


def test_output_npz(run, tmp_path):
    out = tmp_path / "map.npz"
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--samples", "50000", "-o", out,
            "--format", "json", "--manipulability-share", "0.5")
    assert r.exit_code == 0, r.stderr
    d = r.json()
    with np.load(out, allow_pickle=False) as z:
        counts, share, manip, n_manip = z["counts"], z["share"], z["manipulability"], z["manipulability_samples"]
        assert counts.sum() == 50_000 and counts.shape == (100, 100, 1)
        assert n_manip.sum() == 25_000
        assert np.all(np.isfinite(manip) == (n_manip > 0)) and np.all(manip[n_manip > 0] >= 0)
        assert np.isnan(share).all()
        assert z["voxel"] == d["voxel"] == 0.02
        assert np.allclose(z["x"], z["origin"][0] + (np.arange(100) + 0.5) * 0.02)
        assert z["z"].tolist() == [0.0] and z["flat"].tolist() == [False, False, True]
        assert str(z["robot"]) == "planar3r" and str(z["tip"]) == "tool"
        assert z["volume"] == pytest.approx(d["area"])
        assert z["orientations"].shape == (0, 3, 3)
        # every occupied voxel's centre is within half a diagonal of a sampled reach
        X, Y = np.meshgrid(z["x"], z["y"], indexing="ij")
        R = np.hypot(X, Y)[counts[:, :, 0] > 0]
        assert R.max() <= d["reach"]["max"] + 0.02 and R.min() >= d["reach"]["min"] - 0.02


def test_failed_run_leaves_an_existing_map_alone(run, tmp_path):
    out = tmp_path / "map.npz"
    out.write_bytes(b"old map")
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--samples", "1000", "-o", out,
            "--limit", "joint1=1:-1")
    assert r.exit_code == 2 and out.read_bytes() == b"old map"
    assert len(r.stderr.strip().splitlines()) == 1 and "joint1" in r.stderr
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--samples", "1000", "-o",
            tmp_path / "missing" / "map.npz")
    assert r.exit_code == 2 and "no such directory" in r.stderr


def test_limit_narrows_the_sampling(run):
    """joint1 in [0, 10] deg and joint2 = joint3 = 0 (a zero range): the tool sweeps a 10 deg arc
    of radius 1 m."""
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--samples", "20000", "--deg",
            "--limit", "joint1=0:10", "--limit", "joint2=0:0", "--limit", "joint3=0:0", "--format", "json")
    assert r.exit_code == 0, r.stderr
    d = r.json()
    assert d["reach"]["max"] == pytest.approx(1.0) and d["reach"]["min"] == pytest.approx(1.0)
    assert d["bounds"]["min"][1] == pytest.approx(0.0, abs=1e-4)
    assert d["bounds"]["max"][1] == pytest.approx(math.sin(math.radians(10)), abs=1e-4)
    assert d["volume"] == 0.0 and d["dimension"] == 1  # a curve
    assert d["notes"] == ["the tip moves on a curve (rank 1), so its volume is 0"]


def test_plot_option_writes_the_picture(run, tmp_path):
    for name in ("ws.png", "ws.svg"):
        r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--samples", "20000", "--plot",
                tmp_path / name)
        assert r.exit_code == 0, r.stderr
    assert (tmp_path / "ws.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "<svg" in (tmp_path / "ws.svg").read_text()


@pytest.mark.parametrize("args, message", [
    (["--tip", "nope"], "unknown link 'nope'; valid links: base_link, link1"),
    (["--tip", "tool", "--base", "nope"], "unknown link 'nope'"),
    (["--tip", "tool", "--samples", "0"], "--samples '0' must be a positive whole number"),
    (["--tip", "tool", "--samples", "lots"], "--samples 'lots' is not a number"),
    (["--tip", "tool", "--voxel", "-0.1"], "voxel size must be a positive length"),
    (["--tip", "tool", "--voxel", "0.00001"], "choose a voxel of at least"),
    (["--tip", "tool", "--plot", "x.jpg"], "--plot x.jpg: expected a .png or .svg file"),
    (["--tip", "tool", "-o", "x.csv"], "--output x.csv: expected a .npz file"),
    (["--tip", "tool", "--limit", "joint1"], "expected NAME=LOWER:UPPER"),
    (["--tip", "tool", "--limit", "nope=0:1"], "unknown joint variable 'nope'"),
    (["--tip", "base_link"], "no joint variable moves link 'base_link'"),
    (["--tip", "tool", "--dask", "tcp://127.0.0.1:1", "--workers", "2"], "not both"),
])
def test_user_errors_are_one_line(run, args, message):
    r = run("workspace", ROBOTS / "planar3r.urdf", *args)
    assert r.exit_code == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in r.stderr


def test_unbounded_length_asks_for_a_limit(run):
    """mobile_base's camera rides on a planar base: its x and y have no range until one is given;
    relative to the base link the chain is bounded and needs none."""
    path = ROBOTS / "mobile_base.urdf"
    r = run("workspace", path, "--tip", "camera_optical_frame", "--samples", "100")
    assert r.exit_code == 2
    assert "joint variable 'base_planar/x' is a length without limits" in r.stderr
    assert "--limit base_planar/x=LOWER:UPPER" in r.stderr
    r = run("workspace", path, "--tip", "camera_optical_frame", "--samples", "100", "--format", "json",
            "--limit", "base_planar/x=-1:1", "--limit", "base_planar/y=0:2")
    assert r.exit_code == 0, r.stderr
    d = r.json()
    assert -1.0 - 0.5 < d["bounds"]["min"][0] and d["bounds"]["max"][1] < 2.0 + 0.5
    r = run("workspace", path, "--tip", "camera_optical_frame", "--base", "base_link", "--samples", "1000",
            "--format", "json")
    assert r.exit_code == 0, r.stderr


def test_plot_command(run, tmp_path):
    out = tmp_path / "puma.png"
    r = run("plot", ROBOTS / "puma560.dh.yaml", "0", "-45", "90", "0", "30", "0", "--deg", "-o", out,
            "--view", "30,20")
    assert r.exit_code == 0, r.stderr
    assert out.read_bytes()[:4] == b"\x89PNG"
    svg = tmp_path / "panda.svg"
    r = run("plot", ROBOTS / "panda.urdf", "-o", svg, "--frames", "panda_link3", "--base", "panda_link1")
    assert r.exit_code == 0, r.stderr
    assert "panda_link3" in svg.read_text()


@pytest.mark.parametrize("args, message", [
    (["-o", "x.jpg"], "--output x.jpg: expected a .png or .svg file"),
    (["-o", "x.png", "--view", "up"], "--view 'up': expected AZIMUTH,ELEVATION"),
    (["-o", "x.png", "--frames", "nope"], "unknown link 'nope'"),
    (["-o", "x.png", "--base", "nope"], "unknown link 'nope'"),
    (["1", "2", "3", "4", "-o", "x.png"], "4 joint values given; planar3r has 3"),
    (["abc", "-o", "x.png"], "joint value 'abc' is not a number"),
])
def test_plot_user_errors(run, tmp_path, monkeypatch, args, message):
    monkeypatch.chdir(tmp_path)
    r = run("plot", ROBOTS / "planar3r.urdf", *args)
    assert r.exit_code == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0]
    assert not (tmp_path / "x.png").exists()


def test_dexterous_on_the_command_line(run, tmp_path):
    out = tmp_path / "map.npz"
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--samples", "50000", "--voxel", "0.1",
            "--dexterous", "--orientations", "8", "--format", "json", "-o", out)
    assert r.exit_code == 0, r.stderr
    d = r.json()
    assert d["orientations"] == 8 and d["dexterous_volume"] == 0.0
    assert 0.0 < d["dexterous_area"] < d["area"]
    with np.load(out) as z:
        share, counts = z["share"], z["counts"]
        assert np.array_equal(np.isfinite(share), counts > 0)
        assert set(np.unique(share[np.isfinite(share)] * 8).round(9)) <= set(range(9))
        assert (share == 1.0).sum() == d["dexterous_voxels"]
        assert z["orientations"].shape == (8, 3, 3)
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--dexterous", "--solver", "nope")
    assert r.exit_code == 2 and "unknown solver 'nope'" in r.stderr
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--dexterous", "--orientations", "0")
    assert r.exit_code == 2 and "--orientations must be at least 1" in r.stderr


def test_progress_bar_only_on_a_terminal(monkeypatch):
    """The callback is None off a terminal (nothing in pipes and logs); on one it drives a rich
    progress bar per phase, and the library calls it with (phase, done, total)."""
    import io
    import sys

    from robokin.analysis.workspace import workspace as run_workspace
    from robokin.cli.workspace import _progress

    from ._robots import two_r

    with _progress() as callback:
        assert callback is None
    err = io.StringIO()
    err.isatty = lambda: True  # type: ignore[method-assign]
    monkeypatch.setattr(sys, "stderr", err)
    calls = []
    with _progress() as callback:
        assert callable(callback)

        def spy(phase, done, total):
            calls.append((phase, done, total))
            callback(phase, done, total)

        run_workspace(two_r(0.5, 0.3), "tool", samples=600_000, progress=spy, manipulability_share=0.0)
    assert [c[1] for c in calls] == [262_144, 524_288, 600_000] and {c[0] for c in calls} == {"samples"}
    assert all(c[2] == 600_000 for c in calls)
