"""Messages typed in a hurry ("go red no green", "get basket bring here", "chair here pls") and
letters of formal politeness ("I would be most grateful if you could kindly ...", "I should
be most obliged if you would ...", "..., as I am expecting guests", "I beg your pardon, I
meant ...", a correction after an interjection: "Oh dear, I mean the green room")."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # a room taken back between two bare colours, no commas
        ("four", "go yellow no red", "goal:agentInRoom agent0 room0"),
        ("five", "take the chair to green no magenta", "goal:blockInRoom block1 room4"),
        # got, then brought or put, tersely
        ("four", "get chair bring here", "goal:blockInRoom block0 room3"),
        ("five", "grab bag bring 2 me pls", "goal:blockInRoom block2 room3"),
        ("five", "get the basket put in green room", "goal:blockInRoom block0 room2"),
        ("four", "chair here asap", "goal:blockInRoom block0 room3"),
        # a return with nothing joining it, right after the errand's room
        ("five", "grab the bag put it in green room come back",
         "goal:blockInRoom block2 room2 agentInRoom agent0 room3"),
        # the formal register
        ("four", "I would be most grateful if you could kindly proceed to the red room.",
         "goal:agentInRoom agent0 room0"),
        ("classic", "I should be obliged if you would move west twice. Many thanks in advance.",
         "actions:west,west"),
        ("five", "Good afternoon. Please take the bag to the red room, as we are having a "
         "party there. Sincerely, Tom", "goal:blockInRoom block2 room0"),
        ("four", "Kindly go to the green room. I beg your pardon, I meant the yellow room.",
         "goal:agentInRoom agent0 room1"),
        ("five", "Could you go to the red room? Oh dear, I mean the yellow room.",
         "goal:agentInRoom agent0 room1"),
        ("four", "I should like you to call at the red room, if it is no bother.",
         "goal:agentInRoom agent0 room0"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text"),
    [("five", "go red no rush"), ("classic", "go to the red room no problem")],
)
def test_no_before_a_word_that_is_no_colour_takes_nothing_back(
    carries_out: Callable[[str, str, str], None], world: str, text: str
) -> None:
    carries_out(world, text, "goal:agentInRoom agent0 room0")
