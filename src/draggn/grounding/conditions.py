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
from draggn.language.patterns import COLORS
from draggn.world.objects import Block
from draggn.world.state import State

_ROOM = f"(?:{phrase_alternation(lx.ROOM_NAMES)})"


def _block_pattern(name: str) -> str:
    """A block's words, as the group ``name``: "the chair", "a blue backpack"."""
    return rf"(?P<{name}>(?:the |a |an |that |this |your |my )?(?:[a-z]+ ){{0,2}}?[a-z]+)"


_BLOCK = _block_pattern("block")
_WHERE = rf"(?:in|inside) (?:the )?(?P<color>{COLORS}) {_ROOM}"
_NOTHING = r"(?:stuff|objects?|things?|blocks?|items?)"

#: the conditions the reader checks, each with what makes it hold
_IN_ROOM = re.compile(
    rf"^{_BLOCK} (?P<is>is|isn't|is not|is no longer) (?:still |sitting |already |currently "
    rf"|now |lying |standing )?{_WHERE}$"
)
#: ... said of the room ("if the green room has the chair in it") or of finding it there
_HAS = re.compile(
    rf"^(?:the )?(?P<color>{COLORS}) {_ROOM} (?P<has>has|contains|holds|has got|doesn't have"
    rf"|does not have|doesn't contain|does not contain) {_BLOCK}(?: in it| inside)?$"
)
_FOUND = re.compile(rf"^(?:you )?(?:find|see|spot|notice) {_BLOCK} {_WHERE}$")
#: two blocks in one room or not: "if the basket and the chair are in the same room"
_SAME_ROOM = re.compile(
    rf"^{_block_pattern('first')} and {_block_pattern('second')} are (?P<not>not )?(?:both )?"
    rf"(?:in the same {_ROOM}|(?P<apart>in different {_ROOM}s|in separate {_ROOM}s))$"
)
_EMPTY = re.compile(
    rf"^(?:the )?(?P<color>{COLORS}) {_ROOM} (?:is empty|has nothing(?: in it)?"
    rf"|has no {_NOTHING}(?: in it)?|is free)$"
)
_THERE_IS = re.compile(
    rf"^there is (?:a|an|any) {_BLOCK}(?: anywhere| here| around| in the world)?$"
)
_COLORED = re.compile(rf"^{_BLOCK} is (?P<bcolor>{COLORS})$")
#: where the robot is: "if you're in the blue room", "if the robot is standing in green"
#: (the reader may have dropped "the robot": "if is in the blue room")
_ROBOT_IN = re.compile(
    r"^(?:you are|you're|u are|you|the robot is|is)"
    rf"(?: still| already| currently| now| standing| sitting| waiting)* {_WHERE}$"
)

#: where the request after the condition gives way to the one asked if it does not hold
_OTHERWISE = re.compile(
    r"(?: ,| \.)? (?:otherwise|else|or else|if not|if (?:it is|it's|they are|they're)"
    r" (?:elsewhere|somewhere else|not there|anywhere else))(?: ,)? "
)
#: words that join the condition to its request, left between them with no comma
_JOINING = frozenset({"and", "just", "then", "so", "please"})
#: who does what a condition says: "if you find ...", "if we see ..."
_SUBJECTS = frozenset({"you", "u", "i", "we"})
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
        # (a verb after its subject is the condition's: "if you find the bag in red")
        if index and word in lx.ASK_VERBS and words[index - 1] not in _SUBJECTS:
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
    if match := _EMPTY.match(said):
        color = match.group("color")
        standing = blocks_in(color, state)
        return None if standing is None else (not standing, None, color)
    if match := _IN_ROOM.match(said) or _HAS.match(said) or _FOUND.match(said):
        block = _block(match.group("block"), state)
        color = match.group("color")
        inside = block is not None and _in_room_at(block.x, block.y, color, state)
        return inside != _said_not(match), block, color
    if match := _SAME_ROOM.match(said):
        first, second = (_block(match.group(n), state) for n in ("first", "second"))
        if first is None or second is None or first == second:
            return None
        rooms = [state.layout.room_at(b.x, b.y) for b in (first, second)]
        together = rooms[0] is not None and rooms[0] == rooms[1]
        return together != bool(match.group("not") or match.group("apart")), None, None
    if match := _THERE_IS.match(said):
        block = _block(match.group("block"), state)
        return block is not None, block, None
    if match := _COLORED.match(said):
        block = _block(match.group("block"), state)
        if block is None:
            return None
        return block.color in lx.COLOR_NAMES[match.group("bcolor")], block, None
    return None


def _said_not(match: re.Match[str]) -> bool:
    """Whether a condition's verb says the opposite ("isn't", "doesn't have")."""
    verb = match.groupdict().get("is") or match.groupdict().get("has") or ""
    return any(word in ("not", "no") or word.endswith("n't") for word in verb.split())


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
