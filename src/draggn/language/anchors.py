"""Anchor words: what a command must name for the models to ground it.

The grounding models always answer: "the quick brown fox" comes out as ``goLeft(1)`` with high
confidence, because softmax confidence says nothing about text unlike anything seen in
training. Every command the models can ground names a direction, a room, a colour or an
object (in the released data, 3676 of the 3677 training commands and all test commands do).
The predictor reports a segment naming none of them as not understood instead of executing
it, and the segmenter joins such a clause to the goal it belongs to ("..., leave it there").
Typos one edit away from such a word ("rigth", "grean") still count.
"""

from __future__ import annotations

from draggn.language.movements import DIRECTION_WORDS

#: words that name a room; a colour names a room too unless a door follows it ("blue door")
ROOM_WORDS = frozenset({"room", "rooms", "area", "region", "zone"})
COLOR_WORDS = frozenset(
    {"red", "green", "blue", "yellow", "magenta", "pink", "purple", "violet", "orange"}
)
DOOR_WORDS = frozenset({"door", "doors", "doorway", "entrance", "exit"})
#: every word that can anchor a goal (rooms, colours, objects)
GOAL_WORDS = (
    ROOM_WORDS
    | COLOR_WORDS
    | frozenset({"block", "object", "item", "thing", "box", "basket", "chair", "bag", "backpack"})
)

#: every word that says which way to move
DIRECTION_ANCHORS: frozenset[str] = frozenset(
    {
        *DIRECTION_WORDS,
        *("forward", "forwards", "back", "backward", "backwards", "straight", "ahead"),
        *("upstairs", "downstairs"),
    }
)
ANCHOR_WORDS: frozenset[str] = DIRECTION_ANCHORS | GOAL_WORDS

#: shortest word that may be matched with one typo (shorter ones match too many words)
MIN_FUZZY_LENGTH = 4


def one_edit_apart(a: str, b: str) -> bool:
    """Whether ``a`` becomes ``b`` by one insertion, deletion, substitution or swap."""
    if a == b:
        return True
    if abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diffs = [i for i, (x, y) in enumerate(zip(a, b, strict=True)) if x != y]
        if len(diffs) == 1:
            return True
        i = diffs[0]
        return len(diffs) == 2 and diffs[1] == i + 1 and a[i] == b[i + 1] and a[i + 1] == b[i]
    shorter, longer = (a, b) if len(a) < len(b) else (b, a)
    return any(longer[:i] + longer[i + 1 :] == shorter for i in range(len(longer)))


def _matches(token: str, words: frozenset[str]) -> bool:
    """``token`` is one of ``words``, or one typo away from a long enough one."""
    if token in words:
        return True
    if len(token) < MIN_FUZZY_LENGTH:
        return False
    return any(len(word) >= MIN_FUZZY_LENGTH and one_edit_apart(token, word) for word in words)


def is_anchor(token: str) -> bool:
    return _matches(token, ANCHOR_WORDS)


def names_something(tokens: list[str]) -> bool:
    """Whether the tokens name a direction, room, colour or object the models can ground."""
    return any(is_anchor(token) for token in tokens)


def names_a_direction(tokens: list[str]) -> bool:
    """Whether the tokens say which way to move (what every movement instruction does)."""
    return any(_matches(token, DIRECTION_ANCHORS) for token in tokens)
