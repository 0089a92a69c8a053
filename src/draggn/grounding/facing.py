"""Ways said from where the robot faces: "go forward two steps", "walk straight ahead three
steps", "step back once", "turn around and take one step forward".

The robot faces a way (the example worlds start it facing south), and someone watching it
says "forward" for that way and "back" for the way behind it, "in front of you" and "behind
you" for the places that way. No model can know which way the
robot faces, so the reader puts the compass word in their place, in the world as it is:
forward is the way the robot faces, back the way behind it. "Turn around" turns that about;
a compass way said on the way ("go west 2 steps , then 1 step forward") is the way the robot
faces from then on (not one said after "sidestep": "sidestep to your right , then step
forward" steps east, then on the way it faced). Each is reported like a spelling correction.

"Back" is a way only where it counts steps: after a step noun ("1 step back", "two paces
back"), or after a verb of moving with a count after it ("go back 2 steps", "step back
once"). "Go back to the red room", "and then come back", "one step back down" are returns,
read elsewhere. "Forward" or "straight" before where to go ("go straight to the green room")
says no way.

"Turn left" and "turn right" are left to the models, with a command that says them, or a way
to face, or a way right after "forward": in the crowd's commands they are one step that way
on the map ("turn right and move forward one space" is one step east, "face east and make one
move forward", "take one step forward going north"), which the models learned from them.
"Turn around" alone asks for nothing the robot can do (:func:`turn_problem`): it turns only
by moving.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.constants import Direction
from draggn.language.anchors import STEP_NOUN_FORMS
from draggn.language.lexicon import HEADING, MOVEMENT_VERBS
from draggn.language.spelling import Correction
from draggn.world.state import State

_FORWARD = frozenset({"forward", "forwards", "ahead", "onward", "onwards", "straight"})
_BACKWARD = frozenset({"backward", "backwards", "back"})
#: words after which "forward" goes somewhere rather than a way: "go straight to green"
_TOWARDS = frozenset({"to", "into", "for", "towards", "toward", "through", "back"})
_MOVING = MOVEMENT_VERBS | {"stride", "roll"}
_COUNTED = frozenset({"once", "twice", "thrice", "1", "2", "3", "4", "5", "6", "7", "8", "9"})
_HEADING_WORDS = frozenset(HEADING)
_TURN_AROUND = re.compile(
    r"\b(?:turn (?:a)?round|do an? (?:about face|180|u turn|u-turn)|about face|turn 180"
    r"(?: degrees)?)(?: ,| and| then| and then)*(?: |$)"
)
_STRAIGHT_ON = re.compile(r"\bstraight (?:ahead|on)\b")
#: a place said from the robot's face: "the room in front of you", "the room behind you"
_BEFORE_YOU = re.compile(r"\b(?P<side>in front of|ahead of|behind) (?=you\b|yourself\b)")
#: a turn to a side or a way to face, said with "forward": "face east and move forward", "turn
#: yourself right and move one square forward"
_TURN_OR_FACE = re.compile(r"\b(?:face|faces|facing|faced|turn(?! (?:a)?round\b))\b")
#: a "turn around" as one word, kept where it stands so the reading knows where it turned
_TURN = "\0turn"
_WAYS = _FORWARD | _BACKWARD
#: a step to a side without turning to it: "sidestep to your right once, then ... forward"
_SIDESTEPS = frozenset({"sidestep", "sidesteps", "strafe", "sidestepping"})
_CLAUSE_ENDS = frozenset({"", ",", ".", "and", "then"})


def resolve_facing(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with "forward", "ahead" and "back" said as ways read as compass ways, from
    where the robot faces (module docs), and "turn around" read into them."""
    if not _WAYS.intersection(words) and not {"front", "behind"}.intersection(words):
        return list(words), []
    text = _STRAIGHT_ON.sub("ahead", " ".join(words))
    faced = _BEFORE_YOU.search(text)
    if faced is not None:  # "the room in front of you" is the room south of it, facing south
        facing = state.agent.direction
        toward = (facing.opposite if faced.group("side") == "behind" else facing).name.lower()
        said = Correction(faced.group(0).strip(), f"{toward} of")
        placed, rewrites = resolve_facing(_BEFORE_YOU.sub(f"{toward} of ", text, 1).split(), state)
        return placed, [said, *rewrites]
    if _TURN_OR_FACE.search(text):  # "turn right and move forward 1 space": the models' own
        return list(words), []
    turned = _TURN_AROUND.search(text)
    tokens = _TURN_AROUND.sub(f"{_TURN} ", text).split()
    facing = state.agent.direction
    read: list[str] = []
    rewrites = [Correction(turned.group(0).strip(), "")] if turned else []
    for index, word in enumerate(tokens):
        if word == _TURN:  # "turn around": the robot faces the other way from here on
            facing = facing.opposite
            continue
        previous = read[-1] if read else ""
        following = tokens[index + 1] if index + 1 < len(tokens) else ""
        sidestep = _SIDESTEPS.intersection(tokens[max(0, index - 3) : index])
        if word in HEADING and not sidestep:  # ("sidestep to your right": no turn)
            facing = HEADING[word].direction or facing
        said_after = _HEADING_WORDS.intersection(tokens[index + 1 : index + 3])  # "going north"
        way = None if said_after else _way(word, previous, following, facing)
        if way is not None:
            rewrites.append(Correction(word, way))
        read.append(way or word)
    return read, rewrites


def _way(word: str, previous: str, following: str, facing: Direction) -> str | None:
    """The compass way ``word`` says where it stands, or ``None`` where it says none."""
    ahead, behind = facing.name.lower(), facing.opposite.name.lower()
    ends = following in _CLAUSE_ENDS
    if word == "straight":  # "walk straight 3 steps", not "go straight to green"
        return ahead if ends or following in _COUNTED or following in STEP_NOUN_FORMS else None
    if word in _FORWARD:
        return None if following in _TOWARDS else ahead
    if word in ("backward", "backwards"):
        return None if following in _TOWARDS else behind
    if word != "back":
        return None
    counted = previous in STEP_NOUN_FORMS or previous in _COUNTED  # "1 step back", "twice back"
    moved = previous in _MOVING and (following in _COUNTED or following in STEP_NOUN_FORMS)
    if (counted and (ends or following in _COUNTED)) or moved or (previous == "step" and ends):
        return behind
    return None


def turn_problem(words: Sequence[str]) -> str | None:
    """Why "turn around" alone is not done: the robot turns only by moving."""
    text = " ".join(words)
    turned = _TURN_AROUND.search(text)
    if turned is None or _WAYS.intersection(words) or _HEADING_WORDS.intersection(words):
        return None
    if text[turned.end() :].strip():  # something to do after it: the models read it
        return None
    return (
        f"cannot do: '{turned.group(0).strip()}': the robot turns only by moving; say where to "
        "go (e.g. 'go north 2 steps')"
    )
