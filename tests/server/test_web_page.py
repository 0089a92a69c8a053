"""The web page in a real headless browser: it loads the world and runs a command.

Chromium runs the page's JavaScript against a live server on 127.0.0.1; ``--dump-dom`` gives
the document after the page's requests have been answered.
"""

from __future__ import annotations

import shutil
import socket
import subprocess
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from urllib.parse import quote

import pytest
import uvicorn

from draggn.pipeline import Predictor
from draggn.server.app import create_app

pytestmark = pytest.mark.xdist_group("default_model")

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
BROWSER_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--virtual-time-budget=15000",
]


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.fixture(scope="module")
def server_url(default_model_dir: Path) -> Iterator[str]:
    predictor = Predictor.from_directory(default_model_dir)
    port = _free_port()
    config = uvicorn.Config(create_app(lambda: predictor), host="127.0.0.1", port=port)
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started and time.monotonic() < deadline:
        time.sleep(0.05)
    assert server.started, "the test server did not start"
    yield f"http://127.0.0.1:{port}/"
    server.should_exit = True
    thread.join(timeout=10)


def _dom(url: str, profile: Path) -> str:
    if CHROMIUM is None:
        pytest.skip("chromium is not installed (make test installs it: apt-get install chromium)")
    done = subprocess.run(
        [CHROMIUM, *BROWSER_FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def test_page_loads_the_world(server_url: str, tmp_path: Path) -> None:
    dom = _dom(server_url, tmp_path)
    assert "The classic world of the paper" in dom


def test_page_runs_a_command(server_url: str, tmp_path: Path) -> None:
    dom = _dom(f"{server_url}?command={quote('go to the red room')}", tmp_path)
    assert 'data-state="done"' in dom
    assert "agentInRoom agent0 room0" in dom
    assert "Done in 3 action(s)" in dom


def test_page_reports_a_command_it_cannot_ground(server_url: str, tmp_path: Path) -> None:
    dom = _dom(f"{server_url}?command={quote('go to the yellow room')}", tmp_path)
    assert 'data-state="failed"' in dom
    assert "no yellow room" in dom


def test_page_shows_a_move_cut_short_in_amber(server_url: str, tmp_path: Path) -> None:
    dom = _dom(f"{server_url}?command={quote('go up three steps')}", tmp_path)
    assert 'data-outcome="cut_short"' in dom
    assert 'class="warn"' in dom
    assert "moved 1 of 3 step(s): blocked by the wall" in dom


def test_page_shows_corrections(server_url: str, tmp_path: Path) -> None:
    dom = _dom(f"{server_url}?command={quote('go to the gren room')}", tmp_path)
    assert "read “gren” as “green”" in dom
