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
from dataclasses import dataclass

from draggn.constants import CommandKind
from draggn.errors import DraggnError, GroundingError, ModelError
from draggn.grounding import describe_block, ground_step
from draggn.language.anchors import names_something
from draggn.language.schema import Step, Task, UnitKind
from draggn.language.segmentation import segment_command
from draggn.language.tokenize import Vocabulary, tokenize
from draggn.models import GroundingModel, load_model
from draggn.models.config import NEEDS_KIND
from draggn.pipeline.execution import execute_actions, execute_goal, failure_message, shifted
from draggn.pipeline.result import CommandResult, GroundedStep
from draggn.planning import Disturbance
from draggn.world.classic import classic_state
from draggn.world.dynamics import DETERMINISTIC, Dynamics
from draggn.world.state import State

#: commands longer than this are refused rather than read (no command needs a page of text)
MAX_COMMAND_CHARACTERS = 2000
#: at most this many segments per command (bounds execution time on pathological input)
MAX_SEGMENTS = 20


@dataclass(frozen=True)
class PredictorSettings:
    """How the predictor executes what it understood.

    ``min_confidence``: a segment grounded with lower confidence is reported as not
    understood instead of being executed. ``plan_max_nodes``/``plan_timeout`` bound every
    planner call, so an unreachable goal ends with a message instead of a hang.
    """

    dynamics: Dynamics = DETERMINISTIC
    seed: int = 0
    min_confidence: float = 0.0
    plan_max_nodes: int = 2_000_000
    plan_timeout: float = 20.0
    max_steps: int = 500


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
        problem = self._check_text(text)
        if problem is not None:
            return CommandResult(text, None, (), (state,), False, problem)
        segments = segment_command(text)[:MAX_SEGMENTS]
        tokens = [self.model.tokens(segment) for segment in segments]
        unknown = self._unknown_words_message(tokens) or self._vague_message(segments, tokens)
        if unknown is not None:
            return CommandResult(text, None, (), (state,), False, unknown)
        try:
            predictions = self.model.predict(segments, tokens=tokens)
        except GroundingError as error:
            return CommandResult(text, None, (), (state,), False, str(error))
        steps = [
            _Segment(segment, words, prediction.task.steps[0], prediction.confidence)
            for segment, words, prediction in zip(segments, tokens, predictions, strict=True)
        ]
        return self._execute(text, steps, state, execute=execute, disturbances=disturbances)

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
        for segment in steps:
            coming = shifted(disturbances, len(trace) - 1)
            outcome = self._run_step(segment, trace, rng, execute, coming)
            grounded.append(outcome)
            if not outcome.success:
                message = outcome.message
                break
        kinds = {g.kind for g in grounded}
        kind = CommandKind.COMPOUND if len(steps) > 1 else _kind_of(kinds)
        success = all(g.success for g in grounded) and len(grounded) == len(steps)
        return CommandResult(text, kind, tuple(grounded), tuple(trace), success, message)

    # -- internals ------------------------------------------------------------------------

    def _check_text(self, text: str) -> str | None:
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

    def _unknown_words_message(self, segment_tokens: list[list[str]]) -> str | None:
        if not segment_tokens:
            return "no words to ground in the command"
        vocabulary: Vocabulary = self.model.vocabulary
        tokens = [t for words in segment_tokens for t in words]
        known = [t for t in tokens if t in vocabulary]
        if not any(any(ch.isalnum() for ch in t) for t in known):
            shown = ", ".join(repr(t) for t in tokens[:8]) or "(none)"
            return f"not understood: none of the words of the command are known ({shown})"
        return None

    def _vague_message(self, segments: list[str], tokens: list[list[str]]) -> str | None:
        """Refuse the whole command if any part names nothing groundable (nothing moves)."""
        for segment, words in zip(segments, tokens, strict=True):
            if not names_something(words):
                return (
                    f"not understood: '{segment}' names no direction, room or object "
                    "(try e.g. 'go up two steps' or 'go to the red room')"
                )
        return None

    def _run_step(
        self,
        segment: _Segment,
        trace: list[State],
        rng: random.Random,
        execute: bool,
        disturbances: Sequence[Disturbance],
    ) -> GroundedStep:
        """Carry out one segment from ``trace[-1]``, extending ``trace`` with what happened."""
        settings = self.settings
        text, step, confidence = segment.text, segment.step, segment.confidence
        if confidence < settings.min_confidence:
            note = (
                f"not understood: '{text}' grounds to {step} with confidence {confidence:.2f}, "
                f"below the threshold {settings.min_confidence:.2f}"
            )
            return GroundedStep(text, step, confidence, success=False, message=note)
        current = trace[-1]
        if step.kind is UnitKind.ACTION:
            actions = step.primitive_actions()
            if execute:
                trace += execute_actions(current, actions, settings, rng, disturbances)
            return GroundedStep(text, step, confidence, actions=actions)
        try:
            goal = ground_step(step, current, describe_block(segment.tokens))
        except GroundingError as error:
            note = f"cannot ground '{text}' ({step}) in this world: {error}"
            return GroundedStep(text, step, confidence, success=False, message=note)
        if not execute:
            return GroundedStep(text, step, confidence, goal=goal)
        try:
            run = execute_goal(current, goal, settings, rng, disturbances)
        except DraggnError as error:
            note = f"cannot reach {goal}: {error}"
            return GroundedStep(text, step, confidence, goal=goal, success=False, message=note)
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
        )


@dataclass(frozen=True)
class _Segment:
    """One piece of a command on its way to execution: its words and what they ground to."""

    text: str
    tokens: list[str]
    step: Step
    confidence: float


def _kind_of(kinds: set[UnitKind]) -> CommandKind | None:
    if not kinds:
        return None
    if kinds == {UnitKind.ACTION}:
        return CommandKind.ACTION
    if kinds == {UnitKind.GOAL}:
        return CommandKind.GOAL
    return CommandKind.COMPOUND
