"""Temporal planning: A* over world x residual is as short as BFS, its runs satisfy the
formula, and avoiding a room makes it go round (or say why it cannot)."""

from __future__ import annotations

import random
from collections import deque

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies_planning import small_worlds
from strategies_temporal import (
    SHAPES,
    formulas_for,
    reference_shortest,
    robot_colors,
    shape_formula,
)

from draggn.constants import Color, PlanStatus
from draggn.errors import GoalError
from draggn.grounding.temporal import bind_formula
from draggn.planning import PlanResult, plan, plan_formula, replay_deterministic
from draggn.planning.compiled import INF
from draggn.planning.temporal import build_product, start_residual
from draggn.world import Agent, State, classic_state, load_world, random_world
from draggn.world.ltl import Formula, holds_on_run, parse_formula

#: BFS over the product stops here (far above what these small worlds need)
BFS_NODES = 300_000


def _bound(text: str, state: State) -> Formula:
    return bind_formula(parse_formula(text), state)


def _satisfies(state: State, formula: Formula, result: PlanResult) -> bool:
    return holds_on_run(formula, replay_deterministic(state, result.actions))


# -- optimality and soundness on random worlds ---------------------------------------------


@st.composite
def worlds_and_formulas(draw: st.DrawFn) -> tuple[State, Formula]:
    state = draw(small_worlds(max_blocks=1))
    return state, draw(formulas_for(state))


@settings(max_examples=60)
@given(problem=worlds_and_formulas())
def test_astar_is_as_short_as_bfs_over_the_product_and_its_run_satisfies(
    problem: tuple[State, Formula],
) -> None:
    state, formula = problem
    fast = plan_formula(state, formula)
    reference = plan_formula(state, formula, planner="bfs", max_nodes=BFS_NODES)
    assert reference.status is not PlanStatus.BUDGET_EXCEEDED
    assert fast.status is reference.status, (fast.reason, reference.reason)
    if fast.solved:
        assert fast.length == reference.length
        assert _satisfies(state, formula, fast)
        assert _satisfies(state, formula, reference)
    else:
        assert fast.status is PlanStatus.UNSATISFIABLE and fast.reason


@settings(max_examples=40)
@given(problem=worlds_and_formulas())
def test_weighted_astar_runs_satisfy_and_are_at_most_twice_as_long(
    problem: tuple[State, Formula],
) -> None:
    state, formula = problem
    quick = plan_formula(state, formula, planner="wastar")
    best = plan_formula(state, formula)
    assert quick.status is best.status
    if best.solved:
        assert quick.length is not None and best.length is not None
        assert best.length <= quick.length <= 2 * best.length
        assert _satisfies(state, formula, quick)


@st.composite
def tiny_worlds_and_formulas(draw: st.DrawFn) -> tuple[State, Formula]:
    """7 x 7 worlds, where BFS over full reference states stays quick."""
    rng = random.Random(draw(st.integers(0, 10_000)))
    state = random_world(rng, draw(st.integers(2, 3)), draw(st.integers(0, 1)), 7)
    return state, draw(formulas_for(state))


@settings(max_examples=25)
@given(problem=tiny_worlds_and_formulas())
def test_plan_length_equals_bfs_over_the_reference_dynamics(
    problem: tuple[State, Formula],
) -> None:
    """The product (compiled moves, canonical facing, interned residuals) loses no run:
    the shortest run over full states and every action is no shorter."""
    state, formula = problem
    assert plan_formula(state, formula).length == reference_shortest(state, formula)


@settings(max_examples=40)
@given(problem=worlds_and_formulas())
def test_the_bound_never_overestimates_along_a_shortest_plan(
    problem: tuple[State, Formula],
) -> None:
    """Admissibility, state by state: at each state of a shortest plan the bound is at most
    the actions left."""
    state, formula = problem
    result = plan_formula(state, formula, planner="bfs", max_nodes=BFS_NODES)
    if not result.solved or not result.actions:
        return
    residual = start_residual(formula, state)
    product = build_product(state, formula, residual)
    heuristic = product.heuristic()
    key = product.start
    for done, action in enumerate(result.actions):
        assert heuristic(key) <= len(result.actions) - done
        key = dict(product.successors(key))[int(action)]
    assert product.is_goal()(key)


# -- the classic and four-room worlds ---------------------------------------------------------


def test_green_only_through_red_is_unsatisfiable_with_the_reason(classic: State) -> None:
    formula = _bound("& F C G ! R", classic)
    for planner in ("astar", "bfs"):
        result = plan_formula(classic, formula, planner=planner)
        assert result.status is PlanStatus.UNSATISFIABLE
        assert "green" in result.reason and "red" in result.reason
    fast = plan_formula(classic, formula)
    assert fast.reason == "no run reaches the green room without entering the red room"
    assert fast.expanded == 0  # seen from the bound alone, before any search


def _distance_avoiding(state: State, target: Color, avoid: Color | None) -> int:
    """Moves from the agent to a room of ``target`` over free cells outside ``avoid``'s
    rooms (blocks ignored): plain BFS on the layout, independent of the planner."""
    layout = state.layout

    def allowed(cell: tuple[int, int]) -> bool:
        room = layout.room_at(*cell)
        return not layout.is_wall(*cell) and (room is None or room.color is not avoid)

    start = state.agent.cell
    seen, frontier = {start}, deque([(start, 0)])
    while frontier:
        (x, y), depth = frontier.popleft()
        room = layout.room_at(x, y)
        if room is not None and room.color is target:
            return depth
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if (nx, ny) not in seen and allowed((nx, ny)):
                seen.add((nx, ny))
                frontier.append(((nx, ny), depth + 1))
    raise AssertionError("unreachable")


def _four_rooms_from(cell: tuple[int, int]) -> State:
    state = load_world("four-rooms")
    return State(state.layout, Agent(*cell, state.agent.direction), state.blocks)


#: start cells in the blue room: (8, 8) is as far from the green door as from the yellow
#: one; (6, 9) is next to the green door; (8, 6) next to the yellow door
FOUR_ROOM_CASES = [
    ((8, 8), "& F R G ! C", Color.RED, Color.GREEN, False),
    ((8, 8), "& F R G ! Y", Color.RED, Color.YELLOW, False),
    ((6, 9), "& F R G ! C", Color.RED, Color.GREEN, True),
    ((8, 6), "& F R G ! Y", Color.RED, Color.YELLOW, True),
    ((6, 9), "& F Y G ! C", Color.YELLOW, Color.GREEN, False),
]


@pytest.mark.parametrize(("cell", "text", "target", "avoid", "longer"), FOUR_ROOM_CASES)
def test_avoiding_a_room_goes_round_it(
    cell: tuple[int, int], text: str, target: Color, avoid: Color, longer: bool
) -> None:
    state = _four_rooms_from(cell)
    formula = _bound(text, state)
    result = plan_formula(state, formula)
    assert result.solved
    run = replay_deterministic(state, result.actions)
    assert avoid not in robot_colors(run)
    assert robot_colors(run)[-1] is target
    assert holds_on_run(formula, run)
    # the shortest way that avoids the room, and whether avoiding it costs extra steps
    assert result.length == _distance_avoiding(state, target, avoid)
    unconstrained = plan(state, _bound(f"F {text.split()[2]}", state))
    assert unconstrained.length == _distance_avoiding(state, target, None)
    assert (result.length > unconstrained.length) is longer
    if longer:
        assert avoid in robot_colors(replay_deterministic(state, unconstrained.actions))


def test_a_start_in_the_avoided_room_breaks_the_formula() -> None:
    state = load_world("four-rooms")  # the agent starts in the blue room
    result = plan_formula(state, _bound("& F C G ! B", state))
    assert result.status is PlanStatus.UNSATISFIABLE
    assert result.reason.startswith("the start state already breaks the formula")


def test_a_formula_the_start_satisfies_needs_no_action() -> None:
    state = load_world("four-rooms")
    result = plan_formula(state, _bound("F B", state))
    assert result.solved and result.actions == ()


def test_block_and_robot_shapes_in_both_worlds_satisfy() -> None:
    for world in ("classic", "four-rooms"):
        state = load_world(world)
        colors = sorted({room.color for room in state.layout.rooms})
        for shape in SHAPES:
            formula = shape_formula(shape, (colors[0], colors[1], colors[-1], colors[-1]), "block0")
            fast = plan_formula(state, formula)
            reference = plan_formula(state, formula, planner="bfs")
            assert fast.status is reference.status and fast.length == reference.length
            if fast.solved:
                assert _satisfies(state, formula, fast)


# -- the API -----------------------------------------------------------------------------------


def test_plan_accepts_a_formula_and_says_it_in_json(classic: State) -> None:
    formula = _bound("F & C F X", classic)
    result = plan(classic, formula)
    assert result.actions == plan_formula(classic, formula).actions
    payload = result.to_dict()
    assert payload["ltl"] == formula.prefix() == "F & C F block0:blue"
    assert payload["ltl_readable"] == formula.readable()
    assert payload["status"] == "solved" and payload["length"] == len(payload["actions"])


@pytest.mark.parametrize(("max_nodes", "timeout"), [(1, None), (None, 1e-9)])
def test_budgets_stop_the_search(classic: State, max_nodes: int | None, timeout: float) -> None:
    formula = _bound("F & C F X", classic)
    result = plan_formula(classic, formula, planner="bfs", max_nodes=max_nodes, timeout=timeout)
    if timeout is not None and result.status is not PlanStatus.BUDGET_EXCEEDED:
        pytest.skip("the search finished before its first look at the clock")
    assert result.status is PlanStatus.BUDGET_EXCEEDED and "budget" in result.reason


def test_an_unbound_or_unknown_block_is_a_goal_error(classic: State) -> None:
    with pytest.raises(GoalError, match="bind"):
        plan_formula(classic, parse_formula("F X"))
    with pytest.raises(GoalError, match="block7"):
        plan_formula(classic, parse_formula("F block7:green"))


def test_a_colour_without_a_room_is_unsatisfiable(classic: State) -> None:
    result = plan_formula(classic, parse_formula("F yellow"))
    assert result.status is PlanStatus.UNSATISFIABLE and "yellow" in result.reason


def test_a_block_in_a_corner_is_pulled_out() -> None:
    state = classic_state().with_block_at("block0", 1, 1)  # red room corner: only pull frees it
    formula = _bound("F X", state)
    result = plan_formula(state, formula)
    assert result.solved and _satisfies(state, formula, result)
    assert result.length == plan_formula(state, formula, planner="bfs").length


def test_the_bound_of_an_unreachable_target_is_infinite(classic: State) -> None:
    formula = _bound("& F C G ! R", classic)
    product = build_product(classic, formula, start_residual(formula, classic))
    assert product.heuristic()(product.start) >= INF
