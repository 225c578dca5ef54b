"""``robokin view`` as a command: the URL, localhost, a busy port, Ctrl-C, the missing extra, and
inputs that are wrong (one line on stderr, exit 2, before anything is served)."""

from __future__ import annotations

import signal
import socket
import subprocess
import sys
import time
import urllib.request
from urllib.parse import urlsplit

import pytest

from .page import REPO, free_port, serve


def _listening(port: int) -> set[str]:
    """The local addresses (hex, as /proc/net/tcp* writes them) listening on ``port``."""
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with open(table) as f:
            for row in f.readlines()[1:]:
                local, state = row.split()[1], row.split()[3]
                address, _, hex_port = local.partition(":")
                if state == "0A" and int(hex_port, 16) == port:
                    found.add(address)
    return found


def _wait_for(predicate, timeout: float = 10.0) -> bool:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.1)
    return True


def _run(*args: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "robokin", "view", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=REPO)


def test_it_prints_the_url_serves_the_page_on_localhost_and_stops_on_ctrl_c():  # type: ignore[no-untyped-def]
    with serve("robots/planar3r.urdf") as served:
        url = urlsplit(served.url)
        assert url.hostname == "127.0.0.1"
        with urllib.request.urlopen(served.url, timeout=20) as response:
            assert response.status == 200 and b"<html" in response.read(4096).lower()
        assert _listening(url.port) == {"0100007F"}, "it listens on more than the loopback address"
        served.proc.send_signal(signal.SIGINT)
        assert served.proc.wait(timeout=20) == 0
        assert not any("Traceback" in line for line in served.stderr)


_CTRL_C_AFTER_THE_URL = """
import sys, typer
from robokin.cli.app import main
echo = typer.echo

def interrupting_echo(message=None, *args, **kwargs):
    echo(message, *args, **kwargs)
    if str(message).startswith("http://"):
        raise KeyboardInterrupt   # the user's Ctrl-C, the moment the URL is on the screen

typer.echo = interrupting_echo
main(["view", "robots/planar3r.urdf", "--port", sys.argv[1]])
"""


def test_a_ctrl_c_the_moment_the_url_appears_stops_the_server():  # type: ignore[no-untyped-def]
    """The server's threads were left running (the process never ended) when Ctrl-C came between the
    URL and the wait for it."""
    out = subprocess.run([sys.executable, "-c", _CTRL_C_AFTER_THE_URL, str(free_port())], capture_output=True,
                         text=True, timeout=60, cwd=REPO)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("http://127.0.0.1:") and "Traceback" not in out.stderr


def test_a_busy_port_gives_the_next_free_one_and_says_so():  # type: ignore[no-untyped-def]
    port = free_port()
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", port))
        busy.listen()
        with serve("robots/planar3r.urdf", port=port) as served:
            taken = urlsplit(served.url).port
            assert taken is not None and taken != port
            said = f"robokin view: port {port} is busy; serving on {taken}\n"
            assert _wait_for(lambda: said in served.stderr), served.stderr


def test_xacro_arguments_reach_the_viewer():  # type: ignore[no-untyped-def]
    # --tip names a link that exists only with the prefix, so the viewer saw --arg
    with serve("robots/scara.urdf.xacro", "--arg", "prefix:=left_", "--tip", "left_flange") as served:
        assert served.url.startswith("http://127.0.0.1:")
    result = _run("robots/scara.urdf.xacro", "--tip", "left_flange", "--port", str(free_port()))
    assert result.returncode == 2 and "left_flange" in result.stderr


def test_without_the_view_extra_it_prints_the_pip_line():  # type: ignore[no-untyped-def]
    code = ("import sys; sys.modules['viser'] = None\n"   # import viser raises ImportError
            "from robokin.cli.app import main; main(['view', 'robots/panda.urdf'])")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd=REPO)
    assert result.returncode == 2
    assert result.stderr.splitlines() == [
        'robokin: error: robokin view needs viser, which is not installed: pip install "robokin[view]"']
    assert result.stdout == ""


@pytest.mark.parametrize("args, says", [
    (["robots/missing.urdf"], "missing.urdf"),
    (["robots/panda.urdf", "--workspace", "robots/nowhere.npz"], "nowhere.npz: no such file"),
    (["robots/panda.urdf", "--compare", "robots/nowhere.urdf"], "nowhere.urdf"),
    (["robots/panda.urdf", "--tip", "no_such_link"], "no_such_link"),
    (["robots/panda.urdf", "--solver", "no_such_solver"], "no_such_solver"),
    (["robots/panda.urdf", "--port", "70000"], "--port 70000"),
])
def test_wrong_inputs_are_one_line_and_exit_2_before_serving(args, says):  # type: ignore[no-untyped-def]
    if "--port" not in args:
        args = [*args, "--port", str(free_port())]
    result = _run(*args)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and says in lines[0] and "Traceback" not in result.stderr, result.stderr
    assert result.stdout == "", "a URL was printed for a viewer that cannot start"
