"""Random worlds: always valid, connected, of the requested size, and fixed by the seed."""

from __future__ import annotations

import random
from collections import deque

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.errors import LayoutError
from draggn.world import State, random_world, world_from_dict, world_to_dict
from draggn.world.objects import Cell


def reachable_cells(state: State) -> set[Cell]:
    """Cells an agent could walk to from its start with no blocks in the way (flood fill)."""
    layout = state.layout
    seen = {state.agent.cell}
    queue = deque(seen)
    while queue:
        x, y = queue.popleft()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if (nx, ny) not in seen and not layout.is_wall(nx, ny):
                seen.add((nx, ny))
                queue.append((nx, ny))
    return seen


world_params = st.tuples(
    st.integers(0, 2**32 - 1), st.integers(1, 9), st.integers(0, 3), st.integers(9, 25)
)


@settings(max_examples=60)
@given(world_params)
def test_random_world_is_valid_and_as_requested(params: tuple[int, int, int, int]) -> None:
    seed, n_rooms, n_blocks, side = params
    state = random_world(random.Random(seed), n_rooms, n_blocks, side)
    layout = state.layout
    assert (layout.width, layout.height) == (side, side)
    assert len(layout.rooms) == n_rooms and len(state.blocks) == n_blocks
    # It passes the layout-file validator, and survives a JSON round trip.
    again = world_from_dict(world_to_dict(state))
    assert again == state and again.layout == layout
    # The agent and every block stand inside some room.
    assert layout.room_at(*state.agent.cell) is not None, str(state)
    for block in state.blocks:
        assert layout.room_at(*block.cell) is not None, str(state)
    # Every room can be reached from the agent's start.
    reachable = reachable_cells(state)
    for room in layout.rooms:
        assert set(room.interior_cells()) <= reachable, f"{room.name} unreachable\n{state}"


@pytest.mark.parametrize(("n_rooms", "n_blocks", "side"), [(3, 1, 9), (9, 3, 9), (9, 3, 25)])
def test_same_seed_same_world(n_rooms: int, n_blocks: int, side: int) -> None:
    first = random_world(random.Random(7), n_rooms, n_blocks, side)
    second = random_world(random.Random(7), n_rooms, n_blocks, side)
    assert world_to_dict(first) == world_to_dict(second)


def test_different_seeds_give_different_worlds() -> None:
    worlds = {str(world_to_dict(random_world(random.Random(s), 4, 2, 13))) for s in range(10)}
    assert len(worlds) > 1


def test_small_worlds_get_distinct_room_colours() -> None:
    for seed in range(20):
        rooms = random_world(random.Random(seed), 5, 1, 13).layout.rooms
        assert len({room.color for room in rooms}) == 5


def test_default_side_fits_the_rooms() -> None:
    state = random_world(random.Random(0), 9, 3)
    assert state.layout.width >= 9 and len(state.layout.rooms) == 9


@pytest.mark.parametrize(
    ("n_rooms", "n_blocks", "side", "message"),
    [
        (0, 1, 9, "n_rooms must be at least 1"),
        (3, -1, 9, "n_blocks must be at least 0"),
        (3, 1, 4, "side must be at least 5"),
        (40, 1, 9, "could not fit 40 room"),
        (1, 60, 9, "could not fit 1 room"),
    ],
)
def test_impossible_requests_fail_clearly(
    n_rooms: int, n_blocks: int, side: int, message: str
) -> None:
    with pytest.raises(LayoutError, match=message):
        random_world(random.Random(0), n_rooms, n_blocks, side)
