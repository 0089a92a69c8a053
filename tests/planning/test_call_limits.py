"""Planner limits bound the whole call: the set-up work obeys the deadline and the node
budget, and the faster set-up (corner walks, lazy distances, partial abstractions) agrees
with the plain searches it replaced."""

from __future__ import annotations

import random
from collections import deque
from unittest.mock import patch

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies_planning import small_worlds, world_and_goal

from draggn.constants import PlanStatus
from draggn.planning import abstraction, plan
from draggn.planning.abstraction import MAX_WALK, delivery_values, side_walks
from draggn.planning.compiled import INF, clear_cache, compile_layout
from draggn.planning.goal_model import make_heuristic
from draggn.planning.limits import (
    BudgetExceeded,
    check_deadline,
    search_state_limit,
    time_limit,
)
from draggn.planning.planner import prepare
from draggn.planning.search import Budget, astar
from draggn.world import Goal, State, random_world
from draggn.world.ltl import parse_formula


def big_world() -> State:
    """A world at the layout limit: 100 x 100 cells, 66 rooms, 67 blocks."""
    return random_world(random.Random(1), 66, 67, side=100)


def far_goal(state: State) -> Goal:
    rooms = state.layout.rooms
    return Goal.parse(f"blockInRoom block0 {rooms[-1].name} agentInRoom agent0 {rooms[3].name}")


def _walks_by_search(compiled, block: int) -> dict[tuple[int, int], int]:  # type: ignore[no-untyped-def]
    """Reference: every walk between the block's sides by plain BFS, capped as the module caps."""
    sides = [t[block] for t in compiled.neighbour if t[block] >= 0]
    walks = {}
    for start in sides:
        dist = {start: 0}
        queue = deque([start])
        while queue:
            cell = queue.popleft()
            for other in compiled.near[cell]:
                if other != block and other not in dist:
                    dist[other] = dist[cell] + 1
                    queue.append(other)
        for end in sides:
            if end != start:
                walks[(start, end)] = min(dist.get(end, INF), MAX_WALK + 1)
    return walks


@settings(max_examples=30)
@given(state=small_worlds(max_rooms=4), data=st.data())
def test_corner_walks_equal_the_searched_walks(state: State, data: st.DataObject) -> None:
    compiled = compile_layout(state.layout)
    free = [c for c in range(compiled.n_cells) if compiled.free(c)]
    for block in data.draw(st.lists(st.sampled_from(free), min_size=1, max_size=8)):
        assert side_walks(compiled, block, frozenset()) == _walks_by_search(compiled, block)


@settings(max_examples=30)
@given(state=small_worlds(max_rooms=4), data=st.data())
def test_lazy_distances_equal_the_full_tables(state: State, data: st.DataObject) -> None:
    compiled = compile_layout(state.layout)
    free = [c for c in range(compiled.n_cells) if compiled.free(c)]
    source = data.draw(st.sampled_from(free))
    full = compiled.distances(frozenset((source,)), frozenset())
    lazy = compiled.distances_from(source, frozenset())
    asked = data.draw(st.lists(st.integers(0, compiled.n_cells - 1), max_size=30))
    for cell in asked + list(range(compiled.n_cells)):
        assert lazy[cell] == full[cell]


@settings(max_examples=25)
@given(problem=world_and_goal(max_blocks=2), cap=st.integers(1, 60))
def test_a_partial_abstraction_is_weaker_and_plans_stay_shortest(
    problem: tuple[State, Goal], cap: int
) -> None:
    """Cut short by ``max_nodes``, the abstraction's floor keeps the heuristic admissible."""
    state, goal = problem
    full = prepare(state, goal)
    model, compiled = full.model, full.compiled
    partial = make_heuristic(model, compiled, full.blocked, max_states=cap)
    assert partial(full.start) <= full.heuristic(full.start)
    for _, cells in model.block_targets:
        found = delivery_values(compiled, cells, model.agent_target, full.blocked, cap)
        assert found.complete or len(found.values) <= cap  # a cached complete one is kept
    exact = plan(state, goal, planner="bfs", max_nodes=40_000)
    if exact.status is PlanStatus.SOLVED and model.impossible is None:
        outcome = astar(
            full.start, full.successors, model.goal_test(), partial, Budget(max_nodes=100_000)
        )
        assert outcome.actions is not None and len(outcome.actions) == exact.length


def test_a_spent_deadline_stops_compilation_before_it_starts() -> None:
    clear_cache()
    state = big_world()
    with (
        time_limit(1e-9),
        patch("draggn.planning.compiled._compile", side_effect=AssertionError("compiled")),
        pytest.raises(BudgetExceeded, match=r"compiling the layout"),
    ):
        compile_layout(state.layout)


def test_the_timeout_covers_the_heuristic_set_up() -> None:
    """A timeout that ends during the set-up is BUDGET_EXCEEDED, no search node expanded,
    and the unfinished abstraction is not kept."""
    clear_cache()
    state = big_world()
    looks: list[str] = []
    real = abstraction.check_deadline

    def passing_inside_the_dijkstra(what: str) -> None:
        looks.append(what)
        if len(looks) > 3:
            raise BudgetExceeded(0, f"time budget of 2 s spent ({what})")
        real(what)

    with patch.object(abstraction, "check_deadline", passing_inside_the_dijkstra):
        result = plan(state, far_goal(state), timeout=2)
    assert result.status is PlanStatus.BUDGET_EXCEEDED
    assert result.expanded == 0
    assert "building the heuristic" in result.reason
    kept = compile_layout(state.layout).tables.held()
    assert not any(isinstance(key, tuple) and key[0] == "delivery_values" for key in kept)


def test_max_nodes_caps_the_set_up_on_a_large_world() -> None:
    clear_cache()
    state = big_world()
    seen: list[int] = []
    real = abstraction.delivery_values

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        found = real(*args, **kwargs)
        seen.append(len(found.values))
        return found

    with patch("draggn.planning.goal_model.delivery_values", spy):
        result = plan(state, far_goal(state), max_nodes=100)
    assert result.status is PlanStatus.BUDGET_EXCEEDED and result.expanded == 100
    assert seen and max(seen) <= 100


@pytest.mark.parametrize("temporal", [False, True])
def test_a_deadline_spent_before_the_call_stops_it_at_compilation(temporal: bool) -> None:
    """Inside an outer limit (an executor's, a server's) every planner call is bounded too."""
    from draggn.grounding.temporal import bind_formula

    clear_cache()
    state = random_world(random.Random(1), 5, 3, side=100)  # one room of each colour
    here = state.layout.room_at(state.agent.x, state.agent.y)
    there = next(room for room in state.layout.rooms if room != here)
    goal = Goal.parse(f"agentInRoom agent0 {there.name}")
    formula = f"F {there.color.value}"
    target = bind_formula(parse_formula(formula), state) if temporal else goal
    with time_limit(1e-9):
        result = plan(state, target, timeout=30)
    assert result.status is PlanStatus.BUDGET_EXCEEDED
    assert "compiling the layout" in result.reason and result.expanded == 0


def test_nested_limits_keep_the_earlier_deadline() -> None:
    with time_limit(1000.0) as outer, time_limit(1e-9) as inner:
        assert inner is not None and outer is not None and inner < outer
        with pytest.raises(BudgetExceeded, match="1e-09 s"):
            check_deadline("testing")
    with time_limit(1e-9), time_limit(1000.0), pytest.raises(BudgetExceeded):
        check_deadline("testing")
    check_deadline("no limit in force")  # nothing raised


def test_a_search_stops_when_it_would_hold_too_many_states() -> None:
    def successors(s: tuple[int, ...]) -> list[tuple[int, tuple[int, ...]]]:
        return [(0, (s[0] + 1,)), (1, (s[0] + 2,))]  # an endless line

    with pytest.raises(BudgetExceeded, match="memory budget of 50 search states") as stop:
        astar((0,), successors, lambda s: False, lambda s: 0, Budget(max_states=50))
    assert stop.value.expanded < 50


@given(length=st.integers(2, 400))
def test_the_state_limit_shrinks_with_the_key(length: int) -> None:
    assert search_state_limit(length + 1) <= search_state_limit(length)
    assert search_state_limit(length) * (8 * length) <= 160 * 1024 * 1024
