"""Forward, ahead and back are the ways from where the robot faces, and a turn is asked about."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.constants import Direction
from draggn.grounding.facing import resolve_facing, turn_problem
from draggn.pipeline import Predictor
from draggn.world import State, classic_state

_WORD = {Direction.NORTH: "north", Direction.SOUTH: "south", Direction.EAST: "east",
         Direction.WEST: "west"}  # fmt: skip
_BACK = {"north": "south", "south": "north", "east": "west", "west": "east"}


def _facing(state: State, direction: Direction) -> State:
    return replace(state, agent=replace(state.agent, direction=direction))


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("go forward 2 steps", "go F 2 steps"),
        ("walk straight ahead 3 steps", "walk F 3 steps"),
        ("walk straight 3 steps", "walk F 3 steps"),
        ("step back once", "step B once"),
        ("take 2 steps backward", "take 2 steps B"),
        ("go back 2 steps", "go B 2 steps"),
        ("go 1 step forward and then 1 step back", "go 1 step F and then 1 step B"),
        ("turn around and take 1 step forward", "take 1 step B"),
        ("go west 2 steps then 1 step forward", "go west 2 steps then 1 step west"),
        # returns and ways to a room say no way
        ("go to the red room and then come back", "go to the red room and then come back"),
        ("take 1 step up , then 1 step back down", "take 1 step up , then 1 step back down"),
        ("go straight to the green room", "go straight to the green room"),
        ("go back to the blue room", "go back to the blue room"),
    ],
)
@pytest.mark.parametrize("direction", list(Direction))
def test_forward_and_back_are_the_ways_the_robot_faces_and_turns_from(
    text: str, read: str, direction: Direction, worlds: dict[str, State]
) -> None:
    facing = _WORD[direction]
    expected = read.replace("F", facing).replace("B", _BACK[facing])
    words, _ = resolve_facing(text.split(), _facing(worlds["four"], direction))
    assert " ".join(words) == expected


@given(st.sampled_from(list(Direction)), st.integers(1, 9))
def test_forward_then_back_are_opposite_ways(direction: Direction, count: int) -> None:
    state = _facing(classic_state(), direction)
    words, rewrites = resolve_facing(
        f"go {count} steps forward and {count} steps back".split(), state
    )
    ahead = _WORD[direction]
    assert words == f"go {count} steps {ahead} and {count} steps {_BACK[ahead]}".split()
    assert [r.typed for r in rewrites] == ["forward", "back"]


def test_a_turn_in_place_is_refused() -> None:
    assert "the robot turns only by moving" in (turn_problem(["turn", "around"]) or "")


@pytest.mark.parametrize(
    "text",
    ["turn around and go 1 step forward", "turn around and go up", "go north", "turn left",
     "turn on the lights", "return"],
)  # fmt: skip
def test_other_commands_are_no_turn(text: str) -> None:
    assert turn_problem(text.split()) is None


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("text", "actions"),
    [
        ("walk straight ahead 2 steps", ["south", "south"]),
        ("go one step forward and then one step back", ["south", "north"]),
        ("turn around and take one step forward", ["north"]),
    ],
)
def test_the_predictor_goes_the_way_it_faces(
    predictor: Predictor, text: str, actions: list[str], worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds["five"])
    assert result.success, result.message
    assert [a.name.lower() for a in result.actions] == actions


@pytest.mark.parametrize(
    "text",
    [
        "turn right and move forward one space",
        "turn left then go straight 2 steps",
        "face east and make one move forward",
        "take one step forward going north",
    ],
)
def test_forward_after_a_turn_to_a_side_is_left_to_the_models(
    text: str, worlds: dict[str, State]
) -> None:
    """The crowd's "turn right and move forward one space" is one step east, as the models
    learned it: the reader does not make "forward" the way the robot faced before."""
    assert resolve_facing(text.split(), worlds["four"]) == (text.split(), [])
