"""The closed-loop executor re-plans under disturbances and locked doors; open loop fails."""

from __future__ import annotations

import random

import pytest
from strategies_planning import two_doors

from draggn.constants import Action, DoorLock
from draggn.errors import GoalError, LayoutError
from draggn.planning import (
    Disturbance,
    ExecutionStatus,
    execute,
    plan,
    replay,
    solve_mdp,
)
from draggn.world import Dynamics, Goal, State, random_world

GREEN_ROOM = Goal.parse("blockInRoom block0 room1")


def test_plan_executes_without_replanning_in_a_static_world(classic: State) -> None:
    result = execute(classic, GREEN_ROOM)
    assert result.success and result.status is ExecutionStatus.REACHED
    assert result.replans == 0
    assert result.actions == plan(classic, GREEN_ROOM).actions
    assert len(result.states) == len(result.actions) + 1
    assert [s for _, s in result.trace] == list(result.states[1:])


@pytest.mark.parametrize("before_step", [0, 5, 8, 11])
def test_block_moved_mid_execution_closed_loop_succeeds_open_loop_fails(
    classic: State, before_step: int
) -> None:
    # The wind carries the basket to the far east of the red room part-way through.
    wind = [Disturbance(before_step, "block0", (7, 1))]
    planned = plan(classic, GREEN_ROOM)
    open_loop = replay(classic, GREEN_ROOM, planned.actions, disturbances=wind)
    closed = execute(classic, GREEN_ROOM, disturbances=wind)
    assert not open_loop.success, str(open_loop.final_state)
    assert closed.success, str(closed.final_state)
    assert closed.replans == (0 if before_step == 0 else 1)
    assert closed.steps[before_step].disturbed
    assert GREEN_ROOM.holds(closed.final_state)


def test_disturbance_callback_is_called_before_every_step(classic: State) -> None:
    seen: list[int] = []

    def gust(index: int, state: State) -> State | None:
        seen.append(index)
        return state.with_block_at("block0", 1, 1) if index == 3 else None

    result = execute(classic, GREEN_ROOM, disturbances=gust)
    assert result.success
    assert seen[: len(result.steps)] == list(range(len(result.steps)))
    assert result.replans == 1


def test_locked_door_triggers_a_replan_through_the_other_door() -> None:
    state = two_doors((DoorLock.UNKNOWN, DoorLock.UNLOCKED))
    goal = Goal.parse("agentInRoom agent0 room1")
    result = execute(state, goal, dynamics=Dynamics(lock_probability=1.0))
    assert result.success
    assert result.replans == 1
    assert result.final_state.lock_of("door0") is DoorLock.LOCKED
    # the first plan headed for door0, the second one goes around through door1
    assert len(result.plans) == 2 and len(result.plans[1]) > len(result.plans[0])


def test_all_doors_locked_ends_unsatisfiable() -> None:
    state = two_doors((DoorLock.UNKNOWN, DoorLock.UNKNOWN))
    result = execute(
        state, Goal.parse("agentInRoom agent0 room1"), dynamics=Dynamics(lock_probability=1.0)
    )
    assert not result.success
    assert result.status is ExecutionStatus.UNSATISFIABLE
    assert result.replans == 2


@pytest.mark.parametrize("seed", range(4))
def test_slip_is_absorbed_by_replanning(classic: State, seed: int) -> None:
    dynamics = Dynamics(slip_probability=0.3)
    result = execute(classic, GREEN_ROOM, dynamics=dynamics, rng=random.Random(seed))
    again = execute(classic, GREEN_ROOM, dynamics=dynamics, rng=random.Random(seed))
    assert result.success
    assert result.actions == again.actions  # same seed, same run


def test_policy_execution_under_slip_and_wind(classic: State) -> None:
    dynamics = Dynamics(slip_probability=0.3)
    policy = solve_mdp(classic, GREEN_ROOM, dynamics=dynamics, method="vi")
    wind = [Disturbance(6, "block0", (7, 1))]
    result = execute(
        classic,
        GREEN_ROOM,
        dynamics=dynamics,
        rng=random.Random(1),
        policy=policy,
        disturbances=wind,
    )
    assert result.success
    assert result.replans == 0  # the policy covers every reachable state, wind included


def test_step_cap_and_errors(classic: State) -> None:
    capped = execute(classic, GREEN_ROOM, max_steps=3)
    assert not capped.success and capped.status is ExecutionStatus.MAX_STEPS
    assert len(capped.steps) == 3
    with pytest.raises(GoalError, match="block9"):
        execute(classic, Goal.parse("blockInRoom block9 room1"))
    with pytest.raises(LayoutError, match="wall"):
        execute(classic, GREEN_ROOM, disturbances=[Disturbance(1, "block0", (0, 0))])


def test_to_dict_reports_the_run(classic: State) -> None:
    wind = [Disturbance(5, "block0", (7, 1))]
    payload = execute(classic, GREEN_ROOM, disturbances=wind).to_dict()
    assert payload["success"] is True
    assert payload["replans"] == 1
    assert payload["disturbed_at"] == [5]
    assert all(a in {x.label for x in Action} for a in payload["actions"])


def test_wind_that_finishes_the_job_ends_the_run(classic: State) -> None:
    # a gust that drops the basket in the green room before step 2: nothing left to do
    wind = [Disturbance(2, "block0", (1, 6))]
    result = execute(classic, GREEN_ROOM, disturbances=wind)
    assert result.success and len(result.steps) == 2
    assert GREEN_ROOM.holds(result.final_state)
    assert not GREEN_ROOM.holds(result.steps[-1].state)
    late = replay(classic, GREEN_ROOM, plan(classic, GREEN_ROOM).actions[:2], disturbances=wind)
    assert late.success and late.final_state == result.final_state


def test_budget_stop_falls_back_to_weighted_astar() -> None:
    rng = random.Random(0)
    state = random_world(rng, 6, 3, 25)
    rooms = [room.name for room in state.layout.rooms]
    goal = Goal.parse(" ".join(f"blockInRoom {b.name} {rng.choice(rooms)}" for b in state.blocks))
    quick = plan(state, goal, planner="wastar", max_nodes=50_000)
    assert quick.solved
    budget = quick.expanded + 1  # enough for weighted A*, not for the optimal search
    if plan(state, goal, max_nodes=budget).solved:
        pytest.skip("this world's goal is easy enough for optimal A* within the budget")
    strict = execute(state, goal, max_nodes=budget, fallback=False)
    assert strict.status is ExecutionStatus.BUDGET_EXCEEDED
    relaxed = execute(state, goal, max_nodes=budget)
    assert relaxed.success, relaxed.status
    assert goal.holds(relaxed.final_state)
    assert len(relaxed.actions) == quick.length


def test_policy_gaps_are_filled_by_planning(classic: State) -> None:
    # RTDP values only the states its trials visit; after the wind the basket is somewhere
    # the policy never saw, so the executor plans from there (and follows the policy again
    # once it is back in states the policy knows).
    dynamics = Dynamics(slip_probability=0.2)
    policy = solve_mdp(classic, GREEN_ROOM, dynamics=dynamics, method="rtdp")
    far = [Disturbance(3, "block0", (7, 1))]
    assert not policy.covers(classic.with_block_at("block0", 7, 1))
    result = execute(
        classic,
        GREEN_ROOM,
        dynamics=dynamics,
        rng=random.Random(2),
        policy=policy,
        disturbances=far,
    )
    assert result.success
    assert result.replans >= 1
