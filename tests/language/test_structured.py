"""Commands written as data (a JSON object, a Python dict or list) said as sentences: read by
their keys, never by evaluating code, and any other text left to the normaliser."""

from __future__ import annotations

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.normalize import normalize_text
from draggn.language.structured import MAX_LENGTH, as_sentence

WAYS = ("north", "south", "east", "west", "up", "down", "left", "right")
COLOURS = ("red", "green", "blue", "yellow", "magenta")


@pytest.mark.parametrize(
    ("typed", "said"),
    [
        ('{"cmd": "move", "dir": "west", "steps": 3}', "move 3 steps west"),
        ("{'direction': 'up', 'count': 1}", "go 1 steps up"),
        ('{"action": "push", "object": "chair", "color": "yellow", "to": "red"}',
         "push the yellow chair to the red room"),
        ('{"fetch": "backpack", "to": "me"}', "fetch the backpack here"),
        ('{"destination": "green room", "avoid": "blue"}',
         "go to the green room but avoid the blue room"),
        ("{room: yellow, via: red}", "go to the yellow room through the red room"),
        ('path = ["S", "S", "E"];', "south , south , east"),
        ('[{"goto": "red"}, {"goto": "blue"}]', "go to the red room , then go to the blue room"),
    ],
)  # fmt: skip
def test_data_is_said_by_its_keys(typed: str, said: str) -> None:
    assert as_sentence(typed) == said


@pytest.mark.parametrize(
    "typed",
    [
        "go to the red room",
        "move to position [0.35, -1.2, 0.0]",  # a literal inside words is no command as data
        '{"colour": 7, "size": 3}',  # no key that says an errand beyond a colour
        "{}",
        "[__import__('os').system('true')]",  # never evaluated
        "{" * 300 + "}" * 300,
    ],
)
def test_other_text_is_left_alone(typed: str) -> None:
    assert as_sentence(typed) in (None, "")


@given(
    st.sampled_from(("dir", "direction", "way", "heading")),
    st.sampled_from(WAYS),
    st.integers(min_value=1, max_value=9),
    st.booleans(),
)
def test_a_movement_keeps_its_way_and_count(key: str, way: str, count: int, python: bool) -> None:
    fields = {key: way, "steps": count}
    typed = str(fields) if python else json.dumps(fields)
    words = normalize_text(typed).split()
    assert way in words and str(count) in words


@given(st.sampled_from(COLOURS), st.sampled_from(COLOURS), st.sampled_from(("chair", "bag")))
def test_a_blocks_colour_never_names_the_room(block: str, room: str, shape: str) -> None:
    said = as_sentence(json.dumps({"object": shape, "color": block, "room": room}))
    assert said == f"take the {block} {shape} to the {room} room"


@given(st.text(max_size=MAX_LENGTH + 20))
def test_any_text_is_read_or_left_without_an_error(text: str) -> None:
    said = as_sentence(text)
    assert said is None or isinstance(said, str)
