"""Things named by elimination: "not the red room, not the green one, the other one", "the
chair: not in red, not in blue, not in yellow; put it in the one that's left", "not north,
not west, not south, one step the other way".

Each such command lists what is not meant, then names what is meant only as what remains.
No model reads "the other one" as a room, and the rooms listed would be read as the goal
(or set aside by the readers of self-corrections, leaving a guess). So, like rooms named by
how near they lie (:mod:`draggn.grounding.distances`), the reader works out in this world
what remains before anything else reads the text: the list is dropped, and "the other one"
becomes "the C room" (the block, or the way) it leaves, reported like a spelling correction.

Only where the list leaves exactly one: rooms, blocks or the four ways. Where it leaves
several or none, :func:`elimination_problem` says which remain, and the robot does not move.
One way set aside leaves its opposite ("not left, the other way" is right).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

from draggn.constants import Action, Direction
from draggn.grounding.mentions import named_block
from draggn.language import lexicon as lx
from draggn.language.normalize import normalize_text
from draggn.language.spelling import Correction
from draggn.world.objects import Block, Room
from draggn.world.state import State

#: what names the one that remains: "the other one", "the one that's left", "the last room"
_REMAINING = re.compile(
    r"\b(?:(?:the|that) (?:other|last|remaining|leftover|left over|final|only other|one other"
    r"|fourth|4th|fifth|5th)"
    r" (?P<noun>one|1|room|block|thing|object|way|direction)"
    r"|the (?P<noun2>one|1|room|block|way|direction) (?:that's |that is |thats |which is |still )?"
    r"(?:left|left over|remaining|that remains)"
    r"|(?:whichever|whatever) (?:one |room |way )?(?:is |'s )?left"
    r"|the remaining (?P<noun3>one|1|room|block|way|direction))\b"
)
#: the marks that part a list's items
_MARKS = frozenset({",", ".", ";", ":", "!", "?"})
#: words that say "not": one of them opens each item of the list
_NEGATIONS = frozenset({"not", "no", "never", "nor", "neither", "don't", "dont", "isn't"})
#: words an item may have besides its negation and what it sets aside
_ITEM_WORDS = frozenset(
    {"and", "but", "or", "also", "either", "too", "please", "just", "do", "the", "this", "that",
     "in", "into", "to", "it", "go", "stay", "put", "take", "move", "step", "head", "room",
     "one", "1", "way", "direction", "a", "so"}
)  # fmt: skip
#: the robot's own room, set aside: "not the one you're in", "not here"
_ROBOTS_ROOM = re.compile(
    r"\b(?:(?:the )?(?:one|1|room) (?:you're|you are|youre|the robot is) (?:in|at)(?: now)?"
    r"|your (?:own |current )?room|the current room|this room|here|where you are)\b"
)
_HERE = "@here"
#: the word for each way, compass or not, as the list said them
_COMPASS = {Action.NORTH: "north", Action.SOUTH: "south", Action.EAST: "east", Action.WEST: "west"}
_PLAIN = {Action.NORTH: "up", Action.SOUTH: "down", Action.EAST: "right", Action.WEST: "left"}
_BLOCK_NOUNS = frozenset(w for w in lx.BLOCK_WORDS if " " not in w) - {"one"}
#: a word the phrase naming what remains needs, looked for before anything else is done
_SAID = re.compile(r"\b(?:other|left|remaining|last|fourth|4th|fifth|5th)\b")
#: the kind each noun of that phrase names ("one" names any)
_NOUN_KIND = {"room": "room", "block": "block", "thing": "block", "object": "block",
              "way": "way", "direction": "way"}  # fmt: skip
#: words before what remains that ask nothing of their own ("just the other one")
_NO_REQUEST = frozenset({"and", "but", "so", "just", "then", "please", "now", "ok", "okay"})

Referent = tuple[str, object]


class _Way(NamedTuple):
    """A way set aside, and whether it was said by the compass ("north", not "up")."""

    action: Action
    by_compass: bool


@dataclass(frozen=True)
class _Elimination:
    """A list of what is not meant before a phrase naming what remains, in words."""

    start: int  # the list's first word
    remaining_at: int  # the phrase's first word
    end: int  # one past its last
    request: tuple[str, ...]  # the words of the request just before the phrase ("put it in")
    kind: str  # "room", "block" or "way"
    remaining: tuple[object, ...]  # the rooms, blocks or ways left
    compass: bool  # whether ways were said by the compass


def resolve_elimination(text: str, state: State) -> tuple[str, list[Correction]]:
    """``text`` with a list of what is not meant dropped and what remains named: "the C
    room", "the <block>", or the way (normalised where it does so); as typed where nothing
    is named by elimination, or where a list would not leave one."""
    said, found = _found(text, state)
    if not found or any(len(e.remaining) != 1 for e in found):
        return text, []
    words = list(said)
    rewrites: list[Correction] = []
    for elimination in reversed(found):
        opens = all(word in _MARKS or word in _NO_REQUEST for word in words[: elimination.start])
        meant = [*_asked(elimination, opens), *_name(elimination.remaining[0], elimination.compass)]
        typed = " ".join(words[elimination.start : elimination.end])
        rewrites.append(Correction(typed, " ".join(meant)))
        words = [*words[: elimination.start], *meant, *words[elimination.end :]]
    return " ".join(words), rewrites[::-1]


def elimination_problem(text: str, state: State) -> str | None:
    """Why a thing named by elimination is not acted on: the list leaves several, or none,
    of its kind ("not the red room, the other one" where two other rooms are)."""
    words, found = _found(text, state)
    for elimination in found:
        if len(elimination.remaining) == 1:
            continue
        said = " ".join(words[elimination.start : elimination.end])
        if not elimination.remaining:
            return f"not sure what is meant: '{said}' sets aside every {elimination.kind} here"
        left = [" ".join(_name(thing, elimination.compass)) for thing in elimination.remaining]
        return (
            f"not sure which {elimination.kind} is meant: '{said}' leaves "
            f"{' or '.join(left)}; say which"
        )
    return None


@lru_cache(maxsize=256)
def _found(text: str, state: State) -> tuple[tuple[str, ...], tuple[_Elimination, ...]]:
    """``text``'s words, normalised, and what it names by elimination: read once a command,
    for both the rewrite (:func:`resolve_elimination`) and the question
    (:func:`elimination_problem`)."""
    if not _SAID.search(text.lower()):
        return (), ()
    words = normalize_text(text).split(" ")
    return tuple(words), tuple(_eliminations(words, state))


def _eliminations(words: list[str], state: State) -> list[_Elimination]:
    text = " ".join(words)
    found: list[_Elimination] = []
    for match in _REMAINING.finditer(text):
        noun = match.group("noun") or match.group("noun2") or match.group("noun3") or "one"
        first = text[: match.start()].count(" ")
        last = first + match.group(0).count(" ") + 1
        elimination = _elimination_before(words, first, last, _NOUN_KIND.get(noun), state)
        if elimination is not None:
            found.append(elimination)
    return found


def _elimination_before(
    words: list[str], first: int, last: int, kind: str | None, state: State
) -> _Elimination | None:
    """The list of items just before the phrase at ``first:last`` that set things aside,
    each opening with a negation ("not the red room , not the green one ,"), and what it
    leaves of the kind the phrase names (``None``: any); ``None`` where no list comes
    before, or it sets aside things of several kinds."""
    marks = [i for i in range(first) if words[i] in _MARKS]
    lead_start = marks[-1] + 1 if marks else 0
    lead = words[lead_start:first]
    set_aside = _set_aside(lead, state)
    request: list[str] = [] if set_aside else lead
    start = lead_start
    while start > 0:  # back over the items before, each up to its mark
        before = [i for i in marks if i < start - 1]
        item_start = before[-1] + 1 if before else 0
        item = _set_aside(words[item_start : start - 1], state)
        if not item:
            break
        set_aside += item
        start = item_start
    if not set_aside:
        return None
    kinds = {said_kind for said_kind, _ in set_aside}
    if len(kinds) != 1 or (kind is not None and kinds != {kind}):
        return None
    (said_kind,) = kinds
    things = [thing for _, thing in set_aside]
    remaining, compass = _remaining(said_kind, things, request, state)
    return _Elimination(start, first, last, tuple(request), said_kind, remaining, compass)


def _set_aside(item: Sequence[str], state: State) -> list[Referent]:
    """What one item of the list sets aside (none where ``item`` is no such item): each
    thing it names after a negation, as (kind, thing); the robot's own room stands in as
    ``_HERE``."""
    words = _ROBOTS_ROOM.sub(_HERE, " ".join(item)).split()
    referents: list[Referent] = []
    negated = False
    index = 0
    while index < len(words):
        word = words[index]
        following = words[index + 1] if index + 1 < len(words) else ""
        referent: Referent | None = None
        if word in _NEGATIONS:
            negated = True
        elif word == _HERE:
            referent = ("room", _HERE)
        elif word in lx.COLOR_NAMES and following in _BLOCK_NOUNS:
            referent = ("block", named_block([word, following], state))
            index += 1
        elif word in lx.COLOR_NAMES:
            referent = ("room", word)
        elif word in _BLOCK_NOUNS:
            referent = ("block", named_block([word], state))
        elif word in lx.HEADING and word != "back":
            referent = ("way", _Way(lx.HEADING[word], word in _COMPASS.values()))
        elif word not in _ITEM_WORDS:
            return []
        if referent is not None:
            if not negated or referent[1] is None:  # no "not" before, or no such block
                return []
            referents.append(referent)
        index += 1
    return referents


def _remaining(
    kind: str, set_aside: list[object], request: Sequence[str], state: State
) -> tuple[tuple[object, ...], bool]:
    """What of ``kind`` the world has but ``set_aside``, and whether ways were said by the
    compass. One way set aside leaves its opposite. Of rooms, the robot's own is left out
    too where the robot is to go and it would leave one ("don't go to the red room, go to
    the other one" from the blue room is the green room)."""
    if kind == "way":
        said_ways = [thing for thing in set_aside if isinstance(thing, _Way)]
        ways = {said.action for said in said_ways}
        compass = any(said.by_compass for said in said_ways)
        if len(ways) == 1:
            (way,) = ways
            return (Action(int(Direction(int(way)).opposite)),), compass
        return tuple(way for way in _COMPASS if way not in ways), compass
    if kind == "block":
        return tuple(block for block in state.blocks if block not in set_aside), False
    layout = state.layout
    robots = layout.room_at(*state.agent.cell)
    excluded: set[Room] = set()
    for said in set_aside:
        if said == _HERE:
            excluded |= {robots} if robots is not None else set()
        else:
            excluded |= {r for r in layout.rooms if r.color in lx.COLOR_NAMES[str(said)]}
    rooms = tuple(room for room in layout.rooms if room not in excluded)
    if len(rooms) > 1 and robots in rooms and not _moves_a_block(request):
        others = tuple(room for room in rooms if room != robots)
        rooms = others if len(others) == 1 else rooms
    return rooms, False


def _moves_a_block(request: Sequence[str]) -> bool:
    return any(w in _BLOCK_NOUNS or w in ("it", "them", "put", "take", "move") for w in request)


def _asked(elimination: _Elimination, opens: bool) -> list[str]:
    """The request before what remains: as typed, or, where none was typed and the list
    ``opens`` the command, going there ("not the red room , the other one"); not after a
    request the list only says more of ("take the basket to green , not the red one , the
    other one")."""
    request = list(elimination.request)
    typed = any(word not in _NO_REQUEST for word in request)
    if typed or elimination.kind == "block" or not opens:
        return request
    return [*request, "go", "to"] if elimination.kind == "room" else [*request, "go"]


def _name(thing: object, compass: bool) -> list[str]:
    """What remains, in the words the models read: "the C room", "the <block>", a way."""
    if isinstance(thing, Room):
        return ["the", thing.color.value, "room"]
    if isinstance(thing, Block):
        return ["the", *thing.describe().split()]
    assert isinstance(thing, Action)
    return [(_COMPASS if compass else _PLAIN)[thing]]
