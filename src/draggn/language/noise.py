"""Seeded surface noise: typos, capitals, punctuation, fillers and prefixes.

People type fast: a few words come out misspelt ("chiir", "baske"), some commands start with
a capital or end with "!!!", some begin with "robot," or "please". The synthetic corpus adds
such noise to its commands, and the robustness benchmark (``benchmarks/robustness.py``)
applies each kind of :data:`PERTURBATIONS` to real test commands. The same generator state
always gives the same noise.
"""

from __future__ import annotations

import random
from collections.abc import Callable

from draggn.language.keyboard import NEIGHBOURS
from draggn.language.lexicon import COLOR_NAMES, HEADING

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
    neighbours = NEIGHBOURS.get(word[position], "")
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


# -- perturbations of whole commands (the robustness benchmark, and typing noise) ------------

#: shortest key word (colour, direction) a typo is put into: "up" has no unambiguous slip
MIN_KEY_TYPO_LENGTH = 3
#: the words whose typos the benchmark counts apart: colours and directions
KEY_WORDS: frozenset[str] = frozenset(COLOR_NAMES) | frozenset(HEADING)


def _typo_in_one(rng: random.Random, text: str, eligible: Callable[[str], bool]) -> str:
    """``text`` with one typo in one randomly chosen eligible word (unchanged if none)."""
    words = text.split(" ")
    positions = [i for i, word in enumerate(words) if word.isalpha() and eligible(word)]
    if not positions:
        return text
    position = rng.choice(positions)
    for _ in range(8):  # a slip that leaves the word as it was is no slip: try again
        slipped = typo(rng, words[position])
        if slipped != words[position]:
            break
    words[position] = slipped
    return " ".join(words)


def typo_in_key_word(rng: random.Random, text: str) -> str:
    """One typo in one colour or direction word ("go to the gren room")."""
    return _typo_in_one(
        rng, text, lambda w: w.lower() in KEY_WORDS and len(w) >= MIN_KEY_TYPO_LENGTH
    )


def typo_in_other_word(rng: random.Random, text: str) -> str:
    """One typo in one word that is not a key word ("go to the red rom")."""
    return _typo_in_one(
        rng, text, lambda w: w.lower() not in KEY_WORDS and len(w) >= MIN_TYPO_LENGTH
    )


def _fixed(change: Callable[[str], str]) -> Perturbation:
    return lambda rng, text: change(text)


Perturbation = Callable[[random.Random, str], str]

#: how people type a command differently, by name: typos, casing, punctuation, fillers,
#: prefixes; each keeps the command's meaning
PERTURBATIONS: dict[str, Perturbation] = {
    "clean": _fixed(lambda text: text),
    "typo in a key word": typo_in_key_word,
    "typo in another word": typo_in_other_word,
    "UPPER CASE": _fixed(str.upper),
    "Title Case": _fixed(str.title),
    "ends in '!!!'": _fixed(lambda text: text + "!!!"),
    "ends in ' ??'": _fixed(lambda text: text + " ??"),
    "ends in '.'": _fixed(lambda text: text + "."),
    "ends in an emoji": _fixed(lambda text: text + " 🙂"),
    "'please' at the end": _fixed(lambda text: text + " please"),
    "'um' in front": _fixed(lambda text: "um " + text),
    "'robot,' in front": _fixed(lambda text: "robot, " + text),
    "'please' in front": _fixed(lambda text: "please " + text),
    "'can you ...?'": _fixed(lambda text: "can you " + text + "?"),
}
