"""Doors as landmarks: "go through the right-hand door of the blue room", "push the chair
through the doorway on the right side of the red room", "leave by the blue room's bottom
door and go into red", "go through the bottom door of your room and wait on the other side".

The models never learned doors: read word by word, "the right-hand door" is a step right, and
"through the door at the bottom of your room" reads as a room kept out of. A door is a place
in the world, so the reader finds it there: the door on that side of the room said (the
robot's own room for "your door", or where nothing says which; the block's, where a block is
taken through it), and the room on its other side. Where the command names where to go as
well ("... and into the red room"), the door only says the way: its words go. Where it names
nothing else, the room beyond the door is where to go: "go to the magenta room". A door that
is not there ("the door on the left side of your room" where the room has none) is left as
typed, for the robot to ask about. Each is reported like a spelling correction.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.grounding.mentions import named_block
from draggn.grounding.positions import room_named
from draggn.language.lexicon import COLOR_NAMES, SHAPE_NAMES, SIDE_WORDS
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS
from draggn.language.spelling import Correction
from draggn.world.layout import Layout
from draggn.world.objects import Cell, Room
from draggn.world.state import State

#: the side of a room a door is in, by the words for it
#: (the lexicon's sides of a map, and a hand's: "the right-hand door")
_SIDES = {
    **{w: sides[0] for w, sides in SIDE_WORDS.items() if len(sides) == 1 and sides != ("middle",)},
    "down": "bottom", "up": "top", "left hand": "left", "right hand": "right",
}  # fmt: skip
_SIDE = phrase_alternation(_SIDES)
_DOOR_WORDS = frozenset({"door", "doorway", "exit", "opening"})
_DOOR = rf"(?:{phrase_alternation(_DOOR_WORDS)})"


def _owner_pattern(tag: str = "") -> str:
    """The room a door belongs to: the robot's (group ``yours``), or one named by its colour
    (group ``color``), the groups' names ending in ``tag`` (a pattern may say it twice)."""
    return (
        rf"(?:(?P<yours{tag}>your (?:room|1)|the (?:room|1) you're in|this room)"
        rf"|(?:the )?(?P<color{tag}>{COLORS})(?: room)?)"
    )


#: "through the bottom door of your room", "via the left door", "through your door", "out of
#: the blue room's bottom door", "through green's bottom door", "through the door at the
#: bottom of your room", "out the door in the west wall of the blue room", "through the doorway
#: on the right side of the red room"
_THROUGH = re.compile(
    r"(?:^|(?<= ))(?P<how>through|thru|via|by|out of|out|using|take) (?:"
    rf"the {_DOOR} (?:at|on|in) the (?P<side_after>{_SIDE})(?: (?:wall|side|end|edge))?"
    rf"(?: of {_owner_pattern('2')})?"
    rf"|(?:the )?(?:other )?(?:(?P<owner_said>{COLORS})(?: room)?'s )?(?:(?P<side>{_SIDE}) )?"
    rf"{_DOOR}(?: (?:of|in|from) {_owner_pattern()})?"
    rf"|your (?:(?P<your_side>{_SIDE}) )?{_DOOR}"
    r")(?= |$)"
)
#: "by way of the door between red and yellow": the way through the room of the two that
#: is not where the command goes
_BETWEEN = re.compile(
    rf"(?:^|(?<= ))(?:through|via|by way of|by|using) the {_DOOR} between (?:the )?"
    rf"(?P<one>{COLORS})(?: room)? and (?:the )?(?P<other>{COLORS})(?: room)?(?= |$)"
)
#: what follows the door when it is the way to a room said after it: "... and into the red
#: room", "... into yellow", "... to green"
_THEN_A_ROOM = re.compile(
    rf"^(?: and| then| ,)*(?: go| walk| head)? (?:into|to|in) (?:the )?(?:{COLORS})\b"
)
#: "wait on the other side", "stop in the next room": there, past the door
_OTHER_SIDE = re.compile(
    r"\b(?:(?:on|at) the other side(?: of it| of the door)?|in the (?:next|other) room)\b"
)


def resolve_doors(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with a door said as the way read as that way or the room beyond it (module
    docs)."""
    if not _DOOR_WORDS.intersection(words):
        return list(words), []
    text = " ".join(words)
    rewrites: list[Correction] = []
    between = _BETWEEN.search(text)
    if between is not None and (via := _via(between, text, state)) is not None:
        rewrites.append(Correction(between.group(0), f"through the {via.color.value} room"))
        text = f"{text[: between.start()]}through the {via.color.value} room{text[between.end() :]}"
    for match in list(_THROUGH.finditer(text))[::-1]:
        read = _through(match, text, state)
        if read is None:
            continue
        rewrites.append(Correction(match.group(0), read.strip() or "(the way)"))
        text = text[: match.start()] + read + text[match.end() :]
    if rewrites:
        text = _OTHER_SIDE.sub("there", text)
    read_words = [w for w in text.split(" ") if w]
    return read_words, rewrites[::-1]


def _through(match: re.Match[str], text: str, state: State) -> str | None:
    """What a door phrase says: nothing, where a room to go to follows it; the room beyond
    the door, where none does; ``None`` where no one door is meant."""
    room = _owner(match, text, state)
    side = match.group("side") or match.group("your_side") or match.group("side_after")
    in_wall = match.group("side_after") is not None  # "the door on the right side of ..."
    beyond = _beyond(room, _SIDES[side] if side else None, state, in_wall) if room else None
    if beyond is None:
        return None
    verb = "go " if match.group("how") == "take" else ""  # "take the left door into green"
    if _THEN_A_ROOM.match(text[match.end() :]):
        return verb.strip()
    return f"{verb}to the {beyond.color.value} room"


def _via(match: re.Match[str], text: str, state: State) -> Room | None:
    """The room of the two a door joins that the command does not go to, where a door
    joins them and the command names the other elsewhere; ``None`` otherwise."""
    one, other = (
        room_named(match.group("one"), state.layout),
        room_named(match.group("other"), state.layout),
    )
    if one is None or other is None or other not in door_neighbours(one, state.layout):
        return None
    elsewhere = [
        w for w in f"{text[: match.start()]} {text[match.end() :]}".split() if w in COLOR_NAMES
    ]
    named = [room for room in (one, other) if any(room.color in COLOR_NAMES[w] for w in elsewhere)]
    if len(named) != 1:
        return None
    return other if named[0] == one else one


def door_neighbours(room: Room, layout: Layout) -> set[Room]:
    """The rooms a door of ``room`` leads to."""
    return {other for _, other in doors_of(room, layout)}


def _owner(match: re.Match[str], text: str, state: State) -> Room | None:
    """The room whose door is meant: the one named, the robot's for "your", else the block's
    where the command takes a block through, else the robot's."""
    layout = state.layout
    color = match.group("owner_said") or match.group("color") or match.group("color2")
    if color:
        return room_named(color, layout)
    here = layout.room_at(state.agent.x, state.agent.y)
    if match.group("yours") or match.group("yours2") or match.group("your_side"):
        return here
    before = text[: match.start()].split(" ")
    if SHAPE_NAMES.keys() & set(before):
        block = named_block(before, state)
        return None if block is None else layout.room_at(block.x, block.y)
    return here


def _beyond(room: Room, side: str | None, state: State, in_wall: bool) -> Room | None:
    """The room on the other side of ``room``'s one door on ``side`` (of its one door, with
    no side said); of the door furthest that way where that wall has none ("the left door"
    of two in the top wall), unless the door was said to be in that wall; ``None`` where no
    one door is meant."""
    doors = doors_of(room, state.layout)
    if side is None:
        return doors[0][1] if len({other for _, other in doors}) == 1 else None
    on_side = [(cell, other) for cell, other in doors if _on_wall(room, cell, side)]
    if not on_side and not in_wall:
        on_side = _furthest(doors, side)
    rooms = {other for _, other in on_side}
    return rooms.pop() if len(rooms) == 1 else None


def doors_of(room: Room, layout: Layout) -> list[tuple[Cell, Room]]:
    """Each door cell in ``room``'s walls, with the room on its other side."""
    return [
        (cell, other)
        for door in layout.doors
        for cell in door.cells()
        if room.on_boundary(*cell)
        for other in layout.rooms
        if other != room and other.on_boundary(*cell)
    ]


def _on_wall(room: Room, cell: Cell, side: str) -> bool:
    x, y = cell
    return {"bottom": y == room.bottom, "top": y == room.top, "left": x == room.left,
            "right": x == room.right}[side]  # fmt: skip


def _furthest(doors: list[tuple[Cell, Room]], side: str) -> list[tuple[Cell, Room]]:
    """The doors furthest towards ``side`` (the left one of two doors in a top wall)."""
    if len(doors) < 2:
        return []
    key = {"bottom": lambda c: c[1], "top": lambda c: -c[1], "left": lambda c: c[0],
           "right": lambda c: -c[0]}[side]  # fmt: skip
    best = min(key(cell) for cell, _ in doors)
    return [(cell, other) for cell, other in doors if key(cell) == best]
