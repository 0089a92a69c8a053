"""Rooms named by where they lie on the map ("the top left room", "the bottom-right one", "the
room in the northwest corner", "the red room along the bottom") or beside another room ("the
room to the left of this one", "the room below the red room", "the room east of the one it's
in").

Which room is "the top left one" depends on the world, so no model can learn it from
sentences; and a model that reads "go to the bottom right room" sees "right" and goes east.
So, like :mod:`draggn.grounding.references`, the reader rewrites such a phrase into the colour
word of the room it means, in the current layout, and reports it like a spelling correction.

A room lies on a side of the map when its edge is the outermost one there: on the top when
no room reaches higher, on the left when none starts further left. "The top left room" is the
one room on both the top and the left side. A phrase that fits no room, or several ("the top
room" where two rooms share the top edge), is left as it is, and the model reads it as
written. A room already named by its colour and placed as well ("the red room along the
bottom") keeps its colour; the placement is dropped when it fits that room.

A room beside another shares a wall with it on that side: "the room below this one" is the
one room whose top wall is the bottom wall of the robot's room. "This one", "here", "the one
you're in" are the robot's room now; "the one it's in", the room of the block the command
names; "the red room", the red room. Such a phrase that fits no one room is not left for the
model to guess at: :func:`unresolved_places` finds it, and the robot says there is no such
room instead of picking one.

These phrases are read from every word of the command, known to the model or not: "upper",
"lower", "corner" or "northwest" need not be in its vocabulary.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

from draggn.grounding.mentions import named_block
from draggn.language.lexicon import (
    BESIDE_WORDS,
    COLOR_NAMES,
    ROOM_NAMES,
    SHAPE_NAMES,
    SIDE_WORDS,
    STEP_NOUNS,
)
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS
from draggn.language.spelling import Correction
from draggn.world.layout import Layout
from draggn.world.objects import Room
from draggn.world.state import State

_SIDE = phrase_alternation(SIDE_WORDS)
_SHAPES = phrase_alternation(SHAPE_NAMES)
#: one or two side words, perhaps "hand", "side" or "corner" after them ("the right hand
#: room", "the top left corner room")
_PLACE = rf"(?P<place>(?:{_SIDE})(?: (?:{_SIDE}))?)(?: hand)?(?: side| corner)?"
_COLOR = rf"(?P<color>{COLORS})"
_ROOM = rf"(?:{phrase_alternation(ROOM_NAMES)})"
#: "one" as a room, read as the number 1 by then; never before a step noun ("the left 1 step")
#: or a count of times ("to the south 1 time")
_ONE = rf"(?:one|1)\b(?! (?:{'|'.join(sorted({w for w, _ in STEP_NOUNS} | {'time', 'times'}))})\b)"
#: the row or side a place lies in: "the middle room of the top row", "the left room at the
#: top"
_ROW = rf"(?: (?:of|on|in|at) the (?P<row>{_SIDE})(?: row| line)?)?"
_WHERE = rf"(?: (?:corner|side|part|end|edge|half))?(?: of the (?:map|grid|world|house))?{_ROW}"

#: "the top left room", "the bottom right red room", "the top right one", "the middle room
#: of the top row"
_BEFORE = re.compile(rf"\bthe {_PLACE}(?: {_COLOR})? (?:{_ROOM}\b|(?P<one>{_ONE})){_ROW}")
#: "top left room", as typed in a hurry: only before a room word ("go north 1" is a step)
_BARE = re.compile(rf"\b{_PLACE}(?: {_COLOR})? {_ROOM}\b")
#: "the room in the bottom left corner", "the room at the top", "room on top left", "the
#: room of top left", "then the one at the bottom left"
_AFTER = re.compile(
    rf"\b(?:(?:the )?{_ROOM}|the (?P<one>{_ONE})) (?:at|in|on|along|of) (?:the )?{_PLACE}"
    rf"{_WHERE}\b(?! of the {_ROOM})(?! row\b| line\b)"
)
#: "move to room top left", as people new to English say it: two side words right after the
#: room word (one alone may begin "the room left of ...")
_AFTER_BARE = re.compile(
    rf"\b(?:the )?{_ROOM} (?P<place>(?:{_SIDE}) (?:{_SIDE}))(?: hand)?(?: side| corner)?"
    rf"{_WHERE}\b(?! of\b)"
)
#: a corner said bare, where a room is meant: "and you stay in top right", "go to bottom
#: left" (one side alone is a way: "go to the top")
_IN_CORNER = re.compile(
    rf"(?:(?<=\bin )|(?<=\bto )|(?<=into ))(?:the )?(?P<place>(?:{_SIDE}) (?:{_SIDE}))"
    r"(?: corner)?(?= ,| \.| and | then |$)"
)
#: "the other room on the top row", "the other top room": on that side, and not the robot's
_OTHER = re.compile(
    rf"\bthe other (?:(?P<side>{_SIDE}) )?(?:{_ROOM}|(?P<one>{_ONE}))"
    rf"(?: (?:on|in|at|along) the (?P<row>{_SIDE})(?: row| side| line)?)?(?= |$)"
)
#: "the red room along the bottom", "the big green room in the top left corner"
_PLACED = re.compile(
    rf"\bthe (?:[a-z]+ )?{_COLOR} {_ROOM} (?:at|in|on|along) the {_PLACE}{_WHERE}\b"
)


_BESIDE = phrase_alternation(BESIDE_WORDS)
#: what a room is beside: the robot's room, the block's, or a room named by its colour
_REFERENCE = (
    r"(?P<reference>this (?:1|room)|here|where you are|you(?:rself)?(?: are| now)?"
    r"|yours?(?: room| 1)?"
    r"|the (?:1|room) (?:you're|you are|it's|it is|you're standing) in"
    rf"|(?P<whose>the (?:{COLORS} )?(?:{_SHAPES}))'s (?:room|1)"
    rf"|the (?:1|one|room) (?:with|that has|holding|containing) (?P<holding>the (?:{COLORS} )?"
    rf"(?:{_SHAPES}))"
    # "the one the chair is in", "the room where the bag is"
    rf"|the (?:1|one|room) (?:where )?(?P<within>the (?:{COLORS} )?(?:{_SHAPES})) is(?: in)?"
    rf"|(?P<it>it(?! is| 's)|the (?:{COLORS} )?(?:{_SHAPES}))"
    r"|(?P<that>that(?: 1| room)?)"
    rf"|(?:the )?(?P<rcolor>{COLORS})(?: (?:room|1))?(?! (?:{_SHAPES})\b))"
)
_CLOSE = r"(?:that is |that's |which is )?(?:directly |just |right |immediately )?(?:next door )?"
#: how many rooms along: "the room two to the left of the magenta one"
_ALONG = r"(?:(?P<along>2|3|4) (?:rooms? )?)?"
#: the row the room beside lies in, where it has several: "the room beside yours on the top
#: row"
_BESIDE_ROW = rf"(?: (?:on|in|along|at) the (?P<brow>{_SIDE})(?: row| side| line)?)?"
#: a room beside ruled out: "the room next to magenta that isn't yellow"
_BESIDE_NOT = (
    r"(?:(?: ,)? (?:that isn't|that is not|which isn't|which is not|other than|except|but not)"
    rf" (?:the )?(?P<bnot>{COLORS})(?: room| 1)?)?"
)
#: "the room to the left of this one", "the room directly below the red room", "the room
#: east of the one it's in", "the room next to this one", "the room below you", "the room
#: on your left", "the room diagonally across from the one you're in"
_NEXT_TO = re.compile(
    rf"\bthe {_ROOM} {_ALONG}{_CLOSE}"
    rf"(?:(?:(?:to|on) the )?(?:(?P<beside>{_BESIDE})(?: side)?(?: of| from| to)?|next to|beside"
    r"|(?P<diagonal>diagonal(?:l?y)? (?:across|opposite)(?: from| to| of)?"
    r"|(?:across|opposite) diagonall?y(?: from| to)?))"
    rf" {_REFERENCE}|(?:to|on) your (?P<yours>{_BESIDE})(?: side| hand side)?"
    rf"|(?:to|on) its (?P<its>{_BESIDE})(?: side| hand side)?){_BESIDE_ROW}{_BESIDE_NOT}(?=$| )"
)
#: a room said to lie beside something that is no room the reader knows ("the room above
#: the left door"): no one room, for the robot to refuse rather than the model to guess
_BESIDE_ANYTHING = re.compile(
    rf"\bthe {_ROOM} {_CLOSE}(?:(?:to|on) the )?(?:{_BESIDE}|next to|beside|(?:in )?between)"
    r"(?: side)?"
    r"(?: of| from| to)? the [a-z]+(?: [a-z]+)?"
)
#: the n-th room counted from a side, along a row: "the second room from the left on the
#: bottom", "the first room from the right", "the last room on the top row"
_NTH = re.compile(
    r"\bthe (?P<nth>first|1st|second|2nd|third|3rd|last) (?:room|1) (?:from|on|at) the "
    rf"(?P<start>left|right|west|east)(?: (?:on|in|of|along|at) the (?P<row>{_SIDE})"
    r"(?: row| side| line)?)?(?= |$)"
)
_ORDINALS = {"first": 0, "1st": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2, "last": -1}
#: a room by its size, against the others or one named: "the biggest room", "the room
#: that's larger than the green one", "the other room that is the same size as the blue one"
_ONE_ROOM = r"(?:room|1)"
_NAMED = rf"(?:the )?(?P<rcolor>{COLORS})(?: room| 1)?"
_LARGEST = re.compile(
    rf"\bthe (?P<most>biggest|largest|widest|smallest|tiniest|littlest) {_ONE_ROOM}\b"
)
_COMPARED = re.compile(
    rf"\bthe (?:other )?{_ONE_ROOM} (?:that is |that's |which is )?(?:exactly )?"
    rf"(?:(?P<more>larger|bigger|smaller|tinier) than|(?P<same>the same size as|as big as"
    rf"|as large as|as small as)) {_NAMED}(?= |$)"
)
#: a room by the colours it is not: "the room that is neither red nor blue", "the room
#: that isn't red or blue"
_NEITHER = re.compile(
    rf"\bthe {_ONE_ROOM} (?:that is |that's |which is |that isn't |which isn't )?(?:neither|not)?"
    rf" ?(?:the )?(?P<first>{COLORS})(?: room| 1)? (?:nor|or|and not) (?:the )?"
    rf"(?P<second>{COLORS})(?: room| 1)?(?= |$)"
)
#: a room between two others: "the room between green and magenta", "the one in between
#: the red room and the blue one"
_BETWEEN = re.compile(
    rf"\bthe {_ONE_ROOM} (?:that is |that's |which is |right |directly )?(?:in )?between "
    rf"(?:the )?(?P<first>{COLORS})(?: room| 1| one)? and (?:the )?(?P<second>{COLORS})"
    rf"(?: rooms?| 1| one)?(?= |$)"
)
#: any room but one, where to go: "anywhere other than the red room", "to any room except
#: the green one" (not a way: "walk through any room except the blue room" keeps out of it)
_ANYWHERE_BUT = re.compile(
    r"\b(?:anywhere|somewhere|(?:(?<=\bto )|(?<=\bin )|(?<=into ))(?:any|some|a) (?:other )?"
    r"(?:room|1))"
    r"(?: else)? (?:other than|but|except|besides|apart from|aside from|that isn't|that is not"
    r"|which isn't|not)"
    rf" (?:for )?(?P<colours>(?:the )?(?:{COLORS})(?: room| 1| one)?"
    # ... or several: "except blue , green or yellow", "that isn't blue and isn't red"
    rf"(?:(?: ,)? (?:or|nor|and|and not|and isn't|and is not|or not|,)(?: the)? (?:{COLORS})"
    r"(?: room| 1| one)?)*)(?= |$)"
)
#: a room by its place in an order the command never gives: "take the chair to the third
#: room" (the map has no order of rooms; "the second room from the left" has one)
_BARE_ORDINAL = re.compile(
    r"\bthe (?:first|second|third|fourth|fifth|1st|2nd|3rd|4th|5th) (?:room|1)\b"
    r"(?! (?:from|on|in|along|of|to|counting|you|that|which)\b)"
)
_COLOR_WORD = re.compile(rf"\b(?:{COLORS})\b")
#: the words every phrase :func:`unresolved_places` reports opens with: "the room below
#: this one", "anywhere but the red room" (so it can be told from a room's name, "white room")
PLACE_OPENERS = frozenset({"the", "a", "anywhere", "any", "somewhere", "some"})
_BIGGER = frozenset({"biggest", "largest", "widest", "larger", "bigger"})
#: "far" and the like before a side say no more than the side ("the far right room")
_FAR = re.compile(rf"\b(?:far|very|extreme|outer|outermost) (?=(?:{_SIDE})\b)")


def resolve_positions(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with rooms named by their place on the map, or beside another room, rewritten
    as "the C room"."""
    layout = state.layout
    text = _FAR.sub("", " ".join(words))
    rewrites: list[Correction] = []
    text = _NTH.sub(lambda m: _counted_along(m, layout, rewrites), text)
    text = _LARGEST.sub(lambda m: _by_size(m, layout, rewrites), text)
    text = _COMPARED.sub(lambda m: _by_size(m, layout, rewrites), text)
    text = _NEITHER.sub(lambda m: _by_colours_not(m, layout, rewrites), text)
    text = _BETWEEN.sub(
        lambda m: the_one_room(m, _rooms_between(m, layout), layout, rewrites), text
    )
    text = _ANYWHERE_BUT.sub(
        lambda m: the_one_room(m, _rooms_but(m, layout), layout, rewrites), text
    )
    text = sub_in_turn(_NEXT_TO, text, lambda m, t: _beside(m, t, words, state, rewrites))
    text = _OTHER.sub(lambda m: _other_placed(m, state, rewrites), text)
    text = _PLACED.sub(lambda m: _placed(m, layout, rewrites), text)
    text = _BEFORE.sub(lambda m: _placed(m, layout, rewrites), text)
    text = _BARE.sub(lambda m: _placed_bare(m, layout, rewrites), text)
    text = _AFTER.sub(lambda m: _placed_bare(m, layout, rewrites), text)
    text = _AFTER_BARE.sub(lambda m: _placed(m, layout, rewrites), text)
    text = _IN_CORNER.sub(lambda m: _placed(m, layout, rewrites), text)
    return (text.split(" ") if text else []), rewrites


def rooms_on(sides: Sequence[str], layout: Layout) -> list[Room]:
    """The rooms lying on every one of ``sides`` ("top", "bottom", "left", "right")."""
    rooms = list(layout.rooms)
    if not rooms:
        return []
    outermost = {
        "top": lambda room: room.top == max(r.top for r in rooms),
        "bottom": lambda room: room.bottom == min(r.bottom for r in rooms),
        "left": lambda room: room.left == min(r.left for r in rooms),
        "right": lambda room: room.right == max(r.right for r in rooms),
        "middle": lambda room: (
            min(r.left for r in rooms) < room.left and room.right < max(r.right for r in rooms)
        ),
    }
    return [room for room in rooms if all(outermost[side](room) for side in sides)]


def is_place(sides: Sequence[str]) -> bool:
    """Whether ``sides`` name a place: no side twice, no two opposite ones ("the top bottom
    room", "the left right room")."""
    return len(set(sides)) == len(sides) and not any(
        {first, second} <= set(sides)
        for first, second in (
            ("top", "bottom"), ("left", "right"), ("left", "middle"), ("right", "middle")
        )
    )  # fmt: skip


def _placed(match: re.Match[str], layout: Layout, rewrites: list[Correction]) -> str:
    place = match.group("place").split(" ")
    row = match.groupdict().get("row")  # "the middle of the top row"
    sides = tuple(side for word in [*place, *([row] if row else [])] for side in SIDE_WORDS[word])
    if not is_place(sides):
        return match.group(0)
    groups = match.groupdict()
    if groups.get("one") and not {"top", "bottom"} & set(sides):
        return match.group(0)  # "the left one" is as likely a block as a room
    rooms = rooms_on(sides, layout)
    color = groups.get("color")
    if color is not None:  # named by its colour too: the colour must fit the place
        rooms = [room for room in rooms if room.color in COLOR_NAMES[color]]
    return the_one_room(match, rooms, layout, rewrites)


def room_named(color_word: str, layout: Layout) -> Room | None:
    """The one room of ``layout`` that a colour word names; ``None`` for none or several
    ("pink" where a red and a magenta room are)."""
    rooms = [room for room in layout.rooms if room.color in COLOR_NAMES[color_word]]
    return rooms[0] if len(rooms) == 1 else None


def the_one_room(
    match: re.Match[str], rooms: Sequence[Room], layout: Layout, rewrites: list[Correction]
) -> str:
    """ "the C room" for the one room of ``rooms``, whose colour names it alone, reported as
    a rewrite of the match; the match as typed where ``rooms`` are none or several."""
    if len(rooms) != 1 or not layout.color_names_one_room(rooms[0].color):
        return match.group(0)
    read_as = f"the {rooms[0].color.value} room"
    rewrites.append(Correction(match.group(0), read_as))
    return read_as


def _other_placed(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "the other room on the top row": the one room on that side besides the robot's."""
    words = [w for w in (match.group("side"), match.group("row")) if w]
    sides = tuple(side for word in words for side in SIDE_WORDS[word])
    if not sides or not is_place(sides):
        return match.group(0)
    here = state.layout.room_at(state.agent.x, state.agent.y)
    rooms = [room for room in rooms_on(sides, state.layout) if room != here]
    return the_one_room(match, rooms, state.layout, rewrites)


def _counted_along(match: re.Match[str], layout: Layout, rewrites: list[Correction]) -> str:
    """ "the second room from the left on the bottom": the rooms of that row (of the whole
    map if none is said), ordered from that side; the one counted, if no two stand level."""
    row = match.group("row")
    sides = SIDE_WORDS[row] if row else ()
    rooms = rooms_on(sides, layout) if sides else list(layout.rooms)
    from_left = SIDE_WORDS[match.group("start")] == ("left",)
    rooms.sort(key=lambda room: room.left if from_left else -room.right)
    edges = [room.left if from_left else room.right for room in rooms]
    index = _ORDINALS[match.group("nth")]
    if len(set(edges)) != len(edges) or not -len(rooms) <= index < len(rooms):
        return match.group(0)
    return the_one_room(match, [rooms[index]], layout, rewrites)


def floor_area(room: Room) -> int:
    """How many floor cells ``room`` has (inside its walls)."""
    return (room.right - room.left - 1) * (room.top - room.bottom - 1)


def _by_size(match: re.Match[str], layout: Layout, rewrites: list[Correction]) -> str:
    """The one room of the size said: the biggest or smallest of all, or bigger, smaller
    or the same size as the room named (not that room); as typed where none or several are."""
    groups = match.groupdict()
    rooms = list(layout.rooms)
    said = groups.get("most") or groups.get("more")
    if groups.get("rcolor"):
        named = room_named(groups["rcolor"], layout)
        if named is None:
            return match.group(0)
        area = floor_area(named)
        rooms = [r for r in rooms if r != named]
        if groups.get("same"):
            fits = [r for r in rooms if floor_area(r) == area]
        elif said in _BIGGER:
            fits = [r for r in rooms if floor_area(r) > area]
        else:
            fits = [r for r in rooms if floor_area(r) < area]
    else:
        extreme = (max if said in _BIGGER else min)(floor_area(r) for r in rooms)
        fits = [r for r in rooms if floor_area(r) == extreme]
    return the_one_room(match, fits, layout, rewrites)


def _by_colours_not(match: re.Match[str], layout: Layout, rewrites: list[Correction]) -> str:
    """ "the room that is neither red nor blue": the one room of neither colour."""
    colours = COLOR_NAMES[match.group("first")] | COLOR_NAMES[match.group("second")]
    rooms = [room for room in layout.rooms if room.color not in colours]
    return the_one_room(match, rooms, layout, rewrites)


def _rooms_between(match: re.Match[str], layout: Layout) -> list[Room]:
    """The rooms sharing a wall with both rooms a :data:`_BETWEEN` match names ("the room
    between green and magenta"), when those two lie apart (none lies "between" two rooms side
    by side)."""
    first, second = (room_named(match.group(name), layout) for name in ("first", "second"))
    if first is None or second is None or first == second:
        return []
    if second in rooms_beside(first, None, layout):
        return []
    return [
        room
        for room in rooms_beside(first, None, layout)
        if room in rooms_beside(second, None, layout)
    ]


def _rooms_but(match: re.Match[str], layout: Layout) -> list[Room]:
    """The rooms of another colour than those an :data:`_ANYWHERE_BUT` match names."""
    words = match.group("colours").split(" ")
    named = {colour for word in words for colour in COLOR_NAMES.get(word, ())}
    return [room for room in layout.rooms if room.color not in named]


def _placed_bare(match: re.Match[str], layout: Layout, rewrites: list[Correction]) -> str:
    """A place read only where it opens the phrase: not the end of "the top bottom room",
    which fits no place, nor "room of the bottom" in "the middle room of the bottom row"."""
    before = match.string[: match.start()].split()
    if before and (before[-1] == "the" or before[-1] in SIDE_WORDS):
        return match.group(0)
    return _placed(match, layout, rewrites)


def unresolved_places(words: Sequence[str], state: State) -> tuple[str, ...]:
    """Rooms named beside another room that fit no one room of ``state`` ("the room below
    this one" where nothing lies below): left for the robot to refuse, not for a model to
    guess. (Places on the map that fit no one room are read as typed: "the top room" may
    still name a room by its words, as "go to the top" names a direction.)"""
    text = " ".join(words)
    found = list(_NEXT_TO.finditer(text))
    unresolved = [m.group(0) for m in found if _beside_room(m, text, words, state) is None]
    between = [m for m in _BETWEEN.finditer(text) if len(_rooms_between(m, state.layout)) != 1]
    unresolved += [m.group(0) for m in between]
    unresolved += [
        m.group(0) for m in _ANYWHERE_BUT.finditer(text) if len(_rooms_but(m, state.layout)) != 1
    ]
    read = [(m.start(), m.end()) for m in [*found, *between]]
    for match in _BESIDE_ANYTHING.finditer(text):
        if not any(start <= match.start() < end for start, end in read):
            unresolved.append(match.group(0))
    unresolved += [  # "the third room", where no room was named before to count along
        m.group(0)
        for m in _BARE_ORDINAL.finditer(text)
        if not _COLOR_WORD.search(text[: m.start()])
    ]
    return tuple(unresolved)


def rooms_beside(room: Room, side: str | None, layout: Layout) -> list[Room]:
    """The rooms sharing a wall with ``room`` on ``side`` ("left", "right", "top",
    "bottom"; ``None``: any side)."""
    sides = (side,) if side else ("left", "right", "top", "bottom")
    return [
        other
        for other in layout.rooms
        if other != room and any(_shares_wall(room, other, s) for s in sides)
    ]


def rooms_diagonal(room: Room, layout: Layout) -> list[Room]:
    """The rooms touching ``room`` at a corner only: across one of its corners, sharing no
    wall ("the room diagonally across from this one")."""

    def meets(low: int, high: int, other_low: int, other_high: int) -> bool:
        return other_high == low or other_low == high

    return [
        other
        for other in layout.rooms
        if other != room
        and meets(room.left, room.right, other.left, other.right)
        and meets(room.bottom, room.top, other.bottom, other.top)
    ]


def _shares_wall(room: Room, other: Room, side: str) -> bool:
    """Whether ``other`` lies against ``room``'s wall on ``side``, along at least one cell
    inside both (touching at a corner is not lying beside)."""
    across_x = min(room.right, other.right) - max(room.left, other.left) >= 2
    across_y = min(room.top, other.top) - max(room.bottom, other.bottom) >= 2
    return {
        "left": other.right == room.left and across_y,
        "right": other.left == room.right and across_y,
        "top": other.bottom == room.top and across_x,
        "bottom": other.top == room.bottom and across_x,
    }[side]


def sub_in_turn(
    pattern: re.Pattern[str], text: str, replace: Callable[[re.Match[str], str], str]
) -> str:
    """``pattern.sub`` that rewrites one match at a time, left to right, each seeing the
    text as the ones before left it: "the room below the blue one and then the room left
    of *that*" needs to know which room the first phrase was."""
    position = 0
    while (match := pattern.search(text, position)) is not None:
        replacement = replace(match, text)
        text = text[: match.start()] + replacement + text[match.end() :]
        position = match.start() + max(len(replacement), 1)
    return text


def _beside(
    match: re.Match[str],
    text: str,
    words: Sequence[str],
    state: State,
    rewrites: list[Correction],
) -> str:
    room = _beside_room(match, text, words, state)
    if room is None:
        return match.group(0)
    read_as = f"the {room.color.value} room"
    rewrites.append(Correction(match.group(0), read_as))
    return read_as


def _beside_room(
    match: re.Match[str], text: str, words: Sequence[str], state: State
) -> Room | None:
    """The one room a "the room beside ..." match names, if its colour names it alone."""
    reference = _reference_room(match, text, words, state)
    if reference is None:
        return None
    beside = match.group("beside") or match.group("yours") or match.group("its")
    side = BESIDE_WORDS[beside] if beside else None
    if match.group("diagonal"):
        found = rooms_diagonal(reference, state.layout)
    else:
        found = rooms_beside(reference, side, state.layout)
    for _ in range(int(match.group("along") or 1) - 1):  # "two to the left of"
        found = rooms_beside(found[0], side, state.layout) if len(found) == 1 and side else []
    if match.group("brow"):  # "... on the top row"
        row = rooms_on(SIDE_WORDS[match.group("brow")], state.layout)
        found = [room for room in found if room in row]
    if match.group("bnot"):  # "... that isn't yellow"
        found = [room for room in found if room.color not in COLOR_NAMES[match.group("bnot")]]
    if len(found) != 1 or not state.layout.color_names_one_room(found[0].color):
        return None
    return found[0]


def _reference_room(
    match: re.Match[str], text: str, words: Sequence[str], state: State
) -> Room | None:
    """The room a room is said to be beside: by its colour, the block's ("the one it's
    in", "the chair's room", "its left", "the one with the bag"), the one named just before
    ("that one"), or the robot's ("this one", "here")."""
    layout = state.layout
    color = match.group("rcolor")
    if match.group("that"):
        named = re.findall(rf"\bthe ({COLORS}) (?:room|1)\b", text[: match.start()])
        if not named:
            return None
        color = named[-1]
    if color:
        return room_named(color, layout)
    holding = match.group("holding") or match.group("within")
    reference = match.group("whose") or holding or match.group("reference") or ""
    blocks = match.group("it") or match.group("its") or match.group("whose")
    blocks = blocks or holding  # "the room next to the one with the bag"
    if blocks or re.search(r"\bit(?:'s| is)\b", reference):
        named = reference.split(" ") if reference.startswith("the ") else list(words)
        block = named_block(named, state)
        return None if block is None else layout.room_at(block.x, block.y)
    return layout.room_at(state.agent.x, state.agent.y)
