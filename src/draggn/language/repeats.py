"""Movements said again, scaled or undone, spelled out as the movements they ask for.

People do not say every step: "go south , then twice more", "three steps west , then the
same again", "two steps south , and double it", "south 4 , then half as many west", "step
east then step back , and do that whole dance twice", "go east , then undo that". Read word
by word, the models see one movement and words they do not know, and the robot goes too
short. :func:`said_in_full` writes each as the movement it stands for, from the movements
before it in the text; where there is none it leaves the words as typed, for the models to
refuse or ask about. It reads a user's command, within
:func:`~draggn.language.rephrasing.without_wrappers` (the text has a leading space, number
words are digits, clause marks are words of their own).
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.anchors import COUNTED_WAY, WAYS

#: what joins a repetition to the movement before it
_JOINED = r"(?: ,| and| then| \.)+"
#: the last movement said once more: "walk south twice and then one more time", "go west 1
#: step , then do it again", "three steps west , then the same again", "a step down and
#: then another 1" ("another step" is one step that way)
_AGAIN = re.compile(
    rf"{_JOINED}(?: (?:do|go|repeat) (?:it|that|the same(?: thing)?)| the same(?: thing)?)?"
    r" (?:1 more time|1 time more|once more|1 more|again|another(?: 1)?(?: (?P<one>step)| time)?)"
    r"(?: after(?: that)?| too| as well| after it)?(?= ,| \.|$)"
)
#: the last movement said more times: "go south , then twice more", "and 3 more times"
_MORE_TIMES = re.compile(
    rf"{_JOINED}(?: (?:do it|do that|repeat it|repeat that|go))?"
    r" (?P<count>\d+|twice|thrice) (?:more(?: times?)?|times? more)(?= ,| \.|$)"
)
_MULTIPLE = {"twice": 2, "thrice": 3}
#: "again" after a movement that says its way: "west , west again" is one step more
_WAY_AGAIN = re.compile(rf"(?<= )(?P<moved>{COUNTED_WAY}) again(?= ,| \.|$)")
#: "1 more west": one step more that way
_MORE_THAT_WAY = re.compile(rf"(?<= )(?P<count>\d+) more (?=(?:steps? )?(?:{WAYS})\b)")
#: why it is said again, which asks for nothing: "and once more for luck"
_FOR_NOTHING = re.compile(
    r" (?:for luck|for good luck|for good measure|for fun|just because)(?= ,| \.|$)"
)
#: the last count doubled: "go 2 steps south ... no wait , double that", "and double it"
_DOUBLED = re.compile(
    rf"{_JOINED}(?: (?:no|wait|actually|sorry|,))* (?:double that|double it|make it double"
    r"|twice that(?: many)?|twice as many)(?= ,| \.|$)"
)
#: a count said as a share of the one before: "south 4 , then half as many west"
_SCALED = re.compile(
    rf"(?<= )(?P<share>half|twice|double|3 times) as many(?: steps)? (?P<way>{WAYS})(?= ,| \.|$)"
)
_SHARES = {"half": 0.5, "twice": 2.0, "double": 2.0, "3 times": 3.0}
#: everything said before, done again: "south 2 , then repeat the whole thing", "step east
#: then step back , and do that whole dance twice"
_WHOLE_AGAIN = re.compile(
    rf"{_JOINED} (?:repeat (?:the whole thing|everything|all of (?:that|it)|all that|it all)"
    r"|do (?:the whole thing|everything|all of (?:that|it)|all that|it all|that whole \w+"
    r"|the whole \w+)(?: all)? (?P<times>again|twice|thrice|\d+ times))(?= ,| \.|$)"
)
#: a way said as the opposite of another: "go the opposite of north , 2 steps"
_OPPOSITE_OF = re.compile(
    rf"(?<= )(?:the )?(?:opposite|reverse) (?:of|to|from) (?P<way>{WAYS})(?: way| direction)?"
    r"(?= |$)"
)
#: the way opposite the last movement's: "go west 1 , then the other way 1", "go south 2
#: then reverse 1"
_OTHER_WAY = re.compile(
    r"(?<= )(?:(?:go |move |walk |step )?(?:the )?(?:other|opposite|reverse) (?:way|direction)"
    r"|reverse(?= \d| ,| \.|$))(?= |$)"
)
#: the last movement undone: "go east , then undo that by going back the same way"
_UNDONE = re.compile(
    rf"{_JOINED} (?:undo (?:that|it|the last (?:step|move|1))|take (?:that|it) back)"
    rf"(?: by (?:going|coming|walking|stepping) back(?: the same way| (?:{WAYS}))?)?"
    r"(?= ,| \.|$)"
)


def said_in_full(text: str) -> str:
    """``text`` with its movements said again, scaled or undone written out (module docs)."""
    text = _FOR_NOTHING.sub("", text)
    text = _WAY_AGAIN.sub(lambda m: m.group("moved"), text)
    text = _MORE_THAT_WAY.sub(lambda m: f"{m.group('count')} ", text)
    text = _WHOLE_AGAIN.sub(lambda m: _all_again(m, text), text)
    text = _UNDONE.sub(lambda m: _undone(m, text), text)
    text = _OPPOSITE_OF.sub(lambda m: _opposite(m.group("way")) or m.group(0), text)
    text = _OTHER_WAY.sub(lambda m: _other_way(m, text), text)
    text = _MORE_TIMES.sub(lambda m: _more_times(m, text), text)
    text = _AGAIN.sub(lambda m: _more_times(m, text), text)
    text = _SCALED.sub(lambda m: _scaled(m, text), text)
    if (doubled := _DOUBLED.search(text)) is not None:
        text = _doubled(doubled, text) + text[doubled.end() :]
    return text


def last_movement(before: str) -> tuple[str, int] | None:
    """The way and the steps of one doing of the last movement in ``before``: "south 2
    times" was two doings of one step, "west 2 steps" one of two; ``None`` if none."""
    words = before.split()
    ways = [i for i, word in enumerate(words) if word in lx.HEADING]
    if not ways:
        return None
    way = ways[-1]
    near = words[max(0, way - 3) : way + 3]
    counts = [word for word in near if word.isdigit()]
    times = "times" in near or "time" in near
    return words[way], 1 if times or not counts else int(counts[-1])


def _more_times(match: re.Match[str], text: str) -> str:
    """What :data:`_AGAIN` and :data:`_MORE_TIMES` stand for: the movement before said again,
    as many more times as they say; as typed if no movement comes before."""
    movement = last_movement(text[: match.start()])
    if movement is None:
        return match.group(0)
    said = match.groupdict().get("count")
    times = 1 if said is None else _MULTIPLE.get(said) or int(said)
    way, steps = movement
    if match.groupdict().get("one"):
        steps = 1
    return f" , then {way} {steps * times}"


def _undone(match: re.Match[str], text: str) -> str:
    """The last movement before the match, the other way: "go east 2 , then undo that" goes
    back west 2; as typed if no movement comes before."""
    movement = last_movement(text[: match.start()])
    if movement is None:
        return match.group(0)
    way, steps = movement
    direction = lx.HEADING[way].direction
    if direction is None:
        return match.group(0)
    return f" , then {direction.opposite.name.lower()} {steps}"


def _opposite(way: str) -> str | None:
    """The compass word of the way opposite ``way`` ("south" for "up")."""
    direction = lx.HEADING[way].direction
    return None if direction is None else direction.opposite.name.lower()


def _other_way(match: re.Match[str], text: str) -> str:
    """The way opposite the last movement's before the match; as typed if there is none."""
    movement = last_movement(text[: match.start()])
    way = None if movement is None else _opposite(movement[0])
    return match.group(0) if way is None else f"go {way}"


def _all_again(match: re.Match[str], text: str) -> str:
    """Everything before the match said again, as many times more as it says ("twice" is
    once more): only where what came before is movements alone, no room or block."""
    before = text[: match.start()].strip()
    words = before.split()
    movements = any(w in lx.HEADING or w in ("back", "forward") for w in words)
    if not movements or lx.COLOR_NAMES.keys() & set(words) or lx.SHAPE_NAMES.keys() & set(words):
        return match.group(0)
    said = match.group("times") or "again"  # "repeat the whole thing": once more
    times = {"again": 2, "twice": 2, "thrice": 3}.get(said) or int(said.split()[0])
    return "".join(f" , then {before}" for _ in range(times - 1))


def _scaled(match: re.Match[str], text: str) -> str:
    """ "south 4 , then half as many west" is "west 2": the last count before scaled, where
    it makes a whole number of steps; as typed otherwise."""
    counts = [int(w) for w in text[: match.start()].split() if w.isdigit()]
    steps = counts[-1] * _SHARES[match.group("share")] if counts else 0.5
    if steps < 1 or steps != int(steps):
        return match.group(0)
    return f"{match.group('way')} {int(steps)}"


def _doubled(match: re.Match[str], text: str) -> str:
    """ "go 2 steps south , no wait , double that" is "go 4 steps south": the last count
    before it doubled; as typed if none."""
    before = text[: match.start()].split()
    counts = [i for i, word in enumerate(before) if word.isdigit()]
    if not counts:
        return match.group(0)
    before[counts[-1]] = str(2 * int(before[counts[-1]]))
    return " " + " ".join(before)
