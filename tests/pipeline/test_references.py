"""Rooms named by their looks or their contents are resolved against the world."""

from __future__ import annotations

from dataclasses import replace

import pytest

from draggn.grounding.references import resolve_holding, resolve_references, resolve_this_room
from draggn.world import classic_state, load_world

FIVE_ROOMS = "examples/layouts/five_rooms.json"


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("go to the room with the green floor", "go to the green room"),
        ("go to the room whose floor is blue", "go to the blue room"),
        ("go into the red painted room", "go into the red room"),
        ("go to the room the basket is in", "go to the red room"),
        ("go to the room where the basket is", "go to the red room"),
        ("take the basket to the room with a green floor", "take the basket to the green room"),
    ],
)
def test_classic_world(text: str, read: str) -> None:
    tokens, rewrites = resolve_references(text.split(), classic_state())
    assert " ".join(tokens) == read
    assert len(rewrites) == 1 and rewrites[0].read_as in read


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("go to the room the yellow chair is in", "go to the yellow room"),
        ("go to the room with the backpack", "go to the green room"),
        ("go to the room that has the bag", "go to the magenta room"),  # the bag, not the backpack
        ("head for the room that has the green bag in it", "head for the magenta room"),
        ("go to the room with the object", "go to the room with the object"),  # four blocks
        (
            "go to the room with the basket then to the room with the bag",
            "go to the red room then to the magenta room",
        ),
    ],
)
def test_contents_resolve_only_to_one_block(text: str, read: str) -> None:
    tokens, _ = resolve_references(text.split(), load_world(FIVE_ROOMS))
    assert " ".join(tokens) == read


def test_the_room_follows_the_block_when_it_moves() -> None:
    moved = classic_state().with_block_at("block0", 2, 6)  # into the green room
    tokens, _ = resolve_references(["go", "to", "the", "room", "the", "basket", "is", "in"], moved)
    assert tokens == ["go", "to", "the", "green", "room"]


def test_words_that_name_no_colour_or_block_are_left_alone() -> None:
    text = ["go", "to", "the", "room", "with", "the", "dog", "floor"]
    assert resolve_references(text, classic_state()) == (text, [])


@pytest.mark.xdist_group("default_model")
def test_the_predictor_goes_where_the_block_is(predictor) -> None:
    result = predictor.run("go to the room the basket is in", classic_state())
    assert result.success, result.message
    assert result.grounded_goal == "agentInRoom agent0 room0"
    assert any(c.read_as == "the red room" for c in result.corrections)


@pytest.mark.xdist_group("default_model")
def test_annotated_segments_of_a_command_naming_a_room_by_contents(default_model_dir, tmp_path):
    """The annotated segmenter is looked up by the text as understand reads it, references
    resolved: it used to be looked up by the text before resolution, and failed."""
    from draggn.cli.main import main

    tsv = tmp_path / "annotated.tsv"
    tsv.write_text(
        "segmented_text\tsegment_labels\treward_function\n"
        "go to the room the basket is in | then go up two steps\t"
        "agentInRegion roomIsRed | Up 2\tagentInRoom agent0 room0\n",
        encoding="utf-8",
    )
    argv = ["evaluate", "--model", str(default_model_dir), "--file", str(tsv)]
    assert main([*argv, "--segments", "annotated", "--json"]) == 0


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("bring the basket here", "bring the basket to the blue room"),
        ("push the red basket over here please", "push the red basket to the blue room please"),
        ("take that thing here", "take that thing to the blue room"),
        ("come here", "come here"),  # no block to bring
        ("bring the sandwich here", "bring the sandwich here"),  # no block word
        ("bring the chair over here", "bring the chair to the blue room"),
        ("bring me the basket", "bring the basket to the blue room"),
        ("get me the red basket please", "bring the red basket to the blue room please"),
        ("take the basket to me", "take the basket to the blue room"),
        ("push the basket for me", "push the basket to the blue room"),
        ("tell me the way", "tell me the way"),  # no verb bringing a block
        # "fetch the basket for me" as the model reads it: "fetch" is no word it knows
        ("the basket for me", "bring the basket to the blue room"),
        ("go to the red room , the basket for me", "go to the red room , the basket for me"),
    ],
)
def test_a_block_brought_here_goes_to_the_robots_room(text: str, read: str) -> None:
    tokens, _ = resolve_references(text.split(), classic_state())
    assert " ".join(tokens) == read


def test_here_follows_the_robot() -> None:
    state = classic_state()
    in_red = replace(state, agent=replace(state.agent, x=6, y=2))
    tokens, _ = resolve_references(["bring", "the", "basket", "here"], in_red)
    assert tokens == ["bring", "the", "basket", "to", "the", "red", "room"]
    in_door = replace(state, agent=replace(state.agent, x=6, y=4))
    assert resolve_references(["bring", "the", "basket", "here"], in_door)[0][-1] == "here"


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("bring the basket to this room", "bring the basket to the {here} room"),
        ("move it back into the current room", "move it back into the {here} room"),
        ("push the basket into the room you are in", "push the basket into the {here} room"),
        ("put it in the room where you are", "put it in the {here} room"),
        ("bring the basket to the room you're in now", "bring the basket to the {here} room now"),
        ("get the basket into the room you're in right now",
         "get the basket into the {here} room now"),
        # another room is named: "this room" may be the one the robot reaches first
        ("go to the red room and push the basket into this room",
         "go to the red room and push the basket into this room"),
        ("go to the other room", "go to the other room"),
    ],
)  # fmt: skip
@pytest.mark.parametrize(("x", "y", "here"), [(6, 6, "blue"), (6, 2, "red"), (2, 6, "green")])
def test_this_room_is_the_robots_room(text: str, read: str, x: int, y: int, here: str) -> None:
    state = classic_state()
    state = replace(state, agent=replace(state.agent, x=x, y=y))
    words, here_rewrites = resolve_this_room(text.split(), state)
    tokens, _ = resolve_references(words, state)  # in this order, as read_command does
    assert " ".join(tokens) == read.format(here=here)
    assert bool(here_rewrites) == ("{here}" in read)


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    "text", ["push the basket into the current room", "bring the basket to the room where you are"]
)
def test_the_predictor_takes_this_room_to_be_the_robots(predictor, text: str) -> None:
    """Even where the model has no word for "current", the phrase is the robot's room."""
    result = predictor.run(text, classic_state())
    assert result.success, result.message
    assert result.grounded_goal == "blockInRoom block0 room2"


@pytest.mark.xdist_group("default_model")
def test_the_predictor_brings_the_block_here(predictor) -> None:
    result = predictor.run("bring the basket here", classic_state())
    assert result.success, result.message
    assert result.grounded_goal == "blockInRoom block0 room2"


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("move the blue 1 to the red room", "move the blue backpack to the red room"),
        ("push that yellow one into the green room", "push that yellow chair into the green room"),
        ("take the green 1 to the blue room", "take the green bag to the blue room"),
        ("move the white 1 to the red room", "move the white 1 to the red room"),  # no colour
        ("take the red 1 to the green room", "take the red basket to the green room"),
        ("go into the green one", "go into the green one"),  # a room: no verb moving a block
        ("move the blue 1 step up", "move the blue 1 step up"),  # a count, not a block
    ],
)
def test_the_colour_one_is_the_one_block_of_that_colour(text: str, read: str) -> None:
    tokens, rewrites = resolve_references(text.split(), load_world(FIVE_ROOMS))
    assert " ".join(tokens) == read
    assert [str(r) for r in rewrites] == (
        []
        if read == text
        else [f"read '{' '.join(text.split()[:3])} one' as '{' '.join(read.split()[:4])}'"]
    )


@pytest.mark.parametrize(
    ("text", "read"),
    [
        (
            "take the bag and the chair to the blue room",
            "take the bag to the blue room and the chair to the blue room",
        ),
        (
            "push the red basket and the yellow chair into the green room",
            "push the red basket into the green room and the yellow chair into the green room",
        ),
        (
            "bring the basket and the bag here",
            "bring the basket to the blue room and the bag to the blue room",
        ),
        (
            "the chair and the basket to go to the blue room",  # "both need" dropped unread
            "bring the chair to the blue room and the basket to the blue room",
        ),
        # one word for both: perhaps one block, left to the model and the Grounding Module
        ("take the bag and the bag to the blue room", "take the bag and the bag to the blue room"),
    ],
)
def test_two_blocks_sent_to_one_room_are_two_goals(text: str, read: str) -> None:
    tokens, rewrites = resolve_references(text.split(), load_world(FIVE_ROOMS))
    assert " ".join(tokens) == read
    assert len(rewrites) == (text != read)


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("put the backpack where the basket is", "put the backpack to the red room"),
        ("go where the yellow chair is", "go to the yellow room"),
        ("go to the room where the bag is", "go to the magenta room"),  # the contents rule
        ("go where the object is", "go where the object is"),  # four blocks: which?
    ],
)
def test_where_a_block_is_names_its_room(text: str, read: str) -> None:
    tokens, _ = resolve_references(text.split(), load_world(FIVE_ROOMS))
    assert " ".join(tokens) == read


@pytest.mark.xdist_group("default_model")
def test_the_predictor_takes_both_blocks_to_the_room(predictor) -> None:
    state = load_world(FIVE_ROOMS)
    result = predictor.run("take the bag and the chair to the blue room", state)
    assert result.success, result.message
    final = result.final_state
    assert {b.name: state.layout.room_at(b.x, b.y).color.value for b in final.blocks} == {
        "block0": "red", "block1": "blue", "block2": "blue", "block3": "green",
    }  # fmt: skip


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("head over to wherever the red basket is and wait there",
         "head over to the red room and wait there"),
        ("go to whichever room the backpack is in", "go to the green room"),
        ("go stand in the same room as the chair", "go stand in the yellow room"),
        ("go to the room containing the bag", "go to the magenta room"),  # the bag, by name
        ("move the thing that's in the green room to the yellow room",
         "move the blue backpack to the yellow room"),
        ("take the object in the magenta room down to the red room",
         "take the green bag down to the red room"),
        ("take the thing in the blue room to the red room",
         "take the thing in the blue room to the red room"),  # nothing stands in the blue room
        ("go to wherever the object is", "go to wherever the object is"),  # four blocks
    ],
)  # fmt: skip
def test_rooms_by_the_block_they_hold_and_blocks_by_their_room(text: str, read: str) -> None:
    state = load_world(FIVE_ROOMS) if "basket" not in text else classic_state()
    words, rewrites = resolve_holding(text.split(), state)
    assert " ".join(words) == read
    assert len(rewrites) == (read != text)


def test_a_block_named_by_its_room_follows_the_block() -> None:
    moved = load_world(FIVE_ROOMS).with_block_at("block3", 6, 7)  # the backpack, into blue
    words, _ = resolve_holding(["take", "the", "thing", "in", "the", "blue", "room"], moved)
    assert words == ["take", "the", "blue", "backpack"]
