"""A room left with no room to go to is the nearest other room, or where it already is."""

from __future__ import annotations

import random
from collections.abc import Callable

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.constants import Outcome
from draggn.grounding.distances import steps_to
from draggn.grounding.leaving import resolve_leaving
from draggn.pipeline import Predictor
from draggn.world import State
from draggn.world.generate import random_world


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        # the robot, in the room it leaves: the nearest other room
        ("classic", "leave the blue room", "go to the red room"),
        ("classic", "get out of the blue room", "go to the red room"),
        ("classic", "exit the blue room now", "go to the red room now"),
        ("classic", "get out of here", "go to the red room"),
        ("classic", "step outside the blue room , then go west 2 steps",
         "go to the red room , then go west 2 steps"),
        ("classic", "get out of blue and stay out", "go to the red room"),
        # ... a tie between rooms as near: either leaves it (the layout's first)
        ("four", "vacate the blue room", "go to the yellow room"),
        # the robot, already out of it: the room it stands in, which is already true
        ("classic", "get out of the red room", "go to the blue room"),
        ("four", "leave the green room", "go to the blue room"),
        # a block, in the room it is taken out of: the room nearest to it
        ("classic", "take the basket out of the red room", "take the basket to the green room"),
        ("classic", "remove the red basket from the red room",
         "take the red basket to the green room"),
        ("five", "get the bag out of the magenta room", "take the bag to the yellow room"),
        ("five", "push the backpack out of the green room", "take the backpack to the red room"),
        # a block already out of it
        ("five", "move the blue backpack out of the blue room",
         "take the blue backpack to the green room"),
        # any room but the one it is in
        ("four", "go to another room", "go to the yellow room"),
        ("five", "go somewhere else", "go to the green room"),
        ("classic", "get away from the blue room", "go to the red room"),
        ("five", "move the chair to a different room", "take the chair to the magenta room"),
        ("five", "put the backpack somewhere else", "take the backpack to the red room"),
    ],
)  # fmt: skip
def test_a_room_left_is_the_room_it_comes_to(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_leaving(text.split(), worlds[world])
    assert " ".join(words) == read
    assert len(rewrites) == 1 and rewrites[0].read_as in read


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("classic", "leave the blue room and go to the red room"),  # says where to go
        ("classic", "get out of the blue room and into the green one"),
        ("classic", "take the basket out of the red room and into the blue room"),
        ("classic", "never leave the blue room"),  # not asked
        ("classic", "go to the red room without leaving the blue room"),
        ("classic", "don't leave the blue room"),
        ("classic", "you leave the blue room"),
        ("classic", "leave the blue room alone"),  # about the room
        ("classic", "take the basket from the red room"),  # perhaps fetching it
        ("classic", "take the lamp out of the red room"),  # no lamp here
        ("five", "take the block out of the red room"),  # which of four?
        ("five", "leave the purple room"),  # "purple" names no one room here
        ("classic", "leave the basket in the green room"),  # a block left, not a room
        ("classic", "go north 2 steps"),
        ("classic", "stay away from the red room"),  # keeping out, not leaving
        ("classic", "go to another room , the green one"),
    ],
)
def test_leaving_that_says_where_to_or_is_not_asked_is_left_as_typed(
    world: str, text: str, worlds: dict[str, State]
) -> None:
    assert resolve_leaving(text.split(), worlds[world]) == (text.split(), [])


@given(st.integers(0, 10_000), st.integers(2, 5), st.booleans())
def test_the_robot_leaving_a_room_ends_in_the_nearest_other_room(
    seed: int, n_rooms: int, own_room: bool
) -> None:
    """Leaving the robot's own room goes to a room fewest moves away; leaving another room
    names the robot's own room, where it already is."""
    world = random_world(random.Random(seed), n_rooms, 1)
    layout = world.layout
    here = layout.room_at(*world.agent.cell)
    others = [room for room in layout.rooms if room != here]
    left = here if own_room and here is not None else others[0]
    if not layout.color_names_one_room(left.color):
        return
    words, _ = resolve_leaving(f"leave the {left.color.value} room".split(), world)
    if words[:3] != ["go", "to", "the"]:
        # unresolved only where the colour of the room to go to would not say which
        assert words == f"leave the {left.color.value} room".split()
        return
    went = [room for room in layout.rooms if room.color.value == words[3]]
    assert len(went) == 1 and went[0] != left
    if here is not None and here != left:
        assert went[0] == here
    else:
        moves = {room: steps_to(room, [world.agent.cell], world) for room in layout.rooms}
        assert moves[went[0]] == min(n for room, n in moves.items() if room != left)


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("classic", "Get out of the blue room!", "goal:agentInRoom agent0 room0"),
        ("classic", "please leave this room", "goal:agentInRoom agent0 room0"),
        ("four", "leave the blue room", "ltl:F (yellow | green | red)"),
        ("classic", "take the basket out of the red room", "ltl:F (block0:green | block0:blue)"),
        ("four", "push the chair out of the red room",
         "ltl:F (block0:yellow | block0:green | block0:blue)"),
    ],
)  # fmt: skip
def test_a_room_left_is_left(
    world: str, text: str, meant: str, carries_out: Callable[[str, str, str], None]
) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
def test_leaving_a_room_the_robot_is_not_in_does_not_move_it(
    predictor: Predictor, worlds: dict[str, State]
) -> None:
    """ "get out of the red room" from the blue room walked into the red room: the one
    room named was read as the goal."""
    result = predictor.run("get out of the red room", worlds["classic"])
    assert result.success and result.actions == ()
    assert result.outcome is Outcome.ALREADY_TRUE
