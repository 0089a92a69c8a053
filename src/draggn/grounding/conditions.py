"""Commands that hold on a condition of the world, checked in the world.

People say "if the backpack is in the green room, take it to the yellow room", "if the green
room is empty, go there", "if there's a chair anywhere take it to red, otherwise just go to
the green room". No model reads "if": dropped as an unknown word, the condition becomes a
story the request is read through, and the robot acts whether or not it holds. The robot sees
the whole world, though, so a condition on where a block or the robot is, whether a room is
empty, whether there is such a block, or what colour a block is, is checked, not guessed: the
command becomes the request whose condition holds (the one after the condition when it
holds; the one after "otherwise", "else" or "if not" when it does not), and the reading
reports it like a rewrite. "It" in the request is the block the condition names, "there" its
room.

A condition that does not hold, with nothing asked otherwise, is nothing to do; a condition of
another kind is left for :mod:`draggn.models.understanding` to refuse ("the robot cannot check
one yet"), never for a model to guess through.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from draggn.grounding.mentions import named_block
from draggn.grounding.references import blocks_in
from draggn.language import lexicon as lx
from draggn.language.normalize import phrase_alternation
from draggn.world.objects import Block
from draggn.world.state import State

_COLORS = phrase_alternation(lx.COLOR_NAMES)
_ROOM = f"(?:{phrase_alternation(lx.ROOM_NAMES)})"
_BLOCK = r"(?P<block>(?:the |a |an |that |this |your |my )?(?:[a-z]+ ){0,2}?[a-z]+)"
_WHERE = rf"(?:in|inside) (?:the )?(?P<color>{_COLORS}) {_ROOM}"
_NOTHING = r"(?:stuff|objects?|things?|blocks?|items?)"

#: the conditions the reader checks, each with what makes it hold
_IN_ROOM = re.compile(
    rf"^{_BLOCK} is (?:still |sitting |already |currently |now |lying |standing )?{_WHERE}$"
)
_EMPTY = re.compile(
    rf"^(?:the )?(?P<color>{_COLORS}) {_ROOM} (?:is empty|has nothing(?: in it)?"
    rf"|has no {_NOTHING}(?: in it)?|is free)$"
)
_THERE_IS = re.compile(
    rf"^there is (?:a|an|any) {_BLOCK}(?: anywhere| here| around| in the world)?$"
)
_COLORED = re.compile(rf"^{_BLOCK} is (?P<bcolor>{_COLORS})$")
#: where the robot is: "if you're in the blue room", "if the robot is standing in green"
#: (the reader may have dropped "the robot": "if is in the blue room")
_ROBOT_IN = re.compile(
    r"^(?:you are|you're|u are|you|the robot is|is)"
    rf"(?: still| already| currently| now| standing| sitting| waiting)* {_WHERE}$"
)

#: where the request after the condition gives way to the one asked if it does not hold
_OTHERWISE = re.compile(r"(?: ,| \.)? (?:otherwise|else|or else|if not)(?: ,)? ")
#: words that join the condition to its request, left between them with no comma
_JOINING = frozenset({"and", "just", "then", "so", "please"})
#: "'s" that is "is" in a condition: "the basket's still in the red room", "there's"
_IS = re.compile(r"\b([a-z]+)'s\b")


@dataclass(frozen=True)
class Condition:
    """A command's opening condition, checked: ``holds`` is ``None`` where it is of no kind
    the reader checks; ``request`` is the words asked for under the outcome (``None``:
    nothing is asked then)."""

    said: str
    holds: bool | None
    request: tuple[str, ...] | None


def check_condition(words: Sequence[str], state: State) -> Condition | None:
    """The condition ``words`` open with ("if ...", "unless ..."), checked in ``state``;
    ``None`` if they open with none."""
    if not words or words[0] not in ("if", "unless"):
        return None
    said, then = _split_condition(list(words[1:]))
    checked = _holds(_IS.sub(r"\1 is", said), state)
    if checked is None:
        return Condition(said, None, None)
    holds, block, room = checked
    holds = holds if words[0] == "if" else not holds
    parts = _OTHERWISE.split(" " + " ".join(then) + " ", maxsplit=1)
    chosen = parts[0] if holds else (parts[1] if len(parts) > 1 else "")
    request = _with_referents(chosen.split(), block, room)
    return Condition(said, holds, tuple(request) if request else None)


def _split_condition(words: list[str]) -> tuple[str, list[str]]:
    """The condition and what follows it: up to the first clause mark, or, with none, up to
    the first verb of the robot's ("if the bag is in the red room bring it here")."""
    for index, word in enumerate(words):
        if word in (",", ".", "then"):
            return " ".join(words[:index]), words[index + 1 :]
        if index and word in lx.ASK_VERBS:
            said = words[:index]
            while said and said[-1] in _JOINING:  # "if ... and just go": the "and just"
                said.pop()
            return " ".join(said), words[index:]
    return " ".join(words), []


def _holds(said: str, state: State) -> tuple[bool, Block | None, str | None] | None:
    """Whether ``said`` holds in ``state``, with the block and the room colour it names;
    ``None`` if it is of no kind checked here."""
    if match := _ROBOT_IN.match(said):
        color = match.group("color")
        return _in_room_at(state.agent.x, state.agent.y, color, state), None, color
    if match := _IN_ROOM.match(said):
        block = _block(match.group("block"), state)
        color = match.group("color")
        inside = block is not None and _in_room_at(block.x, block.y, color, state)
        return inside, block, color
    if match := _EMPTY.match(said):
        color = match.group("color")
        standing = blocks_in(color, state)
        return None if standing is None else (not standing, None, color)
    if match := _THERE_IS.match(said):
        block = _block(match.group("block"), state)
        return block is not None, block, None
    if match := _COLORED.match(said):
        block = _block(match.group("block"), state)
        if block is None:
            return None
        return block.color in lx.COLOR_NAMES[match.group("bcolor")], block, None
    return None


def _block(words: str, state: State) -> Block | None:
    """The one block ``words`` name in ``state``, or ``None`` (none, or no block word)."""
    named = words.split()
    if not any(w in lx.SHAPE_NAMES or w in lx.OBJECT_NAMES for w in named):
        return None
    return named_block(named, state)


def _in_room_at(x: int, y: int, color: str, state: State) -> bool:
    """Whether cell (x, y) lies in a room of a colour ``color`` names."""
    room = state.layout.room_at(x, y)
    return room is not None and room.color in lx.COLOR_NAMES[color]


def _with_referents(words: list[str], block: Block | None, color: str | None) -> list[str]:
    """``words`` with "it" after a verb read as ``block``, and "there" as the room of
    ``color``: "take it to the yellow room", "go there"."""
    result: list[str] = []
    for index, word in enumerate(words):
        previous = words[index - 1] if index else ""
        if word in ("it", "that") and block is not None and previous in lx.ASK_VERBS:
            result += ["the", block.color.value, block.shape.value]
        elif word == "there" and color is not None and previous not in ("in", "into"):
            result += ["to", "the", color, "room"]
        else:
            result.append(word)
    while result and result[-1] in (",", "."):
        result.pop()
    return result
