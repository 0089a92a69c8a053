"""Executing grounded steps: movement units step by step, goal units by planning.

Goal units go to the planner and are executed closed-loop: every step's outcome is compared
with the plan's prediction, and a divergence (a door that locked, a slip) triggers a new plan
from where the robot really is.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import TYPE_CHECKING

from draggn.constants import Action, PlanStatus
from draggn.planning import plan
from draggn.world.dynamics import Dynamics, sample
from draggn.world.goals import Goal
from draggn.world.state import State

if TYPE_CHECKING:
    from draggn.pipeline.predictor import PredictorSettings


@dataclass(frozen=True)
class GoalRun:
    """The executed trajectory of one goal: states (start first), actions, outcome."""

    states: tuple[State, ...]
    actions: tuple[Action, ...]
    success: bool
    replans: int
    message: str | None


def execute_actions(
    state: State, actions: tuple[Action, ...], dynamics: Dynamics, rng: random.Random
) -> list[State]:
    """The states after each action (the start state excluded)."""
    states: list[State] = []
    current = state
    for action in actions:
        current = sample(current, action, rng, dynamics)
        states.append(current)
    return states


def execute_goal(
    state: State, goal: Goal, settings: PredictorSettings, rng: random.Random
) -> GoalRun:
    """Plan to ``goal`` and follow the plan, re-planning whenever the world diverges."""
    states = [state]
    actions: list[Action] = []
    replans = -1
    while not goal.holds(states[-1]):
        if len(actions) >= settings.max_steps:
            return GoalRun(
                tuple(states),
                tuple(actions),
                False,
                max(replans, 0),
                f"gave up after {len(actions)} steps without reaching {goal}",
            )
        replans += 1
        result = plan(
            states[-1],
            goal,
            max_nodes=settings.plan_max_nodes,
            timeout=settings.plan_timeout,
        )
        if result.status is not PlanStatus.SOLVED:
            what = "unreachable" if result.status is PlanStatus.UNSATISFIABLE else "too hard"
            reason = f": {result.reason}" if result.reason else ""
            return GoalRun(
                tuple(states),
                tuple(actions),
                False,
                replans,
                f"goal {goal} is {what} from here{reason}",
            )
        predicted = result.states()
        for expected, action in zip(predicted[1:], result.actions, strict=True):
            observed = sample(states[-1], action, rng, settings.dynamics)
            states.append(observed)
            actions.append(action)
            if observed != expected:
                break
    return GoalRun(tuple(states), tuple(actions), True, max(replans, 0), None)
