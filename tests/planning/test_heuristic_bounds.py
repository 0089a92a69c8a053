"""The A* heuristic never overestimates: h(state) <= the BFS plan length from that state."""

from __future__ import annotations

import random
from dataclasses import replace

from hypothesis import given, settings
from hypothesis import strategies as st
from strategies_planning import world_and_goal

from draggn.constants import Action, PlanStatus
from draggn.planning import plan
from draggn.planning.compiled import INF
from draggn.planning.planner import prepare
from draggn.world import Agent, Goal, State, sample


def _h(state: State, goal: Goal) -> int:
    problem = prepare(state, goal)
    return problem.heuristic(problem.start)


@settings(max_examples=40)
@given(problem=world_and_goal(max_blocks=2), seed=st.integers(0, 1000))
def test_heuristic_is_a_lower_bound_along_random_walks(
    problem: tuple[State, Goal], seed: int
) -> None:
    state, goal = problem
    rng = random.Random(seed)
    for _ in range(4):
        exact = plan(state, goal, planner="bfs", max_nodes=40_000)
        h = _h(state, goal)
        if exact.status is PlanStatus.SOLVED:
            assert h <= exact.length, f"h={h} > {exact.length} for {goal}\n{state}"
        if h >= INF:
            assert exact.status is not PlanStatus.SOLVED, f"dead state is solvable\n{state}"
        for _ in range(6):
            state = sample(state, rng.choice(list(Action)), rng)


def test_heuristic_is_exact_for_a_straight_push(classic: State) -> None:
    # block0 at (2, 2) with the agent right below it: three pushes north reach room1
    below = replace(classic, agent=Agent(2, 1))
    goal = Goal.parse("blockInRoom block0 room1")
    assert _h(below, goal) == 3 == plan(below, goal).length
