""" "... and come back": a visit, then back to where the robot started.

"Go to the red room and come back" names one room, but means two: the red room, then the
room the robot is in *now*. A model trained on sentences cannot know which room that is
(it depends on the world's current state), and one taught "and come back" as "the start
room" learns the colour of the start room of the worlds it was taught in, then reports
"already true: nothing to do". So, like rooms named by their contents
(:mod:`draggn.grounding.references`), the reader takes such an ending off the command
before grounding, and :func:`come_back_step` adds the return afterwards as a step of its
own, ``agentInRoom(start)``, after the goal: the robot reaches the red room, then the start
room, with any model (a paper-space one has no temporal units).

An ending names no room of its own ("and come back", "then return here", "and go back to
where you started"); "... and come back to the green room" names one and is left to the
model, as the paper's data labels it. After movements the return is the way back: "go up two
steps and come back" means the start cell, not the start room, so the movements are walked
again backwards, each the other way (:func:`come_back_steps`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from draggn.constants import Color
from draggn.grounding.references import robots_room_color
from draggn.language import lexicon as lx
from draggn.language.anchors import phrase_alternation
from draggn.language.schema import CallableUnit, Step, UnitKind, room_descriptor
from draggn.language.spelling import Correction
from draggn.world.state import State

#: words that may join a return to what comes before ("..., and then come back", "and ,
#: after that , come back"): a joining word or mark, a word of what comes next, or both
_JOINS = ((), ("and",), (",",), (",", "and"), ("and", ","))
_NEXTS = (
    (), ("then",), ("after",), ("after", "that"), ("after", "that", ","), ("afterwards",),
    ("afterwards", ","), ("finally",), ("and", "then"),
)  # fmt: skip
_CONNECTORS = tuple((*join, *after) for join in _JOINS for after in _NEXTS if join or after)
#: marks that may end a command after the return ("and come back .")
TRAILING_MARKS = frozenset({".", ",", "!", "?"})


def _endings() -> tuple[tuple[str, ...], ...]:
    """Every return ending as tokens, longest first so the longest one matches."""
    found: set[tuple[str, ...]] = set()
    phrases = [*lx.COME_BACK, *lx.BACK_AGAIN]
    # "come right back", "and straight back", "come back up here", "and then come back over"
    phrases += [
        p.replace(" back", f" {way} back") for p in phrases for way in ("right", "straight")
    ] + [p.replace(" back", f" back {way}") for p in phrases for way in ("up", "down", "over")]
    for phrase in dict.fromkeys(phrases):
        words = tuple(phrase.split(" "))
        # "then come back" and "then come back here" alike: "here" is where it started
        here = words if words[-1] in ("here", "me") else (*words, "here")
        found |= {words, (",", *words), here, (",", *here)}
    said = [f"{verb} {place}".strip() for verb in lx.RETURN_VERBS for place in lx.START_PLACES]
    for phrase in dict.fromkeys([*lx.BACK_TO_START, *said, *lx.GOING_HOME]):
        for connector in _CONNECTORS:
            found.add((*connector, *phrase.split(" ")))
    return tuple(sorted(found, key=lambda words: (-len(words), words)))


RETURN_ENDINGS = _endings()
#: the endings by length, longest first: a command's last words are looked up, not compared
#: with each of the endings in turn (there are over a thousand)
_ENDINGS_BY_LENGTH = {
    length: frozenset(e for e in RETURN_ENDINGS if len(e) == length)
    for length in sorted({len(e) for e in RETURN_ENDINGS}, reverse=True)
}


@dataclass(frozen=True)
class Return:
    """A return ending taken off a command: what was typed, and the room it means."""

    typed: str
    start: Color

    def correction(self, read_as: str | None = None) -> Correction:
        """The return reported: "then back to the C room", or ``read_as``."""
        return Correction(self.typed, read_as or f"then back to the {self.start.value} room")


def split_return(tokens: Sequence[str], state: State) -> tuple[list[str], Return] | None:
    """``tokens`` without a return ending, and the return; ``None`` if there is none, or if
    the robot does not stand in a room that its colour alone names."""
    words = list(tokens)
    while words and words[-1] in TRAILING_MARKS:
        words.pop()
    ending = _ending_said_when(words) or _ending(words)
    if ending is None or len(words) == len(ending):
        return None
    start = robots_room_color(state)
    if start is None:
        return None
    kept = words[: -len(ending)]
    return kept, Return(" ".join(token for token in ending if token != ","), start)


#: words after a return that only say when ("... and come back after", "... and come back
#: when you're done"): the return is the same, and "after" would sway the model's reading
_WHEN_DONE = (
    ("when", "you're", "done"), ("when", "you", "are", "done"), ("when", "youre", "done"),
    ("when", "you're", "finished"), ("when", "done"), ("when", "finished"), ("after", "that"),
    ("afterwards",), ("afterward",), ("after",), ("later",),
)  # fmt: skip


def _ending_said_when(words: Sequence[str]) -> tuple[str, ...] | None:
    """The return ending that ends ``words`` with one of :data:`_WHEN_DONE` after it, the two
    together; ``None`` where none does."""
    when = next((t for t in _WHEN_DONE if tuple(words[-len(t) :]) == t), None)
    ending = _ending(words[: -len(when)]) if when else None
    return (*ending, *when) if ending and when else None


def _ending(words: Sequence[str]) -> tuple[str, ...] | None:
    """The return ending that ends ``words``, the longest; ``None`` where none does."""
    return next(
        (
            tuple(words[-length:])
            for length, endings in _ENDINGS_BY_LENGTH.items()
            if length <= len(words) and tuple(words[-length:]) in endings
        ),
        None,
    ) or _bare_return(words)


#: an errand that says only which block to get before the return, no room: "go get the
#: basket and come back", "fetch the chair and come right back" (the block comes back too)
_FETCHED = re.compile(
    r"^(?:(?:go|come|just|please|now|and|then|run|quickly) )*"
    r"(?:get|fetch|grab|bring|collect|pick up|retrieve) (?:the|that|this|my|our) "
    rf"(?P<block>(?:[a-z]+ )?(?:{phrase_alternation(lx.BLOCK_WORDS)}))$"
)


def fetched_back(kept: Sequence[str], comes_back: Return) -> list[str] | None:
    """The words before a return as an errand to the room returned to, where they only say
    which block to fetch ("go get the basket" -> "bring the basket to the blue room");
    ``None`` for any other words."""
    match = _FETCHED.match(" ".join(kept))
    if match is None:
        return None
    return f"bring the {match['block']} to the {comes_back.start.value} room".split(" ")


#: a return said with nothing joining it, as a hurried user types it right after the room
#: of the errand: "get chair put in yellow room come back"
_BARE_RETURNS = (("come", "back", "here"), ("come", "back"))


def _bare_return(words: Sequence[str]) -> tuple[str, ...] | None:
    """The return that ends ``words`` with nothing joining it, where a room's name comes just
    before it; ``None`` otherwise."""
    for ending in _BARE_RETURNS:
        before = words[: -len(ending)]
        if tuple(words[-len(ending) :]) == ending and before and before[-1] == "room":
            return ending
    return None


def come_back_steps(steps: Sequence[Step], start: Color) -> tuple[Step, ...] | None:
    """The steps that bring the robot back after ``steps``: ``agentInRoom(start)`` after a
    goal; after movements only, the movements backwards, each the other way ("go south 2 ,
    then east 1 , and come back" ends with west 1, then north 2); ``None`` after
    movements that follow a goal, where the way back could be to the start room or to
    where the goal left the robot."""
    if steps[-1].kind is UnitKind.GOAL:
        return (Step(CallableUnit.AGENT_IN_ROOM, (room_descriptor(start),)),)
    if any(step.kind is UnitKind.GOAL for step in steps):
        return None
    return tuple(Step(_OPPOSITE[step.unit], step.arguments) for step in reversed(steps))


#: each movement unit's opposite
_OPPOSITE = {
    CallableUnit.GO_UP: CallableUnit.GO_DOWN,
    CallableUnit.GO_DOWN: CallableUnit.GO_UP,
    CallableUnit.GO_LEFT: CallableUnit.GO_RIGHT,
    CallableUnit.GO_RIGHT: CallableUnit.GO_LEFT,
}
