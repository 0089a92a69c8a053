"""Rooms and blocks called by the names the world gives them: "go to room1", "mv block0 rm2".

People who have read a world file (or the map the CLI prints, which lists "room0 = red")
type its names: "rm0 pls", "mv backpack rm4". No sentence of the corpus says them, so a model
reads "room 1" as some room and "block 0" as nothing. The reader rewrites such a name into
what it names in the current world, as :mod:`draggn.grounding.positions` does a room named by
its place: "room 1" is "the green room", "block 0" "the red basket", each reported. A name
the world does not have ("room 7") is left as it is. "Room" before a count of steps is no
name ("the room 2 steps to the left"), nor before a way along ("the room two to the
left of the magenta one").

Typed that tersely, a room just after the block to move leaves out "to" ("mv block0 room1"):
it is put back, so the room reads as where the block goes.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.grounding.positions import sub_in_turn
from draggn.language.anchors import STEP_NOUN_FORMS
from draggn.language.lexicon import ROOM_NAMES, SHAPE_NAMES
from draggn.language.normalize import phrase_alternation
from draggn.language.spelling import Correction
from draggn.world.state import State

_BLOCK_KINDS = ("block", "object")
_NAME = re.compile(
    rf"(?<!\S)(?:the )?(?P<kind>{phrase_alternation(ROOM_NAMES - {'rooms'})}|block|object)"
    rf" (?P<index>\d+)(?!\S)(?! (?:{phrase_alternation(STEP_NOUN_FORMS)})\b)"
    r"(?! (?:rooms? )?(?:to|on) the (?:left|right)\b| (?:rooms? )?(?:over|up|down|along)\b)"
    # a count of doors or rooms: "the room 2 doors away"
    r"(?! (?:doors?|doorways?|rooms?) away\b)"
)


#: a goal written as the state wanted, as engineers write it: "set goal : agent0 in room1 ,
#: block0 in room2", "execute : agent0 -> room0" (the arrow read as "to"), "target
#: configuration : agent0 inside the green room"
_FRAME = re.compile(
    r"^(?:set (?:the )?|the )?(?:goal(?: state)?|target(?: configuration| state)?"
    r"|execute(?: plan)?|objective|task|plan|command)(?: is)? , "
)
_CLAUSE_START = r"(?:(?<=^)|(?<=, )|(?<=and )|(?<=\. ))"
_AGENT = r"(?:the )?(?:agent|robot)(?: 0)?"
_IN = r"(?:is )?(?:in|inside|into|to|at)"
_AGENT_IN = re.compile(rf"{_CLAUSE_START}{_AGENT} {_IN} ")
_BLOCK_IN = re.compile(rf"{_CLAUSE_START}(?P<block>(?:block|object) \d+) {_IN} ")
#: what is left free: "agent final position unconstrained"
_FREE = re.compile(
    rf"(?:^|, |and ){_AGENT}(?:'s)? final position(?: is)? "
    r"(?:unconstrained|free|any|anywhere|irrelevant|does not matter|doesn't matter)(?= ,| \.|$)"
)
#: the robot named as "the agent" after a verb: "navigate the agent to the green region";
#: not a subject beside a block ("robot and basket ...": both are meant)
_AGENT_NAMED = re.compile(rf"(?<= ){_AGENT}(?= )(?! and\b)")


def as_requests(words: Sequence[str]) -> list[str]:
    """``words`` with a goal written as the state wanted read as the request for it: "set goal
    : agent0 in room1 , block0 in room2" is "go to room 1 , put block 0 in room 2" (whose
    names :func:`resolve_identifiers` then reads); "the agent" after a verb is the robot,
    which "navigate to" says already."""
    text = " ".join(words)
    text = _FREE.sub("", _FRAME.sub("", text))
    stated = _AGENT_IN.sub("go to ", text)
    stated = _BLOCK_IN.sub(lambda m: f"put {m.group('block')} in ", stated)
    if stated != text:
        stated = _robot_last(stated)
    return _AGENT_NAMED.sub("", " " + stated).strip().split()


def _robot_last(text: str) -> str:
    """A state's parts as requests, the robot's own last: "agent0 in room0 , block1 in room3"
    holds at the end only if the robot goes to room0 after pushing block1."""
    parts = re.split(r" (?:,|and|;) ", text)
    if not all(p.startswith(("go to ", "put ")) for p in parts):
        return text
    ordered = sorted(parts, key=lambda part: part.startswith("go to "))
    return " , ".join(ordered)


def resolve_identifiers(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with "room N" and "block N" rewritten as the room or block of that name in
    ``state``, and the rewrites made; a goal written as a state is read as its request first
    (:func:`as_requests`)."""
    rewrites: list[Correction] = []
    asked = as_requests(words)
    if asked != list(words):
        rewrites.append(Correction(" ".join(words), " ".join(asked)))
        words = asked

    def rewrite(match: re.Match[str], text: str) -> str:
        meant = _named(match, state)
        if meant is None:
            return match.group(0)
        before = text[: match.start()].split()
        if match.group("kind") not in _BLOCK_KINDS and before and before[-1] in SHAPE_NAMES:
            meant = f"to {meant}"  # "mv backpack rm4": where the backpack goes
        rewrites.append(Correction(match.group(0), meant))
        return meant

    text = sub_in_turn(_NAME, " ".join(words), rewrite)
    return (text.split(), rewrites) if rewrites else (list(words), [])


def _named(match: re.Match[str], state: State) -> str | None:
    """What "room N" or "block N" names in ``state``: "the green room", "the red basket"."""
    index = int(match.group("index"))
    if match.group("kind") in _BLOCK_KINDS:
        block = next((b for b in state.blocks if b.name == f"block{index}"), None)
        return None if block is None else f"the {block.describe()}"
    room = next((r for r in state.layout.rooms if r.name == f"room{index}"), None)
    return None if room is None else f"the {room.color.value} room"
