"""Older users who explain themselves ("..., I am writing it all down", "please young man",
"left on my screen, not yours"), gamers ("afk in green till i say so", "go red... jk"),
learners ("and after the yellow one", "bring to me the bag") and testers probing the limits
("go red... jk", "YELLOW ROOM YELLOW ROOM", "no green allowed")."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # a clause about the speaker after the request, and how they address the robot
        ("classic", "Go west twice please young lady, I am showing my sister",
         "actions:west,west"),
        ("four", "north one step, I hope I did that right", "actions:north"),
        ("five", "three steps down, my son says you are clever", "actions:south,south,south"),
        ("four", "take the chair to the green room, it looks nicer there i think",
         "goal:blockInRoom block0 room2"),
        ("five", "one step east please, just to see how it works", "actions:east"),
        ("five", "put the bag in the yellow room for my daughter to find",
         "goal:blockInRoom block2 room1"),
        # a way said from where the user sees the map
        ("four", "go right twice, right as I look at it on the screen", "actions:east,east"),
        ("classic", "move three steps towards the bottom of the screen",
         "actions:south,south,south"),
        ("classic", "go down one step, towards the bottom of the picture", "actions:south"),
        # a hesitation before a movement counted again
        ("five", "go three steps north, uh, two steps north", "actions:north,north"),
        # staying, said as a gamer or as not leaving
        ("four", "afk in the red room till i say so", "goal:agentInRoom agent0 room0"),
        ("five", "camp in the magenta room and don't leave", "goal:agentInRoom agent0 room4"),
        ("four", "stay in the yellow room, until I tell you", "goal:agentInRoom agent0 room1"),
        # a room kept out of, said as a sign says it
        ("four", "yellow room please, no red allowed", "ltl:F yellow & G !red"),
        # the robot as who does the next part
        ("five", "take the chair to the green room then you wait in the red room",
         "goal:blockInRoom block1 room2 agentInRoom agent0 room0"),
        # a learner's "and after", "bring to me", "before you reach"
        ("four", "first go to the red room and after the green one", "ltl:F (red & F green)"),
        ("five", "bring to me the yellow chair please", "goal:blockInRoom block1 room3"),
        ("five", "pass through yellow before you reach magenta", "ltl:F (yellow & F magenta)"),
        ("five", "put the backpack in the red room... no, in the yellow room",
         "goal:blockInRoom block3 room1"),
        # the robot's room, named by it
        ("classic", "push the red basket to the room where you are now",
         "goal:blockInRoom block0 room2"),
        ("four", "bring the chair into your room", "goal:blockInRoom block0 room3"),
        ("classic", "get it and bring it back to me", "goal:blockInRoom block0 room2"),
        # a return with when it happens after it
        ("four", "take the chair to the yellow room and come back after",
         "goal:blockInRoom block0 room1 agentInRoom agent0 room3"),
        # the start room said again after its colour
        ("classic", "visit the red room, then return to the blue room where you began",
         "ltl:F (red & F blue)"),
        # a room said over and over, a picture of an object said again
        ("five", "MAGENTA ROOM MAGENTA ROOM", "goal:agentInRoom agent0 room4"),
        ("four", "move the chair to yellow \N{CHAIR}", "goal:blockInRoom block0 room1"),
        # a room called "one" by where it is on the map, said first or after the verb
        ("five", "head to the small one on the bottom left please",
         "goal:agentInRoom agent0 room0"),
        ("five", "the greenish one in the top left, walk in there",
         "goal:agentInRoom agent0 room2"),
        ("four", "the room on the top left, go in it", "goal:agentInRoom agent0 room2"),
        # a way kept when the screen is named after it
        ("four", "go up the screen 2 steps", "actions:north,north"),
        # "bags" where a bag and a backpack are both bags
        ("five", "put both bags in the red room",
         "goal:blockInRoom block2 room0 blockInRoom block3 room0"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "go to the green room... jk", "takes back"),
        ("five", "take the bag to red, just kidding", "takes back"),
        ("classic", "go to the red room, jk nvm", "takes back"),
        ("four", "go left twice, don't", "takes back"),
        ("five", "I love the yellow room", "not a command"),
        # two of a shape asked for where the world has one
        ("classic", "pick up both baskets and take them to green", "this world has 1 basket"),
        ("four", "move the two chairs to the red room", "this world has 1 chair"),
        ("five", "go to the yellow room... no, forget I said anything", "takes back"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
