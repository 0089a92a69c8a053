"""From a command as typed to grounded steps: the one grounding path.

``Predictor.run`` (and so ``draggn run``, the HTTP API and the web page) and ``draggn evaluate
--file`` both ground text here, so what is scored is what users run. For each command:

1. **Check** it: not text, empty, or longer than
   :data:`~draggn.models.problems.MAX_COMMAND_CHARACTERS` is refused.
2. **Read** it (:func:`read`): the model's own tokenisation (normalised text for models
   trained that way), then spelling correction of the words the model does not know, against
   its vocabulary, the lexicon and the current world's words. Corrections are kept to be
   reported; words that stay unknown are listed as ignored. Rooms named by their looks or
   contents ("the room the basket is in") are resolved against the world
   (:mod:`draggn.grounding.references`) and reported the same way.
3. **Segment** it (:func:`~draggn.language.segmentation.segment_command`): one segment per
   callable unit.
4. **Gate** it (:mod:`draggn.models.problems`): a question, a description, something the
   robot cannot do, a command none of whose words the model knows or most of whose words it
   does not know, or with a segment that names no direction, room or object, is refused with
   the reason; so is a movement whose count is more than a movement unit takes ("go north
   twenty steps").
5. **Ground** every segment with the model (batched over all commands).

Nothing here moves a robot: :class:`Understanding` is what the predictor executes and what
evaluation scores.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace

from draggn.constants import Action, Color
from draggn.errors import GroundingError
from draggn.grounding.cells import resolve_cells
from draggn.grounding.conditions import check_condition
from draggn.grounding.distances import resolve_distances, unresolved_distances
from draggn.grounding.doors import resolve_doors
from draggn.grounding.elimination import resolve_elimination
from draggn.grounding.every_block import miscount_problem, resolve_every_block
from draggn.grounding.facing import resolve_facing
from draggn.grounding.identifiers import resolve_identifiers
from draggn.grounding.leaving import resolve_leaving
from draggn.grounding.mentions import (
    describe_block,
    kept_out_colors,
    more_rooms_kept_out,
    route_kept_out,
    unknown_beside_blocks,
    unknown_objects,
    unknown_rooms,
    world_words,
)
from draggn.grounding.module import resolve_block
from draggn.grounding.positions import resolve_positions, unresolved_places
from draggn.grounding.references import (
    absent_blocks,
    beside_elsewhere_problem,
    doubled_blocks,
    misplaced_block_problem,
    other_colored_block_problem,
    resolve_holding,
    resolve_references,
    resolve_this_room,
    room_of_block,
    unresolved_room_clauses,
)
from draggn.grounding.returns import (
    TRAILING_MARKS,
    Return,
    come_back_steps,
    fetched_back,
    split_return,
)
from draggn.language import lexicon as lx
from draggn.language.anchors import (
    PLURAL_STEP_NOUNS,
    direction_positions,
    names_any_direction,
    names_something,
)
from draggn.language.schema import (
    DESCRIPTOR_COLOR,
    MAX_STEPS,
    MOVEMENT_ACTION,
    CallableUnit,
    Slot,
    Step,
    Task,
    UnitKind,
    room_descriptor,
    said_keeping_out,
)
from draggn.language.segmentation import segment_command, split_errand
from draggn.language.spelling import Correction
from draggn.language.tokenize import NUMBER_WORDS, Vocabulary
from draggn.models.calibration import scaled_confidence
from draggn.models.grounding_model import GroundingModel
from draggn.models.outputs import Allowed, Prediction
from draggn.models.problems import (
    command_problem,
    particle_problem,
    text_problem,
    to_the_wall_problem,
    to_the_wall_said,
)
from draggn.models.reading import Reading, read_tokens, rewritten
from draggn.world.state import State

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
    #: the movement, by its place among the command's segments, that this step walks back
    #: ("go up 2 and come back"): it takes as many steps as that one really made, so a move
    #: cut short by a wall is not overshot on the way back
    walks_back: int | None = None
    #: a movement as far as the wall ("go all the way down"): as many steps as are free
    #: where it starts, counted when it is carried out, whatever count the model read
    to_the_wall: bool = False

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
    text, eliminated = resolve_elimination(text, state)
    reading = read(model, text, world_words(state))
    if cells or eliminated:
        reading = replace(reading, corrections=(*cells, *eliminated, *reading.corrections))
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
    words, left = resolve_leaving(words, state)
    words, every = resolve_every_block(words, state)
    rewrites = [*named, *here, *faced, *doors, *measured, *placed, *held, *left, *every]
    if rewrites:
        reading = rewritten(reading, words, model.vocabulary, rewrites)
    tokens, rewrites = resolve_references(reading.tokens, state)
    if not rewrites:
        return reading
    return replace(reading, tokens=tuple(tokens), corrections=reading.corrections + tuple(rewrites))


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
    #: the rooms a keep-out phrase lists after its first, taken off before segmenting; kept
    #: out of by every goal after grounding
    also_kept_out: tuple[Color, ...] = ()
    #: the rooms a route's keep-out clause names, taken off before segmenting; kept out of
    #: by every goal after grounding
    route_kept_out: tuple[Color, ...] = ()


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
        problem = command_problem(text, reading, state, model.vocabulary)
        reading, comes_back = _without_return(reading, state, segmenter)
        reading, route_kept = _route_kept_out(reading, model.vocabulary)
        reading, also_kept_out = _one_room_kept_out(reading, model.vocabulary)
        segments = _segments_of(reading, segmenter, state) if problem is None else []
        tokens = [list(read(model, segment, world).tokens) for segment in segments]
        problem = problem or _segments_problem(segments, tokens)
        if problem is not None:
            results.append(Understanding(text, reading, refusal=problem))
            continue
        waiting = _Pending(text, reading, segments, tokens, comes_back, also_kept_out, route_kept)
        pending.append((len(results), waiting))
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
        grounded, directed = _restated(grounded, _stated_direction)
        grounded, counted = _restated(grounded, _stated_count_of)
        counted = directed + counted
        grounded, rooms_read = _with_stated_rooms(grounded, model.config.goal_confidence_scale)
        grounded, kept_out = _with_kept_out(grounded, item.reading.tokens)
        grounded, also = _with_more_kept_out(grounded, item.also_kept_out)
        grounded, routed = _keeping_out(grounded, item.route_kept_out)
        also += routed
        said_again = {c.typed for c in also}  # the last reading of a segment is reported
        kept_out = [c for c in kept_out if c.typed not in said_again] + also
        restated = {c.typed for c in kept_out}  # the last reading of a segment is reported
        counted += [c for c in rooms_read if c.typed not in restated] + kept_out
        problem = next((p for p in map(_movement_problem, grounded) if p), None)
        if all(s.prediction.task.steps[0].kind is UnitKind.ACTION for s in grounded):
            problem = problem or particle_problem(item.reading.read_words, model.vocabulary)
        if item.also_kept_out and not also:
            problem = problem or _UNKEPT_OUT
        grounded, walled = _as_far_as_the_wall(grounded, item.text)
        problem = problem or walled
        reading = item.reading
        if counted:
            reading = replace(reading, corrections=(*reading.corrections, *counted))
        if item.comes_back is not None:
            back = _with_return(grounded, item.comes_back)
            if back is None:
                problem = problem or _unclear_return(item.comes_back)
            else:
                grounded, returned = back
                reading = replace(reading, corrections=(*reading.corrections, returned))
        unknown = frozenset(reading.ignored)
        objects = unknown_objects(reading.read_words, unknown)
        rooms = unknown_rooms(reading.read_words, unknown)
        if state is not None:
            rooms += unresolved_places(reading.read_words, state)
            rooms += unresolved_distances(reading.read_words, state)
            rooms += unresolved_room_clauses(reading.tokens)
            objects += absent_blocks(reading.read_words, state)
            beside = unknown_beside_blocks(reading.read_words, unknown)
            beside += doubled_blocks(reading.read_words, state)
            problem = problem or _missing_beside_problem(beside, state)
            problem = problem or miscount_problem(reading.read_words, state)
            problem = problem or misplaced_block_problem(reading.read_words, state)
            problem = problem or other_colored_block_problem(reading.read_words, state)
            problem = problem or beside_elsewhere_problem(reading.read_words, state)
        results[index] = Understanding(item.text, reading, grounded, problem, objects, rooms)
    return [r for r in results if r is not None]


def _as_far_as_the_wall(
    grounded: tuple[SegmentReading, ...], text: str
) -> tuple[tuple[SegmentReading, ...], str | None]:
    """``grounded`` with its one movement said with no count marked as going as far as the
    wall, where the command says so (:func:`~draggn.models.problems.to_the_wall_said`); a
    refusal where several movements have no count (which one goes to the wall?)."""
    said = to_the_wall_said(text)
    if said is None:
        return grounded, None
    moving = [
        i
        for i, s in enumerate(grounded)
        if s.prediction.task.steps[0].kind is UnitKind.ACTION
        and not any(word.isdigit() for word in s.tokens)
    ]
    if len(moving) != 1:
        return grounded, to_the_wall_problem(said) if moving else None
    [index] = moving
    marked = replace(grounded[index], to_the_wall=True)
    return (*grounded[:index], marked, *grounded[index + 1 :]), None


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


def _restated(
    segments: tuple[SegmentReading, ...],
    restate: Callable[[SegmentReading, Step], SegmentReading | None],
) -> tuple[tuple[SegmentReading, ...], list[Correction]]:
    """Each movement as ``restate`` reads it from its words where they say more than the
    model read (``None``: as the model read it), each change reported."""
    result: list[SegmentReading] = []
    corrections: list[Correction] = []
    for segment in segments:
        step = segment.prediction.task.steps[0]
        stated = restate(segment, step) if step.kind is UnitKind.ACTION else None
        if stated is None:
            result.append(segment)
            continue
        result.append(stated)
        corrections.append(Correction(segment.text, stated.prediction.task.steps[0].surface()))
    return tuple(result), corrections


def _stated_count_of(segment: SegmentReading, step: Step) -> SegmentReading | None:
    """A movement whose words state one count ("go twice to the west", "3 steps left") takes
    that count where the model read another (it read "go twice to the west" as one step):
    the count is in the words, the direction is the model's, and the reading as sure as the
    model is of the direction."""
    count = _stated_count(segment.tokens)
    if count is None or step.arguments == (str(count),):
        return None
    return _stating(segment, Step(step.unit, (str(count),)), segment.prediction.unit_probability)


#: the movement unit that repeats each primitive action
_MOVEMENT_UNIT = {action: unit for unit, action in MOVEMENT_ACTION.items()}


def _stated_direction(segment: SegmentReading, step: Step) -> SegmentReading | None:
    """A movement whose words name one way only ("five steps west, non-stop, here we go")
    takes that way where the model read another (it read that one as going south): the way
    is in the words, the count the model's, and the reading as sure as the model is of its
    count, since the way is read, not guessed."""
    way = _stated_way(segment.tokens)
    if way is None or step.unit.primitive is way:
        return None
    directed = Step(_MOVEMENT_UNIT[way], step.arguments)
    sure_of_count = segment.prediction.argument_probabilities[0]
    return _stating(segment, directed, sure_of_count, keep_arguments=True)


def _stated_way(tokens: Sequence[str]) -> Action | None:
    """The one way a movement's words name (compass or grid words, each as often as said),
    if they name exactly one."""
    words = list(tokens)
    ways = {lx.HEADING[t] for t, way in zip(words, direction_positions(words), strict=True) if way}
    return next(iter(ways)) if len(ways) == 1 else None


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
    kept_out = kept_out_colors(command)
    if len(kept_out) != 1:
        return segments, []
    (avoided,) = kept_out
    segments = tuple(_avoiding_read_second(segment, avoided) for segment in segments)
    if not any(s.prediction.task.steps[0].unit is _REACH_AVOIDING for s in segments):
        return segments, []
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


def _avoiding_read_second(segment: SegmentReading, avoided: Color) -> SegmentReading:
    """A block's errand kept out of a room that the model reads as the block's goal but,
    nearly as sure, as the robot's reach-avoiding of the same room ("put the chair in the
    green room but stay out of the yellow room": 0.39 and 0.41): both readings put the
    block's room where the words put it, so it is read as the reach-avoiding, as sure as the
    two together, and :func:`_kept_out_of` makes it the block's goal kept out of the room."""
    step = segment.prediction.task.steps[0]
    if step.unit not in _BLOCK_GOALS:
        return segment
    target = step.argument(Slot.BLOCK_ROOM)
    if target == room_descriptor(avoided):
        return segment
    avoiding = Step(_REACH_AVOIDING, (target, room_descriptor(avoided)))
    second = next((a for a in segment.prediction.alternatives if a.step == avoiding), None)
    if second is None or not _moves_a_block(segment.tokens, target):
        return segment
    sure = min(1.0, segment.confidence + second.confidence)
    return _stating(segment, avoiding, sure, keep_arguments=True)


def _route_kept_out(reading: Reading, vocabulary: Vocabulary) -> tuple[Reading, tuple[Color, ...]]:
    """``reading`` without the keep-out clause of a route through a room, and the rooms it
    keeps out of: "go to the red room via the yellow room , and don't go in the green room"
    reaches the models as "go to the red room via the yellow room" (no unit says a way
    through one room and not another; the models read one of the two), and every goal
    keeps out of green after grounding (:func:`_keeping_out`)."""
    clause = route_kept_out(reading.read_words)
    if clause is None:
        return reading, ()
    start, end, colours = clause
    words = [*reading.read_words[:start], *reading.read_words[end:]]
    return rewritten(reading, words, vocabulary, ()), colours


def _one_room_kept_out(
    reading: Reading, vocabulary: Vocabulary
) -> tuple[Reading, tuple[Color, ...]]:
    """``reading`` with the rooms a keep-out phrase lists after its first taken off, and
    those rooms: "go to the red room, avoiding the yellow room and the magenta room" reaches
    the models as "... avoiding the yellow room" (no unit keeps out of two rooms, and the
    models, never taught two, read one of them as the room to reach); every goal keeps out of
    the others after grounding (:func:`_with_more_kept_out`)."""
    listed = more_rooms_kept_out(reading.read_words)
    if listed is None:
        return reading, ()
    start, end, colours = listed
    words = [*reading.read_words[:start], *reading.read_words[end:]]
    return rewritten(reading, words, vocabulary, ()), colours


def _with_more_kept_out(
    segments: tuple[SegmentReading, ...], rooms: tuple[Color, ...]
) -> tuple[tuple[SegmentReading, ...], list[Correction]]:
    """Every goal keeps out of ``rooms`` too, once one keeps out of the first room listed
    (the model read it so, or :func:`_with_kept_out` made it so); nothing changes, and
    nothing is reported, where none does: the command is then not understood."""
    goals = [s for s in segments if s.prediction.task.steps[0].kind is UnitKind.GOAL]
    kept = [s for s in goals if s.keep_out or s.prediction.task.steps[0].unit is _REACH_AVOIDING]
    if not kept:
        return segments, []
    return _keeping_out(segments, rooms)


def _keeping_out(
    segments: tuple[SegmentReading, ...], rooms: tuple[Color, ...]
) -> tuple[tuple[SegmentReading, ...], list[Correction]]:
    """Every goal keeping out of ``rooms`` as well (but its own), each change reported."""
    if not rooms:
        return segments, []
    result: list[SegmentReading] = []
    corrections: list[Correction] = []
    for segment in segments:
        step = segment.prediction.task.steps[0]
        own = {DESCRIPTOR_COLOR.get(argument) for argument in step.arguments}
        more = tuple(r for r in rooms if r not in segment.keep_out and r not in own)
        if step.kind is not UnitKind.GOAL or not more:
            result.append(segment)
            continue
        segment = replace(segment, keep_out=(*segment.keep_out, *more))
        result.append(segment)
        corrections.append(Correction(segment.text, said_keeping_out(step, segment.keep_out)))
    return tuple(result), corrections


#: why a command keeping out of several rooms is not carried out when no goal keeps out of one
_UNKEPT_OUT = (
    "not understood: the command keeps out of several rooms, but its reading keeps out of "
    "none (say it again with one room to keep out of per clause, e.g. 'go to the red room, "
    "avoid the yellow room, avoid the green room')"
)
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


def _stating(
    segment: SegmentReading,
    stated: Step,
    confidence: float | None,
    *,
    keep_arguments: bool = False,
) -> SegmentReading:
    """``segment`` read as ``stated``, whose arguments the words state: sure of them, and as
    sure of the whole as ``confidence`` (``None``: as sure as the model was of its own).
    With ``keep_arguments`` the words state the unit, not the arguments: the unit is sure and
    the arguments are as sure as the model was of them."""
    if keep_arguments:
        unit_probability = 1.0
        arguments = segment.prediction.argument_probabilities
    else:
        unit_probability = segment.prediction.unit_probability
        arguments = (1.0,) * len(stated.arguments)
    prediction = replace(
        segment.prediction,
        task=Task((stated,)),
        confidence=segment.confidence if confidence is None else confidence,
        unit_probability=unit_probability,
        argument_probabilities=arguments,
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
    split = _return_as_typed(reading, state)
    if split is None:
        return reading, None
    tokens, comes_back = split
    before = _before_return(reading, tokens)
    fetched = fetched_back(before, comes_back)
    if fetched is not None:  # "go get the basket and come back": the basket comes too
        corrections = (*reading.corrections, Correction(" ".join(before), " ".join(fetched)))
        return replace(reading, tokens=tuple(fetched), corrections=corrections), comes_back
    return replace(reading, tokens=tuple(tokens)), comes_back


def _before_return(reading: Reading, tokens: Sequence[str]) -> list[str]:
    """The words as read (known to the model or not) up to the last of ``tokens``, the
    known words a return ending leaves."""
    words = list(reading.read_words)
    if not tokens:
        return []
    last = max((i for i, word in enumerate(words) if word == tokens[-1]), default=len(words) - 1)
    return words[: last + 1]


def _return_as_typed(reading: Reading, state: State) -> tuple[list[str], Return] | None:
    """A return ending found in the words as typed, words the model lacks after it left off
    ("... and come back dude"), and the known words it leaves: those before the ending's.
    Not in the model's words alone, where a word it lacks inside the ending is gone ("then
    kick back", relax, is no "then back")."""
    words = list(reading.read_words)
    split = split_return(words, state)  # ("then come home": "home" is the ending's)
    ignored = set(reading.ignored)
    while split is None and words and (words[-1] in ignored or words[-1] in TRAILING_MARKS):
        words.pop()
        split = split_return(words, state)
    if split is None:
        return None
    kept, comes_back = split
    tokens = list(reading.tokens)
    while tokens and tokens[-1] not in words[len(kept) :]:  # a known word after the ending
        tokens.pop()
    for word in reversed(words[len(kept) :]):
        if tokens and tokens[-1] == word:
            tokens.pop()
    return tokens, comes_back


def _with_return(
    segments: tuple[SegmentReading, ...], comes_back: Return
) -> tuple[tuple[SegmentReading, ...], Correction] | None:
    """``segments`` and the steps back (:func:`~draggn.grounding.returns.come_back_steps`),
    as sure as what they follow, and the return as reported; ``None`` where the way back is
    not clear (movements after a goal)."""
    last = segments[-1]
    steps = come_back_steps([s.prediction.task.steps[0] for s in segments], comes_back.start)
    if steps is None:
        return None
    said = [_said_as(step, comes_back) for step in steps]
    back = tuple(
        SegmentReading(
            comes_back.typed,
            tuple(words.split()),
            replace(
                last.prediction,
                task=Task((step,)),
                unit_probability=1.0,
                argument_probabilities=(1.0,) * len(step.arguments),
                alternatives=(),
            ),
            walks_back=None if step.kind is UnitKind.GOAL else len(segments) - 1 - index,
        )
        for index, (step, words) in enumerate(zip(steps, said, strict=True))
    )
    if steps[0].kind is UnitKind.GOAL:
        return (*segments, *back), comes_back.correction()
    return (*segments, *back), comes_back.correction("then back the same way: " + ", ".join(said))


def _said_as(step: Step, comes_back: Return) -> str:
    """A step back in words: "then back to the blue room", "go up 2"."""
    if step.kind is UnitKind.GOAL:
        return comes_back.correction().read_as
    return f"go {lx.DIRECTION_WORDS[step.unit][0][0]} {step.arguments[0]}"


def _unclear_return(comes_back: Return) -> str:
    return (
        f"not sure where '{comes_back.typed}' returns to after movements that follow a goal: "
        "the room the robot started in, or where the goal left it (say which, e.g. 'then go "
        f"back to the {comes_back.start.value} room')"
    )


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
