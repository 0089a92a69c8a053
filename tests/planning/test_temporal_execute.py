"""Executing temporal goals: the residual follows the run really made, re-plans never cut
through an avoided room, and success means the formula held on that run."""

from __future__ import annotations

import random
from dataclasses import replace

import pytest
from strategies_temporal import robot_colors

from draggn.errors import DraggnError, GoalError
from draggn.grounding.temporal import bind_formula
from draggn.planning import (
    Disturbance,
    ExecutionStatus,
    execute,
    plan,
    replay,
    replay_deterministic,
    solve_mdp,
)
from draggn.world import Agent, Dynamics, Goal, State, load_world
from draggn.world.ltl import Formula, holds_on_run, parse_formula


def _world(name: str = "four-rooms", cell: tuple[int, int] | None = None) -> State:
    state = load_world(name)
    if cell is None:
        return state
    return State(state.layout, Agent(*cell, state.agent.direction), state.blocks)


def _bound(text: str, state: State) -> Formula:
    return bind_formula(parse_formula(text), state)


def test_a_static_world_runs_the_plan_as_made() -> None:
    state = _world()
    formula = _bound("& F R G ! C", state)
    result = execute(state, formula)
    assert result.success and result.status is ExecutionStatus.REACHED
    assert result.replans == 0 and result.actions == plan(state, formula).actions
    assert result.run == result.states
    assert holds_on_run(formula, result.states)
    payload = result.to_dict()
    assert payload["ltl"] == "& F R G ! C" and payload["success"] is True


@pytest.mark.parametrize("before_step", [0, 2, 4, 6])
@pytest.mark.parametrize(("text", "avoided"), [("& F R G ! C", "green"), ("& F R G ! Y", "yellow")])
def test_wind_in_the_way_forces_a_replan_that_still_avoids_the_room(
    before_step: int, text: str, avoided: str
) -> None:
    """The chair is blown onto the cell the plan walks through two steps later."""
    state = _world()
    formula = _bound(text, state)
    planned = replay_deterministic(state, plan(state, formula).actions)
    ahead = planned[min(before_step + 2, len(planned) - 1)].agent.cell
    wind = [Disturbance(before_step, "block0", ahead)]
    result = execute(state, formula, disturbances=wind)
    assert result.success and result.status is ExecutionStatus.REACHED
    assert result.steps[before_step].disturbed
    assert result.replans == (0 if before_step == 0 else 1)  # the first plan sees it at 0
    assert holds_on_run(formula, result.run) and holds_on_run(formula, result.states)
    assert avoided not in [color.value for color in robot_colors(list(result.run)) if color]


def test_a_disturbance_on_the_block_counts_as_a_visited_state() -> None:
    """The block blown into the blue room and back out: 'never let the block into the blue
    room' is broken by the state the wind made, though no action led there."""
    state = _world()
    formula = _bound("& F C G ! X", state)
    wind = [Disturbance(1, "block0", (7, 7)), Disturbance(1, "block0", (2, 2))]

    def gust(index: int, current: State) -> State | None:
        if index != 1:
            return None
        for disturbance in wind:
            current = disturbance.apply(current)
        return current

    result = execute(state, formula, disturbances=[wind[0]])
    assert result.status is ExecutionStatus.UNSATISFIABLE and not result.success
    assert not holds_on_run(formula, result.run)
    # a callback that moves the block in and out again before the same step: the run never
    # saw it inside (the robot is told of the world only between actions)
    calm = execute(state, formula, disturbances=gust)
    assert calm.success


@pytest.mark.parametrize("seed", range(6))
def test_slips_are_replanned_around_and_never_carry_the_robot_into_the_avoided_room(
    seed: int,
) -> None:
    """A slip goes sideways; from a one-cell door sideways is a wall, so a plan that avoids a
    room keeps avoiding it however often the robot slips."""
    state = _world(cell=(8, 6))  # beside the door to the yellow room, which must be avoided
    formula = _bound("& F R G ! Y", state)
    noisy = Dynamics(slip_probability=0.4)
    result = execute(state, formula, dynamics=noisy, rng=random.Random(seed))
    assert result.success and result.status is ExecutionStatus.REACHED
    assert result.success == holds_on_run(formula, result.run)
    assert "yellow" not in [c.value for c in robot_colors(list(result.run)) if c]


def test_a_robot_carried_into_the_avoided_room_gives_up() -> None:
    state = _world()
    formula = _bound("& F R G ! Y", state)

    def carry(index: int, current: State) -> State | None:
        if index != 3:
            return None
        return replace(current, agent=Agent(8, 3, current.agent.direction))

    result = execute(state, formula, disturbances=carry)
    assert result.status is ExecutionStatus.UNSATISFIABLE and not result.success
    assert len(result.steps) == 3 and not holds_on_run(formula, result.run)
    assert result.to_dict()["success"] is False


def test_an_unsatisfiable_formula_does_not_move() -> None:
    state = _world("classic")
    result = execute(state, _bound("& F C G ! R", state))
    assert result.status is ExecutionStatus.UNSATISFIABLE and not result.steps


def test_replay_judges_the_whole_run() -> None:
    state = _world()
    avoid_green, reach_red = _bound("& F R G ! C", state), _bound("F R", state)
    shortest = plan(state, reach_red).actions
    assert replay(state, reach_red, shortest).success
    through_green = plan(_world(cell=(6, 9)), reach_red)
    open_loop = replay(_world(cell=(6, 9)), avoid_green, through_green.actions)
    assert not open_loop.success and open_loop.status is ExecutionStatus.PLAN_ENDED


def test_formula_goals_are_checked_before_anything_moves() -> None:
    state = _world()
    with pytest.raises(GoalError):
        execute(state, parse_formula("F X"))  # "the block" not bound
    policy = solve_mdp(state, Goal.parse("agentInRoom agent0 room0"))
    with pytest.raises(DraggnError, match="policy"):
        execute(state, _bound("F R", state), policy=policy)
