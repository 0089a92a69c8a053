"""The Grounding Module resolves binding arguments by attributes, in any layout."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.constants import Color, Shape
from draggn.errors import GroundingError
from draggn.grounding import (
    BlockDescription,
    describe_block,
    ground_step,
    resolve_block,
    resolve_room,
)
from draggn.grounding.mentions import AFTER_OBJECT, DETERMINERS, unknown_objects
from draggn.language.schema import CallableUnit, Step, room_descriptor
from draggn.world import Goal, State, classic_state
from draggn.world.generate import random_world

worlds = st.builds(
    lambda seed, rooms, blocks: random_world(random.Random(seed), rooms, blocks),
    st.integers(0, 10_000),
    st.integers(2, 5),
    st.integers(1, 3),
)


@settings(max_examples=40)
@given(worlds)
def test_every_room_colour_resolves_to_its_room(state: State) -> None:
    for room in state.layout.rooms:
        same = state.layout.rooms_with_color(room.color)
        descriptor = room_descriptor(room.color)
        if len(same) == 1:
            assert resolve_room(descriptor, state) == room
        else:
            with pytest.raises(GroundingError, match="does not say which"):
                resolve_room(descriptor, state)


@settings(max_examples=40)
@given(worlds)
def test_absent_colour_lists_the_rooms(state: State) -> None:
    present = {room.color for room in state.layout.rooms}
    for color in set(Color) - present:
        with pytest.raises(GroundingError) as error:
            resolve_room(room_descriptor(color), state)
        for room in state.layout.rooms:
            assert room.name in str(error.value)


@settings(max_examples=40)
@given(worlds)
def test_block_goal_names_the_described_block(state: State) -> None:
    for block in state.blocks:
        description = BlockDescription(
            colors=frozenset({block.color}), shapes=frozenset({block.shape})
        )
        twins = [b for b in state.blocks if description.matches(b)]
        room = state.layout.rooms[0]
        step = Step(CallableUnit.BLOCK_IN_ROOM, (room_descriptor(room.color),))
        if len(twins) == 1 and len(state.layout.rooms_with_color(room.color)) == 1:
            goal = ground_step(step, state, description)
            assert str(goal) == f"blockInRoom {block.name} {room.name}"
        elif len(twins) > 1:
            with pytest.raises(GroundingError, match="several blocks"):
                resolve_block(description, state)


def test_no_matching_block_lists_candidates() -> None:
    state = random_world(random.Random(3), 3, 2)
    used_shapes = {b.shape for b in state.blocks}
    missing = next(s for s in Shape if s not in used_shapes)
    with pytest.raises(GroundingError) as error:
        resolve_block(BlockDescription(shapes=frozenset({missing})), state)
    assert f"there is no {missing.value} here" in str(error.value)
    for block in state.blocks:
        assert block.name in str(error.value)


@pytest.mark.parametrize(
    ("colors", "shapes", "said"),
    [
        ({Color.YELLOW}, {Shape.CHAIR}, "yellow chair"),
        (set(), {Shape.CHAIR}, "chair"),
        ({Color.BLUE}, set(), "blue block"),
    ],
)
def test_a_block_the_world_lacks_is_refused_even_when_it_has_one(colors, shapes, said) -> None:
    description = BlockDescription(colors=frozenset(colors), shapes=frozenset(shapes))
    with pytest.raises(GroundingError) as error:
        resolve_block(description, classic_state())
    assert str(error.value) == f"there is no {said} here; the only block is a red basket"


def test_lenient_single_block_world_takes_the_only_block_whatever_its_name() -> None:
    state = classic_state()
    chair = BlockDescription(colors=frozenset({Color.YELLOW}), shapes=frozenset({Shape.CHAIR}))
    assert resolve_block(chair, state, lenient=True).name == "block0"


@pytest.mark.parametrize(
    "description",
    [
        BlockDescription(),
        BlockDescription(shapes=frozenset({Shape.BASKET})),
        BlockDescription(colors=frozenset({Color.RED, Color.MAGENTA})),
    ],
)
def test_what_the_only_block_is_called_finds_it(description: BlockDescription) -> None:
    assert resolve_block(description, classic_state()).name == "block0"


def test_conjunction_grounds_both_parts() -> None:
    step = Step(CallableUnit.AGENT_AND_BLOCK_IN_ROOM, ("roomIsGreen", "roomIsBlue"))
    goal = ground_step(step, classic_state())
    assert goal == Goal.parse("agentInRoom agent0 room1 blockInRoom block0 room2")


def test_movement_units_are_not_grounded() -> None:
    with pytest.raises(ValueError, match="action unit"):
        ground_step(Step(CallableUnit.GO_UP, ("3",)), classic_state())


@pytest.mark.parametrize(
    ("text", "colors", "shapes"),
    [
        ("put the yellow chair in the blue room", {Color.YELLOW}, {Shape.CHAIR}),
        ("take the basket to the green room", set(), {Shape.BASKET}),
        ("move the red object into the blue room", {Color.RED}, set()),
        ("go to the red room", set(), set()),
        (
            "bring the pink bag to the yellow room",
            {Color.RED, Color.MAGENTA},
            {Shape.BAG, Shape.BACKPACK},
        ),
    ],
)
def test_describe_block(text: str, colors: set, shapes: set) -> None:
    description = describe_block(text.split())
    assert description.colors == frozenset(colors)
    assert description.shapes == frozenset(shapes)


determiners = st.sampled_from(sorted(DETERMINERS))
followers = st.sampled_from(sorted(AFTER_OBJECT))
colour_words = st.sampled_from(["", "red ", "green ", "yellow "])


@given(determiners, colour_words, followers, st.sampled_from(["quokka", "zorblat", "lamp"]))
def test_an_unknown_word_where_a_block_is_named_is_found(determiner, colour, after, word):
    tokens = f"take {determiner} {colour}{word} {after} the red room".split()
    assert unknown_objects(tokens, {word}) == (f"{colour}{word}",)
    description = describe_block([t for t in tokens if t != word], unknown_objects(tokens, {word}))
    assert description.unknown_noun == f"{colour}{word}"
    assert str(description) == f"{colour}{word}"
    assert not description.matches(classic_state().blocks[0])


@pytest.mark.parametrize(
    "text",
    [
        "go to the red room xyzzy",  # not where a block is named
        "please xyzzy go to the red room",
        "take the xyzzy basket to the red room",  # a known shape follows: an adjective
        "go up xyzzy",
    ],
)
def test_unknown_words_elsewhere_are_not_taken_for_a_block(text: str) -> None:
    assert unknown_objects(text.split(), {"xyzzy"}) == ()


def test_a_shape_named_beside_an_unknown_word_still_describes_the_block() -> None:
    tokens = ["take", "the", "basket", "and", "the", "xyzzy", "to", "the", "green", "room"]
    found = unknown_objects(tokens, {"xyzzy"})
    assert found == ("xyzzy",)
    described = describe_block([t for t in tokens if t != "xyzzy"], found)
    assert described.unknown_noun is None and described.shapes == {Shape.BASKET}


def _bag_and_backpack_world() -> State:
    """A world with a green bag and a blue backpack, blocks "bag" could both mean."""
    from pathlib import Path

    from draggn.world import load_world

    layout = Path(__file__).resolve().parents[2] / "examples" / "layouts" / "five_rooms.json"
    return load_world(str(layout))


@pytest.mark.parametrize(
    ("words", "expected"),
    [
        ("take the bag to the red room", "block2"),
        ("take the backpack to the red room", "block3"),
        ("take the green bag to the red room", "block2"),
        ("take the sack to the red room", "block2"),
        ("take the pack to the red room", "block3"),
    ],
)
def test_a_shape_called_by_its_own_name_wins_over_a_loose_match(words, expected) -> None:
    assert resolve_block(describe_block(words.split()), _bag_and_backpack_world()).name == expected


def test_a_loose_shape_word_still_finds_the_only_block_it_may_mean() -> None:
    from dataclasses import replace

    state = _bag_and_backpack_world()
    no_bag = replace(state, blocks=tuple(b for b in state.blocks if b.shape is not Shape.BAG))
    found = resolve_block(describe_block(["take", "the", "bag"]), no_bag)
    assert found.shape is Shape.BACKPACK
