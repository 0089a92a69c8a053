"""From a command as typed to grounded steps: the one grounding path.

``Predictor.run`` (and so ``draggn run``, the HTTP API and the web page) and ``draggn evaluate
--file`` both ground text here, so what is scored is what users run. For each command:

1. **Check** it: not text, empty, or longer than :data:`MAX_COMMAND_CHARACTERS` is refused.
2. **Read** it (:func:`read`): the model's own tokenisation (normalised text for models
   trained that way), then spelling correction of the words the model does not know, against
   its vocabulary, the lexicon and the current world's words. Corrections are kept to be
   reported; words that stay unknown are listed as ignored. Rooms named by their looks or
   contents ("the room the basket is in") are resolved against the world
   (:mod:`draggn.grounding.references`) and reported the same way.
3. **Segment** it (:func:`~draggn.language.segmentation.segment_command`): one segment per
   callable unit.
4. **Gate** it: a command none of whose words the model knows, most of whose words it does
   not know, or with a segment that names no direction, room or object, is refused as not
   understood; so is a movement whose count is more than a movement unit takes ("go north
   twenty steps").
5. **Ground** every segment with the model (batched over all commands).

Nothing here moves a robot: :class:`Understanding` is what the predictor executes and what
evaluation scores.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace

from draggn.constants import Color
from draggn.errors import GroundingError
from draggn.grounding.cells import cell_problem, resolve_cells
from draggn.grounding.conditions import check_condition
from draggn.grounding.distances import resolve_distances, unresolved_distances
from draggn.grounding.doors import resolve_doors
from draggn.grounding.every_block import miscount_problem, resolve_every_block
from draggn.grounding.facing import resolve_facing, turn_problem
from draggn.grounding.identifiers import resolve_identifiers
from draggn.grounding.mentions import (
    describe_block,
    kept_out_colors,
    unknown_beside_blocks,
    unknown_objects,
    unknown_rooms,
    world_words,
)
from draggn.grounding.module import resolve_block
from draggn.grounding.positions import resolve_positions, room_named, unresolved_places
from draggn.grounding.references import (
    absent_blocks,
    doubled_blocks,
    resolve_holding,
    resolve_references,
    resolve_this_room,
    room_of_block,
    unresolved_other,
)
from draggn.grounding.returns import Return, come_back_step, split_return
from draggn.language import lexicon as lx
from draggn.language.anchors import (
    PLURAL_STEP_NOUNS,
    STEP_NOUN_FORMS,
    names_any_direction,
    names_something,
)
from draggn.language.normalize import phrase_alternation
from draggn.language.requests import asks
from draggn.language.schema import (
    DESCRIPTOR_COLOR,
    MAX_STEPS,
    CallableUnit,
    Step,
    Task,
    UnitKind,
    room_descriptor,
    said_keeping_out,
)
from draggn.language.segmentation import segment_command, shapes_meant, split_errand
from draggn.language.spelling import Correction
from draggn.language.tokenize import NUMBER_WORDS, Vocabulary
from draggn.models.calibration import scaled_confidence
from draggn.models.grounding_model import GroundingModel
from draggn.models.outputs import Allowed, Prediction
from draggn.models.reading import Reading, read_tokens, rewritten
from draggn.world.state import State

#: commands longer than this are refused rather than read (no command needs a page of text)
MAX_COMMAND_CHARACTERS = 2000
#: at most this many segments per command (bounds execution time on pathological input;
#: the paper's workers wrote commands of up to 27 steps)
MAX_SEGMENTS = 50

Segmenter = Callable[[str], list[str]]


@dataclass(frozen=True)
class SegmentReading:
    """One segment and the step the model grounded it to."""

    text: str
    tokens: tuple[str, ...]
    prediction: Prediction
    #: rooms the robot keeps out of while it carries the step out, where the command's
    #: words keep out of a room that the step's unit cannot say ("put the chair in the
    #: green room but stay out of the yellow room": a block's goal, kept out of a room)
    keep_out: tuple[Color, ...] = ()

    @property
    def confidence(self) -> float:
        return self.prediction.confidence


@dataclass(frozen=True)
class Understanding:
    """How a command was understood: its reading, its grounded segments, or why not.

    ``refusal`` says why the command is not grounded at all (then ``segments`` is empty).
    """

    text: str
    reading: Reading
    segments: tuple[SegmentReading, ...] = ()
    refusal: str | None = None
    #: words the model does not know where the command names its block ("take the *lamp*
    #: to the red room"): the Grounding Module finds no such block instead of another one
    unknown_objects: tuple[str, ...] = ()
    #: rooms named by a word the model does not know ("the *white* room"), or beside a room
    #: where no one room lies ("the room above the red room"): no room of this world is meant
    unknown_rooms: tuple[str, ...] = ()

    @property
    def task(self) -> Task | None:
        if self.refusal is not None or not self.segments:
            return None
        return Task(tuple(s.prediction.task.steps[0] for s in self.segments))

    @property
    def confidence(self) -> float:
        """How sure the reading is: its least sure segment's confidence (0 if refused).

        The predictor acts on a command only when every segment clears the threshold, so this
        is the number its threshold compares, and the one calibration should judge.
        """
        if self.task is None:
            return 0.0
        return min(segment.confidence for segment in self.segments)


def read(model: GroundingModel, text: str, words: Iterable[str] = ()) -> Reading:
    """The model's tokens for ``text``, unknown words corrected (``words``: the world's)."""
    return read_tokens(model.config, model.vocabulary, text, world=tuple(words))


def read_command(model: GroundingModel, text: str, state: State | None = None) -> Reading:
    """A whole command as :func:`understand` reads it before segmenting: :func:`read` with
    ``state``'s words, then rooms named by their place on the map, looks or contents resolved
    in ``state``."""
    if state is None:
        return read(model, text)
    text, cells = resolve_cells(text, state)
    reading = read(model, text, world_words(state))
    if cells:
        reading = replace(reading, corrections=(*cells, *reading.corrections))
    condition = check_condition(reading.read_words, state)
    if condition is not None and condition.request is not None:
        asked = Correction(" ".join(reading.read_words), " ".join(condition.request))
        reading = rewritten(reading, condition.request, model.vocabulary, [asked])
    words, named = resolve_identifiers(reading.read_words, state)
    words, here = resolve_this_room(words, state)
    words, faced = resolve_facing(words, state)
    words, doors = resolve_doors(words, state)
    words, measured = resolve_distances(words, state)
    words, placed = resolve_positions(words, state)
    words, held = resolve_holding(words, state)
    words, every = resolve_every_block(words, state)
    rewrites = [*named, *here, *faced, *doors, *measured, *placed, *held, *every]
    if rewrites:
        reading = rewritten(reading, words, model.vocabulary, rewrites)
    tokens, rewrites = resolve_references(reading.tokens, state)
    if not rewrites:
        return reading
    return replace(reading, tokens=tuple(tokens), corrections=reading.corrections + tuple(rewrites))


# -- gates ----------------------------------------------------------------------------------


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
_VERB_OPENERS = frozenset({",", ".", "and", "then", "to", "also", "first", "just", "n't", "not"})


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


#: a room said again by another colour: "go to room 2 , the red one" where room 2 is green
_SAID_AGAIN_AS = re.compile(
    rf"\bthe (?P<said>{phrase_alternation(lx.COLOR_NAMES)}) room , the "
    rf"(?P<again>{phrase_alternation(lx.COLOR_NAMES)}) (?:1|one)\b"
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
)
_AS_FAR_AS = re.compile(
    r"\b(?:until|till|til) (?:you|u) (?:can't|cannot|can not)\b[^,.]*"
    r"|\bas far as (?:you|u) (?:can|could|possibly can)\b"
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


def _moved_and_not_problem(text: str) -> str | None:
    """One block asked to be moved and to be left untouched: whichever the robot did would
    go against the other."""
    if (match := _MOVED_AND_NOT.search(text.lower())) is None:
        return None
    return (
        f"not sure what to do: '{match.group(0)}' asks both to move the {match.group('shape')} "
        "and not to touch it; say which"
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
    greeting and sign-off (:func:`_idle_sentence_words`)."""
    idle = _idle_sentence_words(reading)
    known = [t for t in reading.tokens if t.isalpha() and t not in idle]
    unknown = [w for w in reading.ignored if w not in lx.FILLER_WORDS and w not in idle]
    if len(unknown) <= max(1, len(known) // 2):
        return None
    shown = ", ".join(f"'{w}'" for w in unknown[:6])
    return (
        f"not understood: most of its words are unknown to the model ({shown}); "
        "try e.g. 'go up two steps' or 'go to the red room'"
    )


#: words that ask for several things to hold together, at one moment
_AT_ONCE = re.compile(r"\b(?:at the same time|simultaneously|at once|both at once)\b")


def _two_rooms_at_once_problem(reading: Reading) -> str | None:
    """One block asked to be in two rooms at the same moment ("put the bag in the red room
    and in the yellow room at once"): no plan can do it, and any one room would be a guess."""
    words = list(reading.read_words)
    if not _AT_ONCE.search(" ".join(words)):
        return None
    shapes = {shapes_meant(w) for w in words if w in lx.SHAPE_NAMES}
    rooms = {
        w
        for w, after in zip(words, [*words[1:], ""], strict=True)
        if w in lx.COLOR_NAMES and after not in lx.SHAPE_NAMES
    }
    if len(shapes) != 1 or len(rooms) < 2:
        return None
    return (
        "cannot do: one block cannot be in two rooms at once "
        f"({' and '.join(f'the {c} room' for c in sorted(rooms))}); say which room"
    )


def _segments_problem(segments: list[str], tokens: list[list[str]]) -> str | None:
    if not segments:
        return "no words to ground in the command"
    if len(segments) > MAX_SEGMENTS:
        return (
            f"command has too many parts ({len(segments)}; at most {MAX_SEGMENTS}): "
            "give fewer instructions at a time"
        )
    for segment, words in zip(segments, tokens, strict=True):
        if not names_something(words):
            return (
                f"not understood: '{segment}' names no direction, room or object "
                "(try e.g. 'go up two steps' or 'go to the red room')"
            )
    return None


#: the count each word that gives a movement its count besides digits says ("twice": 2)
_MULTIPLIER_COUNT = {word: n for n, words in lx.MULTIPLIERS.items() for word in words}


def _movement_problem(segment: SegmentReading) -> str | None:
    """Why a movement segment cannot be carried out as read, if it cannot (None for a goal)."""
    if segment.prediction.task.steps[0].kind is not UnitKind.ACTION:
        return None
    return _direction_problem(segment) or _count_problem(segment)


def _count_problem(segment: SegmentReading) -> str | None:
    """A movement whose words ask for more steps than a movement unit takes, or for steps
    without saying how many ("go down several steps": the model never read "several")."""
    counts = _digit_counts(segment.tokens)
    words = set(segment.tokens)
    numbered = counts or words & NUMBER_WORDS.keys() or words & _MULTIPLIER_COUNT.keys()
    if words & PLURAL_STEP_NOUNS and not numbered:  # also for a model reading number words
        return (
            f"not understood: '{segment.text}' asks for steps but says no number of them "
            f"(say how many, e.g. 'go {_way(segment)} 2 steps')"
        )
    too_many = [n for n in counts if n > MAX_STEPS]
    if not too_many:
        return None
    way = _way(segment)
    return (
        f"not understood: '{segment.text}' asks for {too_many[0]} steps; one movement takes "
        f"1 to {MAX_STEPS} (split it, e.g. 'go {way} {MAX_STEPS} steps then {way} "
        f"{min(too_many[0] - MAX_STEPS, MAX_STEPS)} steps')"
    )


def _digit_counts(tokens: Sequence[str]) -> list[int]:
    """The counts a movement's words write as digits (number words are digits by then)."""
    return [int(t) for t in tokens if t.isdecimal() and t.isascii()]


def _direction_problem(segment: SegmentReading) -> str | None:
    """A movement whose words name no direction at all ("move the chair"): the model's
    direction is a guess. On the real data's 5,910 action commands, one ("and two through
    green door") names none."""
    if names_any_direction(list(segment.tokens)):
        return None
    return (
        f"not understood: '{segment.text}' reads as a movement but says no direction "
        f"(say which way, e.g. 'go {_way(segment)} 2 steps')"
    )


def _way(segment: SegmentReading) -> str:
    """The direction word of a movement segment as typed, else its unit's own word."""
    unit = segment.prediction.task.steps[0].unit
    typed = [t for t in segment.tokens if lx.HEADING.get(t) is unit.primitive]
    return typed[0] if typed else lx.DIRECTION_WORDS[unit][0][0]


# -- understanding --------------------------------------------------------------------------


@dataclass
class _Pending:
    """A command read and segmented, waiting for its segments' predictions."""

    text: str
    reading: Reading
    segments: list[str]
    tokens: list[list[str]]
    #: "... and come back", taken off before segmenting; added back as a step after grounding
    comes_back: Return | None = None


def understand(
    model: GroundingModel,
    texts: Sequence[str],
    *,
    state: State | None = None,
    allowed: Allowed | None = None,
    segmenter: Segmenter | None = segment_command,
) -> list[Understanding]:
    """Understand each command (see the module docs); one batched model call for all.

    ``state``, the world the commands are for, lends its words to spelling correction and
    resolves rooms named by their contents ("the room the basket is in"). ``segmenter=None``
    grounds every command as one step (as the paper's test sets are); any other segmenter
    gets the command's read text.
    """
    world = tuple(world_words(state)) if state is not None else ()
    results: list[Understanding | None] = []
    pending: list[tuple[int, _Pending]] = []
    for text in texts:
        problem = text_problem(text)
        if problem is not None:
            results.append(Understanding(str(text), Reading(()), refusal=problem))
            continue
        reading = read_command(model, text, state)
        problem = (
            _question_problem(text, reading)
            or (cell_problem(text, state) if state is not None else None)
            or _idle_saying_problem(text)
            or _telling_problem(reading)
            or _condition_problem(reading, state)
            or _said_otherwise_problem(reading, state)
            or _vague_count_problem(reading)
            or _many_blocks_problem(reading)
            or _unable_problem(reading)
            or turn_problem(reading.read_words)
            or _diagonal_problem(text)
            or _no_room_for_the_block_problem(reading)
            or _moved_and_not_problem(text)
            or _unknown_words_problem(reading, model.vocabulary)
            or _mostly_unknown_problem(reading)
            or _two_rooms_at_once_problem(reading)
        )
        reading, comes_back = _without_return(reading, state, segmenter)
        segments = _segments_of(reading, segmenter, state) if problem is None else []
        tokens = [list(read(model, segment, world).tokens) for segment in segments]
        problem = problem or _segments_problem(segments, tokens)
        if problem is not None:
            results.append(Understanding(text, reading, refusal=problem))
            continue
        pending.append((len(results), _Pending(text, reading, segments, tokens, comes_back)))
        results.append(None)
    flat_texts = [s for _, p in pending for s in p.segments]
    flat_tokens = [t for _, p in pending for t in p.tokens]
    predictions = iter(
        model.predict(flat_texts, allowed=allowed, tokens=flat_tokens) if flat_texts else []
    )
    for index, item in pending:
        grounded = tuple(
            SegmentReading(segment, tuple(words_), next(predictions))
            for segment, words_ in zip(item.segments, item.tokens, strict=True)
        )
        grounded, counted = _with_stated_counts(grounded)
        grounded, rooms_read = _with_stated_rooms(grounded, model.config.goal_confidence_scale)
        grounded, kept_out = _with_kept_out(grounded, item.reading.tokens)
        restated = {c.typed for c in kept_out}  # the last reading of a segment is reported
        counted += [c for c in rooms_read if c.typed not in restated] + kept_out
        problem = next((p for p in map(_movement_problem, grounded) if p), None)
        reading = item.reading
        if counted:
            reading = replace(reading, corrections=(*reading.corrections, *counted))
        if item.comes_back is not None and (back := _with_return(grounded, item.comes_back)):
            grounded = back
            corrections = (*reading.corrections, item.comes_back.correction())
            reading = replace(reading, corrections=corrections)
        unknown = frozenset(reading.ignored)
        objects = unknown_objects(reading.read_words, unknown)
        rooms = unknown_rooms(reading.read_words, unknown)
        if state is not None:
            rooms += unresolved_places(reading.read_words, state)
            rooms += unresolved_distances(reading.read_words, state)
            objects += absent_blocks(reading.read_words, state)
            beside = unknown_beside_blocks(reading.read_words, unknown)
            beside += doubled_blocks(reading.read_words, state)
            problem = problem or _missing_beside_problem(beside, state)
            problem = problem or _other_block_problem(reading.read_words)
            problem = problem or miscount_problem(reading.read_words, state)
        results[index] = Understanding(item.text, reading, grounded, problem, objects, rooms)
    return [r for r in results if r is not None]


def _other_block_problem(words: Sequence[str]) -> str | None:
    other = unresolved_other(words)
    if other is None:
        return None
    return (
        f"not sure which block '{other}' is: the blocks set aside before it leave more than "
        "one (or none); name it by its colour and shape (e.g. 'the blue backpack')"
    )


def _missing_beside_problem(nouns: Sequence[str], state: State) -> str | None:
    """Why a command naming a block nobody has beside one the world has ("the sofa and the
    bag") is not carried out: the Grounding Module's word for the missing one."""
    if not nouns:
        return None
    try:
        resolve_block(describe_block((), nouns[:1]), state)
    except GroundingError as error:
        return str(error)
    return None


def _with_stated_counts(
    segments: tuple[SegmentReading, ...],
) -> tuple[tuple[SegmentReading, ...], list[Correction]]:
    """Movements whose words state one count ("go twice to the west", "3 steps left") take
    that count where the model read another (it read "go twice to the west" as one step):
    the count is in the words, the direction is the model's. Each change is reported."""
    result: list[SegmentReading] = []
    corrections: list[Correction] = []
    for segment in segments:
        step = segment.prediction.task.steps[0]
        count = _stated_count(segment.tokens) if step.kind is UnitKind.ACTION else None
        if count is None or step.arguments == (str(count),):
            result.append(segment)
            continue
        counted = Step(step.unit, (str(count),))
        # as sure as the model is of the direction: the count is read, not guessed
        result.append(_stating(segment, counted, segment.prediction.unit_probability))
        corrections.append(Correction(segment.text, counted.surface()))
    return tuple(result), corrections


def _with_stated_rooms(
    segments: tuple[SegmentReading, ...], scale: float
) -> tuple[tuple[SegmentReading, ...], list[Correction]]:
    """Reach-avoiding readings take their rooms from the words where the words say which is
    which: of the two rooms named, the one right after "avoid", "never", "don't go into"...
    is kept out of, the other reached. The model is surer of the unit than of the order
    ("never enter the yellow room, but do end up in the red room" read as reach yellow). So,
    as for stated counts, the unit is the model's, the rooms are read, and a change is
    reported. The confidence is the unit's, on the goals' log-odds ``scale``: the rooms are
    read, not guessed, even where the model read them the same."""
    result: list[SegmentReading] = []
    corrections: list[Correction] = []
    for segment in segments:
        step = segment.prediction.task.steps[0]
        avoiding = step.unit is CallableUnit.REACH_AVOIDING
        rooms = _stated_avoidance(segment.tokens) if avoiding else None
        if rooms is None:
            result.append(segment)
            continue
        stated = Step(step.unit, tuple(map(room_descriptor, rooms)))
        confidence = scaled_confidence(segment.prediction.unit_probability, scale)
        result.append(_stating(segment, stated, confidence))
        if stated != step:
            corrections.append(Correction(segment.text, stated.surface()))
    return tuple(result), corrections


def _with_kept_out(
    segments: tuple[SegmentReading, ...], command: Sequence[str]
) -> tuple[tuple[SegmentReading, ...], list[Correction]]:
    """Every goal of a command keeps out of the room its words keep out of, once the model
    has read an avoidance in it: "go to the red room first, then to the green room, never
    stepping into yellow" keeps out of yellow on the way to red too, and "put the chair in
    the green room but stay out of the yellow room", which the model reads as the robot's
    own reach-avoiding (no unit says a block's), is the chair's goal kept out of yellow.

    A robot's goal becomes reach-avoiding (a unit of its own); a block's goal keeps its
    unit and gets the room as :attr:`SegmentReading.keep_out`, which the predictor adds to
    the goal's formula. Each change is reported."""
    if not any(s.prediction.task.steps[0].unit is _REACH_AVOIDING for s in segments):
        return segments, []
    kept_out = kept_out_colors(command)
    if len(kept_out) != 1:
        return segments, []
    (avoided,) = kept_out
    result: list[SegmentReading] = []
    corrections: list[Correction] = []
    for segment in segments:
        kept = _kept_out_of(segment, avoided)
        result.append(kept)
        if kept is not segment:
            said = said_keeping_out(kept.prediction.task.steps[0], kept.keep_out)
            corrections.append(Correction(segment.text, said))
    return tuple(result), corrections


_REACH_AVOIDING = CallableUnit.REACH_AVOIDING
#: goal units a block's goal can keep out of a room with
_BLOCK_GOALS = frozenset({CallableUnit.BLOCK_IN_ROOM, CallableUnit.AGENT_AND_BLOCK_IN_ROOM})


def _kept_out_of(segment: SegmentReading, avoided: Color) -> SegmentReading:
    """``segment`` keeping out of the ``avoided`` room (itself where it cannot, or does)."""
    step = segment.prediction.task.steps[0]
    avoid = room_descriptor(avoided)
    if step.unit is _REACH_AVOIDING:
        target = step.arguments[0]
        if step.arguments[1] != avoid or not _moves_a_block(segment.tokens, target):
            return segment
        delivering = Step(CallableUnit.BLOCK_IN_ROOM, (target,))
        return replace(_stating(segment, delivering, None), keep_out=(avoided,))
    if step.kind is not UnitKind.GOAL or avoid in step.arguments:
        return segment
    if step.unit is CallableUnit.AGENT_IN_ROOM:
        return _stating(segment, Step(_REACH_AVOIDING, (step.arguments[0], avoid)), None)
    if step.unit in _BLOCK_GOALS:
        return replace(segment, keep_out=(avoided,))
    return segment


def _moves_a_block(tokens: Sequence[str], target: str) -> bool:
    """Whether an object or shape word stands before the first word of the ``target`` room
    ("put the *chair* in the *green* room"): the room is the block's, not the robot's."""
    color = {DESCRIPTOR_COLOR[target]}
    colors = [i for i, t in enumerate(tokens) if lx.COLOR_NAMES.get(t) == color]
    objects = [i for i, t in enumerate(tokens) if t in lx.SHAPE_NAMES or t in lx.OBJECT_NAMES]
    return bool(colors and objects and objects[0] < colors[0])


def _stating(segment: SegmentReading, stated: Step, confidence: float | None) -> SegmentReading:
    """``segment`` read as ``stated``, whose arguments the words state: sure of them, and as
    sure of the whole as ``confidence`` (``None``: as sure as the model was of its own)."""
    prediction = replace(
        segment.prediction,
        task=Task((stated,)),
        confidence=segment.confidence if confidence is None else confidence,
        argument_probabilities=(1.0,) * len(stated.arguments),
    )
    return replace(segment, prediction=prediction)


def _stated_avoidance(tokens: Sequence[str]) -> tuple[Color, Color] | None:
    """(room to reach, room to keep out of) when ``tokens`` name exactly two rooms, each by
    a word of one colour, and a keep-out phrase stands a few words before one of them."""
    colors: list[Color] = []
    for token in tokens:
        named = lx.COLOR_NAMES.get(token)
        if named is None:
            continue
        if len(named) != 1:
            return None  # "pink": which room it is, the rooms of the world decide
        colors += [c for c in named if c not in colors]
    if len(colors) != 2:
        return None
    kept_out = kept_out_colors(tokens)
    if len(kept_out) != 1 or not kept_out <= set(colors):
        return None
    (avoided,) = kept_out
    return next(c for c in colors if c != avoided), avoided


def _stated_count(tokens: Sequence[str]) -> int | None:
    """The one step count a movement's words state (digits, "once", "twice"), if exactly one
    and a movement can take it."""
    counts = _digit_counts(tokens) + [
        _MULTIPLIER_COUNT[t] for t in tokens if t in _MULTIPLIER_COUNT
    ]
    if len(counts) != 1 or not 1 <= counts[0] <= MAX_STEPS:
        return None
    return counts[0]


def _without_return(
    reading: Reading, state: State | None, segmenter: Segmenter | None
) -> tuple[Reading, Return | None]:
    """The reading without a bare "... and come back" ending (see
    :mod:`draggn.grounding.returns`); only for commands read in a world and segmented, as
    users' are."""
    if state is None or segmenter is None:
        return reading, None
    split = split_return(reading.tokens, state) or _return_as_typed(reading, state)
    if split is None:
        return reading, None
    tokens, comes_back = split
    return replace(reading, tokens=tuple(tokens)), comes_back


def _return_as_typed(reading: Reading, state: State) -> tuple[list[str], Return] | None:
    """A return ending said with words the model lacks ("..., then come home"), found in the
    words as typed: the known words it leaves are those before the ending's."""
    split = split_return(reading.read_words, state)
    if split is None:
        return None
    kept, comes_back = split
    tokens = list(reading.tokens)
    for word in reversed(reading.read_words[len(kept) :]):
        if tokens and tokens[-1] == word:
            tokens.pop()
    return tokens, comes_back


def _with_return(
    segments: tuple[SegmentReading, ...], comes_back: Return
) -> tuple[SegmentReading, ...]:
    """``segments`` and, after a goal, the step back to the start room, as sure as the goal
    (reported as a correction); empty after a movement, where the return does not apply."""
    last = segments[-1]
    step = come_back_step(last.prediction.task.steps[0], comes_back.start)
    if step is None:
        return ()
    prediction = replace(
        last.prediction,
        task=Task((step,)),
        unit_probability=1.0,
        argument_probabilities=(1.0,),
        alternatives=(),
    )
    read_as = tuple(comes_back.correction().read_as.split())  # "then back to the blue room"
    return (*segments, SegmentReading(comes_back.typed, read_as, prediction))


def _segments_of(
    reading: Reading, segmenter: Segmenter | None, state: State | None = None
) -> list[str]:
    if segmenter is None:
        return [reading.text] if reading.tokens else []
    segments = [s for s in segmenter(reading.text) if s.strip()]
    if state is None:
        return segments
    return [part for s in segments for part in split_errand(s, lambda t: _block_room(t, state))]


def _block_room(tokens: list[str], state: State) -> str | None:
    """The colour word of the room the one block ``tokens`` name stands in, if any."""
    color = room_of_block(tokens, state)
    return color.value if color is not None else None
