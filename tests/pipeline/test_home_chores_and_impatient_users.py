"""Chores given at home and orders from impatient users: asides about who is in a room
("grandma likes to sit in there"), where the speaker is ("i'm in the yellow room, come here"),
a block needed here, fetched from where it is, or brought back "with you"; a room "after
that"; "for a bit" after a bare colour; a count of times before the way; shouts that say a
way or room again ("EAST!!! go EAST"); "the OTHER room. the green one"; a room set aside as
a sentence of its own ("red. not blue."); frustrated questions ("is that so hard?"); and "don't
do anything" taking all back."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("four", "take the chair to the green room, my dad likes to read in there",
         "goal:blockInRoom block0 room2"),
        ("five", "yellow room please, grandma wants you in there", "goal:agentInRoom agent0 room1"),
        ("five", "im in the magenta room, come here please", "goal:agentInRoom agent0 room4"),
        ("four", "we need the chair here", "goal:blockInRoom block0 room3"),
        ("five", "grab my bag, it's in the magenta room", "goal:blockInRoom block2 room3"),
        ("five", "get the basket from red and come back with it",
         "goal:blockInRoom block0 room3 agentInRoom agent0 room3"),
        ("four", "go to the yellow room, and the red room after that", "ltl:F (yellow & F red)"),
        ("four", "chill in yellow for a while", "goal:agentInRoom agent0 room1"),
        ("classic", "twice west and then stop", "actions:west,west"),
        ("five", "NORTH!!! go NORTH", "actions:north"),
        ("four", "go south. no, west. WEST!!", "actions:west"),
        ("five", "no. the OTHER room. the yellow one.", "goal:agentInRoom agent0 room1"),
        ("four", "the GREEN room. green. not yellow.", "goal:agentInRoom agent0 room2"),
        ("four", "bring it here, is that so hard??", "goal:blockInRoom block0 room3"),
        ("five", "YELLOW CHAIR. HERE.", "goal:blockInRoom block1 room3"),
        ("four", "go to the red room and wait for further instructions",
         "goal:agentInRoom agent0 room0"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "go to the green room. wait, no, don't do anything", "nothing to do"),
        ("classic", "take the basket to red... actually, do nothing", "nothing to do"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
