"""Doors said as landmarks lead to the room beyond them, and moves counted in rooms reach
the room that far that way."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.grounding.distances import doors_between
from draggn.grounding.doors import resolve_doors
from draggn.language.rooms_over import rooms_counted
from draggn.world import State
from draggn.world.generate import random_world


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        # the room beyond the door, where nothing else says where to go
        ("five", "go through the right hand door of the blue room", "go to the magenta room"),
        ("four", "push the chair through the doorway on the right side of the red room",
         "push the chair to the yellow room"),
        ("four", "go out the door in the west wall of the blue room and stop in the next room",
         "go to the green room and stop there"),
        ("four", "go through the bottom door of your room and wait on the other side",
         "go to the yellow room and wait there"),
        ("classic", "take the basket through the left door", "take the basket to the green room"),
        ("five", "take the left door", "go to the green room"),
        # the door as the way to the room said after it
        ("classic", "go through the door at the bottom of your room and into the red room",
         "go and into the red room"),
        ("five", "leave by the blue room's bottom door and go into red", "leave and go into red"),
        # the door between two rooms: through the one the command does not go to
        ("five", "get to yellow by way of the door between red and yellow",
         "get to yellow through the red room"),
        # no such door, or no one: as typed
        ("classic", "leave by the door on the left side of your room",
         "leave by the door on the left side of your room"),
        ("four", "go through the door", "go through the door"),
        ("five", "go to the door of the green room", "go to the door of the green room"),
    ],
)  # fmt: skip
def test_a_door_is_the_way_or_the_room_beyond_it(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_doors(text.split(), worlds[world])
    assert " ".join(words) == read
    assert bool(rewrites) == (read != text)


@given(
    st.integers(0, 10_000), st.integers(2, 5), st.sampled_from(["bottom", "top", "left", "right"])
)
@settings(max_examples=40, deadline=None)
def test_the_room_beyond_a_door_is_one_door_away(seed: int, n_rooms: int, side: str) -> None:
    """Whatever the world, a door read as a room names a room next door to the robot's."""
    world = random_world(random.Random(seed), n_rooms, 1)
    words, rewrites = resolve_doors(f"go through the {side} door of your room".split(), world)
    if not rewrites:
        return  # no one door on that side
    color = words[words.index("the") + 1]
    (room,) = [r for r in world.layout.rooms if r.color.value == color]
    here = world.layout.room_at(*world.agent.cell)
    assert doors_between(here, room, world) == 1


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go 1 room to the left", "go to the room to the left of you"),
        ("go down a room", "go to the room below you"),
        ("move the chair 1 room over to the right",
         "move the chair to the room to the right of it"),
        ("move the backpack 2 rooms to the right",
         "move the backpack to the room 2 rooms to the right of it"),
        ("go down 1 room and then 1 room left",
         "go to the room below you and then go to the room to the left of that 1"),
        ("go 2 steps left", "go 2 steps left"),  # steps are steps
    ],
)  # fmt: skip
def test_a_move_counted_in_rooms_is_the_room_it_reaches(typed: str, read: str) -> None:
    assert rooms_counted(" " + typed).strip() == read


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("classic", "head one room to the left", "agentInRoom agent0 room1"),
        ("four", "shove the chair up a room", "blockInRoom block0 room2"),
        ("five", "move the backpack one room over to the right", "blockInRoom block3 room3"),
        ("five", "walk through the left door of your room", "agentInRoom agent0 room2"),
    ],
)
def test_the_predictor_goes_to_the_room_a_door_or_a_count_says(
    predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("classic", "move two rooms to the right"),  # no room there
        ("four", "leave through the door on the right side of your room"),
    ],
)
def test_a_door_or_room_that_is_not_there_does_not_move_the_robot(
    predictor, world: str, text: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert not result.success and len(result.trace) == 1
