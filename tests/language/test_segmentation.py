"""Command segmentation: movements cut one per movement, goal language kept whole."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.segmentation import names_a_room, segment_command
from draggn.language.tokenize import tokenize


@pytest.mark.parametrize(
    ("text", "segments"),
    [
        ("go up three steps", ["go up three steps"]),
        ("go down four left five up two", ["go down four", "left five", "up two"]),
        (
            "walk two steps west then go to the blue room",
            ["walk two steps west", "then go to the blue room"],
        ),
        (
            "go to the red room then go to the green room",
            ["go to the red room", "then go to the green room"],
        ),
        (
            "go up two steps, take the basket to the green room and then go left",
            ["go up two steps", ", take the basket to the green room", "and then go left"],
        ),
        (
            "three steps down through blue door four steps to the right",
            ["three steps down through blue door", "four steps to the right"],
        ),
        # counts first: a count after the piece's direction opens the next movement
        (
            "go three steps down four to the right and then two up",
            ["go three steps down", "four to the right", "and then two up"],
        ),
        ("three down one down one up", ["three down", "one down", "one up"]),
        ("move 3 steps up 2 steps left", ["move 3 steps up", "2 steps left"]),
        (
            "take three steps south another step west",
            ["take three steps south", "another step west"],
        ),
        # directions first: unchanged
        ("south five west five north one", ["south five", "west five", "north one"]),
        ("go up two steps, then left three", ["go up two steps", ", then left three"]),
        # a direction restating the heading after "to" continues the movement
        ("go down to south turn west", ["go down to south", "turn west"]),
        ("down down down", ["down", "down", "down"]),
        # "up" after "pick" is a particle, not a direction
        ("go west pick up chair go east", ["go west pick up chair", "go east"]),
        ("go right pushing the chair then up", ["go right pushing the chair", "then up"]),
        ("go to the red room.", ["go to the red room ."]),
        (
            "From the green room, go south to the red room, then go north into the blue room.",
            ["from the green room , go south to the red room , then go north into the blue room ."],
        ),
        ("go up three steps. then left.", ["go up three steps", ". then left ."]),
        ("... go up", [". . . go up"]),
        ("?!", ["? !"]),
        (
            "go to the red room, leave it, then go up two steps",
            ["go to the red room , leave it", ", then go up two steps"],
        ),
        (
            "robot c, move to the red room and then move to the green room",
            ["robot c , move to the red room", "and then move to the green room"],
        ),
        (
            "move to the purple room and go to the laundry bin",
            ["move to the purple room and go to the laundry bin"],
        ),
        (
            "go into the red room, get behind the object and push it",
            ["go into the red room , get behind the object and push it"],
        ),
        ("take the basket, then go up two", ["take the basket , then go up two"]),
        (
            "go to the red room and pick up the basket",
            ["go to the red room and pick up the basket"],
        ),
        (
            "move the bag to the red room and the backpack to the yellow room",
            ["move the bag to the red room", "and the backpack to the yellow room"],
        ),
    ],
)
def test_examples(text: str, segments: list[str]) -> None:
    assert segment_command(text) == segments


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("go to the red room", True),
        ("push it into the green", True),
        ("walk through the blue door", False),
        ("push the chair up", False),
        ("go left two spaces", False),
    ],
)
def test_names_a_room(text: str, expected: bool) -> None:
    assert names_a_room(tokenize(text)) is expected


@pytest.mark.parametrize(
    ("text", "segments"),
    [
        # a route of plain visits: one segment per room
        (
            "go to the yellow room, then to the green room",
            "go to the yellow room | , then to the green room",
        ),
        (
            "first go to the red room and then go to the blue room",
            "go to the red room | and then go to the blue room",
        ),
        (
            "go to the red room first then the green room",
            "go to the red room | then the green room",
        ),
        (
            "go to the red room, then the green room, then the blue room",
            "go to the red room | , then the green room | , then the blue room",
        ),
        (
            "can you go to the red room then the blue room please",
            "can you go to the red room | then the blue room please",
        ),
        (
            "go to the green room and come back to the blue room",
            "go to the green room | and come back to the blue room",
        ),
        ("go to red room go to green room", "go to red room | go to green room"),
        (
            "enter the red room and proceed to the green room",
            "enter the red room | and proceed to the green room",
        ),
        # one goal described by its way, or not a plain visit: kept whole
        ("go to the red room and enter it", "go to the red room and enter it"),
        # rooms listed after a verb of going are visited in turn; both at once are one
        ("go to the red room and the green room", "go to the red room | and the green room"),
        ("be in the red room and the green room", "be in the red room and the green room"),
        (
            "go to the red room and then to the red room",
            "go to the red room and then to the red room",
        ),
        (
            "from the green room go into the red room then into the blue room",
            "from the green room go into the red room then into the blue room",
        ),
        (
            "go through the yellow room and then into the red room",
            "go through the yellow room and then into the red room",
        ),
        (
            "enter the room that isn t yellow and then go to the green room",
            "enter the room that isn t yellow and then go to the green room",
        ),
        (
            "don't go to the red room, then go to the blue room",
            "don't go to the red room , then go to the blue room",
        ),
        (
            "go to the green room and stay there, then go to the red room",
            "go to the green room and stay there , then go to the red room",
        ),
        (
            "go to the red room then to the blue room and push the chair into the red room",
            "go to the red room then to the blue room and push the chair into the red room",
        ),
    ],
)
def test_a_route_of_plain_visits_is_one_segment_per_room(text: str, segments: str) -> None:
    """Rule 5 of the segmenter: a route is split only when every piece is a plain visit."""
    assert segment_command(text) == segments.split(" | ")


WORDS = ["go", "up", "down", "left", "two", "then", "and", ",", ".", "the", "red", "room", "chair"]
ROUTE_WORDS = [*WORDS, "first", "green", "to", "through"]


@given(st.lists(st.sampled_from(ROUTE_WORDS), max_size=30))
def test_segments_keep_every_token_in_order(words: list[str]) -> None:
    """Every token, in order; only the "first" of a route split into rooms may go."""
    text = " ".join(words)
    pieces = segment_command(text)
    kept = [t for piece in pieces for t in tokenize(piece)]
    assert _only_firsts_dropped(kept, tokenize(text))
    assert all(piece.strip() for piece in pieces)
    if any(word.isalnum() for word in words):  # no piece is punctuation alone
        assert all(any(c.isalnum() for c in piece) for piece in pieces)


@pytest.mark.parametrize(
    ("text", "directions"),
    [
        ("pick up the chair", []),
        ("pick the basket up", []),
        ("pick it up and go up two", ["up"]),
        ("lift up the bag then go left", ["left"]),
        ("go up three steps", ["up"]),
    ],
)
def test_the_up_of_pick_up_is_no_direction(text: str, directions: list[str]) -> None:
    from draggn.language.anchors import direction_positions

    tokens = text.split()
    marked = zip(tokens, direction_positions(tokens), strict=True)
    found = [token for token, is_direction in marked if is_direction]
    assert found == directions


def _only_firsts_dropped(kept: list[str], typed: list[str]) -> bool:
    """Whether ``kept`` is ``typed`` with some "first" tokens left out."""
    position = 0
    for token in typed:
        if position < len(kept) and kept[position] == token:
            position += 1
        elif token != "first":
            return False
    return position == len(kept)


@pytest.mark.parametrize(
    ("text", "segments"),
    [
        ("go to the red room first , and after that go to the green room , never stepping "
         "into the yellow room",
         ["go to the red room", ", and after that go to the green room , never stepping into "
          "the yellow room"]),
        ("go to the red room and then go to the yellow room , avoiding the magenta room",
         ["go to the red room", "and then go to the yellow room , avoiding the magenta room"]),
        ("go to the green room , the red room and then the yellow room",
         ["go to the green room", ", the red room", "and then the yellow room"]),
    ],
)  # fmt: skip
def test_a_route_that_keeps_out_of_a_room_or_lists_rooms_is_its_visits(text, segments) -> None:
    """The keep-out at its end is for the whole route (the Grounding Module applies it to
    every goal), and a room listed after a visit is the next visit."""
    assert segment_command(text) == segments


@pytest.mark.parametrize(
    "text",
    [
        "go to the green room , avoiding the red room",
        "go to the red room , the big 1",
        "take the basket to the red room , then go to the green room , avoiding the blue room",
    ],
)
def test_one_goal_with_a_keep_out_or_an_aside_stays_one(text: str) -> None:
    assert len(segment_command(text)) == 1
