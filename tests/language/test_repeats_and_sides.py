"""Movements said again, scaled or undone are written out; a robot said to face a way has
its own left and right."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.own_sides import from_the_side_faced
from draggn.language.repeats import said_in_full

_WAYS = ["north", "south", "east", "west"]
_OPPOSITE = {"north": "south", "south": "north", "east": "west", "west": "east"}


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go south , then twice more", "go south , then south 2"),
        ("3 steps west , then the same again", "3 steps west , then west 3"),
        ("west , west again , and once more for luck", "west , west , then west 1"),
        ("2 steps south , and double it", "4 steps south"),
        ("south 2 , then repeat the whole thing , then 1 more west",
         "south 2 , then south 2 , then 1 west"),
        ("south 4 , then half as many west", "south 4 , then west 2"),
        ("go east , then undo that by going back the same way", "go east , then west 1"),
        ("go west 2 , then undo it", "go west 2 , then east 2"),
        ("step east then step back , and do that whole dance twice",
         "step east then step back , then step east then step back"),
        ("go west 1 step , then do it again", "go west 1 step , then west 1"),
        # nothing before to say again: as typed, for the reader to refuse
        ("undo that", "undo that"),
        ("do it again", "do it again"),
        ("south 3 , then half as many west", "south 3 , then half as many west"),
        # a whole errand with a room is no movement to repeat
        ("go to the red room , then repeat the whole thing",
         "go to the red room , then repeat the whole thing"),
    ],
)  # fmt: skip
def test_repetitions_are_written_out_as_movements(typed: str, read: str) -> None:
    assert said_in_full(" " + typed).strip() == read


@given(st.sampled_from(_WAYS), st.integers(1, 9), st.integers(1, 9))
def test_n_more_times_goes_that_many_more_steps(way: str, steps: int, more: int) -> None:
    """However the movement and the count are said, the steps add up."""
    text = said_in_full(f" go {way} {steps} steps , then {more} more times")
    assert text.split()[-2:] == [way, str(steps * more)]


@given(st.sampled_from(_WAYS), st.integers(1, 9))
def test_undoing_a_movement_goes_back_as_far(way: str, steps: int) -> None:
    text = said_in_full(f" go {way} {steps} , then undo that")
    assert text.split()[-2:] == [_OPPOSITE[way], str(steps)]


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("you're facing south , so take 1 step to your left", "take 1 step to the east"),
        ("facing south as you are , step to your right 2 times", "step to the west 2 times"),
        ("you are facing east , go left", "go north"),
        ("you're facing west and go right 2", "go north 2"),
        # the one typing faces a way: no side of the robot's
        ("i'm facing north right now , but go to the red room", "go to the red room"),
        # said of nobody: the map's sides
        ("take 1 step to your left", "take 1 step to your left"),
    ],
)
def test_a_robot_said_to_face_a_way_has_its_own_sides(typed: str, read: str) -> None:
    assert from_the_side_faced(" " + typed).strip() == read


@given(st.sampled_from(_WAYS))
def test_left_and_right_of_a_robot_facing_a_way_are_opposite_and_beside_it(way: str) -> None:
    left = from_the_side_faced(f" you're facing {way} , go left").split()[-1]
    right = from_the_side_faced(f" you're facing {way} , go right").split()[-1]
    assert _OPPOSITE[left] == right
    assert {left, right}.isdisjoint({way, _OPPOSITE[way]})
