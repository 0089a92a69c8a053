"""Places given as the map's coordinates, colours given as screen codes, forms and answers,
ordinal lists, opposite ways, and a colour said after a room: each read as what it names."""

from __future__ import annotations

import random
from collections.abc import Callable

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.grounding.cells import cell_problem, resolve_cells
from draggn.language.normalize import normalize_text
from draggn.language.repeats import said_in_full
from draggn.pipeline import Predictor
from draggn.world import State
from draggn.world.generate import random_world


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        ("classic", "go to cell (2,6)", "go to  the green room "),
        ("classic", "move to x=3, y=6", "move to  the green room "),
        ("five", "push block2 to cell (5, 3)", "push block2 to  the red room "),
        ("four", "target: X=7 Y=3", "target:  the yellow room "),
    ],
)
def test_a_floor_cell_is_its_room(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    said, rewrites = resolve_cells(text, worlds[world])
    assert said == read
    assert len(rewrites) == 1


@pytest.mark.parametrize(
    ("world", "text", "why"),
    [
        ("classic", "goto (4,4)", "a wall"),
        ("classic", "go to (20, 3)", "off the map"),
        ("classic", "go to (6,4)", "a door"),
    ],
)
def test_a_cell_that_is_no_floor_is_refused(
    world: str, text: str, why: str, worlds: dict[str, State]
) -> None:
    assert why in (cell_problem(text, worlds[world]) or "")
    assert resolve_cells(text, worlds[world])[1] == []


@given(st.integers(0, 10_000), st.integers(2, 5), st.integers(0, 15), st.integers(0, 15))
@settings(max_examples=60, deadline=None)
def test_every_cell_is_a_room_or_refused(seed: int, n_rooms: int, x: int, y: int) -> None:
    """Whatever the world and the cell, it is read as the room it lies in, or refused."""
    world = random_world(random.Random(seed), n_rooms, 1)
    said, rewrites = resolve_cells(f"go to ({x}, {y})", world)
    room = world.layout.room_at(x, y) if world.layout.in_grid(x, y) else None
    if rewrites:
        assert room is not None and f"the {room.color.value} room" in said
        assert cell_problem(f"go to ({x}, {y})", world) is None
    else:
        assert cell_problem(f"go to ({x}, {y})", world) is not None or room is not None


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("go to the #00ff00 room", "go to the green room"),
        ("take it to the rgb(0, 0, 255) room", "take it to the blue room"),
        ("go to #FF0", "go to yellow"),
        ("go to the 0xFF00FF room", "go to the magenta room"),
        ("go to the #00ffff room", "go to the cyan room"),  # a colour no room has
        ("k go green ty <3", "k go green ty"),
        ("(^_^) go north :)", "go north"),
        ("destination=green", "destination green"),
        ("[x] go to magenta [ ] go to red", "go to magenta or go to red"),  # done, or chosen?
        ("first south, second east", "south , then east"),
        ("1st: north 2nd: south", "north , then south"),
        ("go to the second room, first", "go to the second room , first"),
        ("go where it's warm (the red room)", "go where it's warm , the red room"),
        ("bring the backpack (the blue one) to red", "bring the backpack to red"),
    ],
)
def test_codes_faces_forms_and_lists_are_read_as_meant(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go the opposite of north , 2 steps", "go south , 2 steps"),
        ("go west 1 , then the other way 1", "go west 1 , then go east 1"),
        ("go south 2 then reverse 1", "go south 2 then go north 1"),
        ("the other way", "the other way"),  # no movement before: as typed
    ],
)
def test_the_other_way_is_the_way_opposite(typed: str, read: str) -> None:
    assert said_in_full(" " + typed).strip() == read


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("four", "go to (3,8)", "agentInRoom agent0 room2"),
        ("five", "relocate block3 -> (7,6)", "blockInRoom block3 room3"),
        ("classic", "take the basket to the #0000ff room", "blockInRoom block0 room2"),
        ("five", "Q: where does the bag go? A: red", "blockInRoom block2 room0"),
        ("four", "Destination = yellow; Object = chair", "blockInRoom block0 room1"),
        ("four", "who: you / where: green", "agentInRoom agent0 room2"),
        (
            "classic",
            "take it to the room I never visit - the green one",
            "blockInRoom block0 room1",
        ),
        ("four", "double-click the green room", "agentInRoom agent0 room2"),
        ("five", "and then our hero heads to yellow", "agentInRoom agent0 room1"),
        ("classic", "go to the greenish room", "agentInRoom agent0 room1"),
    ],
)
def test_the_predictor_reads_places_codes_and_forms(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("classic", "go to cell (4,4)", "is a wall"),
        ("four", "go anywhere but south", "leaves every other way open"),
        ("four", "push the chair into the opposite room", "says opposite to nothing"),
        ("four", "swipe right", "cannot use a screen"),
        ("five", "[x] go to green [ ] go to red", "not sure"),
    ],
)
def test_places_that_are_none_or_open_do_not_move_the_robot(
    refuses: Callable[[str, str, str], None], world: str, text: str, said: str
) -> None:
    refuses(world, text, said)
