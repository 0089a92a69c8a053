"""What the predictor returns: the interpretation of a command and what executing it did."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

from draggn.constants import Action, Color, CommandKind, Outcome
from draggn.language.schema import Step, UnitKind, said_keeping_out
from draggn.language.spelling import Correction
from draggn.models.outputs import Alternative
from draggn.world import ltl
from draggn.world.goals import Goal
from draggn.world.ltl import Formula
from draggn.world.state import State


@dataclass(frozen=True)
class GroundedStep:
    """One segment of the command: its callable unit, arguments, confidence and outcome.

    ``goal`` is the grounded goal of a goal unit (``None`` for movements and for goal units
    that could not be grounded); ``actions`` are the primitive actions this step executed;
    ``replans`` how often its goal was planned again after the world diverged. ``outcome``
    says how it ended and ``message`` why, in words ("moved 1 of 3 steps: blocked by the
    wall", "already true: nothing to do").
    """

    text: str
    step: Step
    confidence: float
    #: a bound formula for a temporal unit
    goal: Goal | Formula | None = None
    actions: tuple[Action, ...] = ()
    success: bool = True
    message: str | None = None
    replans: int = 0
    outcome: Outcome = Outcome.DONE
    #: an unsure step's best readings that the world can carry out ("did you mean ...?")
    alternatives: tuple[Alternative, ...] = ()
    #: rooms the step kept out of on its way besides what its unit says ("put the chair in
    #: the green room but stay out of the yellow room")
    keep_out: tuple[Color, ...] = ()

    @property
    def kind(self) -> UnitKind:
        return self.step.kind

    @property
    def ltl(self) -> str | None:
        """A goal step's meaning as a formula in the temporal data's prefix syntax (every
        goal is one: ``agentInRoom(roomIsGreen)`` is ``F C``)."""
        if self.kind is not UnitKind.GOAL:
            return None
        return ltl.keeping_out(self.step.formula(), self.keep_out).prefix()

    @property
    def says(self) -> str:
        """The step in words, with the rooms it keeps out of."""
        return said_keeping_out(self.step, self.keep_out)

    def to_dict(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "callable_unit": self.step.unit.value,
            "arguments": list(self.step.arguments),
            "confidence": round(self.confidence, 6),
            "lifted_goal": self.step.label() if self.kind is UnitKind.GOAL else None,
            "grounded_goal": _goal_text(self.goal),
            "ltl": self.ltl,
            "says": self.says,
            "actions": [a.label for a in self.actions],
            "success": self.success,
            "outcome": self.outcome.value,
            "message": self.message,
            "alternatives": [reading.to_json() for reading in self.alternatives],
        }


@dataclass(frozen=True)
class CommandResult:
    """A command, how it was understood, and the behaviour it produced.

    ``trace`` starts with the initial state and has one more state per executed action.
    ``kind`` is ``None`` when nothing could be interpreted (empty command, no known words).
    ``corrections`` are the words read differently from how they were typed, ``ignored`` the
    words the model does not know (they played no part).
    """

    text: str
    kind: CommandKind | None
    steps: tuple[GroundedStep, ...]
    trace: tuple[State, ...]
    success: bool
    message: str | None = None
    corrections: tuple[Correction, ...] = ()
    ignored: tuple[str, ...] = ()

    @property
    def outcome(self) -> Outcome:
        """How the whole command ended: the gravest of its steps' outcomes."""
        if not self.steps:
            return Outcome.REFUSED
        outcomes = {step.outcome for step in self.steps}
        for grave in (Outcome.REFUSED, Outcome.UNSURE, Outcome.FAILED, Outcome.CUT_SHORT):
            if grave in outcomes:
                return grave
        return Outcome.ALREADY_TRUE if outcomes == {Outcome.ALREADY_TRUE} else Outcome.DONE

    @property
    def alternatives(self) -> tuple[Alternative, ...]:
        """What the robot asks about when unsure: the unsure step's readings."""
        return tuple(reading for step in self.steps for reading in step.alternatives)

    @property
    def replans(self) -> int:
        return sum(step.replans for step in self.steps)

    @property
    def actions(self) -> tuple[Action, ...]:
        return tuple(a for step in self.steps for a in step.actions)

    @property
    def initial_state(self) -> State:
        return self.trace[0]

    @property
    def final_state(self) -> State:
        return self.trace[-1]

    @property
    def lifted_goal(self) -> str | None:
        goals = [s.step.label() for s in self.steps if s.kind is UnitKind.GOAL]
        return " | ".join(goals) if goals else None

    @property
    def grounded_goal(self) -> str | None:
        goals = [_goal_text(s.goal) for s in self.steps if s.goal is not None]
        return " | ".join(g for g in goals if g) if goals else None

    @property
    def ltl(self) -> str | None:
        """The goal steps' formulas (prefix syntax), joined as :attr:`lifted_goal` is."""
        formulas = [s.ltl for s in self.steps if s.ltl is not None]
        return " ; ".join(formulas) if formulas else None

    def save_gif(self, path: str | os.PathLike[str]) -> None:
        """An animated GIF of the execution, each frame captioned with its action."""
        from draggn.world.render import save_gif

        captions = ["start", *(a.label for a in self.actions)]
        save_gif(list(self.trace), path, captions=captions[: len(self.trace)])

    def to_dict(self) -> dict[str, Any]:
        """The ``draggn run --json`` payload."""
        return {
            "text": self.text,
            "kind": self.kind.value if self.kind is not None else None,
            "steps": [s.to_dict() for s in self.steps],
            "lifted_goal": self.lifted_goal,
            "grounded_goal": self.grounded_goal,
            "ltl": self.ltl,
            "actions": [a.label for a in self.actions],
            "success": self.success,
            "outcome": self.outcome.value,
            "message": self.message,
            "alternatives": [reading.to_json() for reading in self.alternatives],
            "corrections": [c.to_json() for c in self.corrections],
            "ignored": list(self.ignored),
            "replans": self.replans,
            "final_state": self.final_state.to_dict(),
        }


def _goal_text(goal: Goal | Formula | None) -> str | None:
    """A grounded goal as JSON shows it: propositions, or a bound formula's readable form."""
    if goal is None:
        return None
    return goal.readable() if isinstance(goal, Formula) else str(goal)
