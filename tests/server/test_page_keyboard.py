"""Keyboard-only use of the page, in Chromium: run a command, play, pause and step it, and
blow a block away (the wind) with the wind's form instead of dragging, at both widths."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any
from urllib.request import Request, urlopen

import pytest
from cdp import Page

pytestmark = pytest.mark.xdist_group("default_model")

TEXT = "take the basket to the green room"  # the command box's text when the page opens
SIZES = [(1280, 900), (400, 800)]


def _api_run(server_url: str, body: dict[str, Any]) -> dict[str, Any]:
    request = Request(
        f"{server_url}api/run",
        data=json.dumps(body).encode(),
        headers={"Content-Type": "application/json"},
    )
    with urlopen(request, timeout=60) as response:
        return json.loads(response.read())


def _focused(page: Page) -> str:
    return page.evaluate("document.activeElement.id || document.activeElement.tagName")


def _tab_to(page: Page, target: str, limit: int = 60) -> None:
    """Presses Tab until the element with id ``target`` has the focus."""
    for _ in range(limit):
        if _focused(page) == target:
            return
        page.press("Tab", "Tab", 9)
    raise AssertionError(f"Tab never reached #{target}; stopped at {_focused(page)}")


def _step(page: Page) -> int:
    return int(page.evaluate("document.body.dataset.step"))


def _drawn_agent(page: Page) -> str:
    return page.evaluate("document.getElementById('world').dataset.agent")


def _agent(state: dict[str, Any]) -> str:
    agent = state["agent"]
    return f"{agent['x']},{agent['y']},{agent['direction']}"


@pytest.mark.parametrize(("width", "height"), SIZES)
def test_keyboard_only_run_play_step_and_wind(
    server_url: str, browser: Callable[..., Page], width: int, height: int
) -> None:
    expected = _api_run(server_url, {"text": TEXT})
    trace, n = expected["trace"], len(expected["trace"]) - 1
    page = browser(width, height)
    page.open(server_url)
    # run: Tab to the command box and press Enter
    _tab_to(page, "text")
    assert page.evaluate("document.getElementById('text').value") == TEXT
    page.press("Enter", "Enter", 13)
    page.wait_for(
        f"document.body.dataset.outcome === 'done' && document.body.dataset.step === '{n}'"
    )
    assert page.evaluate("player.states") == trace
    assert _drawn_agent(page) == _agent(trace[-1])
    # replay and pause with the play button, from the keyboard
    _tab_to(page, "play")
    page.press("Enter", "Enter", 13)
    assert page.evaluate("document.body.dataset.playing") == "yes"
    page.press("k", "KeyK", 75)  # k pauses, as space does
    assert page.evaluate("document.body.dataset.playing") == "no"
    # step: Home, then the arrow keys, the picture following each step
    page.press("Home", "Home", 36)
    assert _step(page) == 0 and _drawn_agent(page) == _agent(trace[0])
    for k in range(1, 7):
        page.press("ArrowRight", "ArrowRight", 39)
        assert _step(page) == k and _drawn_agent(page) == _agent(trace[k])
    # the wind from the keyboard: open its box if folded, choose the block, set the cell with
    # the number fields' arrow keys, Enter blows
    if not page.evaluate("document.getElementById('wind-box').open"):
        _tab_to(page, "SUMMARY")
        page.press("Enter", "Enter", 13)
        assert page.evaluate("document.getElementById('wind-box').open") is True
    _tab_to(page, "wind-block")
    block = trace[6]["blocks"][0]
    assert page.evaluate("document.getElementById('wind-block').value") == block["name"]
    assert page.evaluate("document.getElementById('wind-when').textContent") == "before action 7"
    _tab_to(page, "wind-x")
    assert page.evaluate("document.getElementById('wind-x').value") == str(block["x"])
    for _ in range(7 - block["x"]):
        page.press("ArrowUp", "ArrowUp", 38)
    _tab_to(page, "wind-y")
    for _ in range(3 - block["y"]):
        page.press("ArrowUp", "ArrowUp", 38)
    assert _step(page) == 6  # arrow keys in the wind's fields are theirs, not playback's
    page.evaluate("delete document.body.dataset.outcome")
    page.press("Enter", "Enter", 13)
    page.wait_for("document.body.dataset.outcome")
    wind = [{"before_step": 6, "block": block["name"], "x": 7, "y": 3}]
    assert json.loads(page.evaluate("document.body.dataset.wind")) == wind
    windy = _api_run(server_url, {"text": TEXT, "disturbances": wind})
    assert windy["replans"] >= 1
    assert page.evaluate("player.states") == windy["trace"]
    assert _step(page) == 6  # it stops where the wind blew
    assert "re-plan" in page.evaluate("document.getElementById('report').textContent")
    _tab_to(page, "forward")  # out of the wind's fields, to the player again
    page.press("Enter", "Enter", 13)
    assert _step(page) == 7
    assert page.evaluate("document.getElementById('world').dataset.blocks") == (
        f"{block['name']}:7,3"
    )


def test_the_wind_form_says_why_it_will_not_blow(
    server_url: str, browser: Callable[..., Page]
) -> None:
    page = browser()
    page.open(f"{server_url}?step=6&command={TEXT.replace(' ', '%20')}")
    page.wait_for("document.body.dataset.outcome && document.body.dataset.step === '6'")
    state = page.evaluate("player.states[6]")
    agent = state["agent"]
    for (x, y), reason in [
        ((0, 3), "(0, 3) is a wall"),
        ((agent["x"], agent["y"]), f"({agent['x']}, {agent['y']}) is where the robot is"),
        ((40, 3), "(40, 3) lies outside the 9 x 9 grid"),
    ]:
        page.evaluate(
            f"document.getElementById('wind-x').value = '{x}';"
            f" document.getElementById('wind-y').value = '{y}';"
            " document.getElementById('wind-go').click()"
        )
        shown = page.evaluate("document.getElementById('wind-error').textContent")
        assert shown == f"No wind: {reason}."
        assert page.evaluate("document.body.dataset.wind") == "[]"
    assert page.evaluate("document.getElementById('wind-error').getAttribute('role')") == "alert"
    # at the last step there is no action left to blow before
    page.press("End", "End", 35)
    assert page.evaluate("document.getElementById('wind-go').disabled") is True


def test_a_run_without_actions_offers_no_wind(
    server_url: str, browser: Callable[..., Page]
) -> None:
    page = browser()
    page.open(f"{server_url}?command=bring%20the%20chair%20to%20the%20red%20room")
    page.wait_for("document.body.dataset.outcome === 'refused'")
    assert page.evaluate("document.getElementById('wind').hidden") is True
    assert page.evaluate("document.getElementById('play').disabled") is True
