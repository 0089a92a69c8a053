"""A live server on 127.0.0.1 with the default model, and Chromium pages driven over CDP."""

from __future__ import annotations

import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
import uvicorn

from draggn.pipeline import Predictor
from draggn.server.app import create_app

sys.path.insert(0, str(Path(__file__).parent))
from cdp import CHROMIUM, Page


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.fixture(scope="module")
def server_url(default_model_dir: Path) -> Iterator[str]:
    predictor = Predictor.from_directory(default_model_dir)
    port = _free_port()
    config = uvicorn.Config(
        create_app(lambda: predictor), host="127.0.0.1", port=port, log_level="warning"
    )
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


@pytest.fixture()
def browser(tmp_path: Path) -> Iterator[Callable[..., Page]]:
    """``browser(width, height)`` opens a Chromium tab of that size, closed after the test."""
    if CHROMIUM is None:
        pytest.skip("chromium is not installed (make test installs it: apt-get install chromium)")
    pages: list[Page] = []

    def open_page(width: int = 1280, height: int = 900) -> Page:
        page = Page(CHROMIUM, tmp_path / f"profile-{len(pages)}", width, height)
        pages.append(page)
        return page

    yield open_page
    for page in pages:
        page.close()
