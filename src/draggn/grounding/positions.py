"""Rooms named by where they lie on the map: "the top left room", "the bottom-right one", "the
room in the northwest corner", "the red room along the bottom".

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

These phrases are read from every word of the command, known to the model or not: "upper",
"lower", "corner" or "northwest" need not be in its vocabulary.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.language.lexicon import COLOR_NAMES, ROOM_NAMES, SIDE_WORDS, STEP_NOUNS
from draggn.language.spelling import Correction
from draggn.world.layout import Layout
from draggn.world.objects import Room

_SIDE = "|".join(sorted(SIDE_WORDS, key=len, reverse=True))
#: one or two side words, perhaps "hand" or "side" after them ("the right hand room")
_PLACE = rf"(?P<place>(?:{_SIDE})(?: (?:{_SIDE}))?)(?: hand)?(?: side)?"
_COLOR = rf"(?P<color>{'|'.join(sorted(COLOR_NAMES))})"
_ROOM = rf"(?:{'|'.join(sorted(ROOM_NAMES))})"
#: "one" as a room, read as the number 1 by then; never before a step noun ("the left 1 step")
_ONE = rf"(?:one|1)\b(?! (?:{'|'.join(sorted({w for w, _ in STEP_NOUNS}))})\b)"
_WHERE = r"(?: (?:corner|side|part|end|edge|half))?(?: of the (?:map|grid|world|house))?"

#: "the top left room", "the bottom right red room", "the top right one"
_BEFORE = re.compile(rf"\bthe {_PLACE}(?: {_COLOR})? (?:{_ROOM}\b|(?P<one>{_ONE}))")
#: "the room in the bottom left corner", "the room at the top"
_AFTER = re.compile(rf"\bthe {_ROOM} (?:at|in|on|along) the {_PLACE}{_WHERE}\b")
#: "the red room along the bottom", "the big green room in the top left corner"
_PLACED = re.compile(
    rf"\bthe (?:[a-z]+ )?{_COLOR} {_ROOM} (?:at|in|on|along) the {_PLACE}{_WHERE}\b"
)


def resolve_positions(words: Sequence[str], layout: Layout) -> tuple[list[str], list[Correction]]:
    """``words`` with rooms named by their place on the map rewritten as "the C room"."""
    text = " ".join(words)
    rewrites: list[Correction] = []
    text = _PLACED.sub(lambda m: _placed(m, layout, rewrites), text)
    text = _BEFORE.sub(lambda m: _placed(m, layout, rewrites), text)
    text = _AFTER.sub(lambda m: _placed(m, layout, rewrites), text)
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
    }
    return [room for room in rooms if all(outermost[side](room) for side in sides)]


def is_place(sides: Sequence[str]) -> bool:
    """Whether ``sides`` name a place: no side twice, no two opposite ones ("the top bottom
    room", "the left right room")."""
    return len(set(sides)) == len(sides) and not any(
        {first, second} <= set(sides) for first, second in (("top", "bottom"), ("left", "right"))
    )


def _placed(match: re.Match[str], layout: Layout, rewrites: list[Correction]) -> str:
    sides = tuple(side for word in match.group("place").split(" ") for side in SIDE_WORDS[word])
    if not is_place(sides):
        return match.group(0)
    groups = match.groupdict()
    if groups.get("one") and not {"top", "bottom"} & set(sides):
        return match.group(0)  # "the left one" is as likely a block as a room
    rooms = rooms_on(sides, layout)
    color = groups.get("color")
    if color is not None:  # named by its colour too: the colour must fit the place
        rooms = [room for room in rooms if room.color in COLOR_NAMES[color]]
    if len(rooms) != 1 or len(layout.rooms_with_color(rooms[0].color)) != 1:
        return match.group(0)
    read_as = f"the {rooms[0].color.value} room"
    rewrites.append(Correction(match.group(0), read_as))
    return read_as
