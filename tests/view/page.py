"""Driving ``robokin view`` in a real headless Chromium (Debian's, through Playwright's Python client):
start the command, open the page, read and move its controls, take screenshots as arrays."""

from __future__ import annotations

import io
import os
import queue
import re
import shlex
import signal
import socket
import subprocess
import sys
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

CHROMIUM = "/usr/bin/chromium"
#: software WebGL (SwiftShader through ANGLE): no GPU on these machines
CHROMIUM_ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
VIEWPORT = {"width": 1100, "height": 760}
REPO = Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Served:
    """A running ``robokin view``: its URL, its process, what it wrote on stderr."""

    url: str
    proc: subprocess.Popen
    stderr: list[str] = field(default_factory=list)


def _reader(stream, sink: queue.Queue | None, lines: list[str]) -> None:  # type: ignore[no-untyped-def]
    for line in stream:
        lines.append(line)
        if sink is not None:
            sink.put(line)


@contextmanager
def serve(*args: str, timeout: float = 90.0, port: int | None = None):  # type: ignore[no-untyped-def]
    """Start ``robokin view ARGS --port P`` and yield a :class:`Served` once it printed its URL;
    stop it with SIGINT (Ctrl-C) afterwards."""
    command = [sys.executable, "-m", "robokin", "view", *args, "--port", str(port or free_port())]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=REPO)
    out: queue.Queue = queue.Queue()
    stdout_lines: list[str] = []
    served = Served("", proc)
    threading.Thread(target=_reader, args=(proc.stdout, out, stdout_lines), daemon=True).start()
    threading.Thread(target=_reader, args=(proc.stderr, None, served.stderr), daemon=True).start()
    try:
        try:
            line = out.get(timeout=timeout)
        except queue.Empty:
            raise AssertionError(f"{shlex.join(command)} printed no URL in {timeout} s; stderr: "
                                 f"{''.join(served.stderr)[-2000:]}") from None
        served.url = line.strip()
        assert re.fullmatch(r"http://[\w.:\[\]-]+:\d+", served.url), f"not a URL: {line!r}"
        yield served
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


def launch(playwright):  # type: ignore[no-untyped-def]
    """Debian's Chromium, headless, with a fresh profile (Playwright makes one per launch)."""
    if not os.path.exists(CHROMIUM):
        raise AssertionError(f"{CHROMIUM} is missing: the view tests need Debian's chromium "
                             "(apt-get install chromium; .ci/run installs it)")
    return playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)


class Page:
    """One browser tab on a viewer."""

    def __init__(self, browser, url: str) -> None:  # type: ignore[no-untyped-def]
        self.page = browser.new_page(viewport=VIEWPORT)
        self.page.goto(url)
        self.page.get_by_text("Reframe", exact=True).wait_for(timeout=60_000)
        self.dismiss_notices()
        self.settle()

    def close(self) -> None:
        self.page.close()

    def dismiss_notices(self) -> None:
        """Hide viser's notices (the software-WebGL one covers the top left of the scene)."""
        self.page.add_style_tag(content=".mantine-Notification-root { display: none !important; }")

    # -- controls ---------------------------------------------------------------------------------

    def _row(self, label: str):  # type: ignore[no-untyped-def]
        """The GUI row a label heads (viser lays each control out as label | control)."""
        label_el = self.page.locator("label").filter(has_text=re.compile(f"^{re.escape(label)}$")).first
        return label_el.locator("xpath=ancestor::div[contains(@class, 'mantine-Flex-root')][1]")

    def text(self, label: str) -> str:
        return self._row(label).locator("input.mantine-Input-input").first.input_value()

    def type_text(self, label: str, value: str) -> None:
        box = self._row(label).locator("input.mantine-Input-input").first
        box.fill(value)
        box.press("Enter")

    def click_slider(self, label: str, fraction: float) -> None:
        """Click the slider's track at ``fraction`` (0 left end, 1 right end), as a person does."""
        track = self._row(label).locator(".mantine-Slider-track").first
        track.scroll_into_view_if_needed()
        box = track.bounding_box()
        assert box is not None
        self.page.mouse.click(box["x"] + fraction * box["width"], box["y"] + box["height"] / 2)

    def checkbox(self, label: str) -> None:
        self._row(label).locator("input[type=checkbox]").first.click()

    def button(self, label: str) -> None:
        self.page.get_by_role("button", name=label, exact=True).first.click()

    def button_containing(self, text: str) -> None:
        self.page.get_by_role("button").filter(has_text=text).first.click()

    def pick(self, label: str, option: str) -> None:
        """Choose ``option`` in the dropdown ``label``."""
        self._row(label).locator("input[role=combobox]").first.click()
        self.page.get_by_role("option", name=option, exact=True).click()

    def wait_text(self, label: str, predicate, timeout: float = 20.0) -> str:  # type: ignore[no-untyped-def]
        """Wait until the text box ``label`` holds a value for which ``predicate`` is true."""
        deadline = time.monotonic() + timeout
        value = self.text(label)
        while not predicate(value):
            assert time.monotonic() < deadline, f"{label!r} stayed {value!r}"
            time.sleep(0.1)
            value = self.text(label)
        return value

    # -- pixels -----------------------------------------------------------------------------------

    def scene_box(self) -> dict[str, float]:
        """The part of the page where the scene shows: left of the GUI panel."""
        title = self.page.get_by_text(re.compile("^robokin view: ")).first.bounding_box()
        assert title is not None
        return {"x": 0, "y": 0, "width": max(title["x"] - 60, 100), "height": VIEWPORT["height"]}

    def shot(self, path: str | os.PathLike[str] | None = None) -> np.ndarray:
        """The scene as an (H, W, 3) uint8 array."""
        from PIL import Image

        data = self.page.screenshot(clip=self.scene_box())
        if path is not None:
            Path(path).write_bytes(data)
        return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))

    def settle(self, timeout: float = 20.0) -> np.ndarray:
        """Wait until two screenshots half a second apart are the same; return the last."""
        deadline = time.monotonic() + timeout
        last = self.shot()
        while True:
            time.sleep(0.5)
            now = self.shot()
            if np.array_equal(now, last) or time.monotonic() > deadline:
                return now
            last = now


def command_values(text: str) -> list[float]:
    """The joint values of the ``robokin fk FILE v1 ...`` text the viewer shows."""
    parts = shlex.split(text)
    assert parts[:2] == ["robokin", "fk"], text
    return [float(v) for v in parts[3:]]


def changed(a: np.ndarray, b: np.ndarray, tol: int = 24) -> np.ndarray:
    """(H, W) bool: where two screenshots differ by more than ``tol`` in a channel."""
    return np.any(np.abs(a.astype(int) - b.astype(int)) > tol, axis=2)


def yellow(img: np.ndarray) -> np.ndarray:
    """(H, W) bool: the viewer's highlight yellow, lit or in shade."""
    r, g, b = (img[..., k].astype(int) for k in range(3))
    return (r > 110) & (g > 0.55 * r) & (g < 0.95 * r) & (b < 0.35 * r)


def reddish(img: np.ndarray) -> np.ndarray:
    """(H, W) bool: the viewer's error red, lit or in shade."""
    r, g, b = (img[..., k].astype(int) for k in range(3))
    return (r > 110) & (g < 0.35 * r) & (b < 0.35 * r)


def centroid(mask: np.ndarray) -> np.ndarray:
    ys, xs = np.nonzero(mask)
    assert len(xs), "nothing of that colour on the screen"
    return np.array([xs.mean(), ys.mean()])
