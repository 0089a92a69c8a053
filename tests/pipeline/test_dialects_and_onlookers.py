"""Speech typed with its dropped sounds ("t' basket int' green room", "'ere"), dialect words,
onlookers' frames ("my son wants to see you ..."), standing by a block, sayings that forbid
or hold a place, bearings listed on, a step "and another one after", and several blocks
counted by their shape ("both bags")."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.constants import Color, Shape
from draggn.grounding.every_block import resolve_every_block
from draggn.language import lexicon as lx
from draggn.language.normalize import normalize_text
from draggn.world import State, load_world

_FIVE_ROOMS = Path(__file__).parents[2] / "examples" / "layouts" / "five_rooms.json"

_APOSTROPHES = ["'", "\N{RIGHT SINGLE QUOTATION MARK}", "`"]


@given(st.sampled_from(sorted(lx.ELIDED_WORDS)), st.sampled_from(_APOSTROPHES))
def test_a_word_with_its_dropped_sound_marked_is_read_whole(elided: str, apostrophe: str) -> None:
    """ "'ere" is "here" and "int'" is "into the", with any apostrophe, and normalising
    again changes nothing."""
    typed = f"go {elided.replace(chr(39), apostrophe)} now"
    normal = normalize_text(typed)
    assert normal == f"go {lx.ELIDED_WORDS[elided]} now", (typed, normal)
    assert normalize_text(normal) == normal


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("don't go to 'red'", "don't go to red"),
        ("the 'green' room", "the green room"),
        ("be there at 5 o'clock", "be there at 5 o'clock"),
    ],
)
def test_quotes_and_apostrophes_inside_words_are_no_dropped_sounds(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # Yorkshire's dropped sounds and words, a Jamaican "come yah"
        ("classic", "tek t' basket up int' green room, ta", "goal:blockInRoom block0 room1"),
        ("four", "fetch yon chair back 'ere", "goal:blockInRoom block0 room3"),
        ("five", "shift t' backpack int' red room an' get thissen back 'ere",
         "goal:blockInRoom block3 room0 agentInRoom agent0 room3"),
        ("four", "carry the chair come yah", "goal:blockInRoom block0 room3"),
        # an onlooker who wants to watch
        ("five", "my son wants to see you take the chair to the green room",
         "goal:blockInRoom block1 room2"),
        ("four", "we'd love to watch you go to the yellow room", "goal:agentInRoom agent0 room1"),
        # how long a room is kept, what the speaker will do, "show me"
        ("four", "stay in the red room for a while", "goal:agentInRoom agent0 room0"),
        ("five", "go sit in the green room, i'll come get you later",
         "goal:agentInRoom agent0 room2"),
        ("five", "show me the yellow room", "goal:agentInRoom agent0 room1"),
        # standing by a block is being in its room
        ("five", "go to the yellow room and stand next to the chair",
         "goal:agentInRoom agent0 room1"),
        ("five", "go stand by the backpack", "goal:agentInRoom agent0 room2"),
        ("four", "wait beside the chair", "goal:agentInRoom agent0 room0"),
        # ... but going to a block to move it is still the errand
        ("five", "go next to the chair and push it to the blue room",
         "goal:blockInRoom block1 room3"),
        # holding a place, a dare that forbids, the British way through
        ("four", "go to the green room and hold your position there",
         "goal:agentInRoom agent0 room2"),
        ("five", "go to the magenta room but don't you dare enter the yellow room",
         "ltl:F magenta & G !yellow"),
        ("five", "go through to the green room", "goal:agentInRoom agent0 room2"),
        # a step more, bearings listed on, a likeness of the mover, Spanish's east
        ("five", "step south, and another one too", "actions:south,south"),
        ("four", "bearing 270 for 1 pace then 180 for 2 paces", "actions:west,south,south"),
        ("five", "move like a crab: one square east, one square north", "actions:east,north"),
        ("five", "camina un paso al este", "actions:east"),
        # several blocks counted by their shape: a backpack is a bag too
        ("five", "put both bags in the yellow room",
         "goal:blockInRoom block2 room1 blockInRoom block3 room1"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("five", "put the three bags in the red room", "this world has 2 bag"),
        ("four", "take both chairs to the green room", "this world has 1 chair"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)


def _said(text: str, state: State) -> str:
    words, _ = resolve_every_block(text.split(" "), state)
    return " ".join(words)


@given(
    st.integers(2, 3),
    st.sampled_from(["put the {n} chairs in", "move both chairs to", "take all {n} chairs to"]),
    st.sampled_from(["red", "yellow", "green"]),
)
def test_the_blocks_of_a_shape_counted_go_one_errand_each(
    chairs: int, phrasing: str, room: str
) -> None:
    """As many chairs as counted: one errand per chair, each named by its own colour and
    none of the other blocks; a count that is not the world's leaves the words as typed."""
    state = load_world(str(_FIVE_ROOMS))
    chair = next(block for block in state.blocks if block.shape is Shape.CHAIR)
    colors = [Color.YELLOW, Color.MAGENTA, Color.BLUE][:chairs]
    extra = [
        replace(chair, name=f"block{9 - i}", color=color, x=chair.x + i)
        for i, color in enumerate(colors[1:], start=1)
    ]
    state = replace(state, blocks=(*state.blocks, *extra))
    counted = 2 if phrasing.startswith("move both") else chairs
    text = f"{phrasing.format(n=counted)} the {room} room"
    said = _said(text, state)
    if counted != chairs:
        assert said == text
        return
    for color in colors:
        assert f"the {color.value} chair " in said, said
    assert said.count(f"the {room} room") == chairs
    assert "basket" not in said and "backpack" not in said, said
