"""Rules, headlines, shouts, recipes and quizzes: the registers of batch thirty-five, each
read for the errand in it, and real words kept from being read as keywords."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.grounding.conditions import check_condition
from draggn.language import steps_said
from draggn.language.afterthoughts import without_idle_tail
from draggn.language.normalize import normalize_text
from draggn.language.rephrasing import without_wrappers
from draggn.models.reading import corrector_for
from draggn.pipeline import Predictor
from draggn.world import State


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("up 1 , back down 1 , shake it off", "up 1 , back down 1"),
        ("go to the red room , ok buddy", "go to the red room"),
        ("go to the red room , and wait", "go to the red room , and wait"),
        ("go up 1 , then right", "go up 1 , then right"),
        ("go to red , not the green one", "go to red , not the green one"),
        ("shake it off", "shake it off"),  # nothing before says where: left as typed
        ("go to red . and you as well", "go to red . and you as well"),
        ("go west 2 , keep those legs pumping", "go west 2"),
        ("go west 2 , keep going", "go west 2 , keep going"),
    ],
)
def test_a_tail_that_names_nothing_goes(typed: str, read: str) -> None:
    assert " ".join(without_idle_tail(typed.split())) == read


@given(st.lists(st.sampled_from(["go", "to", "red", ",", ".", "it", "off", "wow", "2", "up"])))
@settings(max_examples=200, deadline=None)
def test_dropping_an_idle_tail_keeps_a_prefix(words: list[str]) -> None:
    """What is kept is the words as typed up to a point, never reordered or added to, and
    every word dropped is no word a request is made of."""
    kept = without_idle_tail(words)
    assert kept == words[: len(kept)]
    assert not {"red", "go", "up", "2"} & set(words[len(kept) :])


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("hustle down south , 6 steps", "hustle south , 6 steps"),
        ("down , 3 steps south", "3 steps south"),
        ("go up up", "go up up"),  # the same word twice still counts steps
        ("go down left", "go down left"),
        ("head south until you reach the red room", "head to the red room"),
        ("robot visits yellow , shuns green", "visit yellow , avoid green"),
        ("local robot walks 6 steps west", "walk 6 steps west"),
        ("steps south", "steps south"),  # a noun that counts steps is no verb
        ("backpack leaves green room for magenta", "take backpack to magenta"),
        ("chair relocated to green room", "take chair to green room"),
        ("the basket shall be transferred to the blue room", "take the basket to the blue room"),
        (
            "the robot is directed to proceed to the yellow room and is prohibited at all "
            "times from entering the green room",
            "proceed to the yellow room and never enter the green room",
        ),
        ("3 hard steps south , then east 1", "3 steps south , then east 1"),
        ("go south 3 steps and wait there", "go south 3 steps"),
        ("take 3 steps west , then stop once golden", "take 3 steps west"),
        ("go west 1 , and right after that , 1 step east", "go west 1 , and then , 1 step east"),
        ("show me you know where the red room is by going there", "go to the red room"),
        ("go to the green room and put the basket there", "take the basket to the green room "
         ", then go to the green room"),
        ("let the magenta room be where you end up", "go to the magenta room"),
        ("put the basket in the room it is already in", "put the basket in the room the basket "
         "is in"),
        ("move the chair yellow", "move the chair to the yellow room"),
        ("what i'd like to see at the end , you , standing in the red room",
         "go in the red room"),
    ],
)  # fmt: skip
def test_registers_are_read_for_their_errand(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("typed", "kept"),
    [
        ("let it rest . go west", "let"),
        ("step east 1 , i need to get past you", "past"),
        ("enter the green room at least once", "least"),
        ("let's test your counting", "test"),
        ("then fold in 4 steps west", "fold"),
    ],
)
def test_real_words_are_kept_where_no_keyword_stands(
    predictor: Predictor, typed: str, kept: str
) -> None:
    """A word of English one letter from a direction or colour is that keyword only where
    one could stand (after a verb of going, with a count, alone): elsewhere it is meant."""
    corrected, _ = corrector_for(predictor.model.vocabulary).correct(typed.split())
    assert kept in corrected


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("typed", "read"),
    [("go let 2 steps", "left"), ("eft", "left"), ("turn lest", "left"), ("the bed room", "red")],
)
def test_slips_where_a_keyword_stands_are_still_read(
    predictor: Predictor, typed: str, read: str
) -> None:
    corrected, _ = corrector_for(predictor.model.vocabulary).correct(typed.split())
    assert read in corrected


@pytest.mark.parametrize(
    ("world", "said", "holds"),
    [
        ("four", "if the green room has the chair in it , go there", False),
        ("four", "if the red room has the chair in it , go there", True),
        ("five", "if the red room doesn't have the bag in it , go there", True),
        ("five", "if the chair isn't already in the green room , take it there", True),
        ("five", "if the chair is not in the yellow room , take it there", False),
        ("five", "if you find the bag in the magenta room , carry it to blue", True),
        ("five", "if the basket and the chair are in the same room , go to magenta", False),
        ("five", "if the basket and the chair are in different rooms , go to magenta", True),
        ("four", "if the yellow room has nothing in it , go there", True),
    ],
)
def test_conditions_on_the_world_are_checked(
    world: str, said: str, holds: bool, worlds: dict[str, State]
) -> None:
    condition = check_condition(said.split(), worlds[world])
    assert condition is not None and condition.holds is holds


def test_the_branch_for_a_block_found_elsewhere_is_the_other(worlds: dict[str, State]) -> None:
    said = "if you find the bag in the red room , carry it to blue , if it's elsewhere , leave it"
    condition = check_condition(said.split(), worlds["five"])
    assert condition is not None and condition.holds is False
    assert condition.request == ("leave", "the", "green", "bag")


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("four", "If the green room has the chair in it, go there; otherwise go to red.",
         "agentInRoom agent0 room0"),
        ("five", "If you find the bag in magenta, carry it to blue; if it's elsewhere, leave it.",
         "blockInRoom block2 room3"),
        ("classic", "go to the red room. put the basket in the red room.",
         "agentInRoom agent0 room0 blockInRoom block0 room0"),
        ("classic", "BASKET, ROBOT BOTH END UP IN BLUE ROOM",
         "agentInRoom agent0 room2 blockInRoom block0 room2"),
        ("five", "Chair, Basket Swap Rooms In Dramatic Night",
         "blockInRoom block0 room1 blockInRoom block1 room0"),
        ("four", "It would be nice if the robot were found in the red room at the end.",
         "agentInRoom agent0 room0"),
        ("classic", "The basket is to be delivered to the green room, and the robot shall "
         "thereafter return to its room of origin.",
         "agentInRoom agent0 room2 blockInRoom block0 room1"),
        ("five", "take the backpack to the room in the middle of the top row - blue",
         "blockInRoom block3 room3"),
        ("four", "go to the yellow room and put the chair in the green room at the same time",
         "agentInRoom agent0 room1 blockInRoom block0 room2"),
        ("four", "mv chair yellow", "blockInRoom block0 room1"),
        ("four", "Please go to the red room and do the needful", "agentInRoom agent0 room0"),
    ],
)  # fmt: skip
def test_the_predictor_carries_out_the_registers(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert _facts(goal) <= _facts(result.grounded_goal)


def _facts(goal: str | None) -> set[str]:
    """A grounded goal's facts ("agentInRoom agent0 room2", ...), of every step ("|")."""
    words = (goal or "").replace("|", " ").split()
    return {" ".join(words[i : i + 3]) for i in range(0, len(words), 3)}


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        (" bearing 180 , 3 paces", " south , 3 paces"),
        (" heading 2 7 0 , 2 steps", " west , 2 steps"),
        (" set your compass to 090 and walk 1 pace", " east and walk 1 pace"),
        (" bearing 000 , 1 pace , then 90 , 1 pace", " north , 1 pace , then east , 1 pace"),
        (" bearing 225 , 2 paces", " southwest , 2 paces"),  # between two ways: a diagonal
        (" bearing 200 , 2 paces", " bearing 200 , 2 paces"),  # no way of the robot's
        (" go 2 steps west , then 90 more", " go 2 steps west , then 90 more"),  # no bearing
    ],
)
def test_bearings_are_ways(typed: str, read: str) -> None:
    assert steps_said.bearings_said(typed) == read


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("3 steps S, then 1 step E", "3 steps south , then 1 step east"),
        ("1 step W, 1 step N.", "1 step west , 1 step north"),  # "n" is no texted "and" here
        ("rock n roll", "rock and roll"),
    ],
)
def test_compass_letters_after_a_count_are_ways(typed: str, read: str) -> None:
    assert normalize_text(typed) == read


@given(st.integers(0, 7), st.integers(0, 3))
@settings(max_examples=64, deadline=None)
def test_a_bearing_is_its_compass_way(eighth: int, turns: int) -> None:
    """Every bearing a multiple of 45 degrees (and the same plus whole turns) reads as the
    way, or the diagonal, it points to; a right angle points where its compass word does."""
    degrees = 45 * eighth + 360 * turns
    if degrees > 999:
        return
    said = steps_said.bearings_said(f" bearing {degrees} , 1 step").split()[0]
    ways = ["north", "northeast", "east", "southeast", "south", "southwest", "west", "northwest"]
    assert said == ways[eighth]


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        (" and a 5 , 6 , 7 , 8 . south , west", " south , west"),
        (" on the 1 , step south , on the 2 , step south", " step south , step south"),
        (" east on 1 , west on 2", " east , west"),  # each beat after its way goes
        (" 1 , south , 3 and 4 , freeze", " 1 , south ,"),
        (" shimmy south for 2 counts", " shimmy south for 2 steps"),
        (" 1 count west", " 1 step west"),
        (" 8 count combo , east", " east"),
    ],
)
def test_a_dancers_counts_keep_time_and_ask_for_nothing(typed: str, read: str) -> None:
    assert " ".join(steps_said.without_beats(typed).split()) == read.strip()


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "actions"),
    [
        ("classic", "Bearing 180, three paces.", ["south"] * 3),
        ("four", "Hx: pt was in blue. Plan: 1 step S, 1 step W, 1 step N.",
         ["south", "west", "north"]),
        ("classic", "Sidestep to your right once, then take one step forward.",
         ["east", "south"]),
        ("classic", "go down three squares. South.", ["south"] * 3),
        ("five", "Take one step west and then come straight down to me, three steps south.",
         ["west", "south", "south", "south"]),
        ("classic", "go to the red room and don't step into green", ["south"] * 3),
    ],
)  # fmt: skip
def test_the_predictor_takes_the_steps_said(
    predictor: Predictor, world: str, text: str, actions: list[str], worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert [a.label for a in result.actions] == actions


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        # a room or block no word names is asked about
        ("four", "After lunch, go to the room.", "not sure which room"),
        ("four", "take the chair to the room", "not sure which room"),
        ("five", "At the end, the block should be in the green room.", "which"),
        # what no world has, or no plan can do, is refused
        ("five", "Move the robot to the room x such that x is both red and yellow.",
         "no room is both"),
        ("five", "transfer specimen from magenta to red", "specimen"),
        ("classic", "go to the green room and the blue room at the same time",
         "the robot cannot be in two rooms at once"),
        ("four", "Let f(x) = 2x. Walk west f(1) steps.", "counts steps by a name"),
        ("four", "put the chair in the red room and in the yellow room at once",
         "one block cannot be in two rooms at once"),
    ],
)  # fmt: skip
def test_what_is_unnamed_or_impossible_does_not_move_the_robot(
    refuses: Callable[[str, str, str], None], world: str, text: str, said: str
) -> None:
    refuses(world, text, said)
