"""The page at a desktop and a phone width: it fits, the report is beside or under the world."""

from __future__ import annotations

from collections.abc import Callable
from urllib.parse import quote

import pytest
from cdp import Page

pytestmark = pytest.mark.xdist_group("default_model")

LONG = "walk two steps west then go to the blue room"

BOXES = """(() => {
  const box = id => { const r = document.getElementById(id).getBoundingClientRect();
                      return { left: r.left, right: r.right, top: r.top, bottom: r.bottom }; };
  return { canvas: box('world'), report: box('report'), width: innerWidth,
           height: innerHeight, scroll: document.scrollingElement.scrollWidth };
})()"""


def _boxes(page: Page) -> dict:
    page.evaluate("window.scrollTo(0, 0)")
    return page.evaluate(BOXES)


@pytest.mark.parametrize("text", ["", LONG, "take the basket to the green room"])
def test_no_horizontal_scroll_at_400_px(
    server_url: str, browser: Callable[..., Page], text: str
) -> None:
    page = browser(400, 800)
    page.open(f"{server_url}?command={quote(text)}" if text else server_url)
    if text:
        page.wait_for("document.body.dataset.outcome")
    boxes = _boxes(page)
    assert boxes["scroll"] <= boxes["width"], boxes
    canvas, report = boxes["canvas"], boxes["report"]
    assert canvas["left"] >= 8 and canvas["right"] <= boxes["width"] - 8, "side margins"
    assert report["top"] >= canvas["bottom"], "the report is under the world"
    if text:  # the verdict is on the first screen
        assert report["top"] < boxes["height"] - 20, boxes


def test_report_beside_the_world_when_wide(server_url: str, browser: Callable[..., Page]) -> None:
    page = browser(1280, 900)
    page.open(f"{server_url}?command={quote(LONG)}")
    page.wait_for("document.body.dataset.outcome")
    boxes = _boxes(page)
    assert boxes["scroll"] <= boxes["width"]
    canvas, report = boxes["canvas"], boxes["report"]
    assert report["left"] >= canvas["right"], "the report is beside the world"
    assert report["top"] < canvas["bottom"]
    assert canvas["bottom"] <= boxes["height"], "the whole world is on the first screen"
    assert canvas["left"] >= 16


def test_cell_size_follows_the_viewport(server_url: str, browser: Callable[..., Page]) -> None:
    page = browser(1280, 900)
    page.open(server_url)
    wide = int(page.evaluate("document.getElementById('world').dataset.cell"))
    page.call(
        "Emulation.setDeviceMetricsOverride",
        {"width": 400, "height": 800, "deviceScaleFactor": 1, "mobile": False},
    )
    page.wait_for(f"Number(document.getElementById('world').dataset.cell) < {wide}")
    boxes = _boxes(page)
    assert boxes["scroll"] <= 400
    assert boxes["canvas"]["right"] <= 400


@pytest.mark.parametrize(("width", "height"), [(1280, 900), (400, 800)])
def test_favicon_and_nothing_else_leaves_the_machine(
    server_url: str, browser: Callable[..., Page], width: int, height: int
) -> None:
    page = browser(width, height)
    page.open(f"{server_url}?command={quote('go to the red room')}")
    page.wait_for("document.body.dataset.outcome")
    page.evaluate("new Promise(r => setTimeout(r, 300))")
    page.evaluate("1")  # collect the events that came meanwhile
    responses = page.responses()
    assert any(url.endswith("/favicon.svg") and status == 200 for url, status in responses)
    assert [r for r in responses if r[1] >= 400] == []
    assert all(url.startswith(server_url) for url in page.requested_urls()), page.requested_urls()
