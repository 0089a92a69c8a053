"""The part of a chatty message that asks for something (``language.requests``)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language import lexicon as lx
from draggn.language.requests import asking_part

WORDS = [
    "go", "to", "the", "red", "green", "room", "chair", "it", "there", "is", "my", "son",
    "left", "visiting", "she", "and", "then", "north", "2", "steps", "ok", "so", "shove",
    "day", "long", ",", ".",
]  # fmt: skip


@given(st.lists(st.sampled_from(WORDS), max_size=25))
def test_nothing_is_added_but_what_the_story_named(words: list[str]) -> None:
    """What is kept is the message's own words, with "it" and "there" perhaps read as the
    block or room the dropped part named; a change is always reported."""
    kept, corrections = asking_part(words)
    if kept == words:
        assert corrections == []
        return
    assert len(corrections) == 1 and corrections[0].typed == " ".join(words)
    assert set(kept) <= set(words) | {"the", "red", "green", "room", "chair", "to"}
    assert any(w in lx.COLOR_NAMES or w in lx.HEADING for w in kept)


@given(st.lists(st.sampled_from([w for w in WORDS if w not in ("go", "shove", "2")])))
def test_a_message_that_asks_nothing_is_left_whole(words: list[str]) -> None:
    assert asking_part(words) == (words, [])


@pytest.mark.parametrize(
    ("text", "kept"),
    [
        ("my son left the chair in the red room . shove it into the green room",
         "shove the chair into the green room"),
        ("long day . the green room is empty . go there", "go to the green room"),
        ("ok so , nothing fancy , 2 steps north", "2 steps north"),
        ("she is visiting the red room and i like it , so go to the green room",
         "so go to the green room"),
    ],
)  # fmt: skip
def test_the_asking_part_is_kept(text: str, kept: str) -> None:
    words, corrections = asking_part(text.split())
    assert " ".join(words) == kept
    assert corrections


@pytest.mark.parametrize(
    "text",
    [
        "go to the red room",
        "yellow room . go",  # what is left would say nowhere
        "red , avoid yellow",  # a clause that names a room is no story
        "go west . then go south . then west again",  # goes on from the request
        "the chair is in the red room . take it there",
        "basket to the green room , then go to the red room",
    ],
)
def test_what_the_request_needs_is_kept(text: str) -> None:
    assert asking_part(text.split()) == (text.split(), [])
