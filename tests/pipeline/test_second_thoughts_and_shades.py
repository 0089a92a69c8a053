"""Commands as people change their minds, hesitate, set one thing aside for another, text on a
phone or name a colour by its shade: each must do what was finally meant, or not move."""

from __future__ import annotations

import pytest

from draggn.pipeline import Predictor
from draggn.world import State
from draggn.world.ltl import holds_on_run, parse_formula

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        # shades of a colour, and verbs of moving a block the model never read
        ("classic", "head for the scarlet room", "agentInRoom agent0 room0"),
        ("four", "haul the chair into the jade room", "blockInRoom block0 room2"),
        ("five", "ferry the amber chair to the azure chamber", "blockInRoom block1 room3"),
        ("classic", "transport the cherry basket to the cobalt room", "blockInRoom block0 room2"),
        # hesitations and the pauses they leave
        ("four", "er, walk to the... uh... the green room", "agentInRoom agent0 room2"),
        ("five", "hmm, the bag, the green one, into the, erm, blue room",
         "blockInRoom block2 room3"),
        # a room or way set aside for the one meant
        ("four", "don't go to the red room, go to the yellow room", "agentInRoom agent0 room1"),
        ("classic", "forget the blue room, take the basket to the green room",
         "blockInRoom block0 room1"),
        ("five", "magenta is where i need you", "agentInRoom agent0 room4"),
        # texting
        ("four", "pls push chair 2 green rm", "blockInRoom block0 room2"),
        # a room by its place in a row
        ("five", "bring the backpack to the room in the center of the top row",
         "blockInRoom block3 room3"),
    ],
)  # fmt: skip
def test_what_was_finally_meant_is_done(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal


@pytest.mark.parametrize(
    ("world", "text", "actions"),
    [
        ("classic", "go down two, I mean left two", ["west", "west"]),
        ("four", "step up 1 - no wait - down 1", ["south"]),
        ("classic", "one step west, no, east, one step east", ["east"]),
        ("four", "west, 2 steps west", ["west", "west"]),
        ("four", "go left 1, not up", ["west"]),
        ("classic", "rather than going up, go down 2 steps", ["south", "south"]),
        ("four", "go down once and then left thrice", ["south", "west", "west", "west"]),
    ],
)
def test_a_movement_taken_back_or_said_again_is_taken_once(
    predictor: Predictor, world: str, text: str, actions: list[str], worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert [a.name.lower() for a in result.actions] == actions


@pytest.mark.parametrize(
    ("world", "text", "formula"),
    [
        ("four", "visit yellow then green, wait no, green then yellow", "F (green & F yellow)"),
        ("classic", "go to the red room and, um, after that come back", "F (red & F blue)"),
        ("four", "Reach the yellow room. Do not, for any reason, enter the red room.",
         "F yellow & G !red"),
    ],
)  # fmt: skip
def test_routes_said_with_second_thoughts_hold_on_the_run(
    predictor: Predictor, world: str, text: str, formula: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert holds_on_run(parse_formula(formula), result.trace)


def test_a_way_kept_out_of_is_not_set_aside(predictor: Predictor, worlds: dict[str, State]) -> None:
    """ "don't go through the green room, go to the red room" keeps out of it: in the four-room
    world the robot goes round by the yellow room."""
    result = predictor.run("don't go through the green room, go to the red room", worlds["four"])
    assert result.success, result.message
    assert holds_on_run(parse_formula("F red & G !green"), result.trace)


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("five", "go to the violet room"),  # violet: the blue or the magenta room
        ("classic", "go to the middle room"),  # no room lies between two others
    ],
)
def test_a_shade_or_place_of_two_meanings_is_asked_about(
    predictor: Predictor, world: str, text: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert len(result.trace) == 1
