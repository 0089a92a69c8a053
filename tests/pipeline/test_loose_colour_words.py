"""A colour word the crowd used loosely ("pink" for red or magenta) names a room clearly in a
world with one of those rooms, and makes the robot ask in a world with several."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.constants import Color, Outcome
from draggn.grounding.mentions import loose_room_words
from draggn.language.lexicon import COLOR_NAMES
from draggn.world import classic_state, load_world
from draggn.world.generate import random_world

FIVE_ROOMS = Path(__file__).resolve().parents[2] / "examples" / "layouts" / "five_rooms.json"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("go to the pink room", {"pink": (Color.MAGENTA, Color.RED)}),
        ("go to the purple room", {"purple": (Color.BLUE, Color.MAGENTA)}),
        ("go out of the red room and into the pink one", {"pink": (Color.MAGENTA, Color.RED)}),
        ("take the pink basket to the green room", {}),  # a block's colour, not a room's
        ("go to the magenta room", {}),
    ],
)
def test_in_the_five_room_world(text: str, expected: dict) -> None:
    assert loose_room_words(text.split(), load_world(str(FIVE_ROOMS))) == expected


def test_in_the_classic_world_pink_and_purple_are_clear() -> None:
    for text in ("go to the pink room", "go to the purple room", "go to the orange room"):
        assert loose_room_words(text.split(), classic_state()) == {}


@settings(max_examples=40)
@given(st.integers(0, 10_000), st.integers(2, 5), st.sampled_from(sorted(COLOR_NAMES)))
def test_a_word_is_loose_exactly_when_it_may_mean_two_rooms_of_the_world(seed, rooms, word):
    state = random_world(random.Random(seed), rooms, 1)
    present = {room.color for room in state.layout.rooms}
    meant = COLOR_NAMES[word] & present
    found = loose_room_words(["go", "to", "the", word, "room"], state)
    if len(meant) > 1:
        assert set(found[word]) == meant
    else:
        assert found == {}


@pytest.mark.xdist_group("default_model")
def test_the_robot_asks_which_room_and_stays(predictor) -> None:
    state = load_world(str(FIVE_ROOMS))
    result = predictor.run("go to the pink room", state)
    assert not result.success and len(result.trace) == 1
    [step] = result.steps
    assert step.outcome is Outcome.UNSURE
    offered = {alternative.step.label() for alternative in step.alternatives}
    assert offered == {"agentInRegion roomIsRed", "agentInRegion roomIsMagenta"}
    assert "'pink' could be" in result.message
