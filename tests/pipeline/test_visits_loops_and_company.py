"""Rooms listed after one verb of going, the robot going along with a block, rooms skipped,
steps said once more, loops as programmers write them and words kept from being read as
keywords: what batches forty to forty-three of everyday commands missed."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.language.normalize import normalize_text
from draggn.language.rephrasing import without_wrappers
from draggn.language.segmentation import segment_command
from draggn.models.reading import corrector_for
from draggn.pipeline import Predictor


@pytest.mark.parametrize("verb", ["visit", "go to", "head to", "walk into", "check"])
@pytest.mark.parametrize(("first", "second"), [("green", "red"), ("yellow", "blue")])
def test_rooms_listed_after_a_verb_of_going_are_visited_in_turn(
    verb: str, first: str, second: str
) -> None:
    text = f"{verb} the {first} room and the {second} room"
    assert segment_command(text) == [f"{verb} the {first} room", f"and the {second} room"]


@pytest.mark.parametrize(
    "text",
    ["be in the red room and the green room", "put the basket in the red room and the green room",
     "go to the red room and the green room at the same time"],
)  # fmt: skip
def test_rooms_listed_without_a_visit_stay_one_segment(text: str) -> None:
    """Both rooms at once (refused later), or a block's: no route of visits."""
    assert segment_command(text) == [text]


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("robot and basket to green", "take basket to green , then go to green"),
        ("robot and the basket both end the scene in the green room",
         "take the basket in the green room , then go in the green room"),
        ("load the basket into the blue room and you ride along with it",
         "take the basket into the blue room , then go into the blue room"),
        ("take the chair to red and come with it", "take the chair to red , then go to red"),
        ("can the chair go to the blue room with you",
         "can take the chair to the blue room , then go to the blue room"),
        ("green then yellow , skip red", "green then yellow , avoid the red room"),
        ("the yellow room is mid , skip it , get to the red room",
         "avoid the yellow room , get to the red room"),
        ("skip to the red room", "skip to the red room"),
        ("go down , and then another 1", "go down , then down 1"),
        ("chair green , you red", "put chair to the green room , then go to the red room"),
        ("the yellow chair green and self red .",
         "put the yellow chair to the green room , then go to the red room"),
        ("chair green", "chair green"),  # one bare colour: no list of places
        ("put the basket in the blue room and yourself in the green room",
         "put the basket in the blue room , then go in the green room"),
        ("have the red basket sent to the blue room , and wait for it there",
         "take the red basket to the blue room , then go to the blue room"),
        ("take the bag to the yellow room , and then rendezvous with it there",
         "take the bag to the yellow room , then go to the yellow room"),
        ("the magenta room is not for us today . go to yellow",
         "avoid the magenta room . go to yellow"),
        ("you in green and the chair in yellow",
         "put the chair in yellow , then go to green"),
        ("take us to the red room , and keep us out of the magenta room",
         "go to the red room , and keep out of the magenta room"),
        ("head south 2 and stop right there", "head south 2 and stop there"),
        ("go to the yellow room , but go to the magenta room first",
         "go to the magenta room , then go to the yellow room"),
        ("go to yellow , but first visit magenta", "go to magenta , then go to yellow"),
        ("go to yellow but not magenta", "go to yellow but not magenta"),
        ("step south 2 times and hold", "step south 2 times"),  # it stays where it ends
        ("go to red and hold", "go to red and wait there"),  # the corpus says it so
        ("let's count our steps , 1 step south , 2 steps south , 3 steps south",
         "let's count our steps , 3 steps south"),
        ("count with me , 1 step west , 3 steps west",
         "count with me , 1 step west , 3 steps west"),
        ("1 step south , 2 steps south", "1 step south , 2 steps south"),  # no count
        ("pick up the basket and hold it", "pick up the basket and hold it"),  # a thing held
        ("do the green room , then the red room", "visit the green room , then the red room"),
        ("go west 2 , then another step", "go west 2 , then west 1"),
        ("go find the bag and stay there", "go to the room with the bag and stay there"),
        ("go to the green room and let the basket rest there",
         "take the basket to the green room , then go to the green room"),
        ("find the chair and push it to red", "find the chair and push it to red"),  # "it"
    ],
)  # fmt: skip
def test_everyday_phrasings_are_read_as_the_corpus_says_them(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("for i in range(2): robot.move('south')", "robot . move south 2 times"),
        ("for step in range(3): go_west()", "go west 3 times"),
        ("N, E.", "north , east"),
        ("n n e!", "north , north , east"),
        ("for i in range(2): move south; move west", "for i in range 2 , move south , move west"),
    ],
)
def test_loops_and_compass_letters_are_spelled_out(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("typed", "kept"),
    [
        ("go 2 steps south and 1 west , easy", "easy"),  # as common as "east": meant
        ("sudo move bag to green", "sudo"),  # sounds like "seat", but names no block here
        ("put the chair in yellow and clock off in green", "clock"),  # no block stands there
        ("go to green and let the basket be", "let"),  # a verb before "the": no way left
        # ... and a block heard or texted where a block is named is read
        ("push the yelo chare to the yellow room", "chair"),
        ("move the cher", "chair"),
        ("mv bag 2 ylw rm and chr 2 grn rm", "chair"),  # texted: the chair wherever it stands
    ],
)
def test_keywords_are_read_only_where_they_stand(
    predictor: Predictor, typed: str, kept: str
) -> None:
    corrected, _ = corrector_for(predictor.model.vocabulary).correct(typed.split())
    assert kept in corrected


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("four", "visit the green room and the red room", "ltl:F (green & F red)"),
        ("four", "at some point visit the green room and at some point the red room",
         "ltl:F green & F red"),
        ("five", "pasa por el magenta room y termina en el yellow room",
         "ltl:F (magenta & F yellow)"),
        ("four", "green then yellow, skip red.", "ltl:F (green & F yellow) & G !red"),
        ("four", "the yellow room is mid, skip it fr, just get to the red room",
         "ltl:F red & G !yellow"),
        ("classic", "ROBOT and the basket both end the scene in the green room.",
         "goal:agentInRoom agent0 room1 blockInRoom block0 room1"),
        ("classic", "Load the basket into the blue room and you ride along with it.",
         "goal:agentInRoom agent0 room2 blockInRoom block0 room2"),
        ("four", "can the chair go to the blue room with you",
         "goal:agentInRoom agent0 room3 blockInRoom block0 room3"),
        ("classic", "for i in range(2): robot.move('south')", "actions:south,south"),
        ("classic", "do a big step down and then another one", "actions:south,south"),
        ("four", "just do two steps south and one west, easy", "actions:south,south,west"),
        ("classic", "N, E.", "actions:north,east"),
        ("classic", "Bro, shred down three and chill.", "actions:south,south,south"),
        ("classic", "Sink into the green room and let the red basket settle there with you.",
         "goal:agentInRoom agent0 room1 blockInRoom block0 room1"),
        ("five", "Take me to the yellow room, but swing by the magenta room first.",
         "ltl:F (magenta & F yellow)"),
        ("classic", "Jeeves, do be a good chap and toddle off to the green room.",
         "goal:agentInRoom agent0 room1"),
        ("five", "Listen up: magenta room, then yellow room, and you do NOT set one foot in the "
         "red room!", "ltl:F (magenta & F yellow) & G !red"),
        ("four", "chair green, you red", "goal:agentInRoom agent0 room0 blockInRoom block0 room2"),
        ("classic", "I want the basket in the blue room and you in the green room.",
         "goal:agentInRoom agent0 room1 blockInRoom block0 room2"),
        ("four", "go to both the green room and the red room", "ltl:F green & F red"),
        ("four", "Paddle out to the yellow room, then kick back in the green room, brah.",
         "ltl:F (yellow & F green)"),
        ("four", "make it so: robot.room == green && chair.room == yellow",
         "goal:agentInRoom agent0 room2 blockInRoom block0 room1"),
        ("four", "First we go to the green room, then we go to the red room, then we're all done!",
         "ltl:F (green & F red)"),
        ("five", "Shred over to the red room, dude, no detours through green.",
         "ltl:F red & G !green"),
        ("five", "Bro, hit up the green room, then the red room, then bail back to the blue room.",
         "ltl:F (green & F (red & F blue))"),
        ("classic", "camina dos pasos south, ándale", "actions:south,south"),
        ("five", "Do the green room, then the red room, then finish in the yellow room.",
         "ltl:F (green & F (red & F yellow))"),
    ],
)  # fmt: skip
def test_the_predictor_carries_them_out(
    carries_out: Callable[[str, str, str], None], world: str, text: str, meant: str
) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("text", "said"),
    [
        ("while True: robot.move('south')", "while true"),
        ("for i in range(2): robot.move('south'); robot.move('west')", "for i in range"),
        ("move south forever", "south forever"),
        ("Dude, just bounce to the room next door.", "no one room"),  # green or red?
        ("Put the basket in both the green room and the blue room.", "two rooms at once"),
        ("leave the basket in the green room and the blue room", "two rooms at once"),
    ],
)
def test_loops_without_an_end_are_refused_and_say_why(
    refuses: Callable[[str, str, str], None], text: str, said: str
) -> None:
    refuses("classic", text, said)
