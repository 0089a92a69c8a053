"""The built-in four-room world: the same world as its example file, loadable by name."""

from __future__ import annotations

from pathlib import Path

import pytest

from draggn.constants import Color
from draggn.errors import LayoutError
from draggn.world import load_world, world_to_dict
from draggn.world.four_rooms import FOUR_ROOMS_NAME, four_rooms_state
from draggn.world.io import BUILTIN_WORLDS, validate_state

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "layouts" / "four_rooms.json"


def test_builtin_is_the_example_file() -> None:
    from_file, built_in = load_world(EXAMPLE), four_rooms_state()
    assert from_file == built_in and from_file.layout == built_in.layout
    assert from_file.layout.name == built_in.layout.name == FOUR_ROOMS_NAME
    assert world_to_dict(from_file) == world_to_dict(built_in)


@pytest.mark.parametrize("name", BUILTIN_WORLDS)
def test_every_builtin_loads_by_name_and_validates(name: str) -> None:
    state = load_world(name)
    validate_state(state)
    assert state.layout.name == name


def test_four_rooms_is_a_ring_of_four_colours() -> None:
    state = load_world("four-rooms")
    layout = state.layout
    assert sorted(room.color for room in layout.rooms) == sorted(
        [Color.RED, Color.YELLOW, Color.GREEN, Color.BLUE]
    )
    assert len(layout.doors) == 4
    # every door joins exactly two rooms: the cells on either side lie in different rooms
    for door in layout.doors:
        ((x, y),) = door.cells()
        sides = [layout.room_at(x + dx, y + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))]
        assert len({room.name for room in sides if room is not None}) == 2
    assert layout.room_at(*state.agent.cell).color is Color.BLUE
    (chair,) = state.blocks
    assert layout.room_at(*chair.cell).color is Color.RED


def test_unknown_builtin_lists_both_names() -> None:
    with pytest.raises(LayoutError, match="four-rooms"):
        load_world("five-rooms")
