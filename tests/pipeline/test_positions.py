"""Rooms named by where they lie on the map are resolved against the layout."""

from __future__ import annotations

import random
from collections.abc import Callable

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.grounding.positions import (
    is_place,
    resolve_positions,
    rooms_beside,
    rooms_diagonal,
    rooms_on,
    unresolved_places,
)
from draggn.language.lexicon import SIDE_WORDS
from draggn.world import State
from draggn.world.generate import random_world


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        ("classic", "take the basket to the top left room", "take the basket to the green room"),
        ("classic", "go to the room in the bottom right corner", "go to the red room"),
        ("classic", "go stand in the big red room along the bottom", "go stand in the red room"),
        ("classic", "go to the northeast room", "go to the blue room"),
        ("four", "go to the bottom right room", "go to the yellow room"),
        ("four", "go to the upper left hand room", "go to the green room"),
        ("four", "go to the room at the top right of the map", "go to the blue room"),
        ("five", "and go to the top right 1", "and go to the magenta room"),
        ("five", "go to the lower right room then the top left room",
         "go to the yellow room then the green room"),
        ("five", "go to the top middle room", "go to the blue room"),
        ("five", "take the bag to the room in the centre of the top row",
         "take the bag to the blue room"),
        ("four", "go to the green room , then the 1 at the bottom left",
         "go to the green room , then the red room"),
        ("classic", "bring the basket into the left room at the top",
         "bring the basket into the green room"),
        ("four", "go to the other room on the top row", "go to the green room"),
        ("classic", "go to the other top room", "go to the green room"),
        ("five", "go to the room between green and magenta", "go to the blue room"),
        ("five", "put the bag in the room in between the green 1 and the magenta 1",
         "put the bag in the blue room"),
    ],
)  # fmt: skip
def test_a_place_on_the_map_is_the_one_room_there(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_positions(text.split(), worlds[world])
    assert " ".join(words) == read
    assert rewrites and all(r.read_as.endswith(" room") for r in rewrites)


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("classic", "go to the top room"),  # green and blue share the top
        ("five", "go to the top room"),  # three rooms
        ("classic", "go to the top red room"),  # the red room lies at the bottom
        ("classic", "move the left 1 to the red room"),  # "the left one" may be a block
        ("classic", "go to the right 1 step"),  # a count
        ("classic", "go to the top"),  # a direction, no room
        ("classic", "go to the top bottom room"),  # no place
        ("classic", "go to the left right room"),
        ("classic", "go to the middle room"),  # no room lies between two
        ("five", "go to the left middle room"),  # no place
        ("five", "go to the middle room of the bottom row"),  # red and yellow only there
        ("classic", "go to the middle room of the bottom row"),  # not "the bottom" room
        ("five", "go to the other room on the top row"),  # green and magenta
        ("classic", "go to the other room"),  # no place
        ("five", "take the 1 at the left to the red room"),  # a block, as likely
    ],
)
def test_a_place_that_fits_no_one_room_is_left_alone(
    world: str, text: str, worlds: dict[str, State]
) -> None:
    assert resolve_positions(text.split(), worlds[world]) == (text.split(), [])


@given(
    st.integers(0, 10_000),
    st.integers(2, 5),
    st.sampled_from(sorted(SIDE_WORDS)),
    st.sampled_from(sorted(SIDE_WORDS)),
)
def test_a_place_is_rewritten_exactly_when_one_room_lies_there(seed, n_rooms, first, second):
    """In any layout, "the FIRST SECOND room" becomes the one room lying on all those sides,
    if it is the only room of its colour; otherwise it is left as typed."""
    world = random_world(random.Random(seed), n_rooms, 1)
    layout = world.layout
    sides = (*SIDE_WORDS[first], *SIDE_WORDS[second])
    fitting = rooms_on(sides, layout)
    one = is_place(sides) and len(fitting) == 1
    one = one and len(layout.rooms_with_color(fitting[0].color)) == 1
    words, rewrites = resolve_positions(["go", "to", "the", first, second, "room"], world)
    if one:
        assert words == ["go", "to", "the", fitting[0].color.value, "room"]
    else:
        assert rewrites == []


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("four", "go to the bottom-right room", "agentInRoom agent0 room1"),
        ("five", "take the basket to the top right room", "blockInRoom block0 room4"),
        ("classic", "go to the room in the top left corner", "agentInRoom agent0 room1"),
    ],
)
def test_the_predictor_goes_to_the_room_at_that_place(
    predictor, world, text, goal, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal


@pytest.mark.parametrize("world", ["classic", "five", "four"])
def test_rooms_on_a_side_touch_the_outermost_edge(world: str, worlds: dict[str, State]) -> None:
    layout = worlds[world].layout
    for side, edge, outer in (("top", "top", max), ("bottom", "bottom", min),
                              ("left", "left", min), ("right", "right", max)):  # fmt: skip
        found = rooms_on([side], layout)
        assert found, side
        extreme = outer(getattr(room, edge) for room in layout.rooms)
        assert all(getattr(room, edge) == extreme for room in found)
        assert all(getattr(r, edge) != extreme for r in layout.rooms if r not in found)


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        ("classic", "put it in the room to the left of this 1", "put it in the green room"),
        ("classic", "go to the room below here", "go to the red room"),
        ("four", "move the chair to the room east of the 1 it's in",
         "move the chair to the yellow room"),
        ("four", "take it to the room directly below this 1", "take it to the yellow room"),
        ("four", "go to the room above the red room", "go to the green room"),
        ("four", "go to the room that is to the right of the green room", "go to the blue room"),
        ("classic", "drive into the room below you", "drive into the red room"),
        ("four", "go to the room directly below you", "go to the yellow room"),
        ("four", "go into the room on your left", "go into the green room"),
        ("five", "go to the room to your right", "go to the magenta room"),
        ("five", "move into the room to the left of you", "move into the green room"),
        ("four", "take the chair to the room above it", "take the chair to the green room"),
        ("four", "push it into the room just to the right of the chair",
         "push it into the yellow room"),
        ("four", "go to the room diagonally across from the 1 you're in", "go to the red room"),
        ("four", "go to the room diagonally opposite the yellow room", "go to the green room"),
        ("four", "go to the room left of yellow", "go to the red room"),
        ("four", "go to the room diagonally opposite your", "go to the red room"),
        ("four", "go to the room right of the chair's room", "go to the yellow room"),
        ("five", "move the chair into the room to its left", "move the chair into the red room"),
        ("four", "go to the room where the chair is , then to the room to its right",
         "go to the room where the chair is , then to the yellow room"),
    ],
)  # fmt: skip
def test_a_room_beside_another_is_the_one_room_sharing_that_wall(
    world, text, read, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_positions(text.split(), worlds[world])
    assert " ".join(words) == read
    assert [r.read_as for r in rewrites] == [" ".join(read.split()[-3:])]
    assert unresolved_places(text.split(), worlds[world]) == ()


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("classic", "go to the room above the red room"),  # green and blue
        ("classic", "go to the room next to the green room"),  # red and blue
        ("classic", "go to the room to the right of this 1"),  # nothing east of blue
        ("five", "take the chair to the room next to the 1 it's in"),  # red and magenta
        ("five", "go to the room diagonally opposite this 1"),  # none meets blue at a corner
        ("five", "put the bag in the room below the chair"),  # the chair's room is at the bottom
        ("classic", "go to the room to the left of it"),  # the basket's room spans the map
        ("four", "go to the room between green and yellow"),  # red and blue
        ("five", "go to the room between the red room and the green room"),  # side by side
        ("classic", "take the basket anywhere but the red room"),  # green or blue
    ],
)
def test_a_room_beside_no_one_room_is_reported_not_guessed(
    world: str, text: str, worlds: dict[str, State]
) -> None:
    words, rewrites = resolve_positions(text.split(), worlds[world])
    assert words == text.split() and rewrites == []
    assert len(unresolved_places(text.split(), worlds[world])) == 1


@given(st.integers(0, 10_000), st.integers(2, 5), st.integers(0, 4))
def test_anywhere_but_one_room_is_the_other_room_only_where_one_is_left(
    seed: int, n_rooms: int, which: int
) -> None:
    """ "go anywhere but the C room" is the one room of another colour, if there is one
    (and its colour names it alone); with two or more to choose from it is refused."""
    world = random_world(random.Random(seed), n_rooms, 1)
    rooms = world.layout.rooms
    color = rooms[which % len(rooms)].color.value
    text = f"go anywhere but the {color} room".split()
    others = [room for room in rooms if room.color.value != color]
    one = len(others) == 1 and len(world.layout.rooms_with_color(others[0].color)) == 1
    words, _ = resolve_positions(text, world)
    if one:
        assert words == f"go the {others[0].color.value} room".split()
    else:
        assert words == text
        assert len(unresolved_places(text, world)) == (len(others) != 1)


@given(st.integers(0, 10_000), st.integers(2, 5))
def test_rooms_beside_are_symmetric(seed: int, n_rooms: int) -> None:
    """B lies left of A exactly when A lies right of B (and above / below alike)."""
    layout = random_world(random.Random(seed), n_rooms, 1).layout
    opposite = {"left": "right", "right": "left", "top": "bottom", "bottom": "top"}
    for room in layout.rooms:
        for side, other_side in opposite.items():
            for other in rooms_beside(room, side, layout):
                assert room in rooms_beside(other, other_side, layout)
        assert set(rooms_beside(room, None, layout)) == {
            r for side in opposite for r in rooms_beside(room, side, layout)
        }


@given(st.integers(0, 10_000), st.integers(2, 5))
def test_rooms_across_a_corner_share_no_wall_and_are_symmetric(seed: int, n_rooms: int) -> None:
    layout = random_world(random.Random(seed), n_rooms, 1).layout
    for room in layout.rooms:
        for other in rooms_diagonal(room, layout):
            assert other not in rooms_beside(room, None, layout)
            assert room in rooms_diagonal(other, layout)


@pytest.mark.xdist_group("default_model")
def test_the_predictor_refuses_a_room_beside_no_one_room(
    refuses: Callable[[str, str, str], None],
) -> None:
    refuses(
        "classic",
        "go to the room above the red room",
        "'the room above the red room' is no one room here",
    )


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        ("four", "go to the room beneath the blue 1 and then to the room left of that",
         "go to the yellow room and then to the red room"),
        ("five", "go to the green room , then to the room right of that 1",
         "go to the green room , then to the blue room"),
    ],
)  # fmt: skip
def test_that_room_is_the_room_named_just_before(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    """ "That" is the room the words name last before it, as earlier phrases left them: the
    first phrase is resolved before the second is read."""
    words, _ = resolve_positions(text.split(), worlds[world])
    assert " ".join(words) == read


def test_that_room_with_no_room_before_it_is_reported_not_guessed(worlds: dict[str, State]) -> None:
    text = ["go", "to", "the", "room", "left", "of", "that"]
    assert resolve_positions(text, worlds["four"]) == (text, [])
    assert unresolved_places(text, worlds["four"]) == ("the room left of that",)


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        ("five", "go to the bottom right corner room", "go to the yellow room"),
        ("four", "take the chair to the top left corner room", "take the chair to the green room"),
    ],
)  # fmt: skip
def test_a_corner_room_is_the_room_in_that_corner(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    words, _ = resolve_positions(text.split(), worlds[world])
    assert " ".join(words) == read
