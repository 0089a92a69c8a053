"""Rooms closed or slept in, routes through three rooms, household deadlines and how the
robot is to go: what batches forty-five and forty-six of everyday commands missed."""

from __future__ import annotations

import pytest

from draggn.language.rephrasing import without_wrappers
from draggn.language.segmentation import segment_command
from draggn.pipeline import Predictor, carried_out_as_meant, describe_result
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
        ("stay in green until i come home", "stay in green"),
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
        ("go over the red room in the yellow room", "go through the red room in the yellow room"),
        ("go over to the red room", "go over to the red room"),
        ("keep off the yellow room", "keep out of the yellow room"),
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
    ],
)  # fmt: skip
def test_the_predictor_carries_them_out(
    predictor: Predictor, world: str, text: str, meant: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert carried_out_as_meant(result, meant), describe_result(result)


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
