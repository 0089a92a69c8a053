"""Executing grounded steps: movement units action by action, goal units closed-loop.

Goal units go to :func:`draggn.planning.execute`, which compares every step's outcome with
the plan's prediction and re-plans when the world diverges (a door that locked, a slip, a
block moved by someone else). Movement units are executed as given — that is what an
action-oriented command means — so a disturbance can make them miss, which is the paper's
argument for goal-based commands.

Disturbances are scheduled over the whole command: ``before_step=k`` means before the k-th
primitive action the command executes, whichever segment it belongs to.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from draggn.constants import Action
from draggn.planning import Disturbance, ExecutionStatus, execute
from draggn.planning.execute import DisturbanceCallback
from draggn.world.dynamics import sample
from draggn.world.goals import Goal
from draggn.world.state import State

if TYPE_CHECKING:
    from draggn.pipeline.predictor import PredictorSettings

FAILURE_MESSAGES: dict[ExecutionStatus, str] = {
    ExecutionStatus.UNSATISFIABLE: "the goal {goal} cannot be reached from here",
    ExecutionStatus.BUDGET_EXCEEDED: "the planner gave up on {goal} (search or re-plan budget)",
    ExecutionStatus.MAX_STEPS: "stopped after {steps} steps without reaching {goal}",
    ExecutionStatus.PLAN_ENDED: "the actions ended without reaching {goal}",
}


@dataclass(frozen=True)
class GoalRun:
    """The executed trajectory of one goal: states (start first), actions, outcome."""

    states: tuple[State, ...]
    actions: tuple[Action, ...]
    success: bool
    replans: int
    message: str | None


class Schedule:
    """Disturbances over a whole command, handed to each segment with the right offset."""

    def __init__(self, disturbances: Sequence[Disturbance] = ()):
        self._by_step: dict[int, list[Disturbance]] = {}
        for disturbance in disturbances:
            self._by_step.setdefault(disturbance.before_step, []).append(disturbance)

    def apply(self, index: int, state: State) -> State | None:
        due = self._by_step.get(index)
        if not due:
            return None
        for disturbance in due:
            state = disturbance.apply(state)
        return state

    def shifted(self, offset: int) -> DisturbanceCallback:
        """The schedule as seen by a segment that starts after ``offset`` actions."""
        return lambda index, state: self.apply(index + offset, state)


def execute_actions(
    state: State,
    actions: tuple[Action, ...],
    settings: PredictorSettings,
    rng: random.Random,
    disturb: DisturbanceCallback,
) -> list[State]:
    """The states after each action (the start state excluded), disturbances applied."""
    states: list[State] = []
    current = state
    for index, action in enumerate(actions):
        current = disturb(index, current) or current
        current = sample(current, action, rng, settings.dynamics)
        states.append(current)
    return states


def execute_goal(
    state: State,
    goal: Goal,
    settings: PredictorSettings,
    rng: random.Random,
    disturb: DisturbanceCallback,
) -> GoalRun:
    """Plan to ``goal`` and follow the plan, re-planning whenever the world diverges."""
    result = execute(
        state,
        goal,
        dynamics=settings.dynamics,
        rng=rng,
        disturbances=disturb,
        max_steps=settings.max_steps,
        max_nodes=settings.plan_max_nodes,
        timeout=settings.plan_timeout,
    )
    message = None
    if not result.success:
        template = FAILURE_MESSAGES.get(result.status, "{goal} was not reached")
        message = template.format(goal=goal, steps=len(result.steps))
    return GoalRun(result.states, result.actions, result.success, result.replans, message)
