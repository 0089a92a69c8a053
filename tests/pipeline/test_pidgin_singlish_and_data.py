"""Nigerian Pidgin ("abeg waka go ..."), Singapore's English (the block first, "can anot"),
the American South ("git on into", "fer a spell"), older English ("but one pace", "of crimson
hue", "bring hither"), a gamer's keys typed as often as pressed ("sss"), a plural written
"step(s)", "and to" a second room, "afterwards", "here" said as "where you are now", and
commands written as data (JSON, a Python list)."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("classic", "take 2 step(s) east", "actions:east,east"),
        ("four", "go to the red room and to the yellow room", "ltl:F (red & F yellow)"),
        ("classic", "walk to the red room and afterwards to the green room",
         "ltl:F (red & F green)"),
        ("five", "take the backpack and bring it back to where you are now",
         "goal:blockInRoom block3 room3"),
        ("four", "bring the chair over for us", "goal:blockInRoom block0 room3"),
        ("five", "off to the magenta room with you", "goal:agentInRoom agent0 room4"),
        ("five", "the green bag can bring to the red room or not?",
         "goal:blockInRoom block2 room0"),
        ("classic", "move the basket go green room can anot", "goal:blockInRoom block0 room1"),
        ("four", "abeg waka go green room", "goal:agentInRoom agent0 room2"),
        ("four", "abeg go red room but no enter yellow room", "ltl:F red & G !yellow"),
        ("five", "go to the room wey get blue backpack", "goal:agentInRoom agent0 room2"),
        ("classic", "git on into the red room", "goal:agentInRoom agent0 room0"),
        ("four", "go to the red room, then get yourself on into the green room",
         "ltl:F (red & F green)"),
        ("five", "yoink the chair and stash it in the red room", "goal:blockInRoom block1 room0"),
        ("classic", "sss then dd", "actions:south,south,south,east,east"),
        ("four", "mash a x2", "actions:west,west"),
        ("classic", "go write 2 steps", "actions:east,east"),
        ("classic", "go thou southward but two paces", "actions:south,south"),
        ("five", "bring hither the bag of green hue", "goal:blockInRoom block2 room3"),
        ("classic", "take the basket of red colour to the green room",
         "goal:blockInRoom block0 room1"),
        ("four", '{"cmd": "go", "dir": "west", "steps": 2}', "actions:west,west"),
        ("five", '{"push": "chair", "to": "red"}', "goal:blockInRoom block1 room0"),
        ("four", '{"goto": "green", "avoid": ["red"]}', "ltl:F green & G !red"),
        ("five", "route = ['S', 'E']", "actions:south,east"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        # the colour is the block's, not the room's: there is no such basket
        ("classic", '{"action": "fetch", "object": "basket", "color": "yellow"}', "no yellow"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)


def test_a_block_sent_with_the_robot_keeps_both(
    carries_out: Callable[[str, str, str], None],
) -> None:
    """ "with you" after a room drops only where no block is sent: here both end there."""
    carries_out(
        "four",
        "i'd like the chair to end up in the blue room with you",
        "goal:agentInRoom agent0 room3 blockInRoom block0 room3",
    )
