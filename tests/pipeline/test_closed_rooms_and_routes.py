"""Rooms closed or slept in, routes through three rooms, household deadlines, how the robot
is to go, rooms kept out of in a list and verbs the robot lacks: what batches forty-five to
forty-eight of everyday commands missed."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.grounding.mentions import more_rooms_kept_out
from draggn.language.rephrasing import without_wrappers
from draggn.language.segmentation import segment_command
from draggn.pipeline import Predictor, carried_out_as_meant
from draggn.world import State


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("the green room is closed , go to the red room",
         "avoid the green room , go to the red room"),
        ("the green room is being mopped so go to red", "avoid the green room so go to red"),
        ("go to red , green room is forbidden for you", "go to red , avoid the green room"),
        ("my husband is napping in the green room , so go to red",
         "avoid the green room so go to red"),
        ("the kids are asleep in green so go to red", "avoid the green room so go to red"),
        ("the chair is resting in the green room", "the chair is resting in the green room"),
        ("go to red but don't wake the baby in the green room",
         "go to red but avoid the green room"),
        ("don't disturb my husband in the green room , take the bag to blue",
         "avoid the green room , take the bag to blue"),
        ("don't disturb the bag , take the chair to blue", "take the chair to blue"),
        ("the basket is sleeping in the green room", "the basket is sleeping in the green room"),
        ("stay in green until i come home", "wait in green"),
        ("take the bag to red before the baby wakes up", "take the bag to red"),
        ("go on your own to the red room", "go to the red room"),
        ("go to red , all by yourself", "go to red"),
        ("go to green . also bring the chair there",
         "take the chair to green , then go to green"),
        ("the basket in the green room and you in the magenta room",
         "put the basket in the green room , then go in the magenta room"),
        ("then back up here to the blue room", "then back to the blue room"),
        ("go via the green room and then to the red 1",
         "go through the green room and then to the red 1"),
        ("go to red but go via the green room", "go to red but go via the green room"),
        # with a comma after the room, the route's first visit (as before batch forty-five)
        ("go via the green room , then the red room", "go to the green room , then the red room"),
        ("then go via the green room , then red", "then go to the green room , then red"),
        ("go over the red room in the yellow room", "go through the red room in the yellow room"),
        ("go over to the red room", "go over to the red room"),
        ("keep off the yellow room", "keep out of the yellow room"),
        ("access to the green room is restricted , go to red", "avoid the green room , go to red"),
        ("first go to red room , then from there go to green room",
         "first go to red room , then go to green room"),
        ("1 step west , then back east , and hold it", "1 step west , then back east"),
        ("sprint to the red room . no stopping .", "sprint to the red room"),
        ("go to red , no stopping in the green room", "go to red , avoid the green room"),
        ("bring the bag up here", "bring the bag here"),
        ("3 steps south , 0 east , 0 west .", "3 steps south"),
        ("skipping the red room tonight , straight through to yellow",
         "avoid the red room , straight through to yellow"),
        ("watch this , it goes to the green room", "goes to the green room"),
        ("it goes in the green room", "it goes in the green room"),  # a block's place
        ("take the long way round to the red room", "go to the red room"),
    ],
)  # fmt: skip
def test_everyday_phrasings_are_read_as_the_corpus_says_them(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.parametrize(
    ("text", "segments"),
    [
        ("go thru the yellow room then to the red room then to the blue room",
         ["go to the yellow room", "then to the red room", "then to the blue room"]),
        ("go to the red room via the green room , then to the blue room",
         ["go to the red room via the green room", ", then to the blue room"]),
        ("go to the blue room , then to the red room via the green room",
         ["go to the blue room", ", then to the red room via the green room"]),
        ("hike to the red room , then back to the blue room in the blue room",
         ["hike to the red room", ", then back to the blue room in the blue room"]),
    ],
)  # fmt: skip
def test_a_way_through_rooms_is_a_visit_of_a_route(text: str, segments: list[str]) -> None:
    assert segment_command(text) == segments


@pytest.mark.parametrize(
    "text",
    [
        "go through the yellow room and enter the green room",  # two rooms: reachThrough
        "instead of going through the red room move through the blue room to the yellow room",
        "to reach the blue go through the green",  # the way to the room before
        "go to the blue room and make sure to go through the red room",
        "go to the blue room , then go through the red room , then to the green room",
    ],
)
def test_a_way_said_with_more_than_rooms_stays_one_goal(text: str) -> None:
    assert segment_command(text) == [text]


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("four", "the green room is closed for cleaning, go to the red room",
         "ltl:F red & G !green"),
        ("four", "My husband is napping in the green room, so please go to the red room.",
         "ltl:F red & G !green"),
        ("four", "the kids are asleep in the green room so keep out of it and go to red",
         "ltl:F red & G !green"),
        ("four", "go thru yellow then to red then back up here to blue",
         "ltl:F (yellow & F (red & F blue))"),
        ("four", "go to the red room via the green room, then to the blue room",
         "ltl:F (green & F (red & F blue))"),
        ("classic", "go thru the green room and then to the red one", "ltl:F (green & F red)"),
        ("classic", "go via the green room and then to the red one", "ltl:F (green & F red)"),
        ("five", "Go over the red room in the yellow room.", "ltl:F (red & F yellow)"),
        ("classic", "Go to the green room and stay there until I come home.",
         "goal:agentInRoom agent0 room1"),
        ("classic", "take the basket to the green room before the baby wakes up",
         "goal:blockInRoom block0 room1"),
        ("classic", "go on your own to the red room", "goal:agentInRoom agent0 room0"),
        ("five", "basket in green room, you in magenta",
         "goal:agentInRoom agent0 room4 blockInRoom block0 room2"),
        ("four", "Keep off the yellow, it's been seeded, and get yourself to red",
         "ltl:F red & G !yellow"),
        ("four", "go 2 rd rm but dnt go thru grn", "ltl:F red & G !green"),
        ("four", "don't wake the baby in the green room and go to red", "ltl:F red & G !green"),
        ("classic", "Bear due south three paces.", "actions:south,south,south"),
        ("classic", "move eest 1", "actions:west"),
        ("classic", "go own 2", "actions:south,south"),
        ("classic", "go to the re room", "goal:agentInRoom agent0 room0"),
        ("five", "Go to the red room, avoiding both the yellow room and the magenta room.",
         "ltl:F red & G !yellow & G !magenta"),
        ("five", "I want you in red, but stay away from green and from yellow",
         "ltl:F red & G !green & G !yellow"),
        ("five", "take the bag to the red room but avoid the yellow room and the green room",
         "ltl:F block2:red & G !yellow & G !green"),
        ("classic", "put the block in the green room", "goal:blockInRoom block0 room1"),
        ("four", "put the object in the yellow room", "goal:blockInRoom block0 room1"),
        ("five", "bring the basket and the chair up here",
         "goal:blockInRoom block0 room3 blockInRoom block1 room3"),
        ("classic", "Swing by the red room, then the green room, then you're off the clock.",
         "ltl:F (red & F green)"),
        ("classic", "tidy up: basket to the green room", "goal:blockInRoom block0 room1"),
        # slips of a known word before "up" or "down" are no verb the robot lacks
        ("classic", "one sep down", "actions:south"),
        ("classic", "them up", "actions:north"),
        ("classic", "and com down once", "actions:south"),
        ("five", "Backpack and basket, both to magenta room please",
         "goal:blockInRoom block3 room4 blockInRoom block0 room4"),
        ("five", "take the backpack and the basket to magenta room",
         "goal:blockInRoom block3 room4 blockInRoom block0 room4"),
        ("four", "Net movement: three steps south, zero east, zero west.",
         "actions:south,south,south"),
        ("classic", "watch this: it goes to the green room and then comes back",
         "ltl:F (green & F blue)"),
        ("five", "Skipping the red room tonight, straight through to the yellow room!",
         "ltl:F yellow & G !red"),
        ("five", "Post yourself to the green room and the bag to the red room.",
         "goal:agentInRoom agent0 room2 blockInRoom block2 room0"),
        ("classic", "Shove the basket up the stair intae the blue room an bide there yersel",
         "goal:blockInRoom block0 room2 agentInRoom agent0 room2"),
    ],
)  # fmt: skip
def test_the_predictor_carries_them_out(
    carries_out: Callable[[str, str, str], None], world: str, text: str, meant: str
) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
def test_a_meaning_is_judged_by_what_the_run_did(
    predictor: Predictor, worlds: dict[str, State]
) -> None:
    refused = predictor.run("fly to the moon", worlds["classic"])
    assert carried_out_as_meant(refused, "refuse")
    assert not carried_out_as_meant(refused, "goal:agentInRoom agent0 room2")  # true, unmoved
    walked = predictor.run("go down 2", worlds["classic"])
    assert carried_out_as_meant(walked, "actions:south,south")
    assert not carried_out_as_meant(walked, "refuse")
    assert not carried_out_as_meant(walked, "ltl:F red")
    with pytest.raises(ValueError, match="goal:, ltl:, actions: or refuse"):
        carried_out_as_meant(walked, "south,south")


@pytest.mark.parametrize(
    ("text", "listed"),
    [
        ("avoid the yellow room and the magenta room", ["and", "the", "magenta", "room"]),
        ("stay away from the green room and from the yellow room",
         ["and", "from", "the", "yellow", "room"]),
        ("never enter green or magenta , go to red", ["or", "magenta"]),
        ("avoid the yellow room and go into the red room", None),  # red is reached
        ("stay out of the yellow room and in the red room", None),
        ("stay out of red , the red room", None),  # one room said twice
        ("reach the yellow room while avoiding yellow and red", None),  # yellow: which?
        ("avoid the yellow room", None),
    ],
)  # fmt: skip
def test_the_rooms_a_keep_out_lists_after_its_first(text: str, listed: list[str] | None) -> None:
    words = text.split()
    found = more_rooms_kept_out(words)
    assert (words[found[0] : found[1]] if found else None) == listed


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("text", "said"),
    [
        ("Make the chair float up to the ceiling!", "'float up' is no way to go"),
        ("Shake up a margarita for table four.", "'shake up' is no way to go"),
        ("Could you take this luggage up to the fifth floor?", "'luggage up'"),
        ("move the green bad to the red room", "there is no green bad here"),
        ("Go to the green room but stay in the blue room.", "two rooms at once"),
        ("move the clock to the red room", "there is no clock here"),
        ("put the backpack in green and keep it out of green", "keep it out of the green room"),
    ],
)
def test_what_the_robot_cannot_know_it_refuses_and_says(
    refuses: Callable[[str, str, str], None], text: str, said: str
) -> None:
    refuses("five" if "ba" in text else "four", text, said)
