"""Why a command, read, is not one the robot can carry out: the gates of the one grounding
path (:mod:`draggn.models.understanding`, step 4).

Each check reads the command as typed or as read (:class:`~draggn.models.reading.Reading`)
and says, in words a user can act on, why the robot will not move: a question or a
description rather than a request, a count of no whole steps, something the robot cannot do,
a place that is no place, words the model does not know. :func:`command_problem` runs them in
turn; the first that finds something speaks. A command none of them stops goes on to be
segmented and grounded.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from functools import lru_cache

from rapidfuzz import process
from rapidfuzz.distance import OSA

from draggn.constants import Color
from draggn.grounding.cells import cell_problem
from draggn.grounding.conditions import check_condition
from draggn.grounding.elimination import elimination_problem
from draggn.grounding.facing import turn_problem
from draggn.grounding.mentions import only_kept_out, reached_and_kept_out
from draggn.grounding.positions import room_named
from draggn.language import lexicon as lx
from draggn.language.anchors import STEP_NOUN_FORMS, STEP_WORDS, WAYS
from draggn.language.english import english_count
from draggn.language.normalize import normalize_text, phrase_alternation
from draggn.language.patterns import COLORS
from draggn.language.requests import asks
from draggn.language.segmentation import shapes_meant
from draggn.language.taking_back import taken_back_entirely
from draggn.language.tokenize import Vocabulary
from draggn.models.reading import Reading
from draggn.world.state import State

#: commands longer than this are refused rather than read (no command needs a page of text)
MAX_COMMAND_CHARACTERS = 2000


def command_problem(
    text: str, reading: Reading, state: State | None, vocabulary: Vocabulary
) -> str | None:
    """Why the command ``text``, read as ``reading`` in ``state``, is not carried out (the
    first check that finds a reason), or ``None``."""
    typed = normalize_text(text)
    return (
        _question_problem(text, reading)
        or (cell_problem(text, state) if state is not None else None)
        or (elimination_problem(text, state) if state is not None else None)
        or _idle_saying_problem(text)
        or _taken_back_problem(text, reading)
        or _telling_problem(reading)
        or _condition_problem(reading, state)
        or _said_otherwise_problem(reading, state)
        or _vague_count_problem(reading)
        or _code_loop_problem(typed)
        or _many_blocks_problem(reading)
        or _unable_problem(reading)
        or turn_problem(reading.read_words)
        or _diagonal_problem(text)
        or _lost_way_problem(reading)
        or _either_way_problem(reading)
        or _between_ways_problem(reading)
        or _somewhere_problem(typed, reading)
        or _no_room_for_the_block_problem(reading)
        or _moved_and_not_problem(text)
        or _unknown_place_problem(reading, state)
        or _unknown_words_problem(reading, vocabulary)
        or _unknown_verb_problem(reading, vocabulary)
        or _mostly_unknown_problem(reading)
        or _two_rooms_at_once_problem(reading)
        or _only_kept_out_problem(reading)
        or _reached_and_kept_out_problem(reading)
        or _unnamed_room_problem(reading, state)
        or _two_coloured_room_problem(reading)
    )


def text_problem(text: object) -> str | None:
    """Why ``text`` cannot be a command at all, or ``None``."""
    if not isinstance(text, str):
        return f"a command must be text, got {type(text).__name__}"
    if not text.strip():
        return "empty command: say what the robot should do, e.g. 'go to the red room'"
    if len(text) > MAX_COMMAND_CHARACTERS:
        return (
            f"command too long ({len(text)} characters; at most {MAX_COMMAND_CHARACTERS}): "
            "give one instruction at a time"
        )
    return None


#: words a question opens with ("what colour is the room you're in?")
_QUESTION_OPENERS = lx.QUESTION_WORDS | {
    "when", "is", "are", "am", "was", "were", "do", "does", "did", "has", "have",
}  # fmt: skip


def _question_problem(text: str, reading: Reading) -> str | None:
    """A question, not a command: one sentence that opens as a question does ("what", "is",
    "how many") and ends with "?". The robot cannot answer, and whatever room or block the
    question names is not one to go to. A request asked as a question ("could you go ...?",
    "how about the green room?", "why don't you ...?") opens with a request frame, which
    the reading has taken off, and opens with what to do."""
    words = reading.read_words
    if not text.rstrip().rstrip("!").endswith("?") and not _asked_without_mark(text, words):
        return None
    if not words or "." in words or words[0] not in _QUESTION_OPENERS:
        return None
    return (
        f"not a command: '{text.strip()}' is a question, and the robot only carries out "
        "instructions (e.g. 'go to the red room')"
    )


#: verbs that follow a question word in a question asked without its "?": "why is the
#: chair yellow"
_QUESTION_VERBS = frozenset({"is", "are", "was", "were", "does", "do", "did", "isn't"})


def _asked_without_mark(text: str, words: Sequence[str]) -> bool:
    """Whether ``text`` is a question typed without a "?": it opens with a question word
    ("why is the chair yellow", "what's in the red room"), asking the robot for nothing."""
    typed = text.lower().split()
    if len(typed) < 2:
        return False
    first = typed[0].removesuffix("'s")
    # a question word, with or without its "'s"; or another word's "'s" before a verb
    opened = first in lx.QUESTION_WORDS or (first != typed[0] and typed[1] in _QUESTION_VERBS)
    return opened and not asks(words)


#: where a verb opens what is asked: the start, or after a clause mark, "and", "then", "to"
_VERB_OPENERS = frozenset(
    {",", ".", "and", "then", "to", "also", "first", "just", "n't", "not", "can", "could",
     "will", "would", "please", "maybe", "perhaps", "kindly"}
)  # fmt: skip


#: the openers of a description, as words: :data:`~draggn.language.lexicon.DESCRIPTION_OPENERS`
_DESCRIPTIONS = tuple(tuple(opener.split(" ")) for opener in lx.DESCRIPTION_OPENERS)


_IDLE_SAYING = re.compile(rf"\b(?:{phrase_alternation(lx.IDLE_SAYINGS)})\b")


def _idle_saying_problem(text: str) -> str | None:
    """A saying that sounds like going somewhere (:data:`~draggn.language.lexicon.
    IDLE_SAYINGS`: "go paint the town red"): read word by word, "town" is "down" and "red" a
    room, and the robot would go; it asks for nothing the robot does."""
    if (match := _IDLE_SAYING.search(text.lower())) is None:
        return None
    return (
        f"not a command: '{match.group(0)}' is a saying, and asks for nothing the robot does "
        "(it goes to rooms, takes steps and moves blocks, e.g. 'go to the red room')"
    )


def _telling_problem(reading: Reading) -> str | None:
    """A command that says what is and asks nothing: it opens as a description does
    (:data:`~draggn.language.lexicon.DESCRIPTION_OPENERS`: "i see a yellow chair in the red
    room") and no verb of the robot's opens a request in it ("there's a chair in the red room
    , bring it here" asks)."""
    words = reading.read_words
    opener = next((o for o in _DESCRIPTIONS if words[: len(o)] == o), None)
    if opener is None or asks(words):
        return None
    return (
        f"not a command: '{' '.join(words)}' says what is ('{' '.join(opener)} ...'), not "
        "what to do (e.g. 'put the chair in the red room')"
    )


def _condition_problem(reading: Reading, state: State | None) -> str | None:
    """A command that still opens with a condition once :func:`read_command` has checked
    it (:mod:`draggn.grounding.conditions`): one that does not hold, with nothing asked
    otherwise, is nothing to do; one of a kind the reader does not check ("unless ...",
    "if the door is open") would be a guess. ("... but only if it takes you through a green
    room" says the way, and is read.)"""
    words = reading.read_words
    if not words or words[0] not in _CONDITION_OPENERS:
        return None
    checked = check_condition(words, state) if state is not None else None
    said = f"{words[0]} {checked.said}" if checked is not None else " ".join(words)
    if checked is not None and checked.holds is False:
        return f"nothing to do: '{said}' does not hold here, and nothing else is asked"
    return (
        f"not sure what to do: '{said}' is a condition the robot cannot check yet; say "
        "what to do (e.g. 'go to the green room')"
    )


#: a room by its colour, with "the" and "room" or without
_A_ROOM = rf"(?:the )?(?:{COLORS})(?: room)?"
#: a room said again by another colour: "go to room 2 , the red one" where room 2 is green
_SAID_AGAIN_AS = re.compile(rf"\bthe (?P<said>{COLORS}) room , the (?P<again>{COLORS}) (?:1|one)\b")


def _taken_back_problem(text: str, reading: Reading) -> str | None:
    """A command that ends by taking back all it said ("go to the red room , scratch
    that"): it asks for nothing, and the robot does not move. Not a question's tag ("...
    to the yellow room, no?"), which asks for what was said."""
    # (with the idle tail, which may hold the mark: "..., scratch that"; or without it, where
    # an apology follows the mark: "..., forget it , don't bother , sorry to have troubled you")
    mark = taken_back_entirely([*reading.read_words, *reading.idle]) or taken_back_entirely(
        reading.read_words
    )
    if mark is None or (mark == "no" and text.rstrip().endswith("?")):
        return None
    return (
        f"nothing to do: '{mark}' at the end takes back what was asked before it "
        "(say what the robot should do)"
    )


def _said_otherwise_problem(reading: Reading, state: State | None) -> str | None:
    """A room named, then said again as a room of another colour ("room 2, the red one",
    where room 2 is the green room): one of the two is wrong, and the robot asks which."""
    if state is None:
        return None
    for match in _SAID_AGAIN_AS.finditer(" ".join(reading.read_words)):
        said, again = (room_named(match.group(g), state.layout) for g in ("said", "again"))
        if said is not None and again is not None and said != again:
            return (
                f"not sure which room: '{match.group(0)}' names the {said.color.value} room "
                f"and then the {again.color.value} one; say which"
            )
    return None


def _vague_count_problem(reading: Reading) -> str | None:
    """A movement of no whole number of steps: part of one ("half a step", "a quarter of a
    step"), a repetition that may or may not count the time said ("repeat twice"), or as
    many as the walls allow ("head east until you can't go any further", "as
    far as you can"): the robot moves in whole steps it is told."""
    text = " ".join(reading.read_words)
    if (match := _PART_OF_A_STEP.search(text)) is not None:
        return (
            f"not understood: '{match.group(0)}' is part of a step, and the robot moves in whole "
            "steps (say how many, e.g. 'go up 1 step')"
        )
    if (match := _a_range(text)) is not None:
        return (
            f"not sure how far: '{match.group(0)}' says no one number of steps (say how many, "
            "e.g. 'go right 2 steps')"
        )
    if (match := _REPEATED_SO_OFTEN.search(text)) is not None:
        return (
            f"not sure how many times: '{match.group(0)}' may count the time already said or "
            "not (say how many steps in all, e.g. 'go west 4 steps')"
        )
    if (match := _AS_FAR_AS.search(text)) is not None:
        return (
            f"not understood: '{match.group(0)}' says no number of steps (say how many, e.g. "
            "'go right 3 steps', or name the room to go to)"
        )
    for pattern, why in _NO_COUNT_OF_STEPS:
        if (match := pattern.search(text)) is not None:
            return why.format(said=match.group(0))
    return None


#: "move west 2 steps , repeat twice": twice in all, or twice more?
_REPEATED_SO_OFTEN = re.compile(
    r"\brepeat(?: it| that| this)? (?:twice|thrice|\d+ times?)(?! (?:in all|in total|more)\b)"
)
_PART_OF_A_STEP = re.compile(
    rf"\b(?:half|quarter|third|fraction|bit)(?: of)?(?: a| an| 1)? "
    rf"(?:{'|'.join(sorted(STEP_NOUN_FORMS))})\b"
)
_STEPS = "|".join(sorted(STEP_NOUN_FORMS))
#: a count said as a range: "2-3 steps" (the reader has "2 3 steps"), "a step or two", "1 or
#: 2 steps" ("a few steps" says no number at all: :func:`_count_problem`)
_A_RANGE = re.compile(
    rf"\b(?P<low>\d+|a|an) (?:(?:or|to) )?(?P<high>\d+) (?:{_STEPS})\b"
    rf"|\b(?:a|an|1) (?:{_STEPS}) or (?:\d+|so|more)\b"
)


def _a_range(text: str) -> re.Match[str] | None:
    """The first count of :data:`_A_RANGE` in ``text`` that is a range: "2 3 steps" and "2
    or 4 steps" rise ("six five units", as the paper's data has it, is a slip, not a range)."""
    for match in _A_RANGE.finditer(text):
        low, high = match.group("low"), match.group("high")
        if low is None or not low.isdigit():
            return match
        rise = int(high) - int(low)
        if rise > 0 and (rise <= 2 or " or " in match.group(0) or " to " in match.group(0)):
            return match
    return None


#: a count of no steps, or of fewer than none: "go south zero steps", "minus two steps"
_NO_STEPS = re.compile(
    rf"\b(?:(?:0|zero|no|minus|negative) (?:{_STEPS})|(?:minus|negative) \d+(?: (?:{_STEPS}))?)\b"
)
#: lengths the robot does not measure in: "move 3 meters south", "a few feet"
_UNITS = re.compile(
    r"\b(?:\d+|a|one|a few|few|some|several) (?:meters?|metres?|feet|foot|ft|inch(?:es)?|cm"
    r"|centimeters?|centimetres?|yards?|km|kilometers?|kilometres?|miles?)\b"
)
#: a request placed in the past, which nothing now can carry out: "go to the red room
#: yesterday"
_IN_THE_PAST = re.compile(
    r"\b(?:yesterday|last (?:night|week|month|year)|\d+ (?:days?|weeks?) ago)\b"
)
#: what happened before this command, which the robot keeps no record of
_BEFORE_THIS = re.compile(
    r"\b(?:before (?:i|we|someone|somebody|he|she|they) (?:moved|put|took|carried|pushed"
    r"|shifted) (?:it|them)|(?<!\b1 )(?<!\bone )(?<!\bfor the )last time|(?:the|your|my) "
    r"(?:last|previous) "
    r"(?:command|instruction|order|message))\b"
)
#: ... each with what the robot says of it
_NO_COUNT_OF_STEPS = (
    (
        _NO_STEPS,
        "not understood: '{said}' is no number of steps to take (say how many, from 1, e.g. "
        "'go up 2 steps')",
    ),
    (
        _UNITS,
        "not understood: '{said}': the robot moves in steps of one grid cell, not in meters "
        "or feet (say how many steps, e.g. 'go down 3 steps')",
    ),
    (
        _IN_THE_PAST,
        "not a command: '{said}' is in the past, and the robot can only do something now "
        "(e.g. 'go to the red room')",
    ),
    (
        # (of ways: "anywhere but the red room" is the other room, where there is one)
        re.compile(
            r"\b(?:anywhere|any way|any direction|somewhere) (?:but|except|other than) "
            r"(?:the )?(?:north|south|east|west|up|down|left|right)\b"
        ),
        "not sure where: '{said}' leaves every other way open (say which, e.g. 'go south 2 "
        "steps' or 'go to the red room')",
    ),
    (
        re.compile(r"\bthe opposite (?:room|1|one)\b(?! (?:of|from|to)\b)"),
        "not sure which room: '{said}' says opposite to nothing (say which, e.g. 'the room "
        "opposite the red room', or its colour)",
    ),
    (
        _BEFORE_THIS,
        "not understood: '{said}' speaks of what happened before this command, and the robot "
        "keeps no record of it (say where, e.g. 'put the chair in the yellow room')",
    ),
    (
        # a count worked out from a name: "walk west f(1) steps", "move south n times"
        re.compile(
            rf"(?:^|(?<= ))(?![ai]\b)[b-z](?: \d+)? (?:{phrase_alternation(STEP_WORDS)})\b"
            r"|(?:^|(?<= ))(?![ai]\b)[b-z] - \d+ (?:times|steps)\b"
        ),
        "not sure how many: '{said}' counts steps by a name, which the robot cannot work out "
        "(say the number, e.g. 'go west 2 steps')",
    ),
)
_AS_FAR_AS = re.compile(
    r"\b(?:until|till|til) (?:you|u) (?:can't|cannot|can not)\b[^,.]*"
    r"|\bas far as (?:you|u) (?:can|could|possibly can)\b"
    r"|\b(?:north|south|east|west|up|down|left|right)(?: [a-z]+){0,2}"
    r" (?:forever|indefinitely|endlessly|nonstop|non-stop)\b"
)
#: a way walked until a wall stops it, said with no count: "go all the way down", "head
#: left till you hit the wall" (the reader drops "all the way" as a manner of speaking)
_TO_THE_WALL = re.compile(
    rf"\ball the way (?:{WAYS})\b(?! (?:to|into|in|towards?|till|until) (?!you\b|u\b))"
    r"|\b(?:until|till|til|to) (?:you|u) (?:hit|reach|get to|touch|bump into|run into)"
    r" (?:the |a )?(?:[a-z]+ )?wall\b"
)


def to_the_wall_said(text: str) -> str | None:
    """The words of ``text`` that ask for a movement as far as a wall ("go all the way
    down", "head left till you hit the wall", not "all the way down to the red room"), or
    ``None``. Read without them the robot would take one step: the predictor counts the
    steps from where the movement starts (``SegmentReading.to_the_wall``)."""
    match = _TO_THE_WALL.search(normalize_text(text))
    return None if match is None else match.group(0)


def to_the_wall_problem(said: str) -> str:
    """Why a movement as far as a wall is not carried out where the command holds more than
    one movement: which of them goes to the wall is not clear."""
    return (
        f"not sure which movement: '{said}' goes as far as the wall, and the command has "
        "several (say how many steps, e.g. 'go down 4 steps')"
    )


#: a programmer's loop the normaliser did not spell out, with no end or of several
#: statements: "while true : ...", "for i in range(2): ...; ..."
_LOOP_AS_TYPED = re.compile(r"\bwhile true\b|\bfor [a-z_]\w* in range\b")


def _code_loop_problem(typed: str) -> str | None:
    """A loop the normaliser left as typed (it spells out only a loop of one statement:
    ``normalize._CODE_LOOP``); read in the whole text normalised (``typed``), as the
    reading may drop it."""
    if (match := _LOOP_AS_TYPED.search(typed)) is None:
        return None
    return (
        f"not sure how many times: '{match.group(0)}' loops over more than one step or "
        "forever (say the steps in all, e.g. 'go south 2 steps, then west 1')"
    )


def _many_blocks_problem(reading: Reading) -> str | None:
    """A command that moves more blocks at once than a goal of the models holds (two):
    "everything", "all the blocks", "the other three blocks", or three named in a row
    ("the chair and the bag and the basket"). Read as one or two of them, the robot would
    move some and leave the rest."""
    text = " ".join(reading.read_words)
    match = _ALL_BLOCKS.search(text) or _THREE_BLOCKS.search(text)
    if match is None:
        return None
    return (
        f"not sure what to do: '{match.group(0)}' is more blocks than the robot moves in one "
        "request; name them one or two at a time (e.g. 'put the chair and the bag in the "
        "yellow room, then the basket')"
    )


_BLOCK_NOUNS = "|".join(sorted(lx.SHAPE_NAMES.keys() | {"block", "blocks", "object", "objects"}))
_ALL_BLOCKS = re.compile(
    r"\b(?:put|move|take|bring|carry|push|get|place|drag|shove|collect|gather|haul) "
    r"(?:everything|every (?:block|object|item|thing|one of them)|all (?:the |of the |4 |3 )?"
    r"(?:blocks|objects|items|things)|all of them|the other (?:2|3) (?:blocks|objects|items"
    r"|things|ones)|the rest of (?:them|the blocks))\b"
)
_MENTION = rf"(?:the |a |that )?(?:[a-z]+ )?(?:{_BLOCK_NOUNS})"
_THREE_BLOCKS = re.compile(rf"\b{_MENTION}(?: ,)? (?:and )?{_MENTION}(?: ,)? and {_MENTION}\b")
#: words a condition opens with
_CONDITION_OPENERS = frozenset({"if", "unless", "whenever"})


#: a room or a block given a doing the robot cannot do: "give the red room a good clean"
_GIVEN_A_DOING = re.compile(
    r"\bgive (?:[a-z]+ ){1,3}a (?:good |quick |proper |thorough |little |)"
    rf"(?P<doing>{phrase_alternation(lx.UNABLE_VERBS)})\b"
)


def _unable_problem(reading: Reading) -> str | None:
    """Something the robot cannot do, asked by its verb (:data:`~draggn.language.lexicon.
    UNABLE_VERBS`: "open the door to the green room", "pick up the basket and hold it"): the
    room or block it names is not a goal, and acting on the rest would be a guess. "Hold on"
    only asks to wait. Nor can it go through or over a wall ("lift the chair over the wall
    into the yellow room")."""
    words = reading.read_words
    for index, word in enumerate(words):
        opens = index == 0 or words[index - 1] in _VERB_OPENERS
        following = words[index + 1] if index + 1 < len(words) else ""
        phrases = (" ".join(words[index : index + size]) for size in (2, 3))
        said = next((p for p in phrases if p in lx.UNABLE_PHRASES), "")
        cannot = lx.UNABLE_PHRASES.get(said) if opens else None
        if word in lx.UNABLE_VERBS and opens and following not in ("on", "off", "position", ""):
            cannot, said = lx.UNABLE_VERBS[word], word
        if cannot is not None:
            return (
                f"cannot do: the robot cannot {cannot} ('{said}'); it can go to rooms, take "
                "steps and push blocks (e.g. 'push the basket into the red room')"
            )
    if (given := _GIVEN_A_DOING.search(" ".join(words))) is not None:
        return (
            f"cannot do: the robot cannot {lx.UNABLE_VERBS[given['doing']]} ('{given[0]}'); "
            "it can go to rooms, take steps and push blocks (e.g. 'push the basket into the "
            "red room')"
        )
    if (wall := _THROUGH_A_WALL.search(" ".join(words))) is not None:
        return (
            f"cannot do: '{wall.group(0)}': the robot cannot pass walls, nor lift a block "
            "over one; it goes from room to room through the doors"
        )
    if (storey := _ANOTHER_STOREY.search(" ".join(words))) is not None:
        return (
            f"cannot do: '{storey.group(0)}': this world is one floor of rooms, with no stairs; "
            "the robot goes from room to room through the doors"
        )
    return None


#: a floor of a building above or below this one, which the world does not have (not "the
#: first floor", which may be this one)
_ANOTHER_STOREY = re.compile(
    r"\b(?:(?:the )?(?:second|third|2nd|3rd|top|upper|next|lower) (?:floor|storey|story)"
    r"|basement|attic|cellar|the stairs|staircase|stairway|elevator)\b"
)


#: a way between two compass ways, as a way to go: "go northeast one step", "move
#: diagonally"; not a room or a corner named so ("the north-east room", "the room
#: diagonally opposite yours", "to the northeast")
_DIAGONAL = re.compile(
    r"(?<!\bthe )\b(?P<way>(?:north|south)-?(?:east|west)(?:wards?|erly)?|diagonally|diagonal)"
    r"\b(?![- ]?(?:room|rooms|corner|side|part|quarter|of|opposite|across|from)\b)"
)


#: a block pushed with no room said, before the robot is sent on: "move the chair , then go
#: to green" (carrying verbs take it along: "take the chair , then go to green")
_PUSHED_NOWHERE = re.compile(
    r"(?:^| )(?P<said>(?:move|push|shove|shift|nudge) (?:the |that |this )?(?:[a-z]+ )?"
    rf"(?:{_BLOCK_NOUNS}))(?: ,| \.)?(?: and)? then (?:go|walk|head|run|come)\b"
)


def _no_room_for_the_block_problem(reading: Reading) -> str | None:
    """A block to push, with no room for it, then somewhere for the robot to go: the room
    said for the robot may or may not be the block's."""
    if (match := _PUSHED_NOWHERE.search(" ".join(reading.read_words))) is None:
        return None
    return (
        f"not sure where: '{match.group('said')}' says no room for it, and the room after "
        f"it is for the robot (say where, e.g. '{match.group('said')} to the green room')"
    )


#: a block asked to be moved and not to be touched: "move the chair to blue but don't touch
#: the chair"
_MOVED_AND_NOT = re.compile(
    r"\b(?:move|take|put|push|bring|carry|shove|drag) (?:the |that )?(?:[a-z]+ )?"
    rf"(?P<shape>{_BLOCK_NOUNS})\b[^.]*?\b(?:don't|dont|do not|never|without) "
    r"(?:touch|move|push|shove|disturb)(?:ing)? (?:the |that )?(?:[a-z]+ )?(?P=shape)\b"
)


#: ... or put in a room and kept out of it in one breath: "put the backpack in green and keep
#: it out of green"
_IN_AND_OUT = re.compile(
    r"\b(?:put|place|take|move|bring|leave) (?:the |that )?(?:[a-z]+ )?"
    rf"(?P<shape>{_BLOCK_NOUNS}) (?:in|into|to|inside) (?:the )?(?P<room>[a-z]+)(?: room)?,?"
    r" (?:and|but) (?:also )?keep (?:it|them) out of (?:the )?(?P=room)\b"
)


def _only_kept_out_problem(reading: Reading) -> str | None:
    """A command that only keeps out of rooms ("1) avoid green room 2) avoid red room")
    asks for nothing to be done; a model reads one of them as the room to reach."""
    kept = only_kept_out(reading.read_words)
    if not kept:
        return None
    rooms = " and the ".join(f"{color.value}" for color in kept)
    return (
        f"not sure where to go: '{' '.join(reading.read_words)}' only says to keep out of the "
        f"{rooms} room{'s' if len(kept) > 1 else ''}; say where to go too (e.g. 'go to the "
        f"{_another(kept).value} room but avoid the {kept[0].value} room')"
    )


def _reached_and_kept_out_problem(reading: Reading) -> str | None:
    """One room to go to and to keep out of: whatever the robot did would go against one."""
    color = reached_and_kept_out(reading.read_words)
    if color is None:
        return None
    return (
        f"not sure what to do: '{' '.join(reading.read_words)}' asks both to go to the "
        f"{color.value} room and to keep out of it; say which"
    )


def _another(kept: Sequence[Color]) -> Color:
    """A colour for an example room that is not one of ``kept``."""
    return next(color for color in (Color.RED, Color.GREEN, Color.BLUE, Color.YELLOW)
                if color not in kept)  # fmt: skip


def _moved_and_not_problem(text: str) -> str | None:
    """One block asked to be moved and to be left untouched, or put in a room and kept out
    of it: whichever the robot did would go against the other."""
    lowered = text.lower()
    if (match := _MOVED_AND_NOT.search(lowered)) is not None:
        said = "not to touch it"
    elif (match := _IN_AND_OUT.search(lowered)) is not None and match["room"] in lx.COLOR_NAMES:
        said = f"to keep it out of the {match['room']} room"
    else:
        return None
    return (
        f"not sure what to do: '{match.group(0)}' asks both to move the {match.group('shape')} "
        f"and {said}; say which"
    )


def _diagonal_problem(text: str) -> str | None:
    """A step between two compass ways, which the robot cannot take: it steps north,
    south, east or west; which of the two first, and how many of each, is the user's to
    say."""
    if (match := _DIAGONAL.search(text.lower())) is None:
        return None
    return (
        f"cannot do: '{match.group('way')}': the robot steps only north, south, east or west, "
        "one way at a time (say e.g. 'go north 1 step, then east 1 step')"
    )


#: a way through or over a wall, which no robot or block can take
_THROUGH_A_WALL = re.compile(r"\b(?:over|through|thru) (?:the |a )?walls?\b")


#: a count after the movement before it, then one word and the clause's end: "..., then
#: twa sooth" (where the word is unknown, the way it named is lost)
_COUNT_THEN_WORD = re.compile(
    r"(?:^|(?<=, )|(?<=\. )|(?<=then )|(?<=and ))(?P<said>\d+ "
    rf"(?:(?:{phrase_alternation(STEP_NOUN_FORMS)}) )?(?P<word>[a-z]+))(?= ,| \.| and| then|$)"
)


#: ... or the word before a count of times: "west 3 times then de once" (or a determiner
#: left of it, a foreign word read as "the")
_WORD_THEN_TIMES = re.compile(
    r"(?:(?<=, )|(?<=then )|(?<=and ))(?P<said>(?P<word>[a-z]+) "
    r"(?:once|twice|thrice|\d+ times?))(?= ,| \.| and| then|$)"
)


#: two ways offered as a choice: "go left or right", "up or down, you pick"
_EITHER_WAY = re.compile(rf"\b(?P<said>(?P<a>{WAYS}) or (?:go |maybe |perhaps )?(?P<b>{WAYS}))\b")


def _either_way_problem(reading: Reading) -> str | None:
    """Two ways offered as a choice ("go left or right", "north or south, surprise me"):
    which one is the user's to say, not the robot's to guess."""
    for match in _EITHER_WAY.finditer(" ".join(reading.read_words)):
        if lx.HEADING[match.group("a")] != lx.HEADING[match.group("b")]:
            return (
                f"not sure which way: '{match.group('said')}' offers two; say one"
                " (e.g. 'go left 2 steps')"
            )
    return None


#: a place left to the robot: "put the chair somewhere nice", "go somewhere warm" (not
#: "somewhere else", which the reader takes as any other room)
_SOMEWHERE = re.compile(r"\b(?P<said>(?:some|any) ?where(?! else\b)(?: [a-z]+)?)")
_NOT_ANYWHERE = re.compile(r"\b(?:don't|dont|do not|never|not|nowhere)\b[^,.]*\banywhere\b")
_A_ROOM_NAMED = re.compile(
    rf"\b(?:to|into|in|inside) (?:the )?(?:{COLORS})\b|\b(?:{COLORS}) (?:room|1|one)\b"
)


def _somewhere_problem(typed: str, reading: Reading) -> str | None:
    """A place left to the robot and no room named: which room is the user's to say (read
    from the words typed, normalised: the reader drops "somewhere" as a word it does not
    know)."""
    match = _SOMEWHERE.search(typed)
    if match is None or _A_ROOM_NAMED.search(" ".join(reading.read_words)):
        return None
    if _NOT_ANYWHERE.search(typed):  # "don't take the chair anywhere": nothing to do
        return None
    return (
        f"not sure where: '{match.group('said')}' names no room; say which"
        " (e.g. 'put the chair in the green room')"
    )


def _between_ways_problem(reading: Reading) -> str | None:
    """A word one slip from two ways that differ ("est": east or west; "wast"), which the
    spelling corrector leaves as typed: read without it, a movement would lose its way or
    take the one before; the robot asks which way."""
    for word in reading.read_words:
        near = _ways_one_slip_from(word)
        if len({lx.HEADING[way] for way in near}) > 1:
            return f"not sure which way: '{word}' could be {' or '.join(near)}; say which"
    return None


@lru_cache(maxsize=8192)
def _ways_one_slip_from(word: str) -> tuple[str, ...]:
    """The ways one edit from ``word`` (none for a way itself, or a word not of letters)."""
    if word in lx.HEADING or not word.isalpha():
        return ()
    found = process.extract(word, _WAYS, scorer=OSA.distance, score_cutoff=1, limit=None)
    return tuple(sorted(way for way, distance, _ in found if distance == 1))


_WAYS = tuple(lx.HEADING)


def _lost_way_problem(reading: Reading) -> str | None:
    """A count whose way is a word the model does not know ("two steps east , then two
    sooth", "west 3 times then de once"): read without it, the count would be another
    movement's, or none; the robot asks which way instead."""
    ignored = set(reading.ignored) - lx.FILLER_WORDS
    text = " ".join(reading.read_words)
    lost = [
        match
        for pattern in (_COUNT_THEN_WORD, _WORD_THEN_TIMES)
        for match in pattern.finditer(text)
        if match.group("word") in ignored or match.group("word") in ("the", "a")
    ]
    if not lost:
        return None
    return (
        f"not sure which way: '{lost[0].group('said')}' names no way the robot knows"
        " (say north, south, east or west, e.g. 'then 2 steps south')"
    )


def _unknown_words_problem(reading: Reading, vocabulary: Vocabulary) -> str | None:
    if not any(any(ch.isalnum() for ch in t) for t in reading.tokens if t in vocabulary):
        typed = reading.tokens + tuple(w for w in reading.ignored if w not in reading.tokens)
        if not typed:  # every word read away: "wait five seconds", "leave the chair be"
            return (
                "nothing to do: the command asks for nothing the robot does (it goes to rooms, "
                "takes steps and moves blocks, e.g. 'go to the red room')"
            )
        shown = ", ".join(repr(t) for t in typed[:8])
        return f"not understood: none of the words of the command are known ({shown})"
    return None


#: a place gone to that is named by a word the model does not know: "to the lobby"
_TO_THE_PLACE = re.compile(
    r"(?<!next )(?<!close )(?<!closer )(?<!up )\b(?:to|into|towards|toward|out of) the"
    r" (?P<place>[a-z]+)"
    r"(?= ,| \.| and|$)"
)


def _unknown_place_problem(reading: Reading, state: State | None) -> str | None:
    """A place to go to, or to take a block to, that no word the model knows names ("carry
    the backpack down to the lobby", "take the chair to the kitchen", "out of the house"):
    read without it, the command is a way or a room the model guesses, not what was asked."""
    ignored = set(reading.ignored) - lx.FILLER_WORDS
    text = " ".join(reading.read_words)
    for match in _TO_THE_PLACE.finditer(text):
        place = match.group("place")
        if place not in ignored or lx.PRONOUNS.intersection(text[match.end() :].split()):
            continue  # ("go over to the animal and push it ...": a thing, gone to)
        rooms = (
            ""
            if state is None
            else f"; the rooms are {', '.join(c.value for c in state.layout.colors())}"
        )
        return f"cannot do: there is no {place} here{rooms} (say which room, e.g. 'the red room')"
    return None


def _unknown_verb_problem(reading: Reading, vocabulary: Vocabulary) -> str | None:
    """A command that opens with a verb neither the model nor the reader knows, then a room
    or a thing that is no block ("relight the blue room", Tagalog's "pakilinis yung red
    room": clean it), and has no verb the robot knows: read without the verb, it is a room to
    go to, which is not what was asked."""
    words = reading.read_words
    if len(words) < 3 or words[1] not in lx.DETERMINERS:
        return None
    verb = words[0]
    if verb in vocabulary or verb in _NO_STRANGE_VERB or not verb.isalpha():
        return None
    short = len(verb) < _SHORTEST_VERB and english_count(verb) < _SHORT_VERB_COUNT
    if short or lx.ASK_VERBS.intersection(words):
        return None  # ("mow the magenta room" is a verb of English, "mve" a slip)
    if sum(word in lx.COLOR_NAMES for word in words) > 1:
        return None  # rooms in a list: "primero the red room , luego the green room"
    if words[2] == "way" or any(word in lx.BLOCK_WORDS for word in words[2:4]):
        return None  # "ease the chair into the yellow room": an errand, by a verb unknown
    return (
        f"cannot do: '{verb}' is nothing the robot knows how to do; it can go to rooms, take "
        "steps and push blocks (e.g. 'push the basket into the red room')"
    )


#: the directions a verb the robot does not know may take as its particle ("shake *up* a
#: margarita", "make the chair float *up* to the ceiling"); "left", "south" after a word
#: are other things ("my son left his basket", "due south")
_PARTICLES = frozenset({"up", "down"})
#: the shortest unknown word taken for a verb before its particle: shorter ones are likelier
#: slips ("com down", "sep down")
_SHORTEST_VERB = 4
#: ... unless they are words of English at least this common ("mow", "dig", "dye")
_SHORT_VERB_COUNT = 250_000
#: words of English before a direction that are no verb the robot lacks: its own verbs and
#: ways of going, the wrappers of a request, counts
_NO_STRANGE_VERB = (
    lx.GOING_VERBS
    | lx.MOVING_VERBS
    | lx.GOING_UP_VERBS
    | lx.IDLE_UP_VERBS
    | lx.PARTICLE_VERBS
    | lx.ASK_VERBS
    | lx.FILLER_WORDS
)


def particle_problem(words: Sequence[str], vocabulary: Vocabulary) -> str | None:
    """Why a command read as movements alone is not carried out when its "up" or "down" comes
    right after a word of English the model does not know: the direction is that word's
    particle, no way to go ("shake up a margarita for table four", "make the chair float up
    to the ceiling", "take this luggage up to the fifth floor"). Read without the word, the
    direction alone was a movement the command never asked for. (Where the command also has a
    goal, "tidy up: bag to the green room", the particle asks for nothing.) Slips of a known
    word are no verb: a short word or a pronoun ("them up", "and com down once", the
    robustness benchmark's typos of "then" and "come"), or what a count counts ("one sep
    down")."""
    for counted, word, following in zip(["", *words], words, words[1:], strict=False):
        if following not in _PARTICLES or word in vocabulary or word in _NO_STRANGE_VERB:
            continue
        if len(word) < _SHORTEST_VERB or word in lx.PRONOUNS or counted.isdigit():
            continue
        if word.isalpha() and english_count(word):
            return (
                f"not understood: '{word} {following}' is no way to go the robot knows"
                " (it goes to rooms, takes steps and moves blocks, e.g. 'go up two steps')"
            )
    return None


#: words that only address the robot, in a greeting or a sign-off ("morning robot")
_ADDRESSING = frozenset({"robot", "you", "dear", "my", "friend", "buddy", "mate", "pal"})


def _idle_sentence_words(reading: Reading) -> frozenset[str]:
    """The words of sentences that hold no word the model knows but the robot's name: a
    letter's greeting and sign-off ("hiya . can you bring the basket to blue . love , gran
    xx"). Their words ask for nothing, so they do not make the command a riddle."""
    sentences = " ".join(reading.read_words).split(" . ")
    if len(sentences) < 2:
        return frozenset()
    unknown = set(reading.ignored)
    idle: set[str] = set()
    for sentence in sentences:
        words = [w for w in sentence.split() if w.isalpha()]
        if words and all(w in unknown or w in _ADDRESSING for w in words):
            idle.update(words)
    return frozenset(idle) if len(idle) < len(set(reading.read_words)) else frozenset()


def _mostly_unknown_problem(reading: Reading) -> str | None:
    """More words the model does not know than words it does: whatever it made of the rest
    would be a guess ("the quick brown fox jumps left"). Words that only wrap a request
    ("um", "kindly", "thanks": :data:`~draggn.language.lexicon.FILLER_WORDS`) are not counted:
    "could you kindly step east once, thanks" is a command, not a riddle; nor are a letter's
    greeting and sign-off (:func:`_idle_sentence_words`), nor the clauses after the request
    that name nothing (``reading.idle``: "..., shake it off"), nor what was set aside before
    the request (``reading.set_aside``: "sorry to be a pest , but ...")."""
    idle = _idle_sentence_words(reading) | frozenset(reading.idle) | frozenset(reading.set_aside)
    known = [t for t in reading.tokens if t.isalpha() and t not in idle]
    unknown = [w for w in reading.ignored if w not in lx.FILLER_WORDS and w not in idle]
    if len(unknown) <= max(1, len(known) // 2):
        return None
    shown = ", ".join(f"'{w}'" for w in unknown[:6])
    return (
        f"not understood: most of its words are unknown to the model ({shown}); "
        "try e.g. 'go up two steps' or 'go to the red room'"
    )


#: a room said to be of two colours: "the room x such that x is both red and yellow"
_TWO_COLOURED = re.compile(
    rf"\b(?:is|are|be|being) both (?:the )?(?P<a>{COLORS})(?: room)? and (?:the )?(?P<b>{COLORS})"
    r"(?: room)?\b"
)


def _two_coloured_room_problem(reading: Reading) -> str | None:
    """A room asked for that is of two colours at once: no room is."""
    match = _TWO_COLOURED.search(" ".join(reading.read_words))
    if match is None or lx.COLOR_NAMES[match.group("a")] == lx.COLOR_NAMES[match.group("b")]:
        return None
    return (
        f"cannot do: no room is both {match.group('a')} and {match.group('b')} (each room has "
        "one colour); say which room"
    )


#: a room said with no word of which: "go to the room", "take the chair to a room"
_BARE_ROOM = re.compile(r"\b(?:to|into|in|inside) (?:the|a) room(?= ,| \.|$)")


def _unnamed_room_problem(reading: Reading, state: State | None) -> str | None:
    """A room to go to that no word names, in a world of several rooms: whichever the model
    picked ("the room" is read as the one the robot stands in) would be a guess."""
    words = reading.read_words
    if state is None or len(state.layout.rooms) < 2 or any(w in lx.COLOR_NAMES for w in words):
        return None
    if (match := _BARE_ROOM.search(" ".join(words))) is None:
        return None
    colors = ", ".join(color.value for color in state.layout.colors())
    return f"not sure which room: '{match.group(0)}' names none (the rooms are {colors}); say which"


#: words that ask for several things to hold together, at one moment
_AT_ONCE = re.compile(
    r"\b(?:at the same time|simultaneously|at once|both at once)\b"
    # one block put in two rooms: "put the basket in both the green room and the blue room",
    # "leave the chair in the red room and the green room"; or the robot: "be in both ..."
    rf"|\b(?:put|place|leave|keep|set|stick|drop) (?:the |a )?(?:[a-z]+ )?(?:{_BLOCK_NOUNS})"
    rf" (?:in|into|inside) (?:both )?{_A_ROOM} and (?:also )?(?:in |into )?{_A_ROOM}"
    r"(?: too| as well)?(?= ,| \.| and|$)"
    rf"|\bbe in both {_A_ROOM} and\b"
    # ... or the same block said again for another room: "place the red basket in the green
    # room and the red basket in the yellow room"
    rf"|\b(?:put|place|leave|set|move|take|push|bring|carry) (?P<block>(?:the |a )?"
    rf"(?:[a-z]+ )?(?:{_BLOCK_NOUNS})) (?:in|into|inside|to) {_A_ROOM} and (?P=block)"
    rf" (?:in|into|inside|to) {_A_ROOM}(?= ,| \.|$)"
    # ... or to go to one room and stay in another: "go to the green room but stay in the blue"
    rf"|\b(?:go|head|walk|move) (?:to|into) {_A_ROOM} (?:,? ?and|,? ?but) (?:also )?"
    rf"(?:stay|remain|wait) (?:in|inside) {_A_ROOM}(?= ,| \.|$)"
)


def _two_rooms_at_once_problem(reading: Reading) -> str | None:
    """One block, or the robot, asked to be in two rooms at the same moment ("put the bag in
    the red room and in the yellow room at once", "go to the green room and the blue room at
    the same time", "put the basket in both the green room and the blue room"): no plan can
    do it, and any one room would be a guess."""
    words = list(reading.read_words)
    if not _AT_ONCE.search(" ".join(words)):
        return None
    shapes = {shapes_meant(w) for w in words if w in lx.SHAPE_NAMES}
    # a block's rooms are those said after it ("go to yellow and put the chair in green at
    # once" asks the robot in one room and the chair in another, which a plan can do)
    first_shape = next((i for i, w in enumerate(words) if w in lx.SHAPE_NAMES), 0)
    said_after = words[first_shape:]
    rooms = {
        w
        for w, after in zip(said_after, [*said_after[1:], ""], strict=True)
        if w in lx.COLOR_NAMES and after not in lx.SHAPE_NAMES
    }
    if len(shapes) > 1 or len(rooms) < 2:
        return None
    said = " and ".join(f"the {c} room" for c in sorted(rooms))
    who = "one block" if shapes else "the robot"  # "go to green and blue at the same time"
    return f"cannot do: {who} cannot be in two rooms at once ({said}); say which room"
