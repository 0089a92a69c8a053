"""Plans are valid and shortest; impossible goals and budgets give the right status."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import given, settings
from strategies_planning import two_rooms, world_and_goal

from draggn.constants import Color, Direction, DoorLock, PlanStatus
from draggn.errors import DraggnError, GoalError
from draggn.planning import plan, replay_deterministic
from draggn.planning.planner import WASTAR_WEIGHT
from draggn.world import Agent, Block, Door, Goal, Layout, Room, State, classic_state

BFS_BUDGET = 200_000


@settings(max_examples=60)
@given(problem=world_and_goal(max_blocks=1))
def test_astar_plans_reach_goal_with_bfs_length(problem: tuple[State, Goal]) -> None:
    state, goal = problem
    astar = plan(state, goal)
    bfs = plan(state, goal, planner="bfs", max_nodes=BFS_BUDGET)
    if bfs.status is PlanStatus.BUDGET_EXCEEDED:
        return  # too large for the reference; the other properties still ran elsewhere
    assert astar.status is bfs.status, f"{goal}\n{state}"
    if astar.solved:
        final = replay_deterministic(state, astar.actions)[-1]
        assert goal.holds(final), f"{goal}: {astar.actions}\n{final}"
        assert goal.holds(replay_deterministic(state, bfs.actions)[-1])
        assert astar.length == bfs.length, f"{goal}\n{state}"
        assert astar.expanded <= bfs.expanded or astar.length == 0


@settings(max_examples=25)
@given(problem=world_and_goal(max_blocks=2))
def test_two_block_plans_replay_to_goal(problem: tuple[State, Goal]) -> None:
    state, goal = problem
    result = plan(state, goal, max_nodes=50_000)
    if result.solved:
        assert goal.holds(replay_deterministic(state, result.actions)[-1])
    else:
        assert result.actions == () and result.length is None


@pytest.mark.parametrize(
    ("goal_text", "expected_length"),
    [
        ("agentInRoom agent0 room2", 0),
        ("agentInRoom agent0 room0", 3),
        ("agentInRoom agent0 room1", 9),
    ],
)
def test_classic_agent_goals_have_the_walking_distance(
    classic: State, goal_text: str, expected_length: int
) -> None:
    # Counted by hand on the spec's map: south x3 reaches the red room through door0 at
    # (6, 4); the green room is 4 more west and 2 north through door1 at (2, 4).
    result = plan(classic, Goal.parse(goal_text))
    assert result.status is PlanStatus.SOLVED
    assert result.length == expected_length


def test_classic_block_to_green_room_is_solved_and_shortest(classic: State) -> None:
    goal = Goal.parse("blockInRoom block0 room1")
    astar = plan(classic, goal)
    bfs = plan(classic, goal, planner="bfs")
    assert astar.solved and bfs.solved
    assert astar.length == bfs.length
    assert goal.holds(astar.states()[-1])


def test_pull_brings_a_block_off_a_wall_towards_the_agent() -> None:
    # The block stands against the east wall (x = 6) with the agent just west of it: no push
    # can move it west, but pull swaps them and one push west then puts it in door0 (3, 2).
    rooms = (Room("room0", 4, 0, 0, 6, Color.RED), Room("room1", 4, 0, 0, 3, Color.BLUE))
    layout = Layout("box", 7, 5, rooms, (Door("door0", 2, 3, 2, 3),))
    state = State(layout, Agent(4, 2, Direction.EAST), (Block("block0", 5, 2),))
    goal = Goal.parse("blockInDoor block0 door0")
    result = plan(state, goal)
    assert [a.label for a in result.actions] == ["pull", "west"]
    assert plan(state, goal, planner="bfs").length == 2
    assert goal.holds(result.states()[-1])


@pytest.mark.parametrize(
    "goal_text",
    [
        "roomIsRed room1",  # a false attribute: attributes never change
        "blockInRoom block0 room1 blockInRoom block0 room2",  # one block, two rooms
        "agentInRoom agent0 room0 agentInDoor agent0 door0",  # door0 is not inside room0
    ],
)
def test_statically_impossible_goals_are_unsatisfiable_without_search(
    classic: State, goal_text: str
) -> None:
    result = plan(classic, Goal.parse(goal_text))
    assert result.status is PlanStatus.UNSATISFIABLE
    assert result.expanded == 0
    assert result.reason


def test_true_attribute_is_ignored(classic: State) -> None:
    with_attribute = plan(classic, Goal.parse("roomIsGreen room1 agentInRoom agent0 room1"))
    without = plan(classic, Goal.parse("agentInRoom agent0 room1"))
    assert with_attribute.length == without.length


def test_room_without_door_is_unreachable() -> None:
    layout = two_rooms(())
    state = State(layout, Agent(2, 3), (Block("block0", 2, 2),))
    for goal_text in ("agentInRoom agent0 room1", "blockInRoom block0 room1"):
        for planner in ("astar", "bfs"):
            result = plan(state, Goal.parse(goal_text), planner=planner)
            assert result.status is PlanStatus.UNSATISFIABLE, (goal_text, planner)
            if planner == "astar":  # the heuristic proves it before any search
                assert result.expanded == 0 and "cannot" in result.reason


def test_locked_door_makes_the_other_room_unreachable() -> None:
    layout = two_rooms((Door("door0", 3, 4, 3, 4),))
    state = State(layout, Agent(2, 3), (), (DoorLock.LOCKED,))
    assert plan(state, Goal.parse("agentInRoom agent0 room1")).status is PlanStatus.UNSATISFIABLE
    unknown = replace(state, locks=(DoorLock.UNKNOWN,))
    assert plan(unknown, Goal.parse("agentInRoom agent0 room1")).length == 3


def test_too_many_blocks_for_a_room_is_unsatisfiable() -> None:
    # room1 spans x 4..6, y 0..3: its interior is the two cells (5, 1) and (5, 2)
    rooms = (
        Room("room0", top=6, left=0, bottom=0, right=4, color=Color.RED),
        Room("room1", top=3, left=4, bottom=0, right=6, color=Color.BLUE),
    )
    layout = Layout("small", 9, 7, rooms, (Door("door0", 2, 4, 2, 4),))
    blocks = tuple(Block(f"block{i}", 1 + i, 2) for i in range(3))
    state = State(layout, Agent(2, 5), blocks)
    three = " ".join(f"blockInRoom block{i} room1" for i in range(3))
    result = plan(state, Goal.parse(three))
    assert result.status is PlanStatus.UNSATISFIABLE
    assert result.expanded == 0
    assert "fit" in result.reason
    two_and_agent = "blockInRoom block0 room1 blockInRoom block1 room1 agentInRoom agent0 room1"
    assert plan(state, Goal.parse(two_and_agent)).status is PlanStatus.UNSATISFIABLE


def test_unknown_object_raises_goal_error_naming_it(classic: State) -> None:
    with pytest.raises(GoalError, match="block7"):
        plan(classic, Goal.parse("blockInRoom block7 room1"))
    with pytest.raises(GoalError, match="room5"):
        plan(classic, Goal.parse("agentInRoom agent0 room5"))


@pytest.mark.parametrize("planner", ["astar", "bfs"])
@pytest.mark.parametrize("max_nodes", [1, 5, 20])
def test_node_budget_is_respected(classic: State, planner: str, max_nodes: int) -> None:
    goal = Goal.parse("agentInRoom agent0 room1 blockInRoom block0 room2")
    result = plan(classic, goal, planner=planner, max_nodes=max_nodes)
    assert result.status is PlanStatus.BUDGET_EXCEEDED
    assert result.expanded <= max_nodes
    assert result.actions == ()


def test_time_budget_stops_a_large_search() -> None:
    import random

    from draggn.world import random_world

    state = random_world(random.Random(1), 6, 3, 25)
    goal = Goal.parse(" ".join(f"blockInRoom {b.name} room0" for b in state.blocks))
    result = plan(state, goal, planner="bfs", timeout=0.05)
    assert result.status is PlanStatus.BUDGET_EXCEEDED
    assert "time" in result.reason


def test_bad_planner_arguments_are_clear_errors(classic: State) -> None:
    goal = Goal.parse("agentInRoom agent0 room1")
    with pytest.raises(DraggnError, match="dijkstra"):
        plan(classic, goal, planner="dijkstra")
    with pytest.raises(DraggnError, match="timeout"):
        plan(classic, goal, timeout=0)


def test_plans_are_deterministic(classic: State) -> None:
    goal = Goal.parse("agentInRoom agent0 room2 blockInRoom block0 room1")
    first = plan(classic, goal)
    assert all(plan(classic, goal).actions == first.actions for _ in range(3))


def test_to_dict_has_the_cli_contract(classic: State) -> None:
    payload = plan(classic, Goal.parse("agentInRoom agent0 room0")).to_dict()
    assert {"goal", "status", "actions", "length", "expanded", "seconds"} <= payload.keys()
    assert payload["actions"] == ["south", "south", "south"]
    assert payload["status"] == "solved"
    assert classic_state() == classic  # planning never mutates the input


@settings(max_examples=25)
@given(problem=world_and_goal(max_blocks=2))
def test_weighted_astar_is_within_its_bound(problem: tuple[State, Goal]) -> None:
    state, goal = problem
    optimal = plan(state, goal, max_nodes=50_000)
    quick = plan(state, goal, planner="wastar", max_nodes=50_000)
    if optimal.solved and quick.solved:
        assert goal.holds(replay_deterministic(state, quick.actions)[-1])
        assert optimal.length <= quick.length <= WASTAR_WEIGHT * optimal.length
    if optimal.status is PlanStatus.UNSATISFIABLE:
        assert quick.status is PlanStatus.UNSATISFIABLE
