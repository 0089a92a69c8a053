"""Executing grounded steps: movement units action by action, goal units closed-loop.

Goal units go to :func:`draggn.planning.execute`, which compares every step's outcome with
the plan's prediction and re-plans when the world diverges (a door that locked, a slip, a
block moved by someone else). Movement units are executed as given — that is what an
action-oriented command means — so a disturbance can make them miss, which is the paper's
argument for goal-based commands.

Disturbances are scheduled over the whole command: ``before_step=k`` means before the k-th
primitive action the command executes, whichever segment it belongs to; :func:`shifted`
renumbers them for a segment.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

from draggn.constants import DIRECTION_DELTAS, Action
from draggn.planning import Disturbance, ExecutionResult, ExecutionStatus, execute, run_actions
from draggn.world.dynamics import step
from draggn.world.goals import Goal
from draggn.world.ltl import Formula, say
from draggn.world.state import State

if TYPE_CHECKING:
    from draggn.pipeline.predictor import PredictorSettings

FAILURE_MESSAGES: dict[ExecutionStatus, str] = {
    ExecutionStatus.UNSATISFIABLE: "the goal {goal} cannot be reached from here",
    ExecutionStatus.BUDGET_EXCEEDED: "the planner gave up on {goal} (search or re-plan budget)",
    ExecutionStatus.MAX_STEPS: "stopped after {steps} steps without reaching {goal}",
    ExecutionStatus.PLAN_ENDED: "the actions ended without reaching {goal}",
}


def shifted(disturbances: Sequence[Disturbance], offset: int) -> tuple[Disturbance, ...]:
    """The disturbances still to come for a segment that starts after ``offset`` actions."""
    return tuple(
        replace(d, before_step=d.before_step - offset)
        for d in disturbances
        if d.before_step >= offset
    )


def execute_actions(
    state: State,
    actions: tuple[Action, ...],
    settings: PredictorSettings,
    rng: random.Random,
    disturbances: Sequence[Disturbance] = (),
) -> list[State]:
    """The states after each action (the start state excluded), disturbances applied."""
    steps = run_actions(
        state, actions, dynamics=settings.dynamics, rng=rng, disturbances=disturbances
    )
    return [step.state for step in steps]


def execute_goal(
    state: State,
    goal: Goal | Formula,
    settings: PredictorSettings,
    rng: random.Random,
    disturbances: Sequence[Disturbance] = (),
) -> ExecutionResult:
    """Plan to ``goal`` and follow the plan, re-planning whenever the world diverges."""
    return execute(
        state,
        goal,
        dynamics=settings.dynamics,
        rng=rng,
        disturbances=disturbances,
        max_steps=settings.max_steps,
        max_nodes=settings.plan_max_nodes,
        timeout=settings.plan_timeout,
    )


def movement_message(start: State, states: Sequence[State]) -> str | None:
    """ "moved 1 of 3 steps: blocked by the wall" when some moves went nowhere, else ``None``.

    A move goes nowhere when the agent stays in its cell: a wall is ahead, or a block that
    cannot be pushed further.
    """
    moved = moves_made(start, states)
    if moved == len(states):
        return None
    before, blocker = start, None
    for after in states:
        if _stayed(before, after):
            blocker = _what_blocks(before, after)
            break
        before = after
    return f"moved {moved} of {len(states)} step(s): blocked by {blocker}"


def steps_to_the_wall(state: State, action: Action) -> int:
    """How many times ``action`` moves the agent to another cell from ``state`` before a
    wall (or a block it cannot push) stops it, under deterministic dynamics: the count of
    "go down until you hit the wall". Bounded by the grid, since every move changes cell."""
    count, current = 0, state
    for _ in range(state.layout.width * state.layout.height):
        after = step(current, action)
        if _stayed(current, after):
            break
        count, current = count + 1, after
    return count


def moves_made(start: State, states: Sequence[State]) -> int:
    """How many of the moves from ``start`` through ``states`` took the agent to another
    cell (a move into a wall, or against a block that cannot be pushed, takes it nowhere)."""
    pairs = zip((start, *states), states, strict=False)
    return sum(not _stayed(before, after) for before, after in pairs)


def _stayed(before: State, after: State) -> bool:
    return (after.agent.x, after.agent.y) == (before.agent.x, before.agent.y)


def _what_blocks(before: State, after: State) -> str:
    """What stands in the cell the agent faces after a move that went nowhere."""
    dx, dy = DIRECTION_DELTAS[after.agent.direction]
    x, y = after.agent.x + dx, after.agent.y + dy
    block = before.block_at(x, y)
    if block is not None:
        return f"the {block.describe()}, which cannot be pushed further"
    return "the wall"


def describe_goal(goal: Goal | Formula) -> str:
    """A grounded goal as messages name it: the propositions, or a formula in words."""
    if isinstance(goal, Goal):
        return str(goal)
    return f"'{say(goal)}' ({goal.readable()})"


def already_true_message(goal: Goal | Formula) -> str:
    return f"already true: {describe_goal(goal)} holds, so there is nothing to do"


def failure_message(result: ExecutionResult) -> str | None:
    """Why an execution did not reach its goal, in words (``None`` if it did)."""
    if result.success:
        return None
    template = FAILURE_MESSAGES.get(result.status, "{goal} was not reached")
    message = template.format(goal=describe_goal(result.goal), steps=len(result.steps))
    return f"{message}: {result.reason}" if result.reason else message
