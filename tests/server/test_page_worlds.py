"""The world picker: built-ins, examples/layouts, random worlds, pasted layouts, continuing."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any
from urllib.parse import quote
from urllib.request import Request, urlopen

import pytest
from cdp import Page

from draggn.errors import LayoutError
from draggn.world.io import load_world

pytestmark = pytest.mark.xdist_group("default_model")

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "layouts"


def _post(server_url: str, path: str, body: dict[str, Any]) -> dict[str, Any]:
    request = Request(
        f"{server_url}{path}",
        data=json.dumps(body).encode(),
        headers={"Content-Type": "application/json"},
    )
    with urlopen(request, timeout=60) as response:
        return json.loads(response.read())


def _choose(page: Page, value: str) -> None:
    page.evaluate(
        f"const s = document.getElementById('layout'); s.value = {json.dumps(value)};"
        " s.dispatchEvent(new Event('change'))"
    )


@pytest.mark.parametrize(("width", "height"), [(1280, 900), (400, 800)])
def test_picker_offers_the_example_layouts(
    server_url: str, browser: Callable[..., Page], width: int, height: int
) -> None:
    page = browser(width, height)
    page.open(server_url)
    values = page.evaluate("[...document.querySelectorAll('#layout option')].map(o => o.value)")
    expected = {f"example:{p.stem}" for p in EXAMPLES.glob("*.json")}
    assert expected and expected <= set(values)
    assert {"classic", "four-rooms", "random", "paste"} <= set(values)
    _choose(page, "example:five_rooms")
    page.wait_for("document.body.dataset.world === 'five_rooms'")
    cell = int(page.evaluate("document.getElementById('world').dataset.cell"))
    assert page.evaluate("document.getElementById('world').width") == 13 * cell
    assert page.evaluate("document.scrollingElement.scrollWidth") <= width
    # a command runs in it, and the page shows what the API answers
    page.evaluate(
        "document.getElementById('text').value = 'go to the magenta room';"
        " document.getElementById('command').requestSubmit()"
    )
    page.wait_for("document.body.dataset.outcome")
    answer = _post(
        server_url, "api/run", {"text": "go to the magenta room", "layout": "example:five_rooms"}
    )
    assert page.evaluate("player.states.length") == len(answer["trace"])
    assert page.evaluate("document.body.dataset.outcome") == answer["outcome"]


def test_random_world_by_seed(server_url: str, browser: Callable[..., Page]) -> None:
    page = browser()
    page.open(f"{server_url}?layout=random:5")
    expected = _post(server_url, "api/world", {"layout": "random:5:3:1"})["world"]
    page.wait_for(f"document.body.dataset.world === {json.dumps(expected['name'])}")
    assert page.evaluate("world") == expected
    assert page.evaluate("document.getElementById('random-box').hidden") is False
    page.evaluate(
        "const s = document.getElementById('seed'); s.value = '6';"
        " s.dispatchEvent(new Event('change'))"
    )
    other = _post(server_url, "api/world", {"layout": "random:6:3:1"})["world"]
    assert other != expected
    page.wait_for(f"JSON.stringify(world) === JSON.stringify({json.dumps(other)})")


@pytest.mark.parametrize(
    "text",
    ['{"name": "x",', '{"name": "x"}', "[]", (EXAMPLES / "classic.json").read_text()[:-3]],
)
def test_pasted_layout_errors_read_as_the_cli_says(
    server_url: str, browser: Callable[..., Page], tmp_path: Path, text: str
) -> None:
    path = tmp_path / "layout.json"
    path.write_text(text)
    with pytest.raises(LayoutError) as cli:
        load_world(path)
    page = browser()
    page.open(f"{server_url}?layout=paste")
    assert page.evaluate("document.getElementById('paste-box').hidden") is False
    page.evaluate(f"document.getElementById('paste').value = {json.dumps(text)}")
    page.click("#use-paste")
    page.wait_for("document.body.dataset.pasteError === 'yes'")
    shown = page.evaluate("document.getElementById('paste-error').textContent")
    assert shown == str(cli.value).replace(str(path), "pasted layout", 1)
    assert page.evaluate("document.getElementById('paste-error').getAttribute('role')") == "alert"


def test_pasted_layout_is_used(server_url: str, browser: Callable[..., Page]) -> None:
    layout = json.loads((EXAMPLES / "five_rooms.json").read_text())
    layout["name"] = "pasted-five"
    page = browser(400, 800)
    page.open(f"{server_url}?layout=paste")
    page.evaluate(f"document.getElementById('paste').value = {json.dumps(json.dumps(layout))}")
    page.click("#use-paste")
    page.wait_for("document.body.dataset.world === 'pasted-five'")
    page.evaluate(
        "document.getElementById('text').value = 'go up';"
        " document.getElementById('command').requestSubmit()"
    )
    page.wait_for("document.body.dataset.outcome")
    assert page.evaluate("world.name") == "pasted-five"


def test_continue_from_here_moves_one_robot(server_url: str, browser: Callable[..., Page]) -> None:
    first = _post(server_url, "api/run", {"text": "go to the red room"})
    second = _post(
        server_url, "api/run", {"text": "go to the green room", "layout": first["final_world"]}
    )
    page = browser()
    page.open(f"{server_url}?continue=1&step=0&command={quote('go to the red room')}")
    page.wait_for("document.body.dataset.outcome")
    assert page.evaluate("document.body.dataset.from") == "continued"
    assert "Continuing" in page.evaluate("document.getElementById('origin').textContent")
    page.evaluate(
        "delete document.body.dataset.outcome;"
        " document.getElementById('text').value = 'go to the green room';"
        " document.getElementById('command').requestSubmit()"
    )
    page.wait_for("document.body.dataset.outcome")
    assert page.evaluate("player.states[0]") == first["final_state"]
    assert page.evaluate("player.states") == second["trace"]
    # untick: the next command starts from the world's start again
    page.click("#continue")
    assert page.evaluate("document.body.dataset.from") == "start"
    page.evaluate(
        "delete document.body.dataset.outcome; document.getElementById('command').requestSubmit()"
    )
    page.wait_for("document.body.dataset.outcome")
    start = _post(server_url, "api/world", {"layout": "classic"})["state"]
    assert page.evaluate("player.states[0]") == start
