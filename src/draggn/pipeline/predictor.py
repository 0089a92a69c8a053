"""The predictor: text + world -> grounded steps -> primitive actions or plans -> execution.

This is draggn's public entry point; the CLI, the HTTP API and the tests all go through it::

    from draggn.pipeline import Predictor
    from draggn.world import classic_state
    predictor = Predictor.default()            # trains the embedded model on first use
    result = predictor.run("take the basket to the green room", classic_state())
    result.success, result.grounded_goal, [a.label for a in result.actions]

Pipeline per command (spec §1): cut the text into segments
(:func:`~draggn.language.segmentation.segment_command`); ground each segment with the model
to a callable unit and its binding arguments; execute movement units as their primitive
actions; resolve goal units with the Grounding Module against the *current* world, plan, and
execute with re-planning. Segments run in order, each from the state the previous left.

Nothing a user types makes :meth:`Predictor.run` raise: bad input becomes a result with
``success=False`` and a message saying what was wrong.
"""

from __future__ import annotations

import os
import random
from collections.abc import Sequence
from dataclasses import dataclass, replace

from draggn.constants import Color, CommandKind, Outcome
from draggn.errors import DraggnError, GroundingError, ModelError
from draggn.grounding import describe_block, ground_step, resolve_block
from draggn.grounding.mentions import TAKING_VERBS, kept_out_colors, loose_room_words
from draggn.grounding.positions import PLACE_OPENERS
from draggn.grounding.temporal import bind_formula
from draggn.language.anchors import COLOR_WORDS, ROOM_WORDS, STEP_WORDS, names_a_block
from draggn.language.lexicon import COLOR_NAMES, KEEP_OUT_WORDS
from draggn.language.schema import (
    DESCRIPTOR_COLOR,
    Slot,
    Step,
    Task,
    UnitKind,
    room_descriptor,
)
from draggn.language.tokenize import tokenize
from draggn.models import GroundingModel, load_model
from draggn.models.calibration import DEFAULT_MIN_CONFIDENCE
from draggn.models.config import NEEDS_KIND
from draggn.models.outputs import Allowed, Alternative
from draggn.models.understanding import Understanding, understand
from draggn.pipeline.execution import (
    already_true_message,
    execute_actions,
    execute_goal,
    failure_message,
    movement_message,
    moves_made,
    shifted,
    steps_to_the_wall,
)
from draggn.pipeline.result import CommandResult, GroundedStep
from draggn.planning import Disturbance
from draggn.world import ltl
from draggn.world.classic import classic_state
from draggn.world.dynamics import DETERMINISTIC, Dynamics
from draggn.world.goals import Goal, Proposition, Relation
from draggn.world.ltl import Formula, holds_on_run
from draggn.world.state import State

#: what a goal unit grounds to: a conjunction for the paper's units, a bound formula for
#: the temporal ones (which constrain the way, so they are checked on the run)
GroundedGoal = Goal | Formula

#: how many readings an unsure robot offers ("did you mean ...?")
READINGS = 3


@dataclass(frozen=True)
class PredictorSettings:
    """How the predictor executes what it understood.

    ``min_confidence``: a segment grounded with lower confidence is reported as not
    understood instead of being executed. ``plan_max_nodes``/``plan_timeout`` bound every
    planner call, so an unreachable goal ends with a message instead of a hang.
    ``lenient_blocks``: in a world with one block, a goal means that block whatever the
    command calls it (see :func:`~draggn.grounding.resolve_block`); scoring the paper's data
    needs it, people using the robot do not.
    """

    dynamics: Dynamics = DETERMINISTIC
    seed: int = 0
    min_confidence: float = DEFAULT_MIN_CONFIDENCE
    lenient_blocks: bool = False
    plan_max_nodes: int = 2_000_000
    plan_timeout: float = 20.0
    max_steps: int = 500


#: what a server's predictor may spend on one plan: a web request at the layout limit
#: answers within about 2 s (then "planner timed out"), where a command line waits longer
SERVER_SETTINGS = PredictorSettings(plan_timeout=2.0)


class Predictor:
    """A grounding model plus the settings that turn its output into behaviour."""

    def __init__(self, model: GroundingModel, settings: PredictorSettings | None = None):
        if model.needs_kind:  # it cannot read free text, whose kind nobody knows in advance
            raise ModelError(NEEDS_KIND)
        self.model = model
        self.settings = settings or PredictorSettings()

    @classmethod
    def from_directory(
        cls, path: str | os.PathLike[str], settings: PredictorSettings | None = None
    ) -> Predictor:
        """A predictor for the model directory at ``path`` (validated, no code executed)."""
        return cls(load_model(path), settings)

    @classmethod
    def default(
        cls, settings: PredictorSettings | None = None, *, progress: bool = True
    ) -> Predictor:
        """A predictor for the embedded default model, trained and cached on first use."""
        from draggn.pipeline.default_model import ensure_default_model

        return cls.from_directory(ensure_default_model(progress=progress), settings)

    @classmethod
    def load(
        cls,
        model_dir: str | os.PathLike[str] | None = None,
        settings: PredictorSettings | None = None,
        *,
        progress: bool = True,
    ) -> Predictor:
        """The model at ``model_dir``, or the embedded default model when it is ``None``."""
        if model_dir:
            return cls.from_directory(model_dir, settings)
        return cls.default(settings, progress=progress)

    # -- interpretation ---------------------------------------------------------------------

    def interpret(self, text: str, state: State | None = None) -> CommandResult:
        """Ground ``text`` without executing it (the trace holds only the current state)."""
        return self.run(text, state, execute=False)

    def run(
        self,
        text: str,
        state: State | None = None,
        *,
        execute: bool = True,
        disturbances: Sequence[Disturbance] = (),
    ) -> CommandResult:
        """Ground, plan and execute one command in ``state`` (the classic world by default).

        ``disturbances`` move blocks behind the robot's back before given actions (numbered
        over the whole command): goal units re-plan around them, movement units cannot.
        """
        state = state if state is not None else classic_state()
        [understanding] = understand(self.model, [text], state=state)
        return self.carry_out(understanding, state, execute=execute, disturbances=disturbances)

    def carry_out(
        self,
        understanding: Understanding,
        state: State,
        *,
        execute: bool = True,
        disturbances: Sequence[Disturbance] = (),
    ) -> CommandResult:
        """Execute what :func:`~draggn.models.understanding.understand` made of a command.

        Every step is checked before the robot moves (confidence, and whether the world has
        the rooms and blocks its goals name), so a command that is partly not understood
        never moves the robot halfway.
        """
        reading = understanding.reading
        # (two rewrites may read one word the same way: "go to green and leave it there")
        corrections, ignored = tuple(dict.fromkeys(reading.corrections)), reading.ignored
        if understanding.refusal is not None:
            return CommandResult(
                understanding.text, None, (), (state,), False, understanding.refusal,
                corrections=corrections, ignored=ignored,
            )  # fmt: skip
        steps = [
            _Segment(
                s.text,
                list(s.tokens),
                s.prediction.task.steps[0],
                s.confidence,
                s.prediction.alternatives,
                understanding.unknown_objects,
                understanding.unknown_rooms,
                s.keep_out,
                s.walks_back,
                s.to_the_wall,
            )
            for s in understanding.segments
        ]
        refused = self._refusal(steps, state)
        if refused is not None:
            kind = _kind_of({s.step.kind for s in steps}, len(steps))
            return CommandResult(
                understanding.text, kind, (refused,), (state,), False, refused.message,
                corrections=corrections, ignored=ignored,
            )  # fmt: skip
        result = self._execute(
            understanding.text, steps, state, execute=execute, disturbances=disturbances
        )
        return replace(result, corrections=corrections, ignored=ignored)

    def execute_task(
        self,
        task: Task,
        state: State | None = None,
        *,
        disturbances: Sequence[Disturbance] = (),
        text: str = "",
    ) -> CommandResult:
        """Execute an already-grounded task (e.g. a dataset label) with full confidence.

        This is the behaviour half of :meth:`run` on its own: it measures execution success
        of a label, independent of any model. ``text``, the command the task labels, tells
        the Grounding Module which block a goal means in a world with several.
        """
        state = state if state is not None else classic_state()
        words = tokenize(text) if text else []
        steps = [_Segment(step.label(), words, step, 1.0) for step in task.steps]
        return self._execute(task.label(), steps, state, execute=True, disturbances=disturbances)

    def _execute(
        self,
        text: str,
        steps: list[_Segment],
        state: State,
        *,
        execute: bool,
        disturbances: Sequence[Disturbance],
    ) -> CommandResult:
        rng = random.Random(self.settings.seed)
        trace: list[State] = [state]
        grounded: list[GroundedStep] = []
        message: str | None = None
        placed: list[Proposition] = []  # blocks earlier goal steps put in rooms stay there
        moved: list[int] = []  # how many moves of each step took the robot to another cell
        for segment in steps:
            coming = shifted(disturbances, len(trace) - 1)
            start = len(trace) - 1
            if segment.walks_back is not None and execute:
                outcome = self._walk_back(segment, moved[segment.walks_back], trace, rng, coming)
            else:
                outcome = self._run_step(segment, trace, rng, execute, coming, tuple(placed))
            moved.append(moves_made(trace[start], trace[start + 1 :]))
            if segment.keep_out:
                outcome = replace(outcome, keep_out=segment.keep_out)
            grounded.append(outcome)
            if not outcome.success:
                message = outcome.message
                break
            if isinstance(outcome.goal, Goal):
                placed = [
                    p for p in outcome.goal.propositions if p.predicate == Relation.BLOCK_IN_ROOM
                ]
        kind = _kind_of({g.kind for g in grounded}, len(steps))
        success = all(g.success for g in grounded) and len(grounded) == len(steps)
        return CommandResult(text, kind, tuple(grounded), tuple(trace), success, message)

    # -- internals ------------------------------------------------------------------------

    def _refusal(self, steps: list[_Segment], state: State) -> GroundedStep | None:
        """The first step that must not run: too unsure, or naming what the world lacks."""
        unknown_room = _unknown_room(steps, state)  # the command's, before any step's
        if unknown_room is not None:
            return unknown_room
        for segment in steps:
            text, step, confidence = segment.text, segment.step, segment.confidence
            missing = self._missing_object(segment, state)
            if missing is not None:
                return missing
            if confidence < self.settings.min_confidence:
                readings = self._readings(segment, state)
                return GroundedStep(
                    text, step, confidence, success=False, message=_unsure_message(segment,
                    readings, self.settings.min_confidence), outcome=Outcome.UNSURE,
                    alternatives=readings,
                )  # fmt: skip
            unnamed = _unnamed_block(segment) or _unnamed_room(segment)
            if unnamed is not None:
                return unnamed
            roomy = self._movement_about_a_room(segment, state)
            if roomy is not None:
                return roomy
            if step.kind is UnitKind.GOAL:
                try:
                    self._ground(segment, state)
                except GroundingError as error:
                    return _cannot_ground(segment, error)
                unsure = (
                    _loose_room(segment, state)
                    or self._route_backwards(segment, state)
                    or self._route_missing_a_room(segment, state)
                )
                if unsure is not None:
                    return unsure
        return None

    def _route_backwards(self, segment: _Segment, state: State) -> GroundedStep | None:
        """Unsure when a route was read against the words that keep out of a room: through
        a room from "go to the red room without passing through the green room or the
        yellow room", or keeping out of the room the robot should reach from "never enter
        the yellow room, but end up in the red room" (read as reach yellow, avoid red).
        That reading is the one sure to be wrong; the readings offered are the others."""
        step = segment.step
        cues = [token for token in segment.tokens if token in KEEP_OUT_WORDS]
        if not cues:
            return None
        if Slot.VIA_ROOM in step.unit.slots:
            said = (
                f"goes through a room ({step.surface()}), but '{cues[0]}' says to keep out of one"
            )
            others = self._readings(segment, state)
            readings = tuple(r for r in others if Slot.VIA_ROOM not in r.step.unit.slots)
        elif Slot.AVOID_ROOM in step.unit.slots and _avoids_the_wrong_room(segment.tokens, step):
            said = f"keeps out of the wrong room ({step.surface()})"
            swapped = Step(
                step.unit, (step.argument(Slot.AVOID_ROOM), step.argument(Slot.AGENT_ROOM))
            )
            readings = (Alternative(Task((swapped,)), segment.confidence),)
        else:
            return None
        return _asking(segment, said, readings)

    def _route_missing_a_room(self, segment: _Segment, state: State) -> GroundedStep | None:
        """Unsure when a route leaves out a room its words name: "go to the magenta room
        without going in the yellow room and then go to the green room" read as reach green
        avoiding yellow would skip magenta. A route's unit holds every room it is about, so
        one left out is a part of the command not carried out (no unit says all of it)."""
        step = segment.step
        if not step.unit.is_temporal:
            return None
        named = {
            c for w in segment.tokens if len(colors := COLOR_NAMES.get(w, ())) == 1 for c in colors
        }
        left_out = named - {DESCRIPTOR_COLOR.get(a) for a in step.arguments}
        if not left_out:
            return None
        rooms = " and ".join(f"the {c.value} room" for c in sorted(left_out, key=str))
        said = f"({step.surface()}) leaves out {rooms}, which the command names"
        return _asking(segment, said, self._readings(segment, state))

    def _movement_about_a_room(self, segment: _Segment, state: State) -> GroundedStep | None:
        """Unsure when a movement's words speak of a room but say neither which (no colour)
        nor how far (no step word): "move the backpack one room over to the right", "to the
        room down on the right side you must go". Read as "go right 1 step", the model has
        kept the direction and lost what the direction was about."""
        tokens = set(segment.tokens)
        if segment.step.kind is not UnitKind.ACTION or not tokens & ROOM_WORDS:
            return None
        if tokens & COLOR_WORDS or tokens & STEP_WORDS:
            return None
        said = f"({segment.step.surface()}) is a movement, but the words speak of a room"
        return _asking(segment, said, self._readings(segment, state))

    def _missing_object(self, segment: _Segment, state: State) -> GroundedStep | None:
        """Refused when the command names an object by a word the model never read and no
        block here is one: whatever the model made of "put a flumph in the green room"
        without "flumph" (the robot's own goal, or a block's), it is a guess, and "there is
        no flumph here" is what is known."""
        nouns = segment.unknown_objects
        taking = bool(segment.tokens) and segment.tokens[0] in TAKING_VERBS
        if Slot.BLOCK_ROOM not in segment.step.unit.slots and not taking:
            # no block moves: after a colour, the unknown word may be the room's ("red rm");
            # not after a verb of taking ("move the green bad to the red room")
            nouns = tuple(noun for noun in nouns if noun.split()[0] not in COLOR_NAMES)
        if not nouns:
            return None
        block = describe_block(segment.tokens, nouns)
        if block.unknown_noun is None:  # a shape word was typed too: ground_step judges it
            return None
        try:
            resolve_block(block, state, lenient=self.settings.lenient_blocks)
        except GroundingError as error:
            return _cannot_ground(segment, error)
        return None

    def _readings(self, segment: _Segment, state: State) -> tuple[Alternative, ...]:
        """The best readings of an unsure segment that this world can carry out (at most
        :data:`READINGS`), the model's own first; readings naming rooms the world lacks are
        replaced by the best ones among its rooms."""
        [within] = self.model.predict(
            [segment.text], allowed=Allowed.for_state(state), tokens=[segment.tokens]
        )
        candidates = [
            Alternative(Task((segment.step,)), segment.confidence),
            *segment.alternatives,
            Alternative(within.task, within.confidence),
            *within.alternatives,
        ]
        readings: dict[Step, Alternative] = {}
        for reading in candidates:
            if reading.step in readings or _against_the_words(segment.tokens, reading.step):
                continue
            if self._feasible(segment, reading.step, state):
                readings[reading.step] = reading
        ranked = sorted(readings.values(), key=lambda reading: -reading.confidence)
        return tuple(ranked[:READINGS])

    def _feasible(self, segment: _Segment, step: Step, state: State) -> bool:
        if step.kind is UnitKind.ACTION:
            return True
        try:
            self._ground(replace(segment, step=step), state)
        except GroundingError:
            return False
        return True

    def _ground(self, segment: _Segment, state: State) -> GroundedGoal:
        block = describe_block(segment.tokens, segment.unknown_objects)
        lenient = self.settings.lenient_blocks
        if segment.keep_out or segment.step.unit.is_temporal:
            formula = ltl.keeping_out(segment.step.formula(), segment.keep_out)
            return bind_formula(formula, state, block, lenient=lenient)
        return ground_step(segment.step, state, block, lenient=lenient)

    def _walk_back(
        self,
        segment: _Segment,
        made: int,
        trace: list[State],
        rng: random.Random,
        disturbances: Sequence[Disturbance],
    ) -> GroundedStep:
        """Walk back a movement that made ``made`` of its moves: as many steps the other way,
        not the count it was told (a wall cut it short), and none if it went nowhere."""
        if made == segment.step.steps:
            return self._run_step(segment, trace, rng, True, disturbances)
        note = f"walked back the {made} step(s) really made, not {segment.step.steps}"
        if made == 0:
            return GroundedStep(
                segment.text, segment.step, segment.confidence,
                message="nothing to walk back: that move went nowhere",
            )  # fmt: skip
        shorter = replace(segment, step=Step(segment.step.unit, (str(made),)))
        outcome = self._run_step(shorter, trace, rng, True, disturbances)
        return replace(outcome, message=outcome.message or note)

    def _run_step(
        self,
        segment: _Segment,
        trace: list[State],
        rng: random.Random,
        execute: bool,
        disturbances: Sequence[Disturbance],
        placed: tuple[Proposition, ...] = (),
    ) -> GroundedStep:
        """Carry out one segment from ``trace[-1]``, extending ``trace`` with what happened.

        ``placed``: blocks that earlier goals of the command put in rooms. A goal step keeps
        them there unless it moves that block itself, so "put the chair in the blue room and
        the basket in the green room" ends with both where they were sent.
        """
        settings = self.settings
        text, step, confidence = segment.text, segment.step, segment.confidence
        current = trace[-1]
        if step.kind is UnitKind.ACTION:
            actions, walled = step.primitive_actions(), None
            if segment.to_the_wall and execute:  # counted from here, however many were read
                free = steps_to_the_wall(current, step.unit.primitive)
                actions, walled = (step.unit.primitive,) * free, _wall_note(free)
            if not execute:
                return GroundedStep(text, step, confidence, actions=actions)
            states = execute_actions(current, actions, settings, rng, disturbances)
            trace += states
            note = movement_message(current, states)
            outcome = Outcome.DONE if note is None else Outcome.CUT_SHORT
            return GroundedStep(
                text, step, confidence, actions=actions, message=note or walled,
                outcome=outcome,
            )  # fmt: skip
        try:
            goal = self._ground(segment, current)
        except GroundingError as error:
            return _cannot_ground(segment, error)
        if isinstance(goal, Goal):
            goal = _keeping(goal, placed)
        if not execute:
            return GroundedStep(text, step, confidence, goal=goal)
        if _holds_now(goal, current):
            return GroundedStep(
                text, step, confidence, goal=goal, message=already_true_message(goal),
                outcome=Outcome.ALREADY_TRUE,
            )  # fmt: skip
        try:
            run = execute_goal(current, goal, settings, rng, disturbances)
        except DraggnError as error:
            note = f"cannot reach {goal}: {error}"
            return GroundedStep(
                text, step, confidence, goal=goal, success=False, message=note,
                outcome=Outcome.FAILED,
            )  # fmt: skip
        trace += run.states[1:]
        return GroundedStep(
            text,
            step,
            confidence,
            goal=goal,
            actions=run.actions,
            success=run.success,
            message=failure_message(run),
            replans=run.replans,
            outcome=Outcome.DONE if run.success else Outcome.FAILED,
        )


@dataclass(frozen=True)
class _Segment:
    """One piece of a command on its way to execution: its words and what they ground to."""

    text: str
    tokens: list[str]
    step: Step
    confidence: float
    #: the model's next readings with their probabilities
    alternatives: tuple[Alternative, ...] = ()
    #: the command's unknown words where it names its block (``Understanding``'s)
    unknown_objects: tuple[str, ...] = ()
    #: the command's rooms this world has none of (``Understanding``'s)
    unknown_rooms: tuple[str, ...] = ()
    #: rooms kept out of on the way (``SegmentReading.keep_out``)
    keep_out: tuple[Color, ...] = ()
    #: the earlier movement this one walks back (``SegmentReading.walks_back``)
    walks_back: int | None = None
    #: a movement as far as the wall, counted where it starts (``SegmentReading.to_the_wall``)
    to_the_wall: bool = False


def _wall_note(free: int) -> str:
    """What a movement as far as the wall did, for the user."""
    if free == 0:
        return "already against the wall: no step to take"
    return f"as far as the wall: {free} step(s)"


def _cannot_ground(segment: _Segment, error: GroundingError) -> GroundedStep:
    """A goal step refused because the world lacks what it names."""
    return _refused(
        segment, f"cannot ground '{segment.text}' ({segment.step}) in this world: {error}"
    )


def _refused(segment: _Segment, message: str) -> GroundedStep:
    return GroundedStep(
        segment.text, segment.step, segment.confidence, success=False, message=message,
        outcome=Outcome.REFUSED,
    )  # fmt: skip


#: the words that name a room: a goal whose words hold none names no room
ROOM_OR_COLOR = COLOR_WORDS | ROOM_WORDS


def _unnamed_block(segment: _Segment) -> GroundedStep | None:
    """Refused when a goal moves a block but its words name none ("rush over to the yellow
    room", corrected to "push over ..."): which block, and whether one should move at all,
    are guesses. An object word the model does not know is :meth:`Predictor._missing_object`'s
    to report."""
    if Slot.BLOCK_ROOM not in segment.step.unit.slots or segment.unknown_objects:
        return None
    if names_a_block(segment.tokens):
        return None
    return _refused(
        segment,
        f"not understood: '{segment.text}' reads as moving a block ({segment.step}) but names "
        "no block (say which, e.g. 'take the basket to the green room')",
    )


def _unknown_room(steps: list[_Segment], state: State) -> GroundedStep | None:
    """Refused when a goal command names a room by a word the model does not know ("go to
    the white room"), or beside another room where no one room lies ("the room above the red
    room", two of them in the classic world): whichever room the model picked, it is a guess."""
    goal = next((s for s in steps if s.step.kind is UnitKind.GOAL), None)
    if goal is None or not goal.unknown_rooms:
        return None
    rooms = goal.unknown_rooms
    colors = ", ".join(color.value for color in state.layout.colors())
    named = rooms[0]
    # "the room below this one" (grounding.positions.unresolved_places), or "white room"
    said = (
        f"'{named}' is no one room here"
        if named.split(" ")[0] in PLACE_OPENERS
        else f"there is no {named} here"
    )
    return _refused(
        goal, f"{said}; the rooms are {colors}" if colors else f"{said}; there are no rooms"
    )


def _unnamed_room(segment: _Segment) -> GroundedStep | None:
    """Refused when a goal's words name no room at all, neither a colour nor a room word
    ("put the basket next to the door"): the room the model chose is a guess. Rooms named
    another way ("here", "the room with the basket", "come back") were rewritten to their
    colours before the model read them; "this room" or "the other room" name one, and on
    the real train split (never trained on) the model reads them right more often than not."""
    if segment.step.kind is not UnitKind.GOAL or set(segment.tokens) & ROOM_OR_COLOR:
        return None
    return _refused(
        segment,
        f"not understood: '{segment.text}' reads as a goal ({segment.step}) but names no "
        "room (say which, e.g. 'the green room')",
    )


def _loose_room(segment: _Segment, state: State) -> GroundedStep | None:
    """Unsure when the room a goal was grounded to was named by a colour word this world
    makes ambiguous ("the pink room" beside a red and a magenta one): the readings offered
    are the same goal with each room the word may mean."""
    colors = [DESCRIPTOR_COLOR.get(argument) for argument in segment.step.arguments]
    for word, meant in loose_room_words(segment.tokens, state).items():
        chosen = next((c for c in colors if c in meant), None)
        if chosen is None:
            continue
        readings = tuple(
            Alternative(Task((step,)), segment.confidence / len(meant))
            for step in _with_room(segment.step, chosen, meant)
        )
        rooms = " or ".join(f"the {color.value} room" for color in meant)
        asked = " or ".join(f"'{r.step.surface()}'" for r in readings)
        message = f"'{word}' could be {rooms} in this world: did you mean {asked}?"
        return GroundedStep(
            segment.text, segment.step, segment.confidence, success=False, message=message,
            outcome=Outcome.UNSURE, alternatives=readings,
        )  # fmt: skip
    return None


def _avoids_the_wrong_room(tokens: Sequence[str], step: Step) -> bool:
    """Whether a reach-avoiding reading swapped its rooms: the room the words keep out of
    (the first colour after "never", "avoid", "without"...) is the one it reaches."""
    kept_out = kept_out_colors(tokens)
    goal = DESCRIPTOR_COLOR.get(step.argument(Slot.AGENT_ROOM))
    avoided = DESCRIPTOR_COLOR.get(step.argument(Slot.AVOID_ROOM))
    return goal in kept_out and avoided not in kept_out


def _against_the_words(tokens: Sequence[str], step: Step) -> bool:
    """Whether ``step`` reads a route against the words that keep out of a room: through a
    room, or keeping out of the one to reach. Never offered as what the user meant."""
    if not any(token in KEEP_OUT_WORDS for token in tokens):
        return False
    slots = step.unit.slots
    return Slot.VIA_ROOM in slots or (
        Slot.AVOID_ROOM in slots and _avoids_the_wrong_room(tokens, step)
    )


def _with_room(step: Step, chosen: Color, meant: tuple[Color, ...]) -> list[Step]:
    """``step`` with the room ``chosen`` named instead by each of ``meant`` (those a step
    can take: a temporal unit's rooms must differ)."""
    steps = []
    for color in meant:
        arguments = tuple(
            room_descriptor(color) if a == room_descriptor(chosen) else a for a in step.arguments
        )
        try:
            steps.append(Step(step.unit, arguments))
        except DraggnError:
            continue
    return steps


def _holds_now(goal: GroundedGoal, state: State) -> bool:
    """Whether ``goal`` is met by staying put: a formula on the run of ``state`` alone."""
    return goal.holds(state) if isinstance(goal, Goal) else holds_on_run(goal, [state])


def _keeping(goal: Goal, placed: tuple[Proposition, ...]) -> Goal:
    """``goal`` and the earlier block placements it does not overrule."""
    moved = {p.args[0] for p in goal.propositions if p.predicate == Relation.BLOCK_IN_ROOM}
    kept = tuple(p for p in placed if p.args[0] not in moved)
    return Goal(kept + goal.propositions) if kept else goal


def _asking(segment: _Segment, said: str, readings: tuple[Alternative, ...]) -> GroundedStep:
    """The robot unsure of ``segment`` because its best reading ``said`` something the words
    do not: it asks about ``readings`` instead of moving."""
    message = f"not sure what '{segment.text}' means: its best reading {said}"
    return GroundedStep(
        segment.text, segment.step, segment.confidence, success=False,
        message=f"{message}. Did you mean {_did_you_mean(readings)}?" if readings else message,
        outcome=Outcome.UNSURE, alternatives=readings,
    )  # fmt: skip


def _did_you_mean(readings: tuple[Alternative, ...]) -> str:
    """ "'go to the green room' (0.42) or 'go left 1 step' (0.08)" """
    return " or ".join(f"'{r.step.surface()}' ({r.confidence:.2f})" for r in readings)


def _unsure_message(segment: _Segment, readings: tuple[Alternative, ...], threshold: float) -> str:
    """ "not sure what 'X' means (...): did you mean 'go to the green room' (0.42) or ...?" """
    head = (
        f"not sure what '{segment.text}' means: its best reading, {segment.step} "
        f"({segment.confidence:.2f}), is below the confidence threshold {threshold:.2f}"
    )
    if not readings:
        return f"{head}; nothing this world can do fits it"
    return f"{head}. Did you mean {_did_you_mean(readings)}?"


def _kind_of(kinds: set[UnitKind], steps: int) -> CommandKind | None:
    if steps > 1:
        return CommandKind.COMPOUND
    if not kinds:
        return None
    if kinds == {UnitKind.ACTION}:
        return CommandKind.ACTION
    if kinds == {UnitKind.GOAL}:
        return CommandKind.GOAL
    return CommandKind.COMPOUND
