"""Commands as a speech recogniser, a terse engineer or a chatty user writes them: words
heard as other words, the world file's names, numbers glued to compass letters, things the
robot cannot do, and requests wrapped in a story."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.pipeline import Predictor
from draggn.world import State, classic_state
from draggn.world.ltl import holds_on_run, parse_formula

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("classic", "go to the reed room", "agentInRoom agent0 room0"),
        ("four", "push the chair into the grin room", "blockInRoom block0 room2"),
        ("five", "take the bag to the yell oh room", "blockInRoom block2 room1"),
        ("classic", "bring the bask it to the blew room", "blockInRoom block0 room2"),
        ("four", "move the cher too the blue room", "blockInRoom block0 room3"),
        ("five", "go to the room with the back pack", "agentInRoom agent0 room2"),
    ],
)  # fmt: skip
def test_words_heard_as_others_are_read_as_the_keyword_they_sound_like(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal
    assert result.corrections


@pytest.mark.parametrize(
    ("world", "text", "actions"),
    [
        ("classic", "take for steps down", ["south"] * 4),
        ("four", "go too steps left", ["west"] * 2),
        ("classic", "one step rite", ["east"]),
        ("classic", "2S 1E", ["south", "south", "east"]),
        ("five", "1w 2s", ["west", "south", "south"]),
    ],
)
def test_steps_heard_or_typed_tersely_are_taken(
    predictor: Predictor, world: str, text: str, actions: list[str], worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert [a.name.lower() for a in result.actions] == actions


def test_a_name_the_world_lacks_is_not_guessed(predictor: Predictor) -> None:
    result = predictor.run("go to room 7", classic_state())
    assert len(result.trace) == 1


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("classic", "open the door to the green room"),
        ("five", "please open the door between blue and magenta"),
        ("classic", "pick up the basket and hold it while you wait"),
        ("four", "clean the red room"),
        ("classic", "sing a song"),
    ],
)
def test_what_the_robot_cannot_do_is_refused(
    refuses: Callable[[str, str, str], None], world: str, text: str
) -> None:
    refuses(world, text, "cannot do")


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("four", "Hey, so I'm setting up for a little game night and the yellow chair is stuck "
         "down in the red room where nobody sits. Could you shove it into the green room? "
         "That's where everyone hangs out. Thanks!", "blockInRoom block0 room2"),
        ("five", "I was just thinking it would be nice if you had a change of scenery, so why "
         "don't you head over to the yellow room and relax there for a while.",
         "agentInRoom agent0 room1"),
        ("four", "I've been meaning to ask you for a while... the green room looks lonely. "
         "Could you pop over there and just hang out for a bit?", "agentInRoom agent0 room2"),
        # the world file's names
        ("classic", "rm1 pls", "agentInRoom agent0 room1"),
        ("five", "mv block3 room4", "blockInRoom block3 room4"),
        ("five", "mv backpack rm0", "blockInRoom block3 room0"),
        ("four", "goto room0", "agentInRoom agent0 room0"),
        # English as people new to it write it
        ("classic", "please to go the room of the basket", "agentInRoom agent0 room0"),
        ("five", "please you go to room where is the bag", "agentInRoom agent0 room4"),
        ("four", "move to room top left", "agentInRoom agent0 room2"),
        ("classic", "make basket be in the room top left", "blockInRoom block0 room1"),
        ("classic", "i want that you are in green room", "agentInRoom agent0 room1"),
        ("five", "put backpack on red room", "blockInRoom block3 room0"),
    ],
)  # fmt: skip
def test_a_request_in_a_story_terse_or_in_new_english_is_carried_out(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal


def test_steps_asked_after_a_story_are_taken(
    predictor: Predictor, worlds: dict[str, State]
) -> None:
    result = predictor.run(
        "We're testing your motors today. Nothing fancy: just one step north, then two steps "
        "west, and then stop so I can take a reading. Thanks, buddy.",
        worlds["four"],
    )
    assert result.success, result.message
    assert [a.name.lower() for a in result.actions] == ["north", "west", "west"]


def test_a_keep_out_said_with_a_reason_keeps_out(
    predictor: Predictor, worlds: dict[str, State]
) -> None:
    result = predictor.run(
        "I know this sounds odd, but I need you to go down to the red room, and please don't "
        "go through the yellow room because the floor there is still wet.",
        worlds["four"],
    )
    assert result.success, result.message
    assert holds_on_run(parse_formula("F red & G !yellow"), result.trace)


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("four", "YELLOW ROOM. GO.", "agentInRoom agent0 room1"),
        ("classic", "wheres the basket? go to that room", "agentInRoom agent0 room0"),
        ("four", "red, avoid yellow", None),
    ],
)
def test_what_the_request_needs_from_before_it_is_kept(
    predictor: Predictor, world: str, text: str, goal: str | None, worlds: dict[str, State]
) -> None:
    """A sentence or clause that only tells is dropped only when what is left says where to
    go by itself."""
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    if goal is None:
        assert holds_on_run(parse_formula("F red & G !yellow"), result.trace)
    else:
        assert result.grounded_goal == goal
