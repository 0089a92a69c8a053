"""Anchor words: what a command must name for the models to ground it.

The grounding models always answer: "the quick brown fox" comes out as ``goLeft(1)`` with high
confidence, because softmax confidence says nothing about text unlike anything seen in
training. Every command the models can ground names a direction, a room, a colour or an
object (in the released data, 3676 of the 3677 training commands and all test commands do).
The predictor reports a segment naming none of them as not understood instead of executing
it, and the segmenter joins such a clause to the goal it belongs to ("..., leave it there").

The words come from the one lexicon (:mod:`draggn.language.lexicon`). Typos are not matched
here: the spelling corrector (:mod:`draggn.language.spelling`) reads "rigth" as "right"
before any of these tests runs.
"""

from __future__ import annotations

from collections.abc import Iterable

from draggn.language import lexicon as lx
from draggn.language.normalize import phrase_alternation

#: words that name a room; a colour names a room too unless a door follows it ("blue door")
ROOM_WORDS = lx.ROOM_NAMES
COLOR_WORDS = frozenset(lx.COLOR_NAMES)
#: every form of the nouns that count steps, one or many ("steps", "step", "moves")
STEP_NOUN_FORMS = frozenset(lx.SINGULAR_NOUN) | frozenset(lx.SINGULAR_NOUN.values())
#: the words that count steps, one or many ("steps", "step", "spaces", "times"); not
#: "move", far more often the verb ("move the basket") than the noun ("two moves")
STEP_WORDS = STEP_NOUN_FORMS - {"move"}
#: every one-word way ("west", "up", "northward"), as a regular alternation
WAYS = phrase_alternation(lx.HEADING)
#: a way and the count said after it, as the readers' text has it: "east", "east 1", "west 2
#: steps", "south 3 times"
COUNTED_WAY = rf"(?:{WAYS})(?: \d+(?: (?:{phrase_alternation(STEP_NOUN_FORMS)}|times?))?)?"
#: nouns that count steps in the plural ("steps", "spaces", "times"): with one of them and no
#: number, a movement says that it has a count but not which
PLURAL_STEP_NOUNS = frozenset(noun for noun, one in lx.SINGULAR_NOUN.items() if noun != one)
DOOR_WORDS = lx.DOOR_NAMES
#: words that name a block (its shape, or "the object"); "one" alone names none
BLOCK_NAMES: frozenset[str] = lx.BLOCK_WORDS - {"one"}
#: every word that can anchor a goal (rooms, colours, objects)
GOAL_WORDS = ROOM_WORDS | COLOR_WORDS | BLOCK_NAMES
#: every word that says which way to move
DIRECTION_ANCHORS: frozenset[str] = frozenset(lx.HEADING) | lx.RELATIVE_DIRECTIONS
ANCHOR_WORDS: frozenset[str] = DIRECTION_ANCHORS | GOAL_WORDS


def is_anchor(token: str) -> bool:
    return token in ANCHOR_WORDS


def names_something(tokens: list[str]) -> bool:
    """Whether the tokens name a direction, room, colour or object the models can ground."""
    return any(is_anchor(token) for token in tokens)


def direction_positions(tokens: list[str]) -> list[bool]:
    """Which tokens are direction words; the particle of a verb is not one: "pick up the
    chair", "pick it up", "pick the basket up" (a particle verb at most three words before),
    nor a word that the word just before makes idle ("I left my needles there":
    :data:`~draggn.language.lexicon.IDLE_BEFORE_WAY`)."""
    return [
        token in lx.HEADING
        and not (token == "up" and lx.PARTICLE_VERBS.intersection(tokens[max(0, i - 3) : i]))
        and not (i and tokens[i - 1] in lx.IDLE_BEFORE_WAY.get(token, ()))
        for i, token in enumerate(tokens)
    ]


def names_a_direction(tokens: list[str]) -> bool:
    """Whether the tokens say which way to move (what every movement instruction does).

    A compass or grid direction always does ("left", "north"); a relative one ("back",
    "forward") only with a count ("step back two"), since "and come back" or "bring the chair
    back" say where to end up, not how to move.
    """
    if any(direction_positions(tokens)):
        return True
    relative = any(token in lx.RELATIVE_DIRECTIONS for token in tokens)
    return relative and any(_is_count(token) for token in tokens)


#: words that stand for a block already named ("push it into the red room")
BLOCK_PRONOUNS = frozenset({"it", "them"})
BLOCK_WORDS: frozenset[str] = BLOCK_NAMES | {"one"} | BLOCK_PRONOUNS


#: words that name a block only after a determiner: "the can" (the crowd's word for the
#: basket, six times in the real train split's goals), never "can you ..."
DETERMINED_BLOCK_WORDS = frozenset({"can"})
DETERMINERS = frozenset({"the", "a", "that", "this"})


def names_a_block(tokens: list[str]) -> bool:
    """Whether the tokens name a block: an object or shape word, "it" or "them", "the can",
    or "one" after a colour, which a model reading numbers as digits reads as "1" ("the red
    1")."""
    if BLOCK_WORDS.intersection(tokens):
        return True
    return any(
        (t == "1" and tokens[i - 1] in COLOR_WORDS)
        or (t in DETERMINED_BLOCK_WORDS and tokens[i - 1] in DETERMINERS)
        for i, t in enumerate(tokens)
        if i
    )


#: words that say which way without a direction of their own: "to the top", "to the bottom"
EDGE_WORDS = frozenset({"top", "bottom"})


def names_any_direction(tokens: list[str]) -> bool:
    """Whether the tokens name a direction of any kind, a relative one without a count too
    ("step forward", "go to the top"): what a movement needs to be more than a guess."""
    return any(direction_positions(tokens)) or bool(
        (lx.RELATIVE_DIRECTIONS | EDGE_WORDS).intersection(tokens)
    )


def _is_count(token: str) -> bool:
    return (token.isdecimal() and token.isascii()) or token in lx.NUMBER_NAMES


def says_where(words: Iterable[str]) -> bool:
    """Whether ``words`` say where to go themselves: a colour or a direction (not "go
    there", "take the chair")."""
    return any(w in lx.COLOR_NAMES or w in lx.HEADING for w in words)
