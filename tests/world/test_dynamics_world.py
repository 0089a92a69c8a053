"""Cleanup World dynamics: hand-worked classic trajectories and properties over random worlds.

Classic layout (north up): the red room0 spans y 0..4 (interior x 1..7, y 1..3), the green
room1 and blue room2 sit above it (interiors x 1..3 and x 5..7, y 5..7), door0 is (6, 4)
and door1 is (2, 4). Positions below were worked out by hand from those numbers.
"""

from __future__ import annotations

import math
import random
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.constants import Action, Color, Direction, DoorLock, Shape
from draggn.world import (
    Agent,
    Block,
    Dynamics,
    State,
    classic_state,
    random_world,
    sample,
    step,
    transitions,
    true_propositions,
)

N, S, E, W, PULL = Action.NORTH, Action.SOUTH, Action.EAST, Action.WEST, Action.PULL
FACE_N, FACE_S, FACE_E, FACE_W = Direction.NORTH, Direction.SOUTH, Direction.EAST, Direction.WEST


def classic_with(agent: tuple[int, int, Direction], *blocks: tuple[int, int]) -> State:
    """The classic layout with the agent and blocks placed by hand."""
    base = classic_state()
    placed = tuple(
        Block(f"block{i}", x, y, Color.RED, Shape.BASKET) for i, (x, y) in enumerate(blocks)
    )
    return State(base.layout, Agent(*agent), placed)


def positions(state: State) -> tuple[tuple[int, int, Direction], list[tuple[int, int]]]:
    agent = state.agent
    return (agent.x, agent.y, agent.direction), [b.cell for b in state.blocks]


# -- hand-worked trajectories ------------------------------------------------------------------


def test_push_a_block_along_the_south_wall_until_it_hits_the_west_wall() -> None:
    start = classic_with((5, 1, FACE_W), (4, 1))
    trajectory = start.run([W, W, W, W])
    assert [positions(s) for s in trajectory] == [
        ((5, 1, FACE_W), [(4, 1)]),
        ((4, 1, FACE_W), [(3, 1)]),
        ((3, 1, FACE_W), [(2, 1)]),
        ((2, 1, FACE_W), [(1, 1)]),
        ((2, 1, FACE_W), [(1, 1)]),  # (0, 1) is wall: nothing moves
    ]


def test_push_a_block_north_through_door0_into_the_blue_room() -> None:
    trajectory = classic_with((6, 2, FACE_N), (6, 3)).run([N, N])
    assert positions(trajectory[1]) == ((6, 3, FACE_N), [(6, 4)])
    assert positions(trajectory[2]) == ((6, 4, FACE_N), [(6, 5)])
    assert true_propositions(trajectory[2]) == [
        "agentInDoor agent0 door0",
        "blockInRoom block0 room2",
    ]


def test_push_a_block_south_from_the_blue_room_into_the_red_room() -> None:
    trajectory = classic_with((6, 6, FACE_S), (6, 5)).run([S, S])
    assert positions(trajectory[-1]) == ((6, 4, FACE_S), [(6, 3)])
    assert "blockInRoom block0 room0" in true_propositions(trajectory[-1])


def test_pull_swaps_agent_and_block_and_faces_the_block() -> None:
    classic = classic_state()  # block0 at (2, 2)
    beside = classic_with((3, 2, FACE_W), (2, 2))
    pulled = beside.step(PULL)
    assert positions(pulled) == ((2, 2, FACE_E), [(3, 2)])
    assert positions(pulled.step(PULL)) == ((3, 2, FACE_W), [(2, 2)])  # and back again
    assert classic.step(PULL) == classic  # nothing in front: nothing happens


def test_pull_frees_a_block_from_a_corner() -> None:
    cornered = classic_with((2, 1, FACE_W), (1, 1))
    assert cornered.step(W) == cornered  # pushing it into the wall does nothing
    freed = cornered.step(PULL)
    assert positions(freed) == ((1, 1, FACE_E), [(2, 1)])
    assert positions(freed.step(E)) == ((2, 1, FACE_E), [(3, 1)])  # now it can be pushed out


def test_blocked_moves_still_turn_the_agent() -> None:
    start = classic_state()  # (6, 6) facing south, in the blue room
    trajectory = start.run([N, N, W, W, E, E, E])
    assert [positions(s)[0] for s in trajectory[1:]] == [
        (6, 7, FACE_N),
        (6, 7, FACE_N),  # (6, 8) is the north wall
        (5, 7, FACE_W),
        (5, 7, FACE_W),  # (4, 7) is the wall shared with the green room
        (6, 7, FACE_E),
        (7, 7, FACE_E),
        (7, 7, FACE_E),  # (8, 7) is the east wall
    ]


def test_a_block_that_cannot_move_blocks_the_agent_but_turns_it() -> None:
    against_wall = classic_with((2, 2, FACE_S), (1, 2))
    assert positions(against_wall.step(W)) == ((2, 2, FACE_W), [(1, 2)])
    two_in_a_row = classic_with((4, 2, FACE_S), (3, 2), (2, 2))
    assert positions(two_in_a_row.step(W)) == ((4, 2, FACE_W), [(3, 2), (2, 2)])


def test_a_block_cannot_be_pushed_into_a_wall_beside_a_door() -> None:
    # Block at (5, 3) under the wall cell (5, 4) next to door0: pushing north does nothing.
    state = classic_with((5, 2, FACE_S), (5, 3))
    assert positions(state.step(N)) == ((5, 2, FACE_N), [(5, 3)])


def test_classic_walk_through_door1_into_the_green_room() -> None:
    # From (6, 6): south x3 to (6, 3), west x4 to (2, 3) (the basket at (2, 2) is below),
    # north x2 through door1 (2, 4) into the green room.
    final = classic_state().run([S, S, S, W, W, W, W, N, N])[-1]
    assert positions(final) == ((2, 5, FACE_N), [(2, 2)])
    assert true_propositions(final)[0] == "agentInRoom agent0 room1"


def test_push_the_basket_through_door1_into_the_green_room() -> None:
    # The README demo: round the basket at (2, 2) to stand below it at (2, 1), push north x3.
    route = [S, S, S, W, W, W, S, S, W]  # (6, 3) -> (3, 3) -> (3, 1) -> (2, 1)
    below = classic_state().run(route)[-1]
    assert positions(below) == ((2, 1, FACE_W), [(2, 2)])
    pushes = below.run([N, N, N])
    assert [positions(s) for s in pushes[1:]] == [
        ((2, 2, FACE_N), [(2, 3)]),
        ((2, 3, FACE_N), [(2, 4)]),  # the basket stands in door1
        ((2, 4, FACE_N), [(2, 5)]),
    ]
    assert true_propositions(pushes[-1]) == ["agentInDoor agent0 door1", "blockInRoom block0 room1"]


def test_slip_and_locks_give_the_hand_computed_distribution() -> None:
    state = classic_with((6, 5, FACE_S)).with_lockable_doors()
    # South into the unknown door0: 0.6 no slip x (0.5 locks / 0.5 opens); 0.2 each way sideways.
    outcomes = transitions(state, S, Dynamics(lock_probability=0.5, slip_probability=0.4))
    table = {positions(o.state)[0]: o.probability for o in outcomes}
    assert table[(6, 5, FACE_S)] == pytest.approx(0.3)  # locked: the move is undone entirely
    assert table[(6, 4, FACE_S)] == pytest.approx(0.3)
    assert table[(7, 5, FACE_E)] == pytest.approx(0.2)
    assert table[(5, 5, FACE_W)] == pytest.approx(0.2)


def test_a_locked_door_stops_step_as_it_stops_transitions() -> None:
    locked = replace(classic_with((6, 5, FACE_N)), locks=(DoorLock.LOCKED, DoorLock.UNKNOWN))
    assert step(locked, S) == locked  # the whole move is turned back, direction included
    assert [o.state for o in transitions(locked, S)] == [locked]
    # Pushing a block into the locked door is stopped too.
    pushing = replace(classic_with((6, 6, FACE_S), (6, 5)), locks=locked.locks)
    assert step(pushing, S) == pushing
    # The unknown door1 opens under deterministic dynamics and is then marked unlocked.
    at_door1 = replace(classic_with((2, 5, FACE_S)), locks=locked.locks)
    opened = step(at_door1, S)
    assert opened.agent.cell == (2, 4) and opened.locks == (DoorLock.LOCKED, DoorLock.UNLOCKED)


# -- properties over random worlds -------------------------------------------------------------

worlds = st.builds(
    lambda seed, rooms, blocks, side: random_world(random.Random(seed), rooms, blocks, side),
    st.integers(0, 10_000),
    st.integers(1, 5),
    st.integers(0, 3),
    st.integers(9, 13),
)
action_lists = st.lists(st.sampled_from(list(Action)), min_size=1, max_size=40)
dynamics_options = st.builds(Dynamics, st.floats(0.0, 1.0), st.floats(0.0, 1.0))


def check_invariants(before: State, after: State) -> None:
    layout = after.layout
    assert not layout.is_wall(*after.agent.cell), str(after)
    cells = [b.cell for b in after.blocks]
    assert len(set(cells)) == len(cells), f"blocks overlap\n{after}"
    assert after.agent.cell not in cells, f"agent on a block\n{after}"
    assert all(not layout.is_wall(*cell) for cell in cells), str(after)
    # Blocks never vanish and keep their names, colours and shapes.
    assert [(b.name, b.color, b.shape) for b in after.blocks] == [
        (b.name, b.color, b.shape) for b in before.blocks
    ]
    # One step moves the agent at most one cell and at most one block at most one cell.
    ax, ay = before.agent.cell
    bx, by = after.agent.cell
    assert abs(ax - bx) + abs(ay - by) <= 1
    moved = [
        (old.cell, new.cell)
        for old, new in zip(before.blocks, after.blocks, strict=True)
        if old.cell != new.cell
    ]
    assert len(moved) <= 1
    for (ox, oy), (nx, ny) in moved:
        assert abs(ox - nx) + abs(oy - ny) == 1


@settings(max_examples=60)
@given(worlds, action_lists)
def test_invariants_hold_along_any_run(world: State, actions: list[Action]) -> None:
    state = world
    for action in actions:
        successor = state.step(action)
        check_invariants(state, successor)
        if action is not PULL:
            assert successor.agent.direction is action.direction
        state = successor


@settings(max_examples=60)
@given(worlds, action_lists, st.sampled_from(list(Direction)))
def test_an_unobstructed_move_is_undone_by_its_opposite(
    world: State, actions: list[Action], direction: Direction
) -> None:
    state = world.run(actions)[-1]
    moved = state.step(Action(int(direction)))
    if moved.agent.cell == state.agent.cell or moved.blocks != state.blocks:
        return  # obstructed, or a push: not reversible by walking back
    back = moved.step(Action(int(direction.opposite)))
    assert back.agent.cell == state.agent.cell and back.blocks == state.blocks
    assert back.agent.direction is direction.opposite


@settings(max_examples=40)
@given(worlds, action_lists)
def test_pulling_twice_restores_the_state(world: State, actions: list[Action]) -> None:
    state = world.run(actions)[-1]
    once = state.step(PULL)
    if once == state:
        return  # no block in front
    assert once.step(PULL) == state


@settings(max_examples=60)
@given(worlds, action_lists, dynamics_options, st.integers(0, 2**31))
def test_transitions_are_distributions_and_sample_draws_from_them(
    world: State, actions: list[Action], dynamics: Dynamics, seed: int
) -> None:
    rng = random.Random(seed)
    state = world.with_lockable_doors() if dynamics.lock_probability > 0 else world
    for action in actions:
        outcomes = transitions(state, action, dynamics)
        assert math.isclose(sum(o.probability for o in outcomes), 1.0, abs_tol=1e-9)
        assert all(o.probability > 0.0 for o in outcomes)
        assert len({o.state for o in outcomes}) == len(outcomes)
        successor = sample(state, action, rng, dynamics)
        assert successor in {o.state for o in outcomes}
        check_invariants(state, successor)
        state = successor


@settings(max_examples=40)
@given(worlds, action_lists, st.lists(st.sampled_from(list(DoorLock)), max_size=12))
def test_deterministic_transitions_agree_with_step(
    world: State, actions: list[Action], locks: list[DoorLock]
) -> None:
    doors = len(world.layout.doors)
    state = world
    if locks:  # some runs with lockable doors in arbitrary lock states
        state = replace(world, locks=tuple((locks * doors)[:doors]))
    for action in actions:
        outcomes = transitions(state, action)
        assert [o.state for o in outcomes] == [step(state, action)]
        assert outcomes[0].probability == 1.0
        state = outcomes[0].state


def test_sample_is_fixed_by_the_seed() -> None:
    dynamics = Dynamics(lock_probability=0.3, slip_probability=0.3)
    start = classic_state().with_lockable_doors()

    def run(seed: int) -> list[State]:
        rng = random.Random(seed)
        states = [start]
        for action in [S, S, S, W, W, N, N, E] * 3:
            states.append(sample(states[-1], action, rng, dynamics))
        return states

    assert run(11) == run(11)
    assert len({tuple(run(seed)) for seed in range(10)}) > 1


def test_with_block_at_moves_only_that_block() -> None:
    state = classic_with((6, 6, FACE_S), (2, 2), (3, 3))
    moved = state.with_block_at("block1", 5, 2)
    assert positions(moved) == ((6, 6, FACE_S), [(2, 2), (5, 2)])
    assert replace(moved, blocks=state.blocks) == state
