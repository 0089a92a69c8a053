"""Screenshots of the web page in each of its states, so a reader sees it without running it.

    python -m draggn.server.screenshots --out docs/page        # or: make screenshots

serves the page on a free port of 127.0.0.1 with the default model (or ``--model DIR``),
opens it in a headless Chromium (``/usr/bin/chromium``; ``make browser`` installs it) at
1280x900 and 400x800, brings it into each state of :data:`STATES` and writes
``OUT/STATE-WIDTHxHEIGHT.png`` (the whole page, at most :data:`MAX_HEIGHT` pixels tall,
reduced to a 256-colour palette to keep the files small). Before each picture it checks that
the page really is in that state (the outcome the API answered, the step shown), so a
picture can never show something else under the state's name.
"""

from __future__ import annotations

import argparse
import base64
import contextlib
import io
import socket
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import urlencode

from draggn.server.cdp import CHROMIUM, Page

#: the window sizes pictured: a laptop and a phone
SIZES = ((1280, 900), (400, 800))
#: the tallest picture taken (a phone's page is long; the rest is more of the same)
MAX_HEIGHT = 1800


@dataclass(frozen=True)
class PageState:
    """One state of the page: the query that brings it about and what must then hold."""

    name: str
    what: str  # what the picture shows, for the documentation
    query: dict[str, str]
    ready: str  # JavaScript that is true once the page is in this state


def _after_run(outcome: str, step: str = "document.body.dataset.steps") -> str:
    return (
        f"document.body.dataset.outcome === {outcome!r} && document.body.dataset.playing === "
        f"'no' && document.body.dataset.step === String({step})"
    )


#: the states pictured, in the order the documentation shows them
STATES = (
    PageState("idle", "the classic world before any command", {}, "!document.body.dataset.busy"),
    PageState(
        "running",
        "a run paused half-way: step 6 of 12 shown, its action highlighted, the path so far",
        {"command": "take the basket to the green room", "step": "6"},
        _after_run("done", "6"),
    ),
    PageState(
        "done",
        "done (green): the run played to its end",
        {"command": "take the basket to the green room"},
        _after_run("done"),
    ),
    PageState(
        "unsure",
        "unsure (amber): the robot does not move and offers its readings as buttons",
        {"command": "put the basket near the door"},
        _after_run("unsure"),
    ),
    PageState(
        "cut-short",
        "cut short (amber): a wall stopped the moves",
        {"command": "go up three steps"},
        _after_run("cut_short"),
    ),
    PageState(
        "refused",
        "refused (red): the classic world has no chair; nothing moves",
        {"command": "bring the chair to the red room"},
        _after_run("refused"),
    ),
    PageState(
        "temporal",
        "a temporal command in the four-room world: the avoided room hatched",
        {"layout": "four-rooms", "command": "go to the green room but avoid the red room"},
        _after_run("done"),
    ),
)


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@contextlib.contextmanager
def running_server(app: Any) -> Iterator[str]:
    """Serves ``app`` on 127.0.0.1 in a thread; yields its URL (ending in ``/``)."""
    import uvicorn

    port = _free_port()
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not server.started and time.monotonic() < deadline:
        time.sleep(0.05)
    if not server.started:
        raise RuntimeError("the page's server did not start")
    try:
        yield f"http://127.0.0.1:{port}/"
    finally:
        server.should_exit = True
        thread.join(timeout=10)


def full_page_png(page: Page, max_height: int = MAX_HEIGHT) -> bytes:
    """The whole page (not only the window) as PNG bytes, cut at ``max_height``."""
    size = page.evaluate(
        "[document.documentElement.scrollWidth, document.documentElement.scrollHeight]"
    )
    clip = {"x": 0, "y": 0, "width": size[0], "height": min(size[1], max_height), "scale": 1}
    shot = page.call(
        "Page.captureScreenshot",
        {"format": "png", "clip": clip, "captureBeyondViewport": True},
    )
    return base64.b64decode(shot["data"])


def small_png(data: bytes, colours: int = 256) -> bytes:
    """``data`` as a palette PNG: a flat page needs few colours, and a third of the bytes."""
    from PIL import Image

    with Image.open(io.BytesIO(data)) as image:
        reduced = image.convert("RGB").quantize(colours, method=Image.Quantize.MEDIANCUT)
    out = io.BytesIO()
    reduced.save(out, format="PNG", optimize=True)
    return out.getvalue()


def take(page: Page, url: str, state: PageState, path: Path, timeout: float = 120) -> None:
    """Brings ``page`` into ``state`` and writes its picture to ``path``; a page that is not
    in that state within ``timeout`` seconds is a :class:`~draggn.server.cdp.BrowserError`."""
    page.open(f"{url}?{urlencode(state.query)}" if state.query else url)
    page.wait_for(state.ready, timeout=timeout)
    page.evaluate("document.activeElement && document.activeElement.blur()")
    page.evaluate("window.scrollTo(0, 0)")
    time.sleep(0.2)  # the last frame painted
    path.write_bytes(small_png(full_page_png(page)))


def write_screenshots(
    out: Path,
    make_app: Callable[[], object],
    sizes: tuple[tuple[int, int], ...] = SIZES,
    states: tuple[PageState, ...] = STATES,
    timeout: float = 120,
) -> list[Path]:
    """Every state at every size, as ``out/STATE-WxH.png``; returns the files written."""
    if CHROMIUM is None:
        raise RuntimeError("chromium is not installed (make browser, or apt-get install chromium)")
    out.mkdir(parents=True, exist_ok=True)
    written = []
    with running_server(make_app()) as url, tempfile.TemporaryDirectory() as profiles:
        for width, height in sizes:
            page = Page(CHROMIUM, Path(profiles) / f"{width}x{height}", width, height)
            try:
                for state in states:
                    path = out / f"{state.name}-{width}x{height}.png"
                    take(page, url, state, path, timeout)
                    written.append(path)
            finally:
                page.close()
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m draggn.server.screenshots",
        description="Screenshots of the web page in each state, at 1280x900 and 400x800.",
    )
    parser.add_argument("--out", type=Path, default=Path("docs/page"), help="directory")
    parser.add_argument("--model", type=Path, help="a model directory (default: embedded)")
    args = parser.parse_args(argv)

    def make_app() -> object:
        from draggn.pipeline import Predictor
        from draggn.server.app import create_app

        if args.model is None:
            predictor = Predictor.default(progress=True)
            return create_app(lambda: predictor)
        predictor = Predictor.from_directory(args.model)
        return create_app(lambda: predictor, model_directory=args.model)

    try:
        for path in write_screenshots(args.out, make_app):
            print(f"{path} ({path.stat().st_size // 1024} KiB)")
    except RuntimeError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
