"""Commands that hold on a condition of the world: the condition is checked in the world, and
the request whose condition holds is the one read; a condition the reader cannot check, or
one that does not hold with nothing else asked, never moves the robot."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.grounding.conditions import check_condition
from draggn.pipeline import Predictor
from draggn.world import State

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.mark.parametrize(
    ("world", "said", "holds"),
    [
        ("classic", "if the basket is in the red room , go up", True),
        ("classic", "if the basket is still in the green room , go up", False),
        ("classic", "if the basket's in the red room , go up", True),
        ("four", "if the chair is sitting in the red room , go up", True),
        ("classic", "if the green room is empty , go up", True),
        ("classic", "if the red room has nothing in it , go up", False),
        ("five", "if the magenta room has no stuff in it , go up", False),
        ("classic", "if there's a chair anywhere , go up", False),
        ("five", "if there is a backpack , go up", True),
        ("classic", "if the basket is red , go up", True),
        ("five", "if the bag is yellow , go up", False),
        ("five", "unless the chair is in the yellow room , go up", False),
        # where the robot is
        ("classic", "if you're in the blue room , go up", True),
        ("four", "if the robot is standing in the blue room , go up", True),
        ("five", "if you are still in the green room , go up", False),
        ("five", "unless you're in the red room , go up", True),
    ],
)  # fmt: skip
def test_a_condition_on_the_world_is_checked_in_it(
    world: str, said: str, holds: bool, worlds: dict[str, State]
) -> None:
    condition = check_condition(said.split(), worlds[world])
    assert condition is not None
    assert condition.holds is holds
    assert condition.request == (("go", "up") if holds else None)


@pytest.mark.parametrize(
    "said", ["go up if the basket is in the red room", "go to the red room , if you can", "go up"]
)
def test_only_a_command_that_opens_with_a_condition_has_one(
    said: str, worlds: dict[str, State]
) -> None:
    assert check_condition(said.split(), worlds["classic"]) is None


def test_a_condition_of_no_kind_checked_is_unknown(worlds: dict[str, State]) -> None:
    condition = check_condition(
        ["if", "the", "door", "is", "open", ",", "go", "up"], worlds["classic"]
    )
    assert condition is not None and condition.holds is None and condition.request is None


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("five", "if the backpack is in the green room, take it to the yellow room",
         "blockInRoom block3 room1"),
        ("five", "if the bag is in the red room bring it here, else go to the magenta room",
         "agentInRoom agent0 room4"),
        ("classic", "if there's a chair anywhere take it to red, otherwise go to the green room",
         "agentInRoom agent0 room1"),
        ("four", "if the yellow room has nothing in it, go there", "agentInRoom agent0 room1"),
        ("five", "the chair is in the yellow room, right? if so push it to the green room",
         "blockInRoom block1 room2"),
        ("five", "unless the chair is in the red room, go to the green room",
         "agentInRoom agent0 room2"),
    ],
)  # fmt: skip
def test_the_request_whose_condition_holds_is_carried_out(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("classic", "if the basket is in the green room, take it to the blue room",
         "does not hold here"),
        ("five", "the chair is in the red room, right? if so push it to the green room",
         "does not hold here"),
        ("classic", "if the door is open, go to the green room", "cannot check"),
        ("four", "unless it rains, go to the red room", "cannot check"),
    ],
)  # fmt: skip
def test_a_condition_not_holding_or_not_checked_does_not_move_the_robot(
    refuses: Callable[[str, str, str], None], world: str, text: str, said: str
) -> None:
    refuses(world, text, said)
