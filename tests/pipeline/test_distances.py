"""Rooms named by how near or far they lie are the one room at that distance, walked."""

from __future__ import annotations

import random

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.grounding.distances import (
    doors_between,
    resolve_distances,
    steps_to,
    unresolved_distances,
)
from draggn.planning.compiled import compile_layout
from draggn.world import State
from draggn.world.generate import random_world
from draggn.world.objects import Cell, Room


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        # from the robot, its own room left out
        ("classic", "go to the room nearest to you", "go to the red room"),
        ("classic", "go to the closest room", "go to the red room"),
        ("four", "go to the room farthest from you", "go to the red room"),
        ("four", "go to the closest room that isn't green", "go to the yellow room"),
        # from a block, its own room left out
        ("classic", "take the basket to the closest room to it that isn't red",
         "take the basket to the green room"),
        ("classic", "take the basket to the room farthest from where it is now",
         "take the basket to the blue room"),
        ("five", "go to the room closest to the chair that isn't yellow",
         "go to the magenta room"),
        # from a room
        ("four", "take the chair to the room farthest from the red room",
         "take the chair to the blue room"),
        ("five", "go to the room that is furthest from the yellow room", "go to the green room"),
        # one of two, by distance
        ("four", "go to whichever is closer to the chair , blue or green",
         "go to the green room"),
        ("four", "go to blue or green , whichever is farther from the chair",
         "go to the blue room"),
        # doors along the way
        ("classic", "go to the room that is 2 doorways away from you", "go to the green room"),
        ("four", "go to the room 2 doors away", "go to the red room"),
    ],
)  # fmt: skip
def test_a_room_by_distance_is_the_one_room_that_far(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_distances(text.split(), worlds[world])
    assert " ".join(words) == read
    assert rewrites and all(r.read_as.endswith(" room") for r in rewrites)
    assert unresolved_distances(text.split(), worlds[world]) == ()


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("four", "go to the room nearest you"),  # green and yellow are as near
        ("four", "go to the nearest room"),
        ("classic", "go to the room farthest from the red room"),  # green and blue
        ("classic", "take the basket to the nearest room"),  # from the robot or the basket?
        ("classic", "go to the closest room to the lamp"),  # no lamp here
        ("four", "go to the room 1 door away"),  # green and yellow
    ],
)
def test_a_room_by_distance_that_fits_no_one_room_is_reported_not_guessed(
    world: str, text: str, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_distances(text.split(), worlds[world])
    assert words == text.split() and rewrites == []
    assert len(unresolved_distances(text.split(), worlds[world])) == 1


def _walked(start: Cell, room: Room, state: State) -> int:
    """Moves from ``start`` to the nearest floor cell of ``room``, read from the planner's
    distance table of the layout: the numbers :func:`steps_to` must find."""
    compiled = compile_layout(state.layout)
    table = compiled.distances(compiled.region_indices([start]), frozenset())
    return min(table[i] for i in compiled.region_indices(room.interior_cells()))


@given(st.integers(0, 10_000), st.integers(2, 5), st.integers(0, 10_000))
def test_steps_to_a_room_are_the_planners_distances(seed: int, n_rooms: int, pick: int) -> None:
    world = random_world(random.Random(seed), n_rooms, 1)
    free = world.layout.free_cells()
    for start in (world.agent.cell, free[pick % len(free)]):
        for room in world.layout.rooms:
            assert steps_to(room, [start], world) == _walked(start, room, world)


@given(st.integers(0, 10_000), st.integers(2, 5))
def test_the_nearest_room_is_the_one_fewest_moves_away(seed: int, n_rooms: int) -> None:
    """ "go to the nearest room" is rewritten exactly when one other room is fewest moves from
    the robot (and its colour names it alone), and is then that room."""
    world = random_world(random.Random(seed), n_rooms, 1)
    here = world.layout.room_at(*world.agent.cell)
    moves = {
        room: _walked(world.agent.cell, room, world) for room in world.layout.rooms if room != here
    }
    best = min(moves.values())
    nearest = [room for room, n in moves.items() if n == best]
    alone = len(nearest) == 1 and len(world.layout.rooms_with_color(nearest[0].color)) == 1
    text = ["go", "to", "the", "nearest", "room"]
    words, _ = resolve_distances(text, world)
    if alone:
        assert words == f"go to the {nearest[0].color.value} room".split()
    else:
        assert words == text


@given(st.integers(0, 10_000), st.integers(2, 5))
def test_doors_between_rooms_are_symmetric_and_one_for_rooms_a_door_joins(
    seed: int, n_rooms: int
) -> None:
    world = random_world(random.Random(seed), n_rooms, 1)
    rooms = world.layout.rooms
    for room in rooms:
        assert doors_between(room, room, world) == 0
        for other in rooms:
            assert doors_between(room, other, world) == doors_between(other, room, world)
    for door in world.layout.doors:
        for x, y in door.cells():
            joined = [room for room in rooms if room.on_boundary(x, y)]
            if len(joined) == 2:
                assert doors_between(joined[0], joined[1], world) == 1


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("text", "room"),
    [
        ("go to the room farthest from you", "room0"),
        ("take the chair to the room farthest from the red room", "room3"),
    ],
)
def test_the_predictor_goes_to_the_room_that_far(
    text: str, room: str, predictor, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds["four"])
    assert result.success
    final = result.trace[-1]
    moved = final.agent if "chair" not in text else final.blocks[0]
    assert final.layout.room_at(moved.x, moved.y).name == room


@pytest.mark.xdist_group("default_model")
def test_the_predictor_refuses_a_room_by_distance_that_ties(
    predictor, worlds: dict[str, State]
) -> None:
    result = predictor.run("go to the room nearest to you", worlds["four"])
    assert not result.success and len(result.trace) == 1
    assert "'the room nearest" in (result.message or "")
    assert "is no one room here" in (result.message or "")


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("push the block nearest to you into red", "push the blue backpack into red"),
        ("take the object farthest from you to yellow", "take the yellow chair to yellow"),
        ("the second closest block should go to blue", "the green bag should go to blue"),
        ("move the 3rd nearest object into magenta", "move the red basket into magenta"),
        ("move the westernmost block into blue", "move the blue backpack into blue"),
        ("bring the southernmost object up to green", "bring the red basket up to green"),
        ("take the rightmost thing to red", "take the green bag to red"),
    ],
)
def test_a_block_by_distance_or_side_is_the_one_block_there(
    text: str, read: str, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_distances(text.split(), worlds["five"])
    assert " ".join(words) == read
    assert len(rewrites) == 1


@given(st.integers(0, 10_000), st.integers(2, 5), st.integers(1, 4))
def test_the_nearest_block_is_the_one_fewest_moves_away(
    seed: int, n_rooms: int, n_blocks: int
) -> None:
    """ "the nearest block" is the block fewest moves from the robot, or left as typed for a
    tie (a block counts as reached on its own cell)."""
    world = random_world(random.Random(seed), n_rooms, n_blocks)
    compiled = compile_layout(world.layout)
    table = compiled.distances(compiled.region_indices([world.agent.cell]), frozenset())
    moves = [table[compiled.index(block.cell)] for block in world.blocks]
    text = ["take", "the", "nearest", "block", "to", "the", "red", "room"]
    words, _ = resolve_distances(text, world)
    if moves.count(min(moves)) == 1:
        block = world.blocks[moves.index(min(moves))]
        assert words[2:4] == [block.color.value, block.shape.value]
    else:
        assert words == text
