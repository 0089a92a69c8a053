"""Names and text with control characters are escaped when the CLI prints them: never a raw
escape sequence, bell or bidi override on the terminal, and JSON that still means the same."""

from __future__ import annotations

import json
import re

import pytest
from fuzzing import fuzz
from hypothesis import given
from hypothesis import strategies as st
from strategies_fuzz import ODD_CHARACTERS, odd_text

from draggn.cli.main import main
from draggn.cli.output import UNSAFE, print_json, terminal_text
from draggn.world import classic_state
from draggn.world.io import world_to_dict


@fuzz(300)
@given(text=odd_text)
def test_terminal_text_leaves_no_unsafe_character_and_keeps_the_rest(text: str) -> None:
    shown = terminal_text(text)
    assert UNSAFE.search(shown) is None
    safe = UNSAFE.sub("", text)
    assert UNSAFE.sub("", re.sub(r"\\x[0-9a-f]{2}|\\u[0-9a-f]{4}", "", shown)).replace(
        "\\", ""
    ) == safe.replace("\\", "")
    if UNSAFE.search(text) is None:
        assert shown == text  # line breaks, tabs and every printable script untouched


@fuzz(200)
@given(payload=st.dictionaries(odd_text, st.one_of(odd_text, st.lists(odd_text)), max_size=4))
def test_json_output_escapes_them_and_means_the_same(
    payload: dict[str, object], capsys: pytest.CaptureFixture[str]
) -> None:
    print_json(payload)
    out = capsys.readouterr().out
    assert UNSAFE.search(out) is None
    assert json.loads(out) == payload


#: a world whose names would drive a terminal: colour, clear screen, bell, right-to-left
HOSTILE_NAMES = {
    "layout": "classic\x1b[2J\u202e",
    "block": "b\x1b[31m\x07lock",
    "room": "r\x9b1moom",
}


def test_draggn_plan_prints_hostile_names_escaped(
    tmp_path, capsys: pytest.CaptureFixture[str]
) -> None:  # type: ignore[no-untyped-def]
    world = world_to_dict(classic_state())
    world["name"] = HOSTILE_NAMES["layout"]
    world["blocks"][0]["name"] = HOSTILE_NAMES["block"]
    world["rooms"][1]["name"] = HOSTILE_NAMES["room"]
    path = tmp_path / "hostile.json"
    path.write_text(json.dumps(world), encoding="utf-8")
    goal = f"blockInRoom {HOSTILE_NAMES['block']} {HOSTILE_NAMES['room']}"
    assert main(["plan", "--layout", str(path), "--goal", goal]) == 0
    out = capsys.readouterr().out
    assert UNSAFE.search(out) is None
    assert "b\\x1b[31m\\x07lock" in out and "r\\x9b1moom" in out
    assert main(["plan", "--layout", str(path), "--goal", goal, "--json"]) == 0
    printed = capsys.readouterr().out
    assert UNSAFE.search(printed) is None
    assert json.loads(printed)["goal"] == goal  # the same names, escaped only in the text


def test_every_odd_character_is_covered() -> None:
    for character in ODD_CHARACTERS:
        unsafe = UNSAFE.fullmatch(character) is not None
        kept = character in "\n\t\u0301\U0001f600"
        assert unsafe != kept, repr(character)
