"""The not-understood gate: nonsense is reported, real commands pass."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.anchors import names_something, one_edit_apart
from draggn.language.readers import load_split
from draggn.language.tokenize import tokenize
from draggn.pipeline import Predictor
from draggn.world import classic_state

words = st.text(alphabet="abcdefghij", min_size=1, max_size=8)


@given(words, st.integers(0, 7), st.sampled_from("abcdefghij"))
def test_single_edits_are_one_apart(word: str, position: int, letter: str) -> None:
    i = position % len(word)
    edits = [
        word[:i] + letter + word[i + 1 :],  # substitution
        word[:i] + word[i + 1 :],  # deletion
        word[:i] + letter + word[i:],  # insertion
    ]
    if i + 1 < len(word):
        edits.append(word[:i] + word[i + 1] + word[i] + word[i + 2 :])  # swap
    for edited in edits:
        if edited:
            assert one_edit_apart(word, edited)
            assert one_edit_apart(edited, word)


@given(words, words)
def test_one_edit_apart_is_symmetric(a: str, b: str) -> None:
    assert one_edit_apart(a, b) == one_edit_apart(b, a)


@pytest.mark.parametrize(("a", "b"), [("room", "rooms"), ("right", "rigth"), ("green", "grean")])
def test_typo_pairs(a: str, b: str) -> None:
    assert one_edit_apart(a, b)


@pytest.mark.parametrize(("a", "b"), [("left", "right"), ("red", "blue"), ("up", "down")])
def test_far_pairs(a: str, b: str) -> None:
    assert not one_edit_apart(a, b)


def test_real_commands_name_something(real_data_dir: Path) -> None:
    split = load_split(real_data_dir, "standard")
    examples = split.train + split.test
    missing = [e.text for e in examples if not names_something(tokenize(e.text))]
    assert len(missing) <= len(examples) // 1000, missing


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize("text", ["the quick brown fox", "sing a song", "what is love", "go"])
def test_nonsense_is_not_understood(predictor: Predictor, text: str) -> None:
    result = predictor.run(text, classic_state())
    assert not result.success
    assert "not understood" in (result.message or "")
    assert result.actions == ()
    assert result.final_state == classic_state()
