"""Compass letters as code and lists write them ("step(S)", "mv N W W", "S x3"), a narrator's
story of the robot ("the robot fetches the backpack and brings it back"), a radio's and a
sailor's orders, a second block added after the first's errand, "come here" and "2 me"
after a block, a room's colour and noun with a word between, and one foreign block name."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language import lexicon as lx
from draggn.language.normalize import normalize_text

_WAY_OF_LETTER = {"N": "north", "S": "south", "E": "east", "W": "west"}


@given(st.lists(st.sampled_from(sorted(_WAY_OF_LETTER)), min_size=2, max_size=6))
def test_a_run_of_capital_compass_letters_is_a_run_of_ways(letters: list[str]) -> None:
    """ "mv S S E" walks south, south, east; normalising again changes nothing."""
    normal = normalize_text("mv " + " ".join(letters))
    assert normal == "move " + " ".join(_WAY_OF_LETTER[letter] for letter in letters)
    assert normalize_text(normal) == normal


@pytest.mark.parametrize(
    ("typed", "ways"),
    [
        ("step(W)", ["west"]),
        ("move('n')", ["north"]),
        ("moves = [S, S, E]", ["south", "south", "east"]),
        ("E x2", ["east"]),
        ("go N 2 steps", ["north"]),
    ],
)
def test_compass_letters_in_code_are_ways(typed: str, ways: list[str]) -> None:
    normal = normalize_text(typed).split(" ")
    assert [word for word in normal if word in lx.HEADING] == ways, normal


@pytest.mark.parametrize(
    "typed",
    ["go to the G R E E N room", "take 3 steps S", "meet me at N , then wait"],
)
def test_letters_of_a_spelled_word_or_alone_are_not_a_run_of_ways(typed: str) -> None:
    """A word spelled out is that word; a capital alone is no run (the reader's older rules
    read "3 steps S" as south and "N" after a comma as "and")."""
    normal = normalize_text(typed)
    assert "east east" not in normal and "north , then" not in normal, normal


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # compass letters as code writes them
        ("five", "for i in range(2): move(W)", "actions:west,west"),
        ("four", "mv N W W", "actions:north,west,west"),
        ("classic", "S x2", "actions:south,south"),
        ("five", "go S 2 steps", "actions:south,south"),
        # a narrator's story of the robot
        ("five", "the robot goes to the green room and waits there",
         "goal:agentInRoom agent0 room2"),
        ("four", "the robot pushes the chair into the green room", "goal:blockInRoom block0 room2"),
        # the room named, then where it started, which only tells of it
        ("five", "take the chair back to the blue room where you started",
         "goal:blockInRoom block1 room3"),
        # a second block after the first's errand; "come here", "2 me"
        ("five", "bring the backpack here, and the bag as well",
         "goal:blockInRoom block3 room3 blockInRoom block2 room3"),
        ("four", "bring the chair come here", "goal:blockInRoom block0 room3"),
        ("five", "get the green bag and bring it 2 me", "goal:blockInRoom block2 room3"),
        # staying in another room after a block's errand
        ("four", "push the chair into the yellow room and wait in the green room",
         "goal:blockInRoom block0 room1 agentInRoom agent0 room2"),
        ("five", "go to whichever room has the bag in it", "goal:agentInRoom agent0 room4"),
        # a word between a room's colour and its noun; a block's name in German
        ("classic", "head into the red storage room", "goal:agentInRoom agent0 room0"),
        ("four", "put the stuhl in the green room", "goal:blockInRoom block0 room2"),
        # a controller's, a sailor's, a speaker's aside, a frame of the robot
        ("five", "proceed direct yellow room, report when established",
         "goal:agentInRoom agent0 room1"),
        ("four", "make for the green room and heave to there", "goal:agentInRoom agent0 room2"),
        ("classic", "wait in the green room while i grab a coffee",
         "goal:agentInRoom agent0 room1"),
        ("five", "i'd like the robot to go to the magenta room", "goal:agentInRoom agent0 room4"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "go to the yellow room... negative, cancel that order", "takes back"),
        ("five", "head for the magenta room, over. disregard that instruction", "takes back"),
        # a count whose way is a word the model lacks: asked, not dropped
        ("five", "two steps east, then two blorf", "not sure which way"),
        ("four", "go 1 step south and 3 zwup", "not sure which way"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
