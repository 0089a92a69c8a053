"""What people say around a movement's way and count that asks for nothing more.

A coach shouts "straight down, three steps south, and hold it there!", a guide says "four
steps west, big strides, and you're in green", someone "heads south until you reach the red
room". Read word by word, "down" and "south" are two movements, "hold it there" and "you're
in green" a goal, "until you reach" a count the model never saw. Here:

- one way said twice ("down south", "down , three steps south", "down 3 squares . south")
  is one way; the same word twice ("up up") still counts steps (:func:`said_once`); a way's
  count on the next line goes with it ("then south / two steps": :func:`count_joined`);
- a way kept to until a room is reached is going to that room (:func:`until_a_room`);
- a compass bearing is its way ("bearing 180": :func:`bearings_said`), and a dancer's counts
  keep time and ask for nothing ("and a five, six, seven, eight", "on the one":
  :func:`without_beats`);
- how the steps are taken ("three hard steps", ", big strides ,") goes, and so does where
  counted steps end, said after them ("..., and you're in green": the steps say it) and
  stopping there ("..., then stop": :func:`without_manner_and_end`, :func:`without_stop`).

The text is the reader's: a leading space, clause marks as words, numbers as digits.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.anchors import STEP_NOUN_FORMS, WAYS
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS

_STEP_NOUNS = phrase_alternation(STEP_NOUN_FORMS)

#: a count of steps: "3 steps", "1 space"
_COUNTED = re.compile(rf"\b\d+ (?:{_STEP_NOUNS})\b")
#: one way said twice in two words, or around a count
_WAY_SAID_TWICE = re.compile(
    rf"(?<= )(?:straight )?(?P<first>{WAYS})(?: to me| here| over here)?(?: ,)? "
    rf"(?=(?:\d+ (?:{_STEP_NOUNS}) )?(?P<second>{WAYS})(?= |$))"
)
#: ... or said again after its count, alone: "go down 3 squares . south"
_WAY_SAID_AGAIN = re.compile(
    rf"(?<= )(?P<first>{WAYS}) (?P<count>\d+ (?:{_STEP_NOUNS})) (?:,|\.) "
    rf"(?P<second>{WAYS})(?= ,| \.|$)"
)
#: a way to keep to until a room is reached (the steps it takes are the room's to say)
_WAY_UNTIL_ROOM = re.compile(
    r"(?<= )(?:up|down|north|south|east|west|left|right|straight|forward|onward|on)"
    r"(?: (?:and )?(?:up|down|north|south|east|west|left|right))? (?:until|till|til|untill)"
    r" (?:you|u|it) (?:reach|get to|get into|are in|arrive in|arrive at|come to|enter|hit|end"
    rf" up in|find yourself in) (?=(?:the )?(?:{COLORS})\b)"
)
#: where counted steps end, said after them ("without a count, "go west and you're in
#: green" names the goal)
_ENDS_UP_IN = re.compile(
    r"(?: ,)? (?:and|then|and then) (?:you're|you are|you'll be|you will be|you'll end up"
    r"|you end up|that puts you|that'll put you) (?:in|at|inside)\b[^,.]*?(?= ,| \.|$)"
)
#: ... or the room they lead into, said right after their way: "four paces west into the green
#: room" is four paces (the room only says where they end)
_COUNTED_INTO_ROOM = re.compile(
    rf"(?<= )(?P<steps>\d+ (?:{_STEP_NOUNS}) (?:{WAYS})) (?:into|in to|to) the (?:{COLORS}) room"
    r"(?= ,| \.| and| then|$)"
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


#: a compass bearing in degrees: "bearing 180", "heading 2 7 0", "set your compass to 090"
_BEARING = re.compile(
    r"(?<= )(?:(?:follow|take|on|at|with|a) )?(?:(?:compass )?(?:bearing|heading|course|azimuth)"
    r"(?: of)?|set your compass to) (?P<degrees>\d \d \d|\d{1,3})(?: degrees?)?(?= |$)"
)
_NEXT_BEARING = re.compile(
    r"(?:(?<=then )|(?<=, )|(?<= on ))(?:bearing )?(?P<degrees>\d{1,3})"
    r"(?= ,| \.|$| for\b| then\b| (?:steps?|paces?)\b)"
)
#: the way of each bearing a robot can take, and of those between two ways (refused as
#: diagonal steps are: the order of the two is the user's to say)
_BEARING_WAYS = {
    0: "north", 90: "east", 180: "south", 270: "west",
    45: "northeast", 135: "southeast", 225: "southwest", 315: "northwest",
}  # fmt: skip


def bearings_said(text: str) -> str:
    """``text`` with compass bearings as ways ("bearing 180" is south; a bearing between
    two ways is that diagonal, which the robot refuses; one of no such angle stays as typed).
    Compass letters after a count ("3 steps S") are the normaliser's to read."""
    said = _BEARING.sub(_bearing_way, text)
    if said != text:  # a list of bearings goes on without the word: "..., then 090 , ..."
        said = _NEXT_BEARING.sub(_bearing_way, said)
    return said


def _bearing_way(match: re.Match[str]) -> str:
    degrees = int(match.group("degrees").replace(" ", "")) % 360
    return _BEARING_WAYS.get(degrees, match.group(0))


#: a dancer's counts, which keep time and ask for nothing: the count-in ("and a 5 , 6 , 7 ,
#: 8"), the beat a step falls on ("on the 1 , step south", "east on 2"), the beats held ("3
#: and 4 , freeze"); a count of beats is a count of steps ("south for 2 counts")
_COUNT_IN = re.compile(
    r"(?<= )(?:and )?(?:a )?5 ,? 6 ,? 7 ,? 8(?: ,| \.)?(?= |$)"
    # ... and a routine named by its count, as a heading: "eight-count combo : ..."
    rf"|^ \d+ count (?!(?:{WAYS})\b)[a-z]+ (?:,|\.)(?= )"
)
_ON_THE_BEAT = re.compile(r"(?:(?<=^ )|(?<= , )|(?<= \. ))on (?:the )?\d+ ,(?= )")
_WAY_ON_THE_BEAT = re.compile(rf"(?<= )(?P<way>{WAYS}) on (?:the )?\d+(?= ,| \.|$)")
_BEATS_HELD = re.compile(
    r"(?<= )\d+ and \d+ ,? (?:freeze|hold|pause|rest|stop|hold it|pose)(?= ,| \.|$)"
    r"|(?<= )(?:, )?(?:then |and )?(?:rest|hold|freeze|pause) for \d+ (?:through|to|till)"
    r" \d+(?= ,| \.|$)"
)
_BEATS = re.compile(
    rf"(?<= for )(?P<n>\d+) (?:counts?|beats?)(?= |$)"
    rf"|(?<= )(?P<m>\d+) (?:counts?|beats?)(?= (?:{WAYS})\b)"
)


#: steps counted aloud, one way: "let's count our steps : 1 step south , 2 steps south , 3
#: steps south" is three steps in all (read so only where the text says it counts; number
#: words are digits here, as everywhere in the reader's rephrasing)
_COUNTED_ALOUD = re.compile(
    rf"(?<= )1 steps? (?P<way>{WAYS})(?P<more>(?: ,? (?:and )?\d+ steps (?P=way))+)"
    r"(?= ,| \.|$)"
)


def _counted_aloud(match: re.Match[str]) -> str:
    counts = [int(n) for n in re.findall(r"\d+", match.group("more"))]
    if counts != list(range(2, len(counts) + 2)):
        return match.group(0)  # "1 step south , 3 steps south": steps, not a count
    return f"{counts[-1]} steps {match.group('way')}"


def without_beats(text: str) -> str:
    """``text`` without a dancer's counts, and its beats counted as steps; steps counted
    aloud are the last count."""
    if " count" in text:
        text = _COUNTED_ALOUD.sub(_counted_aloud, text)
    text = _BEATS_HELD.sub("", _ON_THE_BEAT.sub("", _COUNT_IN.sub("", text)))
    text = _WAY_ON_THE_BEAT.sub(lambda m: m.group("way"), text)
    return _BEATS.sub(_as_steps, text)


def _as_steps(match: re.Match[str]) -> str:
    n = match.group("n") or match.group("m")
    return f"{n} {'step' if n == '1' else 'steps'}"


#: a way, then its count on the next line: "then south / two steps , ..." (a poem's lines)
_COUNT_ON_NEXT_LINE = re.compile(
    rf"(?<= )(?<!\d )(?<!steps )(?<!step )(?P<way>{WAYS}) \. (?P<count>\d+ (?:{_STEP_NOUNS}))"
    r"(?= ,| \.|$)"
)


def count_joined(text: str) -> str:
    """``text`` with a way's count said on the next line put with it ("south . 2 steps" ->
    "south 2 steps")."""
    return _COUNT_ON_NEXT_LINE.sub(lambda m: f"{m.group('way')} {m.group('count')}", text)


def counts_steps(text: str) -> bool:
    """Whether ``text`` counts steps somewhere ("3 steps")."""
    return _COUNTED.search(text) is not None


def said_once(text: str) -> str:
    """``text`` with a way said twice in a row said once ("down south" -> "south", "down 3
    squares . south" -> "down 3 squares")."""
    text = _WAY_SAID_TWICE.sub(lambda m: "" if _same_way(m) else m.group(0), text)
    return _WAY_SAID_AGAIN.sub(
        lambda m: f"{m.group('first')} {m.group('count')}" if _same_way(m) else m.group(0), text
    )


def until_a_room(text: str) -> str:
    """``text`` with "south until you reach the red room" as "to the red room"."""
    return _WAY_UNTIL_ROOM.sub("to ", text)


def without_manner_and_end(text: str) -> str:
    """``text`` without how steps are taken, and without where counted steps end when it is
    said after them."""
    text = _COUNTED_INTO_ROOM.sub(r"\g<steps>", _MANNER_OF_STEPS.sub("", text))
    return _ENDS_UP_IN.sub(lambda m: "" if counts_steps(text[: m.start()]) else m.group(0), text)


def without_stop(text: str) -> str:
    """``text`` without "..., then stop" after counted steps (unchanged without a count)."""
    return _STOP_THEN.sub("", text) if counts_steps(text) else text


def _same_way(match: re.Match[str]) -> bool:
    """Whether a match's ``first`` and ``second`` ways are two words for one way ("down",
    "south"); the same word twice counts steps."""
    first, second = match.group("first"), match.group("second")
    return first != second and lx.HEADING[first] == lx.HEADING[second]
