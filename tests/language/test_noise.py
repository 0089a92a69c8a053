"""Seeded surface noise: typos are small, deterministic and only hit long alphabetic words."""

from __future__ import annotations

import random

from hypothesis import given
from hypothesis import strategies as st

from draggn.language.noise import MIN_TYPO_LENGTH, add_typos, surface, typo


def edit_distance(a: str, b: str) -> int:
    row = list(range(len(b) + 1))
    for i, ca in enumerate(a, start=1):
        previous, row[0] = row[0], i
        for j, cb in enumerate(b, start=1):
            previous, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, previous + (ca != cb))
    return row[-1]


words = st.text(alphabet="abcdefghijklmnopqrstuvwxyz", min_size=1, max_size=12)


@given(words, st.integers(0, 2**16))
def test_typo_is_one_small_edit(word: str, seed: int) -> None:
    slipped = typo(random.Random(seed), word)
    assert abs(len(slipped) - len(word)) <= 1
    assert edit_distance(slipped, word) <= 2  # a swap counts as two edits
    assert typo(random.Random(seed), word) == slipped  # same seed, same slip


@given(st.lists(words, min_size=1, max_size=10), st.integers(0, 2**16))
def test_add_typos_keeps_short_words_and_word_count(tokens: list[str], seed: int) -> None:
    text = " ".join(tokens)
    noisy = add_typos(random.Random(seed), text, 1.0)
    assert len(noisy.split(" ")) == len(tokens)
    for before, after in zip(tokens, noisy.split(" "), strict=True):
        if len(before) < MIN_TYPO_LENGTH:
            assert after == before
    assert add_typos(random.Random(seed), text, 0.0) == text


@given(st.lists(st.text(min_size=1, max_size=8), min_size=1, max_size=4), st.integers(0, 99))
def test_surface_keeps_segments_aligned(segments: list[str], seed: int) -> None:
    result = surface(random.Random(seed), segments)
    assert len(result) == len(segments)
    assert [s.lower() for s in result[1:-1]] == [s.lower() for s in segments[1:-1]]
