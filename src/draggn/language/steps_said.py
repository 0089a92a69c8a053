"""What people say around a movement's way and count that asks for nothing more.

A coach shouts "straight down, three steps south, and hold it there!", a guide says "four
steps west, big strides, and you're in green", someone "heads south until you reach the red
room". Read word by word, "down" and "south" are two movements, "hold it there" and "you're
in green" a goal, "until you reach" a count the model never saw. Here:

- one way said twice ("down south", "down , three steps south") is one way; the same word
  twice ("up up") still counts steps (:func:`said_once`);
- a way kept to until a room is reached is going to that room (:func:`until_a_room`);
- how the steps are taken ("three hard steps", ", big strides ,") goes, and so does where
  counted steps end, said after them ("..., and you're in green": the steps say it) and
  stopping there ("..., then stop": :func:`without_manner_and_end`, :func:`without_stop`).

The text is the reader's: a leading space, clause marks as words, numbers as digits.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.anchors import STEP_NOUN_FORMS
from draggn.language.normalize import phrase_alternation

_COLORS = phrase_alternation(lx.COLOR_NAMES)
_HEADINGS = phrase_alternation(lx.HEADING)
_STEP_NOUNS = phrase_alternation(STEP_NOUN_FORMS)

#: a count of steps: "3 steps", "1 space"
_COUNTED = re.compile(rf"\b\d+ (?:{_STEP_NOUNS})\b")
#: one way said twice in two words, or around a count
_WAY_SAID_TWICE = re.compile(
    rf"(?<= )(?:straight )?(?P<first>{_HEADINGS})(?: ,)? (?=(?:\d+ (?:{_STEP_NOUNS}) )?"
    rf"(?P<second>{_HEADINGS})(?= |$))"
)
#: a way to keep to until a room is reached (the steps it takes are the room's to say)
_WAY_UNTIL_ROOM = re.compile(
    r"(?<= )(?:up|down|north|south|east|west|left|right|straight|forward|onward|on)"
    r"(?: (?:and )?(?:up|down|north|south|east|west|left|right))? (?:until|till|til|untill)"
    r" (?:you|u|it) (?:reach|get to|get into|are in|arrive in|arrive at|come to|enter|hit|end"
    rf" up in|find yourself in) (?=(?:the )?(?:{_COLORS})\b)"
)
#: where counted steps end, said after them ("without a count, "go west and you're in
#: green" names the goal)
_ENDS_UP_IN = re.compile(
    r"(?: ,)? (?:and|then|and then) (?:you're|you are|you'll be|you will be|you'll end up"
    r"|you end up|that puts you|that'll put you) (?:in|at|inside)\b[^,.]*?(?= ,| \.|$)"
)
#: a manner of stepping
_STEP_MANNER = (
    r"(?:big|small|little|tiny|quick|hard|giant|long|short|baby|slow|fast|full|careful|brisk"
    r"|huge|mighty|gentle|light|heavy|strong|good)"
)
_MANNER_OF_STEPS = re.compile(
    rf"(?<= ){_STEP_MANNER} (?=(?:steps?|strides?|paces?)\b)"
    rf"|(?<= ,) (?:{_STEP_MANNER} )+(?:steps|strides|paces)(?= ,| \.|$)"
)
#: stopping where counted steps end, which they do anyway ("stop in the red room" stays)
_STOP_THEN = re.compile(
    r"(?<= )(?:, )?(?:and |then |and then )(?:just )?stop\b(?! (?:in|at|inside|by)\b)[^,.]*?"
    r"(?= ,| \.|$)"
)


def counts_steps(text: str) -> bool:
    """Whether ``text`` counts steps somewhere ("3 steps")."""
    return _COUNTED.search(text) is not None


def said_once(text: str) -> str:
    """``text`` with a way said twice in a row said once ("down south" -> "south")."""
    return _WAY_SAID_TWICE.sub(_one_way, text)


def until_a_room(text: str) -> str:
    """``text`` with "south until you reach the red room" as "to the red room"."""
    return _WAY_UNTIL_ROOM.sub("to ", text)


def without_manner_and_end(text: str) -> str:
    """``text`` without how steps are taken, and without where counted steps end when it is
    said after them."""
    text = _MANNER_OF_STEPS.sub("", text)
    return _ENDS_UP_IN.sub(lambda m: "" if counts_steps(text[: m.start()]) else m.group(0), text)


def without_stop(text: str) -> str:
    """``text`` without "..., then stop" after counted steps (unchanged without a count)."""
    return _STOP_THEN.sub("", text) if counts_steps(text) else text


def _one_way(match: re.Match[str]) -> str:
    """What :data:`_WAY_SAID_TWICE` matched, without its first word if it says the way the
    second does."""
    first, second = match.group("first"), match.group("second")
    if first != second and lx.HEADING[first] == lx.HEADING[second]:
        return ""
    return match.group(0)
