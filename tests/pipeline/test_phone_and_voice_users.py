"""What people type on a phone or say to a voice assistant: a colour autocorrected into another
word before "room" ("grew", "reed", "blur"), laughter that ends a sentence of chat ("lol"), a
block fetched "and come back" (it comes back too), "it" named after ("... the basket I
mean"), a room taken back with no comma between ("the green room no the magenta room"), the
second of two commands joined by "and" taken back, two blocks with "both" after them, "it"
brought here in a world of one block, and a command taken back to "nothing"."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # a colour autocorrected into a word two letters off, before "room"
        ("four", "take the chair to the grew room pls", "goal:blockInRoom block0 room2"),
        ("five", "go to the yell room", "goal:agentInRoom agent0 room1"),
        ("classic", "go to the reed room thanks", "goal:agentInRoom agent0 room0"),
        # laughter ends the chat before the request
        ("four", "sorry im so bored lmao go to the green room", "goal:agentInRoom agent0 room2"),
        ("classic", "haha this is fun. go west 2", "actions:west,west"),
        # a block fetched, then back: the block comes back too
        ("classic", "grab the basket and come right back",
         "goal:blockInRoom block0 room2 agentInRoom agent0 room2"),
        ("five", "go fetch the yellow chair and then come back",
         "goal:blockInRoom block1 room3 agentInRoom agent0 room3"),
        # "it" named after
        ("five", "please take it to the red room. the blue backpack i mean",
         "goal:blockInRoom block3 room0"),
        ("four", "bring it here, i mean the chair", "goal:blockInRoom block0 room3"),
        # a room taken back as speech is written, no comma
        ("five", "go to the yellow room sorry the green room", "goal:agentInRoom agent0 room2"),
        # the second of two commands taken back; "it" names the block of the first
        ("four", "take the chair to yellow and come back, no wait, stay there with it",
         "goal:blockInRoom block0 room1 agentInRoom agent0 room1"),
        # two blocks with "both" or "together" after them, the verb last
        ("five", "the red basket and the green bag both go to the yellow room",
         "goal:blockInRoom block0 room1 blockInRoom block2 room1"),
        ("five", "i want the chair and the bag together in the red room",
         "goal:blockInRoom block1 room0 blockInRoom block2 room0"),
        # "it", with one block in the world, brought to the robot
        ("classic", "hey robot bring it to me", "goal:blockInRoom block0 room2"),
        ("four", "Chair, please bring to here", "goal:blockInRoom block0 room3"),
        # a block named by the room it is in, no article before the room
        ("five", "take the thing in green room to the red room", "goal:blockInRoom block3 room0"),
        # the room said to be the robot's own, an aside
        ("four", "bring the chair to the blue room, that's where you are",
         "goal:blockInRoom block0 room3"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "go to the yellow room... no, forget it, nothing", "nothing to do"),
        ("classic", "go west, never mind, do nothing", "nothing to do"),
        # a word two letters off a colour but far commoner, left as typed
        ("four", "go to the great room", "which room"),
        # with several blocks, "it" names none of them
        ("five", "bring it to me", "not understood"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
