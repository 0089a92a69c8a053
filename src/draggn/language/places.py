"""Rooms and ways named as the user sees the map, read as the robot's.

People look at a picture of the world while they type. They name a room by where it is on
the screen ("the yellowish one down in the bottom right", "the room at the top of the map"),
say ways from their own side ("left on my screen"), and name the map itself ("north on the
map"). Read word by word, "top", "down" and "left" are ways, and the robot would step; these
functions rewrite such words into the room or way they mean, for
:func:`~draggn.language.rephrasing.without_wrappers`.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence

from draggn.language import lexicon as lx
from draggn.language.anchors import WAYS
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS, READ_MARKS

#: a place on the map said as the map's side: "go to the bottom of the map" is the room there
_OF_THE_MAP = re.compile(
    r"(?:(?<= to )|(?<= into )|(?<= in ))the (?P<side>(?:top|bottom|upper|lower)"
    r"(?: (?:left|right))?|left|right) (?:part |side |edge |end |corner )?of the "
    r"(?:map|grid|world|board|screen)\b"
)

#: the map named as where ways are: "north on the map", "as in down the map"
_ON_THE_MAP = re.compile(r" (?:on|of|in|(?P<way>down|up)) the (?:map|grid|screen|display)(?= |$)")

#: the words after which the way of "down the map" is the movement's ("go down the screen 4
#: steps", "3 steps up the screen"; not "downstairs , as in down the map")
_MOVED_ON_THE_MAP = frozenset({"go", "move", "walk", "head", "run", "step", "steps", "squares"})

#: the way a user sees the map from, after a way: "left on my screen", "left as i look at
#: it" (the robot's left and right are the map's already)
_VIEWPOINT = (
    r"(?: (?:(?:on|of|in|from) (?:my|the|your) (?:screen|picture|map|display|monitor|image"
    r"|page|drawing|side|point of view)|as i (?:look at|see|view) (?:it|this|the screen"
    r"|the picture|the map)|from where i (?:sit|stand|am|'m sitting)))+"
)

#: a way said again from the user's side, after the movement that said it: "move to the left
#: 3 times , left on my screen i mean not your left" (read as typed, one more step)
_WAY_FROM_MY_SIDE = re.compile(
    rf"(?P<before> [,.]| please) (?P<way>{WAYS}){_VIEWPOINT}(?: (?:i mean|that is))?"
    rf"(?: ,)?(?: not (?:your|its|the robot's) (?:{WAYS}))?(?= ,| \.|$)"
)

#: ... or said as the user's own, after the robot's: "one to your right ... well , my right ,
#: i'm the one looking at it" (the map's right, which the robot's is)
_MY_WAY = re.compile(
    r"(?P<before> [,.])(?: (?:well|i mean|or rather|sorry|er|erm))*(?: ,)? my (?P<way>left|right)"
    r"(?= ,| \.|$)"
)
#: ... or right after the way: "go left on the screen 2 steps"
_SEEN_FROM = re.compile(rf"(?<= )(?P<way>{WAYS}){_VIEWPOINT}(?= |$)")

#: the top or bottom of the map the user looks at, a way: "towards the bottom of the picture"
_EDGE_OF_THE_MAP = re.compile(
    r"\btowards? the (?P<edge>top|bottom)(?: of the (?:screen|picture|map|grid|page|image"
    r"|display|drawing))?\b"
)


def _way_on_the_map(match: re.Match[str]) -> str:
    """The map named where ways are: nothing, or its way after a verb or a count of steps."""
    said = match.string[: match.start()].split()[-1:]
    return f" {match['way']}" if match["way"] and said and said[0] in _MOVED_ON_THE_MAP else ""


def from_my_side(text: str) -> str:
    """``text`` with the ways a user says from where they see the map read as the robot's:
    said again after the movement, they go; right after a way, the way stays."""
    for pattern in (_WAY_FROM_MY_SIDE, _MY_WAY):
        text = pattern.sub(
            lambda m: (
                m["before"].replace(",", "").replace(".", "")
                if re.search(rf"\b{m['way']}\b", m.string[: m.start()])
                else m[0]
            ),
            text,
        )
    return _EDGE_OF_THE_MAP.sub(_edge_as_way, _SEEN_FROM.sub(r"\g<way>", text))


def _edge_as_way(match: re.Match[str]) -> str:
    """The map's top or bottom as the way there ("towards the bottom of the picture" is
    "down"), or nothing after that way ("5 steps down towards the bottom" is "5 steps down");
    "to the bottom of the map" is a room there (:data:`_OF_THE_MAP`)."""
    way = "up" if match["edge"] == "top" else "down"
    before = match.string[: match.start()].split()
    clause = _last_clause(before)
    after = match.string[match.end() :].split()[:1]
    if not clause and after in ([], [","], ["."]):  # ", towards the bottom": said again
        clause = _last_clause(before[:-1])
    said_so = any(lx.HEADING.get(w) == lx.HEADING[way] for w in clause)
    return "" if said_so else way


def _last_clause(words: Sequence[str]) -> list[str]:
    """The words of the clause ``words`` end with, last first."""
    return list(itertools.takewhile(lambda w: w not in READ_MARKS, reversed(words)))


#: a room called "one" by where it is on the map: "the little one up top", "the reddish one at
#: the bottom", "the big one along the bottom on the left" (read word by word, "top" and
#: "left" are ways, and the robot stepped: the room's place, read as the map's)
_SIDE = r"(?:top|bottom|left|right|upper|lower|middle|centre|center|far)"

_SIZE = r"(?:big|little|small|long|large|tiny|wee|narrow|wide|other|tall)"

_ONE_AT_A_SIDE = re.compile(
    rf"(?<= )(?<!room , )the (?:(?P<color>{COLORS}) (?:(?:{COLORS}) )?|{_SIZE} |[a-z]+ish )?"
    rf"(?:1|one)(?: (?:down|up|over)(?= (?:at|on|in) ))?"
    rf"(?= (?:at|on|in|along) (?:the )?{_SIDE}\b| up top\b)"
)

_UP_TOP = re.compile(r"(?<= room) up top\b")

#: a room named by colour, then said to be the robot's: "the blue room where you are" (which
#: the colour already says; the robot's room would be read as where it ends up too)
_WHERE_YOU_ARE = re.compile(
    rf"(?P<room>(?:{COLORS}) room) where (?:you|u|the robot) (?:are|is)"
    r"(?: (?:now|right now|standing))?(?= ,| \.|$)"
)

#: the way to a room's place said before it, which is no step: "the yellow room down in
#: the bottom right", "... up in the top right corner"
_THITHER = re.compile(
    rf"(?P<room>(?:{COLORS})(?: [a-z]+)? room) (?:down|up|over)"
    rf"(?= (?:at|on|in) (?:the )?{_SIDE}\b)"
)

#: ... said first, then gone into: "the room on the bottom left , go in there would you"
_PLACE_FIRST = re.compile(
    r"^ (?P<room>the (?:[a-z]+ ){0,2}room(?: (?:at|on|in|along) the [a-z]+(?: [a-z]+)?)?)"
    r"(?: please)? [,.] (?:please |can you |could you |would you |now )?(?:go|get|head|walk)"
    r"(?: and stand)?(?: in| into| inside)? (?:there|in there|in it|it)(?: would you| please)?"
    r"(?= ,| \.|$)"
)


#: a corner of the map said alone, which is the room there: "bottom right", "the top left one"
#: (read word by word, a step right)
_CORNER_ALONE = re.compile(
    r"^ (?:go to )?(?:the )?(?P<side>(?:top|bottom|upper|lower) (?:left|right))"
    r"(?: (?:one|1|room|corner|corner room))?(?: (?:please|pls|plz|now))?$"
)
#: a room called by the block in it: "go to the chair room" is the room with the chair
_BLOCKS_ROOM = re.compile(
    rf"(?<= )the (?P<block>(?:(?:{COLORS}) )?(?:{phrase_alternation(lx.SHAPE_NAMES)})) room\b"
)
#: a room named, then said to be next door, which the colour has said: "into the yellow room
#: next door"
_NAMED_NEXT_DOOR = re.compile(rf"(?P<room>(?:{COLORS}) room) next door(?= |$)")
#: going "next door", with no room said: the room next door
_GO_NEXT_DOOR = re.compile(
    r"(?<= )(?P<verb>go|head|pop|nip|move|walk|step|get) next door(?! to\b)(?= |$)"
)


def rooms_as_seen(text: str) -> str:
    """``text`` with rooms named by their place on the map read as rooms: "the green one on
    the upper left", "the yellow room down in the bottom right", "the blue room where you
    are", "the room on the bottom left , go in there", "bottom right" alone; and by the
    block in them ("the chair room"), or as next door ("go next door")."""
    text = _CORNER_ALONE.sub(lambda m: f" go to the room at the {m['side']}", text)
    text = _BLOCKS_ROOM.sub(r"the room with the \g<block>", text)
    text = _GO_NEXT_DOOR.sub(r"\g<verb> to the room next door", text)
    text = _NAMED_NEXT_DOOR.sub(r"\g<room>", text)
    text = _ONE_AT_A_SIDE.sub(lambda m: f"the {m['color'] + ' ' if m['color'] else ''}room", text)
    text = _THITHER.sub(r"\g<room>", _UP_TOP.sub(" at the top", text))
    text = _WHERE_YOU_ARE.sub(r"\g<room>", text)
    return _PLACE_FIRST.sub(r" go to \g<room>", text)


def the_map_named(text: str) -> str:
    """``text`` with the map named as a place ("the bottom of the map" is the room there) or
    as where ways are ("north on the map" is north)."""
    text = _OF_THE_MAP.sub(lambda m: f"the room at the {m.group('side')}", text)
    return _ON_THE_MAP.sub(_way_on_the_map, text)
