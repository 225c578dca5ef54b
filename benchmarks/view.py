"""``robokin view`` measured through a headless browser (Debian's Chromium, software WebGL).

    pip install -e ".[test,bench]"     # viser, playwright; example-robot-data for the humanoid
    python benchmarks/view.py          # Talos (32 joints, meshes) and the Panda (robots/panda.urdf)

Three figures, against the targets of issue 18:

1. **Interactive after opening** (humanoid with meshes, target 2 s): from the start of the page's
   navigation to (a) the panel being there, (b) the scene drawing the robot, (c) a slider clicked
   right then having moved the robot on the screen. Times are the page's own clock
   (``performance.now()``, zero at navigation start).
2. **Slider redrawn** (target 50 ms): from the ``pointerdown`` on a slider's track to the first
   frame whose pixels changed where the moved link is; split into browser -> server (the
   server's callback), the server's own work, and server -> drawn frame. The page reads a patch
   of the canvas with ``gl.readPixels`` every animation frame (the measurement turns on
   ``preserveDrawingBuffer`` so that the last frame can be read).
3. **IK while dragging** (target 30 Hz, 7-DOF Panda): the handle's arrow dragged by pointer events
   the page dispatches every animation frame for 3 s; counted are the drag updates the server
   received, the IK solves and the frames drawn. The server's own rate is measured apart, by
   feeding the handle's callback targets as fast as it takes them.

The browser renders with SwiftShader (no GPU here): its frame rate bounds 2 and 3.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

CHROMIUM_ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
VIEWPORT = {"width": 1000, "height": 700}
READY = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]

#: the page's instruments: pointerdown times, and a watched patch's changes frame by frame
PAGE_JS = r"""
window.__rk = {down: [], changes: [], frames: 0};
document.addEventListener('pointerdown', () => window.__rk.down.push(performance.now()), true);
const __getContext = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (kind, attrs) {
  if (kind === 'webgl2' || kind === 'webgl') attrs = Object.assign({}, attrs || {}, {preserveDrawingBuffer: true});
  return __getContext.call(this, kind, attrs);
};
window.__rkCanvas = () => Array.from(document.querySelectorAll('canvas'))
  .sort((a, b) => b.width * b.height - a.width * a.height)[0];
window.__rkWatch = (x, y, w, h) => {
  const canvas = window.__rkCanvas(), gl = canvas.getContext('webgl2');
  const buf = new Uint8Array(w * h * 4), dpr = window.devicePixelRatio || 1;
  let last = null;
  function frame() {
    window.__rk.frames++;
    gl.readPixels(Math.round(x * dpr), Math.round(canvas.height - (y + h) * dpr), w, h, gl.RGBA, gl.UNSIGNED_BYTE, buf);
    let s = 0, ink = 0;
    for (let i = 0; i < buf.length; i += 4) {
      s = (s * 31 + buf[i] + 7 * buf[i + 1] + 13 * buf[i + 2]) >>> 0;
      if (buf[i] < 200 || buf[i + 1] < 200 || buf[i + 2] < 200) ink++;
    }
    if (s !== last) window.__rk.changes.push([performance.now(), ink]);
    last = s;
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
};
window.__rkDrag = ([sx, sy, ex, ey, ms]) => new Promise(resolve => {
  const canvas = window.__rkCanvas();
  const ev = (kind, x, y, buttons) => canvas.dispatchEvent(new PointerEvent(kind, {clientX: x, clientY: y,
    bubbles: true, cancelable: true, pointerId: 1, isPrimary: true, pointerType: 'mouse', button: 0, buttons}));
  ev('pointermove', sx, sy, 0); ev('pointerdown', sx, sy, 1);
  const t0 = performance.now(); let frames = 0;
  function step() {
    const f = Math.min((performance.now() - t0) / ms, 1);
    ev('pointermove', sx + (ex - sx) * f, sy + (ey - sy) * f, 1); frames++;
    if (f < 1) requestAnimationFrame(step); else { ev('pointerup', ex, ey, 0); resolve(frames); }
  }
  requestAnimationFrame(step);
});
"""


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _viewer(path: str, **options):  # type: ignore[no-untyped-def]
    import robokin
    from robokin.view import Viewer, ViewOptions

    package_paths = options.pop("package_paths", ())
    v = Viewer(path, lambda p: robokin.load(p, package_paths=package_paths),
               ViewOptions(package_paths=tuple(package_paths), **options))
    v.start(port=_free_port())
    return v


def _slider_track(page, label: str):  # type: ignore[no-untyped-def]
    import re

    row = page.locator("label").filter(has_text=re.compile(f"^{re.escape(label)}$")).first.locator(
        "xpath=ancestor::div[contains(@class, 'mantine-Flex-root')][1]")
    track = row.locator(".mantine-Slider-track").first
    track.scroll_into_view_if_needed()
    return track.bounding_box()


def _project(camera, X: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Pixel (x, y) of world point X in a viser client's camera (pinhole, vertical fov)."""
    p, look, up = (np.asarray(v, dtype=float) for v in (camera.position, camera.look_at, camera.up_direction))
    f = (look - p) / np.linalg.norm(look - p)
    r = np.cross(f, up)
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    d = np.asarray(X, dtype=float) - p
    z, t = d @ f, np.tan(camera.fov / 2)
    w, h = VIEWPORT["width"], VIEWPORT["height"]
    return np.array([(1 + (d @ r) / (z * t * w / h)) / 2 * w, (1 - (d @ u) / (z * t)) / 2 * h])


def _instrument_sliders(times: list[tuple[float, float]]) -> None:
    """Record (entry, exit) of the server's slider callback, in ms of the epoch."""
    from robokin.view import joints

    moved = joints.JointPanel._moved

    def timed(self, event, i):  # type: ignore[no-untyped-def]
        t0 = time.time() * 1e3
        moved(self, event, i)
        times.append((t0, time.time() * 1e3))

    joints.JointPanel._moved = timed  # type: ignore[method-assign]


def interactive(browser, path: str, package_paths: tuple[str, ...], slider: str) -> dict[str, float]:  # type: ignore[no-untyped-def]
    v = _viewer(path, package_paths=package_paths)
    try:
        page = _open(browser, v)
        panel = page.evaluate("performance.now()")
        w, h = VIEWPORT["width"] * 0.6, VIEWPORT["height"] * 0.8
        page.evaluate(f"window.__rkWatch({VIEWPORT['width'] * 0.1}, {VIEWPORT['height'] * 0.1}, {int(w)}, {int(h)})")
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:  # the robot is drawn once the patch stops changing for 0.5 s
            changes = page.evaluate("window.__rk.changes")
            if changes and page.evaluate("performance.now()") - changes[-1][0] > 500:
                break
            time.sleep(0.1)
        final = changes[-1][1]
        drawn = next(t for t, ink in changes if ink >= 0.95 * final)
        box = _slider_track(page, slider)
        page.mouse.click(box["x"] + 0.8 * box["width"], box["y"] + box["height"] / 2)
        time.sleep(1.5)
        rk = page.evaluate("window.__rk")
        down = rk["down"][-1]
        after = [c[0] for c in rk["changes"] if c[0] > down]
        page.close()
        return {"panel": panel, "drawn": max(drawn, panel), "clicked": down,
                "moved": after[0] if after else float("nan"),
                "links": len(v.robot.compiled.links), "dof": v.robot.compiled.dof,
                "triangles": sum(len(p.faces) for g in v.geometry.links.values() for p in g.visual)}
    finally:
        v.stop()


def v_url(v) -> str:  # type: ignore[no-untyped-def]
    return f"http://127.0.0.1:{v.port}"


def _open(browser, v):  # type: ignore[no-untyped-def]
    """A new tab on viewer ``v`` with the instruments, once its panel is there."""
    page = browser.new_page(viewport=VIEWPORT)
    page.add_init_script(PAGE_JS)
    page.goto(v_url(v))
    page.get_by_text("Reframe", exact=True).wait_for(timeout=60_000)
    return page


def slider_latency(browser, path: str, slider: str, watch: tuple[int, int, int, int],  # type: ignore[no-untyped-def]
                   runs: int) -> dict[str, list[float]]:
    times: list[tuple[float, float]] = []
    _instrument_sliders(times)
    v = _viewer(path)
    out: dict[str, list[float]] = {"to_server": [], "server": [], "to_frame": [], "total": []}
    try:
        page = _open(browser, v)
        time.sleep(2)
        page.evaluate(f"window.__rkWatch({watch[0]}, {watch[1]}, {watch[2]}, {watch[3]})")
        origin = page.evaluate("performance.timeOrigin")
        box = _slider_track(page, slider)
        for k in range(runs):
            fraction = (0.15, 0.85)[k % 2]
            page.mouse.click(box["x"] + fraction * box["width"], box["y"] + box["height"] / 2)
            time.sleep(0.8)
            rk = page.evaluate("window.__rk")
            down = rk["down"][-1]
            frames = [c[0] for c in rk["changes"] if c[0] > down]
            server = [(a - origin, b - origin) for a, b in times if a - origin > down]
            if not frames or not server:
                continue
            out["to_server"].append(server[0][0] - down)
            out["server"].append(server[0][1] - server[0][0])
            out["to_frame"].append(frames[0] - server[0][1])
            out["total"].append(frames[0] - down)
        page.close()
        return out
    finally:
        v.stop()


def drag_rate(browser, path: str, tip: str, seconds: float = 3.0) -> dict[str, float]:  # type: ignore[no-untyped-def]
    v = _viewer(path, tip=tip)
    try:
        page = _open(browser, v)
        v.set_configuration(READY)   # Franka's "ready" pose, away from the limits and singularities
        time.sleep(2)
        v.ik.wait()
        camera = next(iter(v.server.get_clients().values())).camera
        T = v.pose(tip)
        grip = T[:3, 3] + T[:3, 0] * 0.7 * 0.3 * v.size     # on the handle's x arrow
        start, end = _project(camera, grip), _project(camera, grip + np.array([0.0, 0.0, 0.2]))
        updates = []
        v.ik.handle.on_update(lambda event: updates.append(time.perf_counter()))
        solves0 = v.ik.solves
        t0 = time.perf_counter()
        frames = page.evaluate("window.__rkDrag", [float(start[0]), float(start[1]), float(end[0]), float(end[1]),
                                                   seconds * 1e3])
        elapsed = time.perf_counter() - t0
        v.ik.wait()
        page.close()
        result = {"frames_per_s": frames / elapsed, "updates_per_s": len(updates) / elapsed,
                  "solves_per_s": (v.ik.solves - solves0) / elapsed, "reached": bool(v.ik.last and v.ik.last.success)}
        # the server alone: the handle's targets fed as fast as it takes them
        targets = [T.copy() for _ in range(200)]
        for i, target in enumerate(targets):
            target[2, 3] += 0.001 * i
        t0 = time.perf_counter()
        n0 = v.ik.solves
        for target in targets:
            v.ik.request(target, thorough=False)
            v.ik.wait()
        result["server_solves_per_s"] = (v.ik.solves - n0) / (time.perf_counter() - t0)
        result["compiled"] = v.ik._compiled
        return result
    finally:
        v.stop()


def _humanoid() -> tuple[str, tuple[str, ...]] | None:
    """Talos from example-robot-data (the bench extra), with its meshes, or None."""
    import site

    for root in [*site.getsitepackages(), site.getusersitepackages()]:
        share = Path(root) / "cmeel.prefix" / "share"
        urdf = share / "example-robot-data" / "robots" / "talos_data" / "robots" / "talos_reduced.urdf"
        if urdf.exists():
            return str(urdf), (str(share),)
    return None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=8, help="slider clicks to time")
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    print(f"machine: {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}; browser: Debian chromium, SwiftShader")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS, headless=True)
        humanoid = _humanoid()
        if humanoid is None:
            print("1. interactive: example-robot-data is not installed (pip install -e .[bench]); skipped")
        else:
            r = interactive(browser, humanoid[0], humanoid[1], "arm_left_4_joint")
            print(f"1. Talos ({r['links']} links, {r['dof']} joints, {r['triangles']:,} triangles): panel "
                  f"{r['panel'] / 1e3:.2f} s, robot drawn {r['drawn'] / 1e3:.2f} s, slider clicked at "
                  f"{r['clicked'] / 1e3:.2f} s moved it at {r['moved'] / 1e3:.2f} s after opening (target 2 s)")
        lat = slider_latency(browser, str(REPO / "robots" / "panda.urdf"), "panda_joint4", (250, 150, 250, 300),
                             args.runs)
        if lat["total"]:
            med = {k: float(np.median(v)) for k, v in lat.items()}
            print(f"2. slider -> redrawn, Panda, median of {len(lat['total'])}: {med['total']:.0f} ms "
                  f"(browser -> server {med['to_server']:.0f} ms, server {med['server']:.1f} ms, "
                  f"server -> drawn frame {med['to_frame']:.0f} ms; target 50 ms)")
        else:
            print("2. slider: no change seen")
        d = drag_rate(browser, str(REPO / "robots" / "panda.urdf"), "panda_link8")
        print(f"3. IK drag, Panda: page {d['frames_per_s']:.1f} frames/s while dragging, "
              f"{d['updates_per_s']:.1f} drag updates/s reached the server, {d['solves_per_s']:.1f} IK solves/s "
              f"(target 30 Hz); the server alone {d['server_solves_per_s']:.0f} solves/s "
              f"({'compiled' if d['compiled'] else 'interpreted'} kernels)")
        browser.close()


if __name__ == "__main__":
    main()
