"""A way or a room shouted again for emphasis goes; the same words typed calmly, or by someone
who types everything in capitals, are each read."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.emphasis import without_shouted_echoes
from draggn.language.normalize import normalize_text

WAYS = ("north", "south", "east", "west", "up", "down", "left", "right")
COLOURS = ("red", "green", "blue", "yellow", "magenta")


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go west. no, east. EAST!!", "go west . no , east"),
        ("EAST!!! go EAST", "go east"),
        ("east?? EAST", "east"),
        ("move north, no, west. west!!", "move north , no , west"),
        ("red room. no wait, green. GREEN.", "red room . no wait , green"),
        ("GREEN. GREEN ROOM. thanks", "green room . thanks"),
        # past a sentence that sets a room aside
        ("Magenta room. Not green. MAGENTA.", "magenta room . not green"),
    ],
)
def test_a_shouted_echo_goes(typed: str, read: str) -> None:
    assert normalize_text(typed) == read


@pytest.mark.parametrize(
    "typed",
    [
        "left. left.",  # calm: two steps
        "GO UP. GO UP.",  # all in capitals: nothing is shouted
        "go 2 steps south. south, south, south!",  # one "!" is no shout
        "go west. go north. WEST!",  # north comes between: another step west
        "go to red. THEN THE GREEN ROOM AND THE BLUE ROOM.",  # too long for an echo
        "go west. PLEASE!!",  # names no way or room
    ],
)
def test_what_is_not_an_echo_stays(typed: str) -> None:
    assert without_shouted_echoes(typed) == typed


_SENTENCE = st.lists(
    st.sampled_from([*WAYS, *COLOURS, "go", "to", "the", "room", "no"]), min_size=1, max_size=5
)


@given(st.lists(_SENTENCE, min_size=1, max_size=4), st.sampled_from([". ", "! ", ", "]))
def test_calm_lowercase_text_is_never_changed(sentences: list[list[str]], mark: str) -> None:
    """With no capitals and no "!!" or "??", nothing is shouted, so nothing goes."""
    typed = mark.join(" ".join(words) for words in sentences)
    assert without_shouted_echoes(typed) == typed


@given(st.lists(_SENTENCE, min_size=1, max_size=4))
def test_all_capitals_is_no_shout(sentences: list[list[str]]) -> None:
    typed = ". ".join(" ".join(words) for words in sentences).upper() + "."
    assert without_shouted_echoes(typed) == typed


@given(st.lists(_SENTENCE, min_size=2, max_size=4), st.data())
def test_only_whole_shouted_sentences_go(sentences: list[list[str]], data: st.DataObject) -> None:
    """What is kept is the typed sentences, in order: never part of one."""
    shouted = data.draw(st.integers(0, len(sentences) - 1))
    parts = [
        " ".join(words).upper() + "!!" if i == shouted else " ".join(words) + "."
        for i, words in enumerate(sentences)
    ]
    kept = without_shouted_echoes(" ".join(parts))
    assert kept.split() == [w for p in parts if p in kept for w in p.split()]
    assert len(kept.split()) >= len(" ".join(parts).split()) - len(sentences[shouted])
