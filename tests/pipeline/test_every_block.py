"""Every block at once: spelled out one errand per block of the world, or left as typed."""

from __future__ import annotations

import re
from dataclasses import replace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.constants import Color, Shape
from draggn.grounding.every_block import resolve_every_block
from draggn.world import State, classic_state


def _said(text: str, state: State) -> str:
    words, _ = resolve_every_block(text.split(" "), state)
    return " ".join(words)


@pytest.mark.parametrize(
    "text",
    [
        "put every block in the red room",
        "move everything into the red room",
        "all the objects should go to the red room",
        "take all 4 blocks to the red room",
        "each of the items in the red room",
    ],
)
def test_all_to_one_room_names_each_block_of_the_world(text: str, worlds: dict[str, State]) -> None:
    state = worlds["five"]
    said = _said(text, state)
    for block in state.blocks:
        assert f"the {block.color.value} {block.shape.value} " in said
    assert said.count("the red room") == len(state.blocks)


@pytest.mark.parametrize(
    "text",
    [
        "put each block in its own colour room",
        "every object into the room whose colour matches its own",
        "each block should end up in the room that matches its own colour",
        "move all the blocks to their matching rooms",
    ],
)
def test_each_to_its_own_colour_sends_each_block_to_its_room(
    text: str, worlds: dict[str, State]
) -> None:
    state = worlds["five"]
    said = _said(text, state)
    for block in state.blocks:
        colour = block.color.value
        assert re.search(f"the {colour} {block.shape.value} (?:in|to) the {colour} room", said)


def test_a_block_whose_colour_names_no_room_leaves_the_request_as_typed(
    worlds: dict[str, State],
) -> None:
    state = worlds["four"]  # a yellow chair, and a magenta block but no magenta room
    magenta = replace(state.blocks[0], name="block9", color=Color.MAGENTA, x=2, y=2)
    state = replace(state, blocks=(*state.blocks, magenta))
    text = "put each block in its own colour room"
    assert _said(text, state) == text


@given(st.sampled_from(list(Shape)), st.sampled_from([Color.RED, Color.BLUE]))
def test_two_blocks_no_words_tell_apart_leave_the_request_as_typed(
    shape: Shape, color: Color
) -> None:
    state = classic_state()
    first = replace(state.blocks[0], color=color, shape=shape)
    second = replace(first, name="block1", x=first.x + 1)
    state = replace(state, blocks=(first, second))
    text = "put every block in the green room"
    assert _said(text, state) == text


@pytest.mark.parametrize(
    "text", ["put all of them in the red room", "move the rest to the red room", "go to red"]
)
def test_a_list_said_before_or_no_blocks_at_all_is_not_spelled_out(
    text: str, worlds: dict[str, State]
) -> None:
    assert _said(text, worlds["five"]) == text


@pytest.mark.parametrize("kept", ["chair", "bag", "basket", "backpack"])
def test_every_block_but_one_leaves_that_one_out(kept: str, worlds: dict[str, State]) -> None:
    state = worlds["five"]
    said = _said(f"move everything except the {kept} to the red room", state)
    for block in state.blocks:
        named = f"the {block.color.value} {block.shape.value} "
        assert (named in said) is (block.shape.value != kept)


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("five", "move everything except the lamp to the red room"),  # no lamp here
        ("classic", "move everything except the basket to the green room"),  # nothing left
    ],
)
def test_every_block_but_one_the_world_lacks_or_leaving_none_is_left_as_typed(
    world: str, text: str, worlds: dict[str, State]
) -> None:
    assert _said(text, worlds[world]) == text
