"""Seeded surface noise for synthetic commands: typos, capitals and full stops.

People type fast: a few words come out misspelt ("chiir", "baske"), some commands start with
a capital or end with a full stop. The same generator state always gives the same noise.
"""

from __future__ import annotations

import random

_KEYBOARD_NEIGHBOURS = {
    "a": "qs", "b": "vn", "c": "xv", "d": "sf", "e": "wr", "f": "dg", "g": "fh", "h": "gj",
    "i": "uo", "j": "hk", "k": "jl", "l": "k", "m": "n", "n": "bm", "o": "ip", "p": "o",
    "q": "w", "r": "et", "s": "ad", "t": "ry", "u": "yi", "v": "cb", "w": "qe", "x": "zc",
    "y": "tu", "z": "x",
}  # fmt: skip

#: words this short are left alone: a typo there would often make another word
MIN_TYPO_LENGTH = 4


def typo(rng: random.Random, word: str) -> str:
    """One character-level slip: a dropped, doubled, swapped or neighbouring key."""
    position = rng.randrange(len(word))
    kind = rng.randrange(4)
    if kind == 0:
        return word[:position] + word[position + 1 :]
    if kind == 1:
        return word[:position] + word[position] + word[position:]
    if kind == 2 and position < len(word) - 1:
        return word[:position] + word[position + 1] + word[position] + word[position + 2 :]
    neighbours = _KEYBOARD_NEIGHBOURS.get(word[position], "")
    if not neighbours:
        return word
    return word[:position] + rng.choice(neighbours) + word[position + 1 :]


def add_typos(rng: random.Random, text: str, rate: float) -> str:
    """Each alphabetic word of at least :data:`MIN_TYPO_LENGTH` letters slips with ``rate``."""
    if rate <= 0:
        return text
    return " ".join(
        typo(rng, word)
        if len(word) >= MIN_TYPO_LENGTH and word.isalpha() and rng.random() < rate
        else word
        for word in text.split(" ")
    )


def surface(rng: random.Random, segments: list[str]) -> list[str]:
    """Capitals and final punctuation, as some people type them (segments stay aligned)."""
    result = list(segments)
    if rng.random() < 0.15:
        result[0] = result[0][:1].upper() + result[0][1:]
    if rng.random() < 0.1:
        result[-1] += "."
    return result
