"""Left and right said from a way the robot is told it faces.

Without more, "left" and "right" are the map's sides: the crowd's commands mean them so
("go to the room on your left" is the room to the west). But "you're facing south, so take
one step to your left" says whose left it is: the robot's, facing south, and that is east.
:func:`from_the_side_faced` reads the left and right said after such a statement as the
compass ways of the robot's own sides, and drops the statement, which asks for nothing. A
person's own facing ("I'm facing north right now, but ...") says nothing of the robot's
sides: that statement is dropped too, and the sides stay the map's.
"""

from __future__ import annotations

import re

from draggn.constants import Direction

#: the way the robot is said to face: "you're facing south , so ...", "facing south as you
#: are , ..."
_ROBOT_FACES = re.compile(
    r"(?:^|(?<= ))(?:(?:since|as|because|now) )?(?:you're|you are) (?:facing|turned) "
    r"(?P<way>north|south|east|west)(?: now| right now)?(?: ,)?(?: so| and| but)?(?: ,)? "
    r"|(?:^|(?<= ))facing (?P<as_you_are>north|south|east|west) as you are(?: now)?(?: ,)? "
)
#: the way the one typing faces, which is no side of the robot's
_I_FACE = re.compile(
    r"(?:^|(?<= ))(?:i'm|i am) facing (?:north|south|east|west)(?: now| right now)?"
    r"(?: ,)?(?: so| and| but)?(?: ,)? "
)
#: a side of the one facing a way, as a compass way
_SIDES_OF = {
    Direction.SOUTH: {"left": "east", "right": "west"},
    Direction.NORTH: {"left": "west", "right": "east"},
    Direction.EAST: {"left": "north", "right": "south"},
    Direction.WEST: {"left": "south", "right": "north"},
}


def from_the_side_faced(text: str) -> str:
    """``text`` (words parted by spaces) with a statement of facing dropped, and the robot's
    left and right after the robot's read as compass ways ("to your left" is "to the east",
    facing south)."""
    text = _I_FACE.sub("", text)
    said = _ROBOT_FACES.search(text)
    if said is None:
        return text
    facing = Direction[(said.group("way") or said.group("as_you_are")).upper()]
    sides = _SIDES_OF[facing]
    rest = text[said.end() :].split(" ")
    read = [
        "the" if word == "your" and following in sides else sides.get(word, word)
        for word, following in zip(rest, [*rest[1:], ""], strict=True)
    ]
    return text[: said.start()] + " ".join(read)
