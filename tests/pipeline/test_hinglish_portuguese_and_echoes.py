"""More Hinglish ("do baar", "wapas aa jao", "chale jana") and Brazilian Portuguese ("vai no
yellow room mas não entra no red": its "no" is "in the"), a count taken back twice ("...,
no, three times, no sorry, twice"), a movement cheered on as often as it was counted ("go west
two times. West, west!"), a toddler's "tiny", a second block named without "the", and a place
left to the robot ("somewhere nice"), which it asks about."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("four", "go south twice, no, three times, no sorry, once", "actions:south"),
        ("five", "one tiny step north, sweetie", "actions:north"),
        ("four", "pehle red room jao, phir green room mein chale jana", "ltl:F (red & F green)"),
        ("five", "teen baar west jao", "actions:west,west,west"),
        ("four", "leva a chair pro yellow room e volta aqui",
         "goal:blockInRoom block0 room1 agentInRoom agent0 room3"),
        ("five", "vai no green room mas não entra no red", "ltl:F green & G !red"),
        ("classic", "go east two times. East, east! Good robot!", "actions:east,east"),
        ("five", "take the red basket and yellow chair to the green room",
         "goal:blockInRoom block0 room2 blockInRoom block1 room2"),
        ("four", "west 2, no, 3 west", "actions:west,west,west"),
        ("classic", "north one, no two, no make it one east", "actions:east"),
        # cheered on more often than counted: the extra step is no echo, and is taken
        ("classic", "go 2 steps south. south, south, south!",
         "actions:south,south,south,south,south"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "put the chair somewhere nice", "not sure where"),
        ("classic", "take the basket anywhere you like", "not sure where"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
