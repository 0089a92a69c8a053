"""Neighbouring keys: the slips the noise types are the slips the spelling corrector reads."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.keyboard import NEIGHBOURS, neighbouring_key_slip
from draggn.language.lexicon import KEYWORD_SENSES, KEYWORDS
from draggn.language.spelling import SpellingCorrector

LETTERS = "abcdefghijklmnopqrstuvwxyz"
words = st.text(alphabet=LETTERS, min_size=1, max_size=10)


def test_every_letter_has_neighbours_and_never_itself() -> None:
    assert sorted(NEIGHBOURS) == list(LETTERS)
    for key, beside in NEIGHBOURS.items():
        assert beside and key not in beside and set(beside) <= set(LETTERS)


@given(words, st.data())
def test_a_key_beside_the_one_meant_is_a_neighbouring_slip(word: str, data: st.DataObject) -> None:
    position = data.draw(st.integers(0, len(word) - 1))
    key = data.draw(st.sampled_from(NEIGHBOURS[word[position]]))
    typed = word[:position] + key + word[position + 1 :]
    assert neighbouring_key_slip(typed, word)
    # ... and a key pressed as well beside it, or the same key twice
    assert neighbouring_key_slip(word[:position] + key + word[position:], word)
    assert neighbouring_key_slip(word[:position] + word[position] + word[position:], word)


@given(words, st.data())
def test_a_key_far_from_the_one_meant_or_a_dropped_one_is_not(word: str, data: st.DataObject):
    position = data.draw(st.integers(0, len(word) - 1))
    far = [c for c in LETTERS if c != word[position] and c not in NEIGHBOURS[word[position]]]
    typed = word[:position] + data.draw(st.sampled_from(far)) + word[position + 1 :]
    assert not neighbouring_key_slip(typed, word)
    assert not neighbouring_key_slip(word[:position] + word[position + 1 :], word)
    assert not neighbouring_key_slip(word, word)


USER = SpellingCorrector(["go", "the", "room", "to", "one", "step"], KEYWORDS, KEYWORD_SENSES)
CORPUS = SpellingCorrector(
    ["go", "the", "room", "to", "one", "step"], KEYWORDS, KEYWORD_SENSES, keep_english_words=False
)


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go eest", "go west"),  # e is beside w, not beside a
        ("wast 1 step", "east 1 step"),  # w is beside e; a is not beside e
        ("go est", "go est"),  # a letter dropped from either: a coin toss, left alone
        ("go the re room", "go the red room"),  # two letters before "room" name no room
        ("go own", "go down"),  # a way where a way stands, though "own" is commoner
        ("go to my own room", "go to my own room"),  # no way after "my"
    ],
)
def test_ties_between_ways_go_to_the_key_beside(typed: str, read: str) -> None:
    assert " ".join(USER.correct(typed.split())[0]) == read


def test_the_corpus_keeps_the_reading_its_models_learnt() -> None:
    """A tie between two ways stays unread in the training corpus, as before the keyboard."""
    assert CORPUS.correct(["go", "eest"])[0] == ["go", "eest"]
