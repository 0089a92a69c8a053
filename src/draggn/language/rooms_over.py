"""Moves counted in rooms rather than steps: "go one room to the left", "go down a room",
"move the chair one room over to the right", "move the backpack two rooms to the right".

Read word by word, "go 1 room to the left" is one step left, and the robot would take it. A
room counted is the room that far that way: :func:`rooms_counted` says so in the words the
reader of places knows (``grounding.positions``): "go to the room to the left of you", "move
the chair to the room 2 rooms to the right of it". A second move counted so in one command
starts where the first ended: "go down 1 room and then 1 room left" is "... and then go to
the room to the left of that 1". Where no room lies that way, the reader of places leaves
the words as typed, and the robot asks rather than steps.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.normalize import phrase_alternation

#: the words of each way, as the reader of places says a room beside another
_BESIDE = {
    **dict.fromkeys(("left", "west"), "to the left of"),
    **dict.fromkeys(("right", "east"), "to the right of"),
    **dict.fromkeys(("up", "north"), "above"),
    **dict.fromkeys(("down", "south"), "below"),
}
_WAY = "|".join(_BESIDE)
_VERB = phrase_alternation(
    lx.MOVEMENT_VERBS
    | {"slide", "shove", "push", "bring", "carry", "back"}
    | lx.GOING_VERBS
    | lx.MOVING_VERBS
)
_BLOCK = rf"(?: (?:the |that )?(?:[a-z]+ )?(?:{phrase_alternation(lx.SHAPE_NAMES)}))"
#: "go 1 room to the left", "move the chair 1 room over to the right", "hop over 1 room ,
#: to the left", "move the bag 1 room down", "go down a room", "shove the chair up a room",
#: and after "then" or "and" without a verb: "... and then 1 room left"
_COUNTED_MOVE = re.compile(
    rf"(?:(?<= )(?P<verb>{_VERB})(?P<block>{_BLOCK})? |(?<=then )|(?<=and ))(?:over )?"
    rf"(?:(?P<first_way>{_WAY}) (?P<count>1|2|3|a|one) rooms?"
    rf"|(?P<counted>1|2|3|a|one) rooms?(?: over)?(?: ,)?(?: (?:to the|to your|towards the))?"
    rf" (?P<way>{_WAY}))(?= |$)"
)


def rooms_counted(text: str) -> str:
    """``text`` (words parted by spaces, with a leading space) with moves counted in rooms
    said as the rooms they reach (module docs)."""
    said = 0

    def room(match: re.Match[str]) -> str:
        nonlocal said
        said += 1
        count = match.group("count") or match.group("counted")
        way = match.group("first_way") or match.group("way")
        along = f"{count} rooms " if count in ("2", "3") else ""
        block = match.group("block") or ""
        whose = "that 1" if said > 1 else "it" if block else "you"
        verb = "go" if match.group("verb") in (None, "back") else match.group("verb")
        return f"{verb}{block} to the room {along}{_BESIDE[way]} {whose}"

    return _COUNTED_MOVE.sub(room, text)
