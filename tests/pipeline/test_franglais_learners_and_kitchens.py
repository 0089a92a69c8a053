"""Quebec French and a Swede's words mixed into English, a foreign compass word alone ("to
the zuid"), learners' verb-last orders ("bag here bring", "red room no go"), a count said
again without its way ("3 steps west, i mean 2 steps"), a room forgotten after a taking back,
request frames said as a question ("is it ok if you ...", "would it be possible for you
to ..."), a kitchen's calls, a deadline, a visit on the way said first, and the ways the
robot asks about: two offered as a choice, a slip between two."""

from __future__ import annotations

import itertools
from collections.abc import Callable

import pytest

from draggn.language.lexicon import HEADING


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("five", "stop by the yellow room on your way to the green room",
         "ltl:F (yellow & F green)"),
        ("four", "take the chair to the blue room in under a minute",
         "goal:blockInRoom block0 room3"),
        ("classic", "go to the red room by noon", "goal:agentInRoom agent0 room0"),
        ("four", "stay where you are in the blue room", "goal:agentInRoom agent0 room3"),
        ("classic", "stand in the green room", "goal:agentInRoom agent0 room1"),
        ("five", "bag here bring", "goal:blockInRoom block2 room3"),
        ("five", "yellow room go, but red room no go", "ltl:F yellow & G !red"),
        ("four", "deux fois vers le nord pis une fois vers l'ouest", "actions:north,north,west"),
        ("classic", "two steps to the zuid", "actions:south,south"),
        ("four", "go 3 steps west, i mean 2 steps", "actions:west,west"),
        ("five", "take the chair to the red room, nej vänta, to the green room",
         "goal:blockInRoom block1 room2"),
        ("five", "va dans la red room, non, la green, oublie le red",
         "goal:agentInRoom agent0 room2"),
        ("classic", "would it be possible for you to go to the green room?",
         "goal:agentInRoom agent0 room1"),
        ("five", "is it ok if you go to the red room?", "goal:agentInRoom agent0 room0"),
        ("four", "go to the yellow room, but first you go by the green room",
         "ltl:F (green & F yellow)"),
        ("five", "yes chef! into the red room, heard?", "goal:agentInRoom agent0 room0"),
        ("classic", "go to the red room, then come back blue room", "ltl:F (red & F blue)"),
        ("five", "firstly, take the bag to the red room. secondly, forget the first one. "
         "lastly, go to the green room", "goal:agentInRoom agent0 room2"),
        ("classic", "go to the green room, then go to the red room, forget the previous one",
         "goal:agentInRoom agent0 room1"),
        ("four", "robot, chair here bring", "goal:blockInRoom block0 room3"),
        ("five", "wait in the magenta room for me", "goal:agentInRoom agent0 room4"),
        ("five", "my wife says take the bag to the red room", "goal:blockInRoom block2 room0"),
        ("four", "the boss said go to the red room. no wait, she said yellow",
         "goal:agentInRoom agent0 room1"),
        ("classic", "two steps to the left on the screen", "actions:west,west"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


#: every two of these ways that differ, offered as a choice
_CHOICES = [
    (a, b)
    for a, b in itertools.permutations(("up", "down", "left", "right", "north", "west"), 2)
    if HEADING[a] != HEADING[b]
]


@pytest.mark.parametrize(("first", "second"), _CHOICES)
def test_two_ways_offered_are_asked_about(
    refuses: Callable[[str, str, str], None], first: str, second: str
) -> None:
    refuses("four", f"go {first} or {second}, your choice", "not sure which way")


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "go south 2 then est 1", "could be east or west"),
        ("classic", "go north twice, then est", "could be east or west"),
        (
            "classic",
            "firstly, take the basket to the green room. secondly, forget the first one",
            "takes back what was asked",
        ),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
