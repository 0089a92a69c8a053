"""Rooms named by how far they lie: "the room nearest to you", "the closest room to the chair
that isn't yellow", "the room farthest from the red room", "whichever is closer to the chair,
blue or green", "the room two doors away".

How near a room is depends on the world and on where things stand in it, so no model can
learn it; like :mod:`draggn.grounding.positions`, the reader rewrites such a phrase into the
colour word of the one room it means, and reports it like a spelling correction.

Near means few steps: the fewest moves from what is measured from to a floor cell of the
room, through doors and around walls (blocks do not count: the robot pushes them or goes
round). From the robot or a block, that is from its cell; from a room, from the nearest of its
cells. The room the robot or the block stands in, or the room measured from, is never the
answer: nobody asks for "the room nearest to you" meaning the one you are in. With nothing
to measure from, the robot is meant ("go to the closest room"), unless the command names a
block, which it may as well be measured from.

A phrase that fits no one room (a tie: "the room nearest you" where two doors are as near) is
not left for the model to guess: :func:`unresolved_distances` finds it, and the robot says
there is no such room instead of picking one.

Blocks are named so too, from the robot: "push the block nearest to you into red", "the
second closest block", "the object farthest from you"; and by the side of the map they lie
furthest towards ("the westernmost block", "the southernmost object"). Each becomes the one
block's colour and shape ("the blue backpack"); a tie is left as typed, and the Grounding
Module then asks which block is meant.
"""

from __future__ import annotations

import re
from collections import deque
from collections.abc import Callable, Sequence

from draggn.grounding.doors import door_neighbours
from draggn.grounding.mentions import named_block
from draggn.grounding.positions import room_named, the_one_room
from draggn.language.lexicon import COLOR_NAMES, SHAPE_NAMES
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS
from draggn.language.spelling import Correction
from draggn.world.objects import Block, Cell, Room
from draggn.world.state import State

#: moves to a room no way leads to
INF = 1 << 30
_SHAPES = phrase_alternation(SHAPE_NAMES)
#: how far, by whether it is near ("the nearest") or far ("the farthest")
_HOW_FAR = {
    **dict.fromkeys(("nearest", "closest", "nearer", "closer"), True),
    **dict.fromkeys(("farthest", "furthest", "farther", "further", "most distant"), False),
}
_MOST = rf"(?P<most>{phrase_alternation(_HOW_FAR)})"
_ROOM = r"(?:room|1)"
#: what the distance is measured from: the robot, a block, or a room
_FROM = (
    r"(?P<from>(?P<robot>you(?:rself)?(?: are| now)?|here|where you are(?: now)?"
    r"|your (?:position|spot|location))"
    r"|(?P<block>it|where it is(?: now)?|where it's(?: now)?"
    rf"|(?:the )?(?:{COLORS} )?(?:{_SHAPES}))"
    rf"|(?P<room>(?:the )?(?P<color>{COLORS})(?: room| 1)?|this {_ROOM}|your {_ROOM}"
    rf"|the {_ROOM} (?:you're|you are) in)"
    # ... or something this reader does not know: "the closest room to the lamp"
    r"|(?P<unknown>the [a-z]+))"
)
_FROM_SAID = rf"(?: (?:to|from) {_FROM})?"
#: rooms ruled out after the phrase: "that isn't red", "other than the one you're in"
_NOT = (
    r"(?: ,)? (?:that isn't|that is not|which isn't|which is not|other than|except|but not"
    rf"|besides|apart from|not) (?:(?:the )?(?P<not>{COLORS})(?: room| 1)?|the 1 you're in"
    r"|the 1 you are in|this 1|yours|the 1 it's in|its own)"
)
#: "the room nearest to you", "the room that is closest to the chair that isn't yellow", "the
#: nearest room", "the farthest room from the red room", "the closest room that isn't blue"
_BY_DISTANCE = re.compile(
    # "the room nearest ..." or "the nearest room ...": the room word before or after
    rf"\bthe (?P<lead>{_ROOM} (?:that is |that's |which is )?)?{_MOST}(?(lead)| {_ROOM})"
    rf"{_FROM_SAID}"
    rf"(?:{_NOT})?(?= |$)"
)
#: "whichever is closer to the chair , blue or green", "blue or green , whichever is nearer"
_CHOICE = (
    rf"(?:the )?(?P<first>{COLORS})(?: room| 1)? or (?:the )?(?P<second>{COLORS})(?: room| 1)?"
)
_WHICHEVER = rf"(?:whichever|whatever|the 1|the {_ROOM})(?: {_ROOM})? (?:is )?{_MOST}{_FROM_SAID}"
_CHOICE_AFTER = re.compile(rf"\b{_WHICHEVER}(?: ,)?(?: of)? {_CHOICE}(?= |$)")
_CHOICE_BEFORE = re.compile(rf"\b{_CHOICE}(?: ,)? {_WHICHEVER}(?= |$)")
#: "the room two doors away", "the room that is 2 doorways away from you"
_DOORS_AWAY = re.compile(
    rf"\bthe {_ROOM} (?:that is |that's |which is )?(?P<doors>1|2|3) (?:doors?|doorways?|rooms?)"
    rf" away{_FROM_SAID}(?= |$)"
)


_PATTERNS = (_CHOICE_AFTER, _CHOICE_BEFORE, _BY_DISTANCE, _DOORS_AWAY)
_BLOCK = r"(?:block|object|thing|item|one)"
_NTH = r"(?:(?P<nth>second|third|fourth|2nd|3rd|4th)(?: |-)?)?"
_FROM_ROBOT = r"(?: away)?(?: (?:to|from) (?:you|here|the robot|where you are))?"
#: "the block nearest to you", "the second closest object", "whatever block is furthest away
#: from you", "the third-nearest object"
_BLOCKS_BY_DISTANCE = (
    re.compile(rf"\bthe {_NTH}{_MOST}(?: |-){_BLOCK}{_FROM_ROBOT}(?= |$)"),
    re.compile(
        rf"\b(?:the|whatever|whichever) {_BLOCK} (?:that is |that's |which is |is )?{_NTH}{_MOST}"
        rf"{_FROM_ROBOT}(?= |$)"
    ),
)
_SIDES = {
    "westernmost": (0, -1), "leftmost": (0, -1), "easternmost": (0, 1), "rightmost": (0, 1),
    "northernmost": (1, 1), "topmost": (1, 1), "uppermost": (1, 1), "highest": (1, 1),
    "southernmost": (1, -1), "bottommost": (1, -1), "lowest": (1, -1),
}  # fmt: skip
#: "the westernmost block", "the southernmost object"
_BLOCK_BY_SIDE = re.compile(rf"\bthe (?P<side>{'|'.join(_SIDES)}) {_BLOCK}(?= |$)")
_ORDINAL = {"second": 1, "2nd": 1, "third": 2, "3rd": 2, "fourth": 3, "4th": 3}


def resolve_distances(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with rooms named by how near or far they lie rewritten as "the C room"."""
    text = " ".join(words)
    if not any(word in text for word in (*_HOW_FAR, "away", "most", "highest", "lowest")):
        return list(words), []
    rewrites: list[Correction] = []
    for pattern in _PATTERNS:
        text = pattern.sub(
            lambda m: the_one_room(m, _rooms_meant(m, words, state), state.layout, rewrites), text
        )
    for by_distance in _BLOCKS_BY_DISTANCE:
        text = by_distance.sub(lambda m: _the_block(m, _by_distance(m, state), rewrites), text)
    text = _BLOCK_BY_SIDE.sub(lambda m: _the_block(m, _by_side(m, state), rewrites), text)
    return (text.split(" ") if text else []), rewrites


def _the_block(match: re.Match[str], block: Block | None, rewrites: list[Correction]) -> str:
    """ "the C S" for ``block``, reported; the match as typed where it is ``None``."""
    if block is None:
        return match.group(0)
    read_as = f"the {block.describe()}"
    rewrites.append(Correction(match.group(0), read_as))
    return read_as


def _by_distance(match: re.Match[str], state: State) -> Block | None:
    """The block at the place in order of walking distance from the robot that ``match``
    says ("the nearest", "the second closest"); ``None`` where two stand level there."""
    robot = [state.agent.cell]
    walked = [(_walked(robot, block.cell.__eq__, state), block) for block in state.blocks]
    nearest_first = _HOW_FAR[match.group("most")]
    ranked = sorted(walked, key=_first, reverse=not nearest_first)
    return _at_place(ranked, _ORDINAL.get(match.group("nth") or "", 0))


def _by_side(match: re.Match[str], state: State) -> Block | None:
    """The block lying furthest towards the side ``match`` names; ``None`` for a tie."""
    axis, sign = _SIDES[match.group("side")]
    ranked = sorted(((-sign * block.cell[axis], block) for block in state.blocks), key=_first)
    return _at_place(ranked, 0)


def _first(pair: tuple[int, Block]) -> int:
    return pair[0]


def _at_place(ranked: Sequence[tuple[int, Block]], place: int) -> Block | None:
    """The block at ``place`` of ``ranked`` (by its number), unless one ranks level with it."""
    if place >= len(ranked):
        return None
    number = ranked[place][0]
    if sum(1 for n, _ in ranked if n == number) != 1:
        return None
    return ranked[place][1]


def unresolved_distances(words: Sequence[str], state: State) -> tuple[str, ...]:
    """Rooms named by distance that fit no one room of ``state`` (a tie, or nothing to
    measure from): for the robot to refuse, not for a model to guess."""
    text = " ".join(words)
    return tuple(
        match.group(0)
        for pattern in _PATTERNS
        for match in pattern.finditer(text)
        if len(_rooms_meant(match, words, state)) != 1
    )


def _rooms_meant(match: re.Match[str], words: Sequence[str], state: State) -> list[Room]:
    """The rooms a match of one of the patterns fits: one, or several for a tie."""
    start = _measured_from(match, words, state)
    if start is None:
        return []
    cells, own_room = start
    layout = state.layout
    groups = match.groupdict()
    if groups.get("first"):
        named = [room_named(groups["first"], layout), room_named(groups["second"], layout)]
        candidates = [room for room in named if room is not None]
    else:
        ruled_out = COLOR_NAMES.get(groups.get("not") or "", frozenset())
        candidates = [r for r in layout.rooms if r != own_room and r.color not in ruled_out]
    if groups.get("doors"):
        return [r for r in candidates if doors_between(own_room, r, state) == int(groups["doors"])]
    steps = {room: steps_to(room, cells, state) for room in candidates}
    reachable = {room: n for room, n in steps.items() if n < INF}
    if not reachable:
        return []
    nearest = _HOW_FAR[groups["most"]]
    best = (min if nearest else max)(reachable.values())
    return [room for room, n in reachable.items() if n == best]


def _measured_from(
    match: re.Match[str], words: Sequence[str], state: State
) -> tuple[list[Cell], Room | None] | None:
    """The cells a distance is measured from, and the room they lie in; ``None`` where that
    names nothing of this world ("the closest room to the lamp"), or where the phrase says
    nothing to measure from and the command names a block it may be measured from."""
    layout = state.layout
    groups = match.groupdict()
    if groups.get("unknown"):
        return None
    if groups.get("room"):
        color = groups.get("color")
        room = room_named(color, layout) if color else layout.room_at(*state.agent.cell)
        return None if room is None else (room.interior_cells(), room)
    said = groups.get("block")
    if said:
        described = said.split(" ") if said.startswith("the ") or said in SHAPE_NAMES else words
        block = named_block(described, state)
        return None if block is None else ([block.cell], layout.room_at(*block.cell))
    if not groups.get("robot") and _names_a_block(words):
        return None
    return [state.agent.cell], layout.room_at(*state.agent.cell)


def _names_a_block(words: Sequence[str]) -> bool:
    return any(word in SHAPE_NAMES or word in ("it", "them") for word in words)


def steps_to(room: Room, cells: Sequence[Cell], state: State) -> int:
    """The fewest moves from any of ``cells`` to a floor cell of ``room`` (walls in the way,
    blocks not; a breadth-first search, stopped at the room); :data:`INF` where it cannot be
    reached. (The planner's distance tables are the same numbers, kept for every cell: the
    reader needs a few, and keeps out of the planner's caches.)"""
    return _walked(cells, lambda cell: room.contains(*cell, boundary=False), state)


def _walked(cells: Sequence[Cell], reached: Callable[[Cell], bool], state: State) -> int:
    """The fewest moves from any of ``cells`` to a cell where ``reached`` holds (breadth
    first, walls in the way, blocks not); :data:`INF` where none can be reached."""
    layout = state.layout
    seen = set(cells)
    frontier = deque((cell, 0) for cell in cells)
    while frontier:
        (x, y), moves = frontier.popleft()
        if reached((x, y)):
            return moves
        for step in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if step not in seen and not layout.is_wall(*step):
                seen.add(step)
                frontier.append((step, moves + 1))
    return INF


def doors_between(start: Room | None, end: Room, state: State) -> int | None:
    """How many doors the robot passes at the fewest going from ``start`` to ``end`` (each
    door joins the rooms on either side of it); ``None`` where no way leads there."""
    if start is None:
        return None
    joined = {room: door_neighbours(room, state.layout) for room in state.layout.rooms}
    reached, frontier, doors = {start}, {start}, 0
    while frontier:
        if end in frontier:
            return doors
        frontier = {r for room in frontier for r in joined.get(room, ()) if r not in reached}
        reached |= frontier
        doors += 1
    return None
