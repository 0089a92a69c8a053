"""Welsh and Irish words mixed into English ("the seomra buí", "siar twice, le do thoil"), how
long the robot stays ("till the film's over"), asides about others and about the speaker,
"an" for "and", a visit first said after the goal, a way said of a room, a stenographer's
clipped commands, "hop back", "ain't finna", and a count of times whose way is lost."""

from __future__ import annotations

from collections.abc import Callable

import pytest


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("four", "go to the seomra buí", "goal:agentInRoom agent0 room1"),
        ("five", "take the cadair to the coch room", "goal:blockInRoom block1 room0"),
        ("four", "siar twice, le do thoil", "actions:west,west"),
        (
            "five",
            "go to the yellow room and stay there till the film's over",
            "goal:agentInRoom agent0 room1",
        ),
        (
            "classic",
            "head to the green room, the kids are napping in the red one",
            "goal:agentInRoom agent0 room1",
        ),
        ("four", "bring me the chair, my back is sore", "goal:blockInRoom block0 room3"),
        (
            "five",
            "put the bag in the red room an the chair in the green one",
            "goal:blockInRoom block2 room0 blockInRoom block1 room2",
        ),
        (
            "five",
            "head to the magenta room but stop at the green one first",
            "ltl:F (green & F magenta)",
        ),
        ("classic", "go up the green room", "goal:agentInRoom agent0 room1"),
        ("four", "walk to the west one time", "actions:west"),
        ("four", "TO YLW RM. NO GRN.", "ltl:F yellow & G !green"),
        ("five", "CHR TO MAG RM.", "goal:blockInRoom block1 room4"),
        ("four", "W. W. N.", "actions:west,west,north"),
        (
            "five",
            "grab the chair and bring it to the green room, then hop back over here",
            "goal:blockInRoom block1 room2 agentInRoom agent0 room3",
        ),
        (
            "five",
            "go to the yellow room but you ain't finna go through no red room",
            "ltl:F yellow & G !red",
        ),
        ("classic", "stick the basket in the green room", "goal:blockInRoom block0 room1"),
        # "then" slipped to "ten" between two rooms, where ten counts nothing
        ("four", "go to yellow tgen red", "ltl:F (yellow & F red)"),
    ],
)
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "go west 2 times then de once", "not sure which way"),
        ("five", "north 1 time, then zorple twice", "not sure which way"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
