"""Value iteration and RTDP: exact on deterministic worlds, sensible under slip and locks."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from strategies_planning import two_doors, world_and_goal

from draggn.constants import DoorLock, PlanStatus
from draggn.errors import DraggnError
from draggn.planning import plan, rtdp, solve_mdp, value_iteration
from draggn.world import (
    Dynamics,
    Goal,
    State,
    sample,
)


@settings(max_examples=15)
@given(problem=world_and_goal(max_blocks=1))
def test_value_iteration_equals_minus_astar_length_on_deterministic_worlds(
    problem: tuple[State, Goal],
) -> None:
    state, goal = problem
    result = plan(state, goal)
    policy = value_iteration(state, goal, max_states=60_000)
    if policy.status is PlanStatus.BUDGET_EXCEEDED:
        return
    if result.solved:
        assert policy.status is PlanStatus.SOLVED
        assert policy.start_value == pytest.approx(-result.length)
    else:
        assert policy.status is PlanStatus.UNSATISFIABLE


def test_rtdp_equals_astar_on_the_classic_world(classic: State) -> None:
    for text in ("agentInRoom agent0 room1", "blockInRoom block0 room1"):
        goal = Goal.parse(text)
        policy = rtdp(classic, goal, rng=random.Random(0))
        assert policy.converged
        assert policy.start_value == pytest.approx(-plan(classic, goal).length)


def test_following_the_deterministic_policy_reaches_the_goal(classic: State) -> None:
    goal = Goal.parse("blockInRoom block0 room1")
    policy = solve_mdp(classic, goal, method="vi")
    state = classic
    for _ in range(int(policy.expected_steps)):
        action = policy.action(state)
        assert action is not None
        state = sample(state, action, random.Random(0))
    assert goal.holds(state)
    assert policy.action(state) is None  # goal states need no action


def test_slip_makes_the_expected_cost_higher(classic: State) -> None:
    goal = Goal.parse("agentInRoom agent0 room1")
    exact = solve_mdp(classic, goal, method="vi")
    slippery = solve_mdp(classic, goal, method="vi", dynamics=Dynamics(slip_probability=0.2))
    assert slippery.status is PlanStatus.SOLVED
    assert slippery.expected_steps > exact.expected_steps
    approx = solve_mdp(classic, goal, method="rtdp", dynamics=Dynamics(slip_probability=0.2))
    assert approx.converged
    assert approx.start_value == pytest.approx(slippery.start_value, abs=1e-3)
    assert approx.n_states < slippery.n_states  # RTDP only values the states that matter


def test_lock_risk_is_priced_as_a_dead_end_penalty() -> None:
    # With both doors unknown and p = 0.5, the single attempt at a door succeeds half the
    # time; if it locks the agent tries the other door. Fail both (p = 1/4) and it is stuck.
    state = two_doors().with_lockable_doors()
    goal = Goal.parse("agentInRoom agent0 room1")
    policy = solve_mdp(state, goal, method="vi", dynamics=Dynamics(lock_probability=0.5))
    assert policy.status is PlanStatus.SOLVED
    assert policy.expected_steps > 0.25 * policy.dead_end_cost
    assert policy.expected_steps < 0.26 * policy.dead_end_cost + 20


def test_a_locked_only_door_is_a_dead_end() -> None:
    state = two_doors()
    locked = State(state.layout, state.agent, (), (DoorLock.LOCKED, DoorLock.LOCKED))
    policy = solve_mdp(locked, Goal.parse("agentInRoom agent0 room1"), method="vi")
    assert policy.status is PlanStatus.UNSATISFIABLE


def test_state_cap_falls_back_to_rtdp(classic: State) -> None:
    goal = Goal.parse("agentInRoom agent0 room1")
    capped = solve_mdp(classic, goal, method="vi", max_states=50)
    assert capped.status is PlanStatus.BUDGET_EXCEEDED
    auto = solve_mdp(classic, goal, method="auto", max_states=50)
    assert auto.method.value == "rtdp"
    assert auto.start_value == pytest.approx(-9)


def test_bad_method_is_a_clear_error(classic: State) -> None:
    with pytest.raises(DraggnError, match="policy-iteration"):
        solve_mdp(classic, Goal.parse("agentInRoom agent0 room1"), method="policy-iteration")
