"""The issue's targets, in Chromium: every command of the README's examples can be run,
replayed and stepped from the page in the classic and the five-room world, the page shows the
run the API answers, and a doubtful answer is never shown green."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any
from urllib.request import Request, urlopen

import pytest
from cdp import Page

from draggn.models.calibration import DEFAULT_MIN_CONFIDENCE

pytestmark = pytest.mark.xdist_group("default_model")

#: the commands of README.md's examples (the worked example, people's typing, what the robot
#: says, the temporal commands), as typed there
README_COMMANDS = [
    "take the basket to the green room",
    "go three steps south",
    "walk two steps west then go to the blue room",
    "go to the green room but avoid the red room",
    "go through the blue room to the green room",
    "go through the red or yellow room to the green room",
    "go to the red room but avoid the green room",
    "go to the yellow room",
    "Go To The Red Room!!!",
    "tkae the baskte to the gren room!!",
    "go up three steps",
    "take the basket to the red room",
    "bring the chair to the red room",
    "go north twenty steps",
    "go to the room the basket is in",
]
STATUS_CLASS = {
    "done": "ok",
    "cut_short": "warn",
    "already_true": "warn",
    "unsure": "warn",
    "refused": "fail",
    "failed": "fail",
}


def _api_run(server_url: str, text: str, layout: str) -> dict[str, Any]:
    request = Request(
        f"{server_url}api/run",
        data=json.dumps({"text": text, "layout": layout}).encode(),
        headers={"Content-Type": "application/json"},
    )
    with urlopen(request, timeout=60) as response:
        return json.loads(response.read())


def _agent(state: dict[str, Any]) -> str:
    agent = state["agent"]
    return f"{agent['x']},{agent['y']},{agent['direction']}"


def _run_on_page(page: Page, text: str) -> None:
    page.evaluate(
        "delete document.body.dataset.outcome;"
        f" document.getElementById('text').value = {json.dumps(text)};"
        " document.getElementById('text').focus()"
    )
    page.press("Enter", "Enter", 13)
    page.wait_for("document.body.dataset.outcome && !document.body.dataset.busy")


def _status(page: Page) -> dict[str, Any]:
    return page.evaluate(
        "(() => { const p = document.querySelector('#report [data-outcome]');"
        " return {outcome: p.dataset.outcome, cls: p.className, text: p.textContent,"
        " readings: document.querySelectorAll('#report button.reading').length}; })()"
    )


def _check_honest_status(page: Page, payload: dict[str, Any]) -> None:
    status = _status(page)
    assert status["outcome"] == payload["outcome"]
    assert status["cls"] == STATUS_CLASS[payload["outcome"]]
    if status["cls"] == "ok":  # green: done, as understood, every step sure enough
        assert payload["success"] and payload["outcome"] == "done"
        assert all(s["confidence"] >= DEFAULT_MIN_CONFIDENCE for s in payload["steps"])
        assert not payload["alternatives"]
    if payload["outcome"] == "unsure":
        assert status["readings"] == len(payload["alternatives"]) > 0


def _check_stepping(page: Page, trace: list[dict[str, Any]]) -> None:
    """Home, then every step forward and back: the step shown and the robot drawn follow."""
    n = len(trace) - 1
    page.evaluate("document.activeElement.blur()")
    page.press("Home", "Home", 36)
    for k in range(n + 1):
        assert page.evaluate("document.body.dataset.step") == str(k)
        assert page.evaluate("document.getElementById('world').dataset.agent") == _agent(trace[k])
        info = page.evaluate("document.getElementById('stepinfo').textContent")
        assert info.startswith(f"step {k} / {n}")
        page.press("ArrowRight", "ArrowRight", 39)
    page.press("ArrowLeft", "ArrowLeft", 37)
    assert page.evaluate("document.body.dataset.step") == str(max(n - 1, 0))


def _check_replay(page: Page, trace: list[dict[str, Any]]) -> None:
    n = len(trace) - 1
    if n == 0:
        assert page.evaluate("document.getElementById('play').disabled") is True
        return
    page.evaluate(  # a block: the page's console keeps top-level names between calls
        "{ const s = document.getElementById('speed'); s.value = '4';"
        " s.dispatchEvent(new Event('change')); }"
    )
    page.press("Home", "Home", 36)
    page.click("#play")
    page.wait_for(f"document.body.dataset.step === '{n}' && document.body.dataset.playing === 'no'")
    assert page.evaluate("document.getElementById('world').dataset.agent") == _agent(trace[-1])


@pytest.mark.slow
@pytest.mark.parametrize("layout", ["classic", "example:five_rooms"])
@pytest.mark.parametrize(("width", "height"), [(1280, 900), (400, 800)])
def test_every_readme_command_runs_replays_and_steps(
    server_url: str, browser: Callable[..., Page], layout: str, width: int, height: int
) -> None:
    page = browser(width, height)
    page.open(f"{server_url}?layout={layout}")
    assert page.evaluate("document.getElementById('layout').value") == layout
    for text in README_COMMANDS:
        payload = _api_run(server_url, text, layout)
        _run_on_page(page, text)
        assert page.evaluate("player.states") == payload["trace"], text
        _check_honest_status(page, payload)
        _check_stepping(page, payload["trace"])
        _check_replay(page, payload["trace"])
        scroll = page.evaluate("document.documentElement.scrollWidth")
        assert scroll <= width, f"{text!r}: the page is {scroll} px wide"
    elsewhere = [
        url
        for url in page.requested_urls()
        if not url.startswith((server_url, "data:", "blob:", "about:"))
    ]
    assert elsewhere == []
