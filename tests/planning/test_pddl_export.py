"""PDDL export: well-formed text, and (when installed) Fast Downward agrees with A*."""

from __future__ import annotations

import random

import pytest

from draggn.constants import Action, PlanStatus
from draggn.planning import plan, replay_deterministic
from draggn.planning.pddl import (
    fast_downward_available,
    solve_with_fast_downward,
    strip_marks,
    to_pddl,
)
from draggn.world import Goal, State, random_world

FD_MISSING = fast_downward_available()
needs_fd = pytest.mark.skipif(FD_MISSING is not None, reason=f"Fast Downward: {FD_MISSING}")


def test_problem_lists_every_free_cell_and_object(classic: State) -> None:
    task = to_pddl(classic, Goal.parse("agentInRoom agent0 room1 blockInRoom block0 room2"))
    assert task.marks == 2
    n_free = len(classic.layout.free_cells())
    cells = task.problem.split("(:objects", 1)[1].split("- cell", 1)[0].split()
    assert len(cells) == n_free
    assert "(agent-at c6_6)" in task.problem and "(block-at block0 c2_2)" in task.problem
    assert "(:goal (and (agent-ok) (placed block0)))" in task.problem
    assert task.problem.count("(") == task.problem.count(")")
    assert task.domain.count("(") == task.domain.count(")")


def test_strip_marks_reads_both_plan_formats() -> None:
    steps = ["(move c1_1 c1_2 north south)", "push(c1_2, c1_3, c1_4, block0, north, north)"]
    steps += ["(pull c1_3 c1_4 block0 north south)", "mark-block(block0, c1_3)"]
    assert strip_marks(steps) == (Action.NORTH, Action.NORTH, Action.PULL)


@needs_fd
@pytest.mark.parametrize(
    "goal_text",
    ["blockInRoom block0 room1", "agentInRoom agent0 room1 blockInRoom block0 room2"],
)
def test_fast_downward_finds_plans_of_astar_length(classic: State, goal_text: str) -> None:
    goal = Goal.parse(goal_text)
    external = solve_with_fast_downward(classic, goal)
    assert external.actions is not None, external.status
    assert goal.holds(replay_deterministic(classic, external.actions)[-1])
    assert len(external.actions) == plan(classic, goal).length


@needs_fd
def test_fast_downward_proves_a_false_attribute_unsolvable(classic: State) -> None:
    external = solve_with_fast_downward(classic, Goal.parse("roomIsRed room1"))
    assert external.actions is None
    assert plan(classic, Goal.parse("roomIsRed room1")).status is PlanStatus.UNSATISFIABLE


@needs_fd
def test_fast_downward_agrees_on_a_random_two_block_world() -> None:
    state = random_world(random.Random(7), 3, 2, 9)
    goal = Goal.parse(f"blockInRoom block1 {state.layout.rooms[0].name}")
    ours = plan(state, goal)
    external = solve_with_fast_downward(state, goal)
    assert ours.solved and external.actions is not None
    assert len(external.actions) == ours.length
