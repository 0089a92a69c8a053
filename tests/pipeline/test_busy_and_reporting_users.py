"""People typing while busy with something else ("hold on... ok, blue room", "go south
twice sorry was on mute", "three steps west while i stir the soup"), parents passing on what
a child wants ("my daughter wants the robot to bring her the bag"), people reading the map
("the greenish square at the top left", "the pinkish one up in the corner") and several
errands in one message ("on your way to X, ...", "... and put the bag in there too")."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # a moment asked for first
        ("four", "hold on... ok, go to the yellow room", "goal:agentInRoom agent0 room1"),
        ("classic", "one sec. ok. green room", "goal:agentInRoom agent0 room1"),
        # an aside about the speaker with no comma before it
        ("five", "go south twice sorry was on mute", "actions:south,south"),
        ("four", "three steps west while i stir the soup", "actions:west,west,west"),
        ("classic", "red room please my hands are sticky", "goal:agentInRoom agent0 room0"),
        ("five", "go to the green room im cooking", "goal:agentInRoom agent0 room2"),
        # a correction with no comma, of a room called "one" or of a way
        ("five", "put the basket in the red one no the green one",
         "goal:blockInRoom block0 room2"),
        ("four", "go north no south, twice", "actions:south,south"),
        ("four", "east three times, wait no, just twice", "actions:east,east"),
        # parents passing on what a child wants
        ("five", "My daughter wants the robot to bring her the green bag.",
         "goal:blockInRoom block2 room3"),
        ("four", "my son wants it to go to the red room", "goal:agentInRoom agent0 room0"),
        # the map as the user sees it
        ("classic", "go to the greenish square at the top left", "goal:agentInRoom agent0 room1"),
        ("five", "go to the reddish one down in the bottom left", "goal:agentInRoom agent0 room0"),
        ("five", "the big yellow room down at the bottom right, go there",
         "goal:agentInRoom agent0 room1"),
        ("five", "go where the small chair is sitting", "goal:agentInRoom agent0 room1"),
        ("classic", "put the basket up in the blue room where you are",
         "goal:blockInRoom block0 room2"),
        # several errands in one message
        ("five", "on your way to the yellow room drop the bag in the green room",
         "goal:blockInRoom block2 room2 agentInRoom agent0 room1"),
        ("four", "on your way to the green room grab the chair and take it with you",
         "goal:blockInRoom block0 room2 agentInRoom agent0 room2"),
        ("five", "put the chair in the red room, and while you're at it put the bag in there",
         "goal:blockInRoom block1 room0 blockInRoom block2 room0"),
        ("four", "go to the red room and bring the chair back to the blue room with you",
         "goal:blockInRoom block0 room3 agentInRoom agent0 room3"),
        ("five", "I need the bag brought here. The basket too.",
         "goal:blockInRoom block2 room3 blockInRoom block0 room3"),
        ("five", "the backpack, take it to the yellow room", "goal:blockInRoom block3 room1"),
        ("classic", "grab the basket!! bring it here", "goal:blockInRoom block0 room2"),
        ("five", "I want you to end up in magenta. Swing by yellow on the way.",
         "ltl:F (yellow & F magenta)"),
        ("classic", "on your way to the green room make sure you stop by red",
         "ltl:F (red & F green)"),
        ("four", "move the chair to green and then i want you back here with me",
         "goal:blockInRoom block0 room2 agentInRoom agent0 room3"),
        ("five", "when you're ready head to the yellow room", "goal:agentInRoom agent0 room1"),
        # a block fetched with nowhere said, then the robot elsewhere: brought here first
        ("four", "fetch the chair and then head to the green room",
         "goal:blockInRoom block0 room3 agentInRoom agent0 room2"),
        ("four", "wait for me in the green room", "goal:agentInRoom agent0 room2"),
        ("four", "walk into the red room and don't come out", "goal:agentInRoom agent0 room0"),
        # learners of English from Indonesia and Kenya
        ("four", "tolong bawa chair ke red room", "goal:blockInRoom block0 room0"),
        ("five", "nenda chumba cha yellow", "goal:agentInRoom agent0 room1"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("five", "take the bag to the red room... actually nah, leave it", "takes back"),
        ("classic", "go to the green room... ah no, forget it", "takes back"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
