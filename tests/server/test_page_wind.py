"""The wind on the page: drag a block at step k, the command runs again and re-plans."""

from __future__ import annotations

import json
from collections.abc import Callable
from urllib.parse import quote
from urllib.request import Request, urlopen

import pytest
from cdp import Page

pytestmark = pytest.mark.xdist_group("default_model")

TEXT = "take the basket to the green room"


def _drag(page: Page, start: tuple[int, int], end: tuple[int, int]) -> None:
    page.evaluate("document.getElementById('world').scrollIntoView()")
    points = page.evaluate(
        f"""(() => {{ const c = document.getElementById('world'), b = c.getBoundingClientRect();
              const s = Number(c.dataset.cell) * b.width / c.width;
              const at = ([x, y]) => [b.left + (x + .5) * s,
                                      b.top + (world.height - 1 - y + .5) * s];
              return [at({list(start)}), at({list(end)})]; }})()"""
    )
    (x0, y0), (x1, y1) = points
    page.call("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x0, "y": y0})
    page.call(
        "Input.dispatchMouseEvent",
        {"type": "mousePressed", "x": x0, "y": y0, "button": "left", "clickCount": 1},
    )
    page.call("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x1, "y": y1, "buttons": 1})
    page.call(
        "Input.dispatchMouseEvent",
        {"type": "mouseReleased", "x": x1, "y": y1, "button": "left", "clickCount": 1},
    )


@pytest.mark.parametrize(("width", "height"), [(1280, 900), (400, 800)])
def test_dragging_a_block_replans(
    server_url: str, browser: Callable[..., Page], width: int, height: int
) -> None:
    page = browser(width, height)
    page.open(f"{server_url}?step=6&command={quote(TEXT)}")
    page.wait_for("document.body.dataset.outcome && document.body.dataset.step === '6'")
    block = page.evaluate("player.states[6].blocks[0]")
    page.evaluate("delete document.body.dataset.outcome")
    _drag(page, (block["x"], block["y"]), (7, 3))
    page.wait_for("document.body.dataset.outcome")
    wind = [{"before_step": 6, "block": block["name"], "x": 7, "y": 3}]
    assert json.loads(page.evaluate("document.body.dataset.wind")) == wind
    body = json.dumps({"text": TEXT, "layout": "classic", "disturbances": wind}).encode()
    request = Request(
        f"{server_url}api/run", data=body, headers={"Content-Type": "application/json"}
    )
    with urlopen(request, timeout=60) as response:
        expected = json.loads(response.read())
    assert expected["replans"] >= 1
    assert page.evaluate("player.states") == expected["trace"]
    assert "re-plan" in page.evaluate("document.getElementById('report').textContent")
    assert page.evaluate("document.body.dataset.step") == "6"
    assert "block0 to (7, 3)" in page.evaluate("document.getElementById('wind').textContent")
