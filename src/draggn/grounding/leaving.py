"""Rooms left with no room to go to: "leave the blue room", "get out of the red room", "get
out of here", "take the basket out of the red room".

A paper goal names the room to end in; these name the room *not* to end in. A model reads
the one room it sees as the goal ("get out of the red room" walked into the red room), and
no unit says "anywhere but". So, like rooms named by how near they lie
(:mod:`draggn.grounding.distances`), the reader rewrites the phrase before grounding into the
goal it comes to in this world: "go to the C room" (or "take the basket to the C room"), C
the room nearest to the robot (or to the block) other than the one left, and reports it like
a spelling correction. Where the robot or the block is already out of that room and stands
in another, C is the room it stands in: the goal is already true, and the robot says so
rather than wander off.

Only where the command names no other room: "leave the blue room and go into the red one"
says where to go, and is the model's, as the paper's data has it. Nor where the leaving is
negated or not asked ("never leave the blue room", "without leaving it", "you leave"), nor
"leave the red room alone".
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.constants import Color
from draggn.grounding.distances import INF, steps_to
from draggn.grounding.mentions import named_block
from draggn.grounding.positions import room_named
from draggn.language.lexicon import BLOCK_WORDS, COLOR_NAMES
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS
from draggn.language.spelling import Correction
from draggn.world.objects import Cell, Room
from draggn.world.state import State

_BLOCK_NOUNS = phrase_alternation(w for w in BLOCK_WORDS if " " not in w)
#: the room left: by its colour, or the robot's own ("here", "this room", "the room")
_ROOM_LEFT = (
    rf"(?:(?:the )?(?P<color>{COLORS})(?: room| 1| one)?|(?P<here>here|this room|the room))"
)
_OUT_OF = r"(?:out of|outside(?: of)?|outta|away from)"
#: any room but the one it is in: "another room", "somewhere else"
_ELSEWHERE = (
    r"(?P<elsewhere>(?:(?:over )?(?:to|into|in) )?(?:another|a different|some other|any other)"
    r" room|(?:somewhere|someplace|anywhere) else|elsewhere)"
)
#: the robot leaving: "leave X", "get out of X", "step outside X"
_ROBOT_LEAVES = re.compile(
    r"\b(?P<verb>leave|exit|vacate|(?:get|go|step|walk|move|come|head|clear|run|hop|back|"
    rf"wander|roll|drive|scoot|scram) {_OUT_OF}) {_ROOM_LEFT}"
    r"(?P<rest>(?: and stay (?:out|away)(?: of (?:it|there))?)?)(?= |$)"
)
_ROBOT_GOES_ELSEWHERE = re.compile(
    rf"\b(?P<verb>go|move|head|walk|run|wander|get) {_ELSEWHERE}(?= |$)"
)
#: a block taken out: "take the basket out of X", "remove the chair from X"
_BLOCK = rf"(?P<block>(?:(?:the|that|this) )?(?:(?:{COLORS}) )?(?:{_BLOCK_NOUNS}))"
_BLOCK_LEAVES = re.compile(
    r"\b(?P<verb>take|move|push|get|carry|bring|drag|haul|pull|shove|wheel|roll|remove|clear)"
    rf" {_BLOCK}"
    rf" (?P<out>{_OUT_OF}|from) {_ROOM_LEFT}(?= |$)"
)
_BLOCK_GOES_ELSEWHERE = re.compile(
    rf"\b(?P<verb>take|move|push|get|carry|bring|drag|put|place|shift|wheel|roll) {_BLOCK}"
    rf" {_ELSEWHERE}(?= |$)"
)
#: rooms set aside right after a leaving: "out of the red room , and not into the green room",
#: "... but not to green or yellow"
_A_ROOM_SET_ASIDE = rf"(?:(?:into|in|to) )?(?:the )?(?:{COLORS})(?: room| 1| one)?"
_SET_ASIDE = re.compile(
    rf"(?: ,)? (?:and |but )?(?:not|never) {_A_ROOM_SET_ASIDE}"
    rf"(?:(?: ,)? (?:or|nor|and) (?:not )?{_A_ROOM_SET_ASIDE})*(?= ,| \.|$)"
)
#: what may come before a leaving that is asked for: the start of a clause
_ASKED_AFTER = frozenset(
    {"", ",", ".", ";", "and", "then", "now", "just", "so", "first", "quickly"}
)
#: what may come after it: the end of a clause
_CLAUSE_ENDS = frozenset(
    {"", ",", ".", ";", "!", "?", "and", "but", "then", "now", "so", "please", "quickly", "for"}
)
#: what follows a block's colour ("the green bag") and may follow a room's ("the green one")
_A_ROOMS = frozenset({"one", "1"})
#: "leave the red room alone" is about the room, not about leaving it
_NOT_LEAVING = frozenset({"alone", "be", "as", "untouched", "open", "closed", "clean", "tidy"})


def resolve_leaving(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with a room left, where the command names no room to go to, rewritten as
    the goal it comes to here: "go to the C room" or "take <the block> to the C room"."""
    text = " ".join(words)
    if not any(word in text for word in _SAID_LEAVING):
        return list(words), []
    rewrites: list[Correction] = []
    for pattern, rewrite in _LEAVINGS:
        match = next((m for m in pattern.finditer(text) if _is_asked(m, text)), None)
        if match is None:
            continue
        end, avoided = _not_into(text, match.end())
        if _names_another_room(text[: match.start()] + " " + text[end:]):
            continue
        read_as = rewrite(match, state, avoided)
        if read_as is not None:
            rewrites.append(Correction(text[match.start() : end], read_as))
            text = text[: match.start()] + read_as + text[end:]
    return (text.split(" ") if text else []), rewrites


def _not_into(text: str, start: int) -> tuple[int, frozenset[Color]]:
    """Where the rooms set aside right after a leaving end ("out of the red room |, and not
    into the green room|"), and their colours; ``start`` and none where none follows."""
    aside = _SET_ASIDE.match(text, start)
    if aside is None:
        return start, frozenset()
    colors = {c for word in aside.group(0).split() for c in COLOR_NAMES.get(word, ())}
    return aside.end(), frozenset(colors)


def _is_asked(match: re.Match[str], text: str) -> bool:
    """Whether ``match`` asks for the leaving: it opens a clause and ends one."""
    before = text[: match.start()].split()
    after = text[match.end() :].split()
    return (before[-1] if before else "") in _ASKED_AFTER and (
        after[0] if after else ""
    ) in _CLAUSE_ENDS - _NOT_LEAVING


def _names_another_room(outside_text: str) -> bool:
    """Whether ``outside_text`` (the command but its leaving) names a room: a colour word
    that is not a block's (one before a shape or object word other than "one", which may be
    a room's: "into the green one"), or a room word with no colour."""
    outside = outside_text.split()
    for index, word in enumerate(outside):
        following = outside[index + 1] if index + 1 < len(outside) else "one"
        if word in COLOR_NAMES and (following in _A_ROOMS or following not in BLOCK_WORDS):
            return True
        if word in ("room", "rooms", "here", "there"):
            return True
    return False


def _room_left(match: re.Match[str], state: State, own: Cell) -> Room | None:
    """The room ``match`` leaves: the one its colour names, the robot's ("here"), or that of
    what leaves it, at ``own`` ("somewhere else")."""
    said = match.groupdict()
    if said.get("elsewhere"):
        return state.layout.room_at(*own)
    if said.get("here"):
        return state.layout.room_at(*state.agent.cell)
    return room_named(said["color"], state.layout)


def _room_to_end_in(
    left: Room, standing: Cell, state: State, avoided: frozenset[Color]
) -> Room | None:
    """Where what stands at ``standing`` ends up out of ``left``: the room it stands in if
    that is another (and not ``avoided``), else the nearest other room not ``avoided`` (the
    first of the layout's on a tie); ``None`` where no such room can be reached, or where
    colours would not say which."""
    layout = state.layout
    now = layout.room_at(*standing)
    if now is not None and now != left and now.color not in avoided:
        chosen: Room | None = now
    else:
        others = [room for room in layout.rooms if room != left and room.color not in avoided]
        distances = [steps_to(room, [standing], state) for room in others]
        nearest = min(distances, default=INF)
        chosen = others[distances.index(nearest)] if nearest < INF else None
    if chosen is None or not layout.color_names_one_room(chosen.color):
        return None
    return chosen


def _robot_goes(match: re.Match[str], state: State, avoided: frozenset[Color]) -> str | None:
    standing = state.agent.cell
    left = _room_left(match, state, standing)
    if left is None:
        return None
    goal = _room_to_end_in(left, standing, state, avoided)
    return None if goal is None else f"go to the {goal.color.value} room"


def _block_goes(match: re.Match[str], state: State, avoided: frozenset[Color]) -> str | None:
    if match.groupdict().get("out") == "from" and match.group("verb") not in ("remove", "clear"):
        return None  # "take the basket from the red room" may be fetching it
    block = named_block(match.group("block").split(), state)
    if block is None:
        return None
    left = _room_left(match, state, block.cell)
    if left is None:
        return None
    goal = _room_to_end_in(left, block.cell, state, avoided)
    if goal is None:
        return None
    return f"take {match.group('block')} to the {goal.color.value} room"


#: the patterns, a block's first ("take the basket out of ...": not the robot leaving);
#: a word one of the patterns needs, looked for before any is tried
_SAID_LEAVING = ("leave", "exit", "vacate", "out", "remove", "away", "else", "other", "different")
_LEAVINGS = (
    (_BLOCK_LEAVES, _block_goes),
    (_BLOCK_GOES_ELSEWHERE, _block_goes),
    (_ROBOT_LEAVES, _robot_goes),
    (_ROBOT_GOES_ELSEWHERE, _robot_goes),
)
