"""Things named by elimination ("not the red room, not the green one, the other one") are
what the list leaves in this world; a list that leaves several or none is asked about."""

from __future__ import annotations

import random
from collections.abc import Callable

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.grounding.elimination import elimination_problem, resolve_elimination
from draggn.world import State
from draggn.world.generate import random_world


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        # rooms: the list dropped, what remains named (going there, where nothing is asked)
        ("classic", "not the green room , and don't stay in the blue one either ; the other one",
         "go to the red room"),
        ("four", "not the red room , not the green one , and not this blue one , the other one",
         "go to the yellow room"),
        ("five", "not red , not green , not yellow , not the one you're in . the other one",
         "go to the magenta room"),
        ("four", "the chair : not in red , not in blue , not in yellow . put it in the one "
         "that's left", "the chair , put it in the green room"),
        # ... the robot's own room left out too, where the robot is to go and that leaves one
        ("classic", "don't go to the red room , go to the other one", "go to the green room"),
        ("classic", "not the red room , the other one", "go to the green room"),
        # ... after a request, the list only says more of it
        ("classic", "take the basket to the green room , not the red one , the other one",
         "take the basket to the green room , the green room"),
        # blocks
        ("five", "not the basket , not the chair , not the bag , the other one : put it in "
         "the magenta room", "the blue backpack , put it in the magenta room"),
        # ways, in the words the list used; one way set aside leaves its opposite
        ("four", "not north , not west , not south , one step the other way", "one step east"),
        ("five", "not up , not left , not down , just one step the other way",
         "just one step right"),
        ("classic", "not north , the other way", "go south"),
        ("classic", "not north not west not south the other way", "go east"),
    ],
)  # fmt: skip
def test_what_a_list_leaves_is_named(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    rewritten, rewrites = resolve_elimination(text, worlds[world])
    assert rewritten == read
    assert len(rewrites) == 1 and rewrites[0].read_as in read
    assert elimination_problem(text, worlds[world]) is None


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("classic", "go to the red room then come back the other way"),  # no list
        ("classic", "take the basket to the other room"),
        ("classic", "go to the green room , not the red room"),  # nothing named as remaining
        ("classic", "put the basket in the one that's left"),
        ("five", "not the lamp , the other one"),  # no lamp: no list of this world's things
        ("classic", "not the red room , the other way"),  # a room set aside, a way asked
        ("classic", "not north , the other room"),
        ("five", "not the red room , not the basket , the other one"),  # two kinds
    ],
)
def test_without_a_list_of_one_kind_nothing_is_eliminated(
    world: str, text: str, worlds: dict[str, State]
) -> None:
    assert resolve_elimination(text, worlds[world]) == (text, [])
    assert elimination_problem(text, worlds[world]) is None


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "not the red room , the other one", "the yellow room or the green room"),
        ("classic", "not north , not west , the other way", "south or east"),
        ("classic", "not the basket , the other one", "sets aside every block"),
        ("five", "not the basket , not the chair , the other one : put it in the red room",
         "the green bag or the blue backpack"),
    ],
)  # fmt: skip
def test_a_list_that_leaves_several_or_none_is_asked_about(
    world: str, text: str, said: str, worlds: dict[str, State]
) -> None:
    assert resolve_elimination(text, worlds[world]) == (text, [])
    problem = elimination_problem(text, worlds[world])
    assert problem is not None and said in problem


@given(st.integers(0, 10_000), st.integers(2, 5), st.data())
def test_setting_aside_all_rooms_but_one_leaves_that_one(
    seed: int, n_rooms: int, data: st.DataObject
) -> None:
    """On random worlds: setting aside every room but one, in any order, names that one."""
    world = random_world(random.Random(seed), n_rooms, 1)
    rooms = world.layout.rooms
    if any(not world.layout.color_names_one_room(room.color) for room in rooms):
        return
    meant = data.draw(st.sampled_from(rooms))
    others = data.draw(st.permutations([room for room in rooms if room != meant]))
    listed = " , ".join(f"not the {room.color.value} room" for room in others)
    rewritten, _ = resolve_elimination(f"{listed} , the other one", world)
    assert rewritten == f"go to the {meant.color.value} room"


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("classic", "Not the green room, and don't stay in the blue one either; the other one.",
         "goal:agentInRoom agent0 room0"),
        ("four", "The chair: not in red, not in blue, not in yellow. Put it in the one "
         "that's left.", "goal:blockInRoom block0 room2"),
        ("four", "Not north, not west, not south, one step the other way.", "actions:east"),
        ("five", "Not the basket, not the chair, not the bag, the other one: put it in the "
         "magenta room.", "goal:blockInRoom block3 room4"),
    ],
)  # fmt: skip
def test_things_named_by_elimination_are_carried_out(
    world: str, text: str, meant: str, carries_out: Callable[[str, str, str], None]
) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
def test_a_list_that_leaves_two_rooms_does_not_move_the_robot(
    refuses: Callable[[str, str, str], None],
) -> None:
    refuses("four", "Not the red room, the other one.", "the yellow room or the green room")
