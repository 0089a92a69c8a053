"""The web page in a real headless browser: it loads the world and runs a command.

Chromium runs the page's JavaScript against a live server on 127.0.0.1; ``--dump-dom`` gives
the document after the page's requests have been answered, ``--screenshot`` what it drew.
"""

from __future__ import annotations

import json
import subprocess
from collections.abc import Callable
from html.parser import HTMLParser
from pathlib import Path
from typing import Any
from urllib.parse import quote
from urllib.request import Request, urlopen

import pytest
from cdp import CHROMIUM, HEADLESS, Page
from PIL import Image

pytestmark = pytest.mark.xdist_group("default_model")


BROWSER_FLAGS = [*HEADLESS, "--virtual-time-budget=15000"]


def _browse(profile: Path, *arguments: str) -> str:
    if CHROMIUM is None:
        pytest.skip("chromium is not installed (make test installs it: apt-get install chromium)")
    done = subprocess.run(
        [CHROMIUM, *BROWSER_FLAGS, f"--user-data-dir={profile}", *arguments],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def _dom(url: str, profile: Path) -> str:
    return _browse(profile, "--dump-dom", url)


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


# -- temporal commands in the four-room world ------------------------------------------

#: per temporal unit: (avoided, visited first, goal) argument positions, as the API defines
ROLES: dict[str, tuple[tuple[int, ...], tuple[int, ...], tuple[int, ...]]] = {
    "reachAvoiding": ((1,), (), (0,)),
    "reachThrough": ((), (0,), (1,)),
    "reachThroughEither": ((), (0, 1), (2,)),
    "deliverVia": ((), (0,), (1,)),
}
#: the page's solid colours, which it strokes an avoided room's stripes in
SOLID = {
    "blue": "4f78d6",
    "green": "3f9d4a",
    "magenta": "b64db6",
    "red": "d24b4b",
    "yellow": "d1b52e",
}


class _Elements(HTMLParser):
    """The attributes of every element of a document, and the text inside each id."""

    VOID = frozenset({"br", "hr", "img", "input", "meta", "link", "source", "wbr"})

    def __init__(self, document: str):
        super().__init__()
        self.elements: list[tuple[str, dict[str, str]]] = []
        self.text: dict[str, str] = {}
        self._open: list[tuple[str, str | None]] = []  # (tag, id) of the open elements
        self.feed(document)

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        attributes = {name: value or "" for name, value in attrs}
        self.elements.append((tag, attributes))
        if tag in self.VOID:
            return
        self._open.append((tag, attributes.get("id")))
        if "id" in attributes:
            self.text.setdefault(attributes["id"], "")

    def handle_endtag(self, tag: str) -> None:
        while self._open:
            if self._open.pop()[0] == tag:
                break

    def handle_data(self, data: str) -> None:
        for _, name in self._open:
            if name is not None:
                self.text[name] += data

    def one(self, tag: str, **wanted: str) -> dict[str, str]:
        found = [a for t, a in self.elements if t == tag and wanted.items() <= a.items()]
        assert len(found) == 1, f"expected one <{tag} {wanted}>, found {len(found)}"
        return found[0]

    def all(self, tag: str) -> list[dict[str, str]]:
        return [a for t, a in self.elements if t == tag]


def _api_run(server_url: str, text: str, layout: str) -> dict[str, Any]:
    """What the API answers the page's request (the model is deterministic)."""
    body = json.dumps({"text": text, "layout": layout}).encode()
    request = Request(
        f"{server_url}api/run", data=body, headers={"Content-Type": "application/json"}
    )
    with urlopen(request, timeout=60) as response:
        return json.loads(response.read())


def _color(descriptor: str) -> str:
    assert descriptor.startswith("roomIs"), descriptor
    return descriptor.removeprefix("roomIs").lower()


def _marks(canvas: dict[str, str], name: str) -> set[str]:
    return set(canvas.get(f"data-{name}", "").split())


def _run_on_page(server_url: str, profile: Path, text: str) -> tuple[_Elements, dict]:
    url = f"{server_url}?layout=four-rooms&command={quote(text)}"
    page = _Elements(_dom(url, profile))
    return page, _api_run(server_url, text, "four-rooms")


def _assert_page_shows(page: _Elements, payload: dict[str, Any]) -> None:
    """The page's steps are the API's, and it marks exactly their temporal constraints."""
    steps = payload["steps"]
    assert [
        (li.get("data-unit"), li.get("data-arguments", "").split()) for li in page.all("li")
    ] == [(step["callable_unit"], step["arguments"]) for step in steps]
    assert page.text["actions"].strip() == ", ".join(payload["actions"])
    expected: dict[str, set[str]] = {"avoided": set(), "via": set(), "goal": set()}
    for step in steps:
        if step["callable_unit"] not in ROLES:
            continue
        for name, positions in zip(expected, ROLES[step["callable_unit"]], strict=True):
            expected[name] |= {_color(step["arguments"][i]) for i in positions}
        assert f"meaning: {step['says']}" in page.text["report"]
    canvas = page.one("canvas", id="world")
    for name, colors in expected.items():
        assert _marks(canvas, name) == colors, name
    legend = page.text["legend"]
    assert ("hatched: avoided" in legend) == bool(expected["avoided"])
    for color in expected["avoided"]:
        assert f"the {color} room" in legend and f"the {color} room" in canvas["aria-label"]


def test_page_has_a_world_selector(server_url: str, browser: Callable[..., Page]) -> None:
    page = browser()
    page.open(f"{server_url}?layout=four-rooms")
    assert page.evaluate("document.querySelector('label[for=layout]') !== null")
    values = page.evaluate("[...document.querySelectorAll('#layout option')].map(o => o.value)")
    assert {"classic", "four-rooms"} <= set(values)
    assert page.evaluate("document.body.dataset.layout") == "four-rooms"
    assert "The four-room world" in page.evaluate("document.getElementById('report').textContent")


def test_page_hatches_the_avoided_room(server_url: str, tmp_path: Path) -> None:
    text = "go to the green room but avoid the red room"
    page, payload = _run_on_page(server_url, tmp_path, text)
    avoiding = [s for s in payload["steps"] if s["callable_unit"] == "reachAvoiding"]
    assert avoiding, f"the default model did not read {text!r} as reachAvoiding: {payload}"
    _assert_page_shows(page, payload)
    for step in avoiding:
        assert _color(step["arguments"][1]) in _marks(page.one("canvas", id="world"), "avoided")
    assert "hatched: avoided" in page.text["legend"]
    assert "meaning: " in page.text["report"]


@pytest.mark.parametrize(
    "text",
    [
        "go through the blue room to the green room",
        "go through the red or yellow room to the green room",
    ],
)
def test_page_numbers_the_rooms_to_visit_first(server_url: str, tmp_path: Path, text: str) -> None:
    page, payload = _run_on_page(server_url, tmp_path, text)
    routes = [
        s for s in payload["steps"] if s["callable_unit"] in ROLES and ROLES[s["callable_unit"]][1]
    ]
    assert routes, f"the default model read {text!r} without a room to visit first: {payload}"
    _assert_page_shows(page, payload)
    canvas = page.one("canvas", id="world")
    if len(routes) == 1 and len(payload["steps"]) == 1:
        (step,) = routes
        _, via, goal = ROLES[step["callable_unit"]]
        labels = dict(pair.split(":") for pair in canvas["data-labels"].split())
        assert labels == {
            **{_color(step["arguments"][i]): "1" for i in via},
            **{_color(step["arguments"][i]): "2" for i in goal},
        }
        assert "1, 2: the order to visit" in page.text["legend"]


def test_page_shows_no_marks_for_a_plain_command(server_url: str, tmp_path: Path) -> None:
    page, payload = _run_on_page(server_url, tmp_path, "go to the red room")
    assert not any(step["callable_unit"] in ROLES for step in payload["steps"])
    _assert_page_shows(page, payload)
    canvas = page.one("canvas", id="world")
    assert not {"data-avoided", "data-via", "data-goal", "data-labels"} & canvas.keys()
    assert "hidden" in page.one("figcaption", id="legend")
    assert "meaning:" not in page.text["report"]


def _pixels_of(server_url: str, profile: Path, text: str, color: str) -> int:
    """How many pixels of the page, after running ``text``, are in ``color``'s solid colour."""
    shot = profile / "shot.png"
    url = f"{server_url}?layout=four-rooms&command={quote(text)}"
    _browse(profile, "--window-size=900,900", f"--screenshot={shot}", url)
    with Image.open(shot) as image:
        data = image.convert("RGB").tobytes()
    solid = bytes.fromhex(SOLID[color])
    pixels = zip(data[0::3], data[1::3], data[2::3], strict=True)
    return sum(all(abs(c - r) <= 12 for c, r in zip(p, solid, strict=True)) for p in pixels)


def test_hatching_is_drawn_over_the_avoided_room(server_url: str, tmp_path: Path) -> None:
    text = "go to the green room but avoid the red room"
    payload = _api_run(server_url, text, "four-rooms")
    avoided = {
        _color(s["arguments"][1]) for s in payload["steps"] if s["callable_unit"] == "reachAvoiding"
    }
    assert avoided, f"the default model did not read {text!r} as reachAvoiding: {payload}"
    for color in avoided:
        plain = _pixels_of(server_url, tmp_path / "plain", "go to the red room", color)
        hatched = _pixels_of(server_url, tmp_path / "avoid", text, color)
        assert hatched > plain + 500, (color, hatched, plain)
