"""Playback of a run on the page, in Chromium driven over CDP: play, pause, step, scrub, speed."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any
from urllib.parse import quote
from urllib.request import Request, urlopen

import pytest
from cdp import Page
from PIL import Image

pytestmark = pytest.mark.xdist_group("default_model")

SIZES = [(1280, 900), (400, 800)]
TEXT = "take the basket to the green room"


def api_run(server_url: str, text: str, layout: Any = "classic") -> dict[str, Any]:
    body = json.dumps({"text": text, "layout": layout}).encode()
    request = Request(
        f"{server_url}api/run", data=body, headers={"Content-Type": "application/json"}
    )
    with urlopen(request, timeout=60) as response:
        return json.loads(response.read())


def open_run(page: Page, server_url: str, text: str, extra: str = "&step=0") -> None:
    page.open(f"{server_url}?command={quote(text)}{extra}")
    page.wait_for("document.body.dataset.outcome")


def step(page: Page) -> int:
    return int(page.evaluate("document.body.dataset.step"))


def current_action(page: Page) -> list[str]:
    return page.evaluate(
        "[...document.querySelectorAll('#actions .act.current')].map(e => e.textContent)"
    )


def path_of(trace: list[dict[str, Any]]) -> list[tuple[int, int]]:
    cells: list[tuple[int, int]] = []
    for state in trace:
        cell = (state["agent"]["x"], state["agent"]["y"])
        if not cells or cells[-1] != cell:
            cells.append(cell)
    return cells


def test_controls_are_labelled(server_url: str, browser: Callable[..., Page]) -> None:
    page = browser()
    page.open(server_url)
    unnamed = page.evaluate(
        """[...document.querySelectorAll('button, input, select')].filter(e => {
             const labelled = e.labels && [...e.labels].some(l => l.textContent.trim());
             return !(e.getAttribute('aria-label') || labelled || e.textContent.trim());
           }).map(e => e.outerHTML)"""
    )
    assert unnamed == []
    assert page.evaluate("document.getElementById('report').getAttribute('aria-live')") == "polite"


@pytest.mark.parametrize(("width", "height"), SIZES)
def test_step_scrub_and_keys(
    server_url: str, browser: Callable[..., Page], width: int, height: int
) -> None:
    payload = api_run(server_url, TEXT)
    actions, trace = payload["actions"], payload["trace"]
    n = len(trace) - 1
    assert n == len(actions) > 3
    page = browser(width, height)
    open_run(page, server_url, TEXT)
    assert step(page) == 0
    assert page.evaluate("document.getElementById('stepinfo').textContent") == f"step 0 / {n}"
    assert page.evaluate("document.getElementById('back').disabled") is True
    assert current_action(page) == []
    page.click("#forward")
    assert step(page) == 1
    assert current_action(page) == [actions[0]]
    assert page.evaluate("document.getElementById('stepinfo').textContent") == (
        f"step 1 / {n} · {actions[0]}"
    )
    # keys on the page (not in the command box) step, jump and go back
    page.evaluate("document.activeElement.blur()")
    page.press("ArrowRight", "ArrowRight", 39)
    assert step(page) == 2
    assert current_action(page) == [actions[1]]
    page.press("End", "End", 35)
    assert step(page) == n
    assert page.evaluate("document.getElementById('forward').disabled") is True
    page.press("ArrowLeft", "ArrowLeft", 37)
    assert step(page) == n - 1
    page.press("Home", "Home", 36)
    assert step(page) == 0
    # the scrubber is a slider: arrow keys on it move through the run
    page.evaluate("document.getElementById('scrub').focus()")
    for _ in range(3):
        page.press("ArrowRight", "ArrowRight", 39)
    assert step(page) == 3
    assert page.evaluate("document.getElementById('scrub').getAttribute('aria-valuetext')") == (
        f"step 3 of {n}: {actions[2]}"
    )
    # keys typed in the command box are text, not playback
    page.evaluate("document.getElementById('text').focus()")
    page.press("ArrowLeft", "ArrowLeft", 37)
    assert step(page) == 3


def test_play_pause_and_speed(server_url: str, browser: Callable[..., Page]) -> None:
    payload = api_run(server_url, TEXT)
    n = len(payload["trace"]) - 1
    page = browser()
    open_run(page, server_url, TEXT)
    page.evaluate("document.getElementById('speed').value = '0.5'")
    page.click("#play")
    assert page.evaluate("document.body.dataset.playing") == "yes"
    assert page.evaluate("document.getElementById('play').getAttribute('aria-label')") == "pause"
    page.wait_for("Number(document.body.dataset.step) >= 1")
    page.click("#play")  # pause
    assert page.evaluate("document.body.dataset.playing") == "no"
    paused_at = step(page)
    assert 1 <= paused_at < n
    page.evaluate("new Promise(r => setTimeout(r, 1000))")
    assert step(page) == paused_at
    # faster, and to the end; then the button replays from the start
    page.evaluate(
        "const s = document.getElementById('speed'); s.value = '4';"
        " s.dispatchEvent(new Event('change'))"
    )
    page.evaluate("document.activeElement.blur()")
    page.press(" ", "Space", 32)
    page.wait_for(f"document.body.dataset.step === '{n}' && document.body.dataset.playing === 'no'")
    assert page.evaluate("document.getElementById('play').getAttribute('aria-label')") == "replay"


def test_a_run_plays_by_itself_to_the_end(server_url: str, browser: Callable[..., Page]) -> None:
    n = len(api_run(server_url, "go to the red room")["trace"]) - 1
    page = browser(400, 800)
    open_run(page, server_url, "go to the red room", extra="")
    page.wait_for(f"document.body.dataset.step === '{n}'")
    assert page.evaluate("document.body.dataset.playing") == "no"


def test_keyboard_only_reaches_the_player(server_url: str, browser: Callable[..., Page]) -> None:
    page = browser()
    open_run(page, server_url, TEXT)
    page.evaluate("document.getElementById('text').focus()")
    for _ in range(40):
        page.press("Tab", "Tab", 9)
        if page.evaluate("document.activeElement.id") == "forward":
            break
    assert page.evaluate("document.activeElement.id") == "forward"
    page.press("Enter", "Enter", 13)
    assert step(page) == 1


@pytest.mark.parametrize(("width", "height"), SIZES)
def test_path_is_drawn(
    server_url: str, browser: Callable[..., Page], tmp_path: Path, width: int, height: int
) -> None:
    payload = api_run(server_url, TEXT)
    page = browser(width, height)
    open_run(page, server_url, TEXT)
    drawn = page.evaluate("document.getElementById('world').dataset.path")
    assert [tuple(map(int, c.split(","))) for c in drawn.split()] == path_of(payload["trace"])

    def orange() -> int:
        shot = tmp_path / "shot.png"
        page.evaluate("document.getElementById('world').scrollIntoView()")
        page.screenshot(shot)
        with Image.open(shot) as image:
            data = image.convert("RGB").tobytes()
        pixels = zip(data[0::3], data[1::3], data[2::3], strict=True)
        return sum(abs(r - 0xE8) < 20 and abs(g - 0x59) < 20 and b < 40 for r, g, b in pixels)

    at_start = orange()
    page.press("End", "End", 35)
    assert orange() > at_start + 100
