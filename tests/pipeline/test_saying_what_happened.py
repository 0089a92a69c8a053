"""The predictor says what really happened: corrections, walls, goals already true, blocks the
world lacks, counts too large; and a command it cannot fully carry out never moves the robot."""

from __future__ import annotations

import itertools
import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.cli.main import main
from draggn.constants import MOVE_ACTIONS, Action, Outcome
from draggn.pipeline import Predictor, describe_result
from draggn.pipeline.execution import movement_message
from draggn.world import Goal, classic_state, load_world

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.mark.parametrize(
    ("typed", "goal"),
    [
        ("Go To The Red Room!!!", "agentInRoom agent0 room0"),
        ("go to the red room ??", "agentInRoom agent0 room0"),
        ("gotoo the gren room", "agentInRoom agent0 room1"),
        ("tkae the baskte to the grene room", "blockInRoom block0 room1"),
        ("walk tothe redroom 🙂", "agentInRoom agent0 room0"),
        ("ＧＯ ＴＯ ＴＨＥ ＧＲＥＥＮ ＲＯＯＭ", "agentInRoom agent0 room1"),
    ],
)
def test_typed_as_people_type_it_still_reaches_the_goal(predictor, typed, goal) -> None:
    result = predictor.run(typed, classic_state())
    assert result.success, describe_result(result)
    assert result.grounded_goal == goal
    assert Goal.parse(goal).holds(result.final_state)


def test_corrections_are_reported(predictor: Predictor) -> None:
    result = predictor.run("gotoo the gren room", classic_state())
    assert {(c.typed, c.read_as) for c in result.corrections} == {
        ("gotoo", "goto"),
        ("gren", "green"),
    }
    payload = result.to_dict()
    assert {"typed": "gren", "read_as": "green"} in payload["corrections"]
    assert "read 'gren' as 'green'" in describe_result(result)


def test_a_move_into_the_wall_says_how_far_it_got(predictor: Predictor) -> None:
    result = predictor.run("go up three steps", classic_state())
    assert result.outcome is Outcome.CUT_SHORT
    assert result.success
    assert result.steps[0].message == "moved 1 of 3 step(s): blocked by the wall"
    assert (result.final_state.agent.x, result.final_state.agent.y) == (6, 7)
    assert result.to_dict()["outcome"] == "cut_short"


def test_a_goal_already_true_does_nothing_and_says_so(predictor: Predictor) -> None:
    result = predictor.run("take the basket to the red room", classic_state())
    assert result.outcome is Outcome.ALREADY_TRUE
    assert result.actions == ()
    assert "already true" in (result.steps[0].message or "")
    assert "result: already true: nothing to do" in describe_result(result)


@pytest.mark.parametrize(
    "text",
    [
        "bring the chair to the red room",
        "walk two steps west then bring the chair to the blue room",
        "take the yellow bag to the green room",
    ],
)
def test_a_block_the_world_lacks_is_refused_before_anything_moves(predictor, text) -> None:
    result = predictor.run(text, classic_state())
    assert result.outcome is Outcome.REFUSED
    assert not result.success
    assert result.trace == (classic_state(),)
    assert "the only block is a red basket" in (result.message or "")


@pytest.mark.parametrize(
    ("text", "thing"),
    [
        ("take the quokka to the red room", "quokka"),
        ("push the green zorblat into the blue room", "green zorblat"),
        ("put the flumph in the green room", "flumph"),
        ("walk two steps west then move the quokka to the green room", "quokka"),
        # read as the robot's own goal ("put a in the green room"), refused all the same
        ("put a flumph in the green room", "flumph"),
        ("carry a zorblat over to the blue room", "zorblat"),
    ],
)
def test_an_object_the_model_has_no_word_for_is_not_taken_for_the_block(
    predictor, text, thing
) -> None:
    """The model never reads unknown words: "take the quokka to ..." reaches it as "take
    the to ...", which it grounds as moving *a* block, or as going there itself; the robot
    must say it has no such thing instead of moving the basket or itself."""
    result = predictor.run(text, classic_state())
    assert result.outcome is Outcome.REFUSED, describe_result(result)
    assert result.trace == (classic_state(),)
    assert f"there is no {thing} here; the only block is a red basket" in (result.message or "")


@pytest.mark.parametrize("text", ["go to the red rm", "go into the green chamber"])
def test_an_unknown_word_after_a_room_colour_is_no_object(predictor: Predictor, text) -> None:
    """Where no block is moved, an unknown word after a colour may be the room's own noun
    ("rm"): the robot goes there instead of looking for a "red rm" among its blocks."""
    result = predictor.run(text, classic_state())
    assert result.success, describe_result(result)
    assert [s.step.unit.value for s in result.steps] == ["agentInRoom"]


def test_more_steps_than_a_movement_takes_are_refused(predictor: Predictor) -> None:
    result = predictor.run("go north twenty steps", classic_state())
    assert result.outcome is Outcome.REFUSED
    assert result.trace == (classic_state(),)
    assert "asks for 20 steps" in (result.message or "")
    assert "go north 10 steps" in (result.message or "")


@pytest.mark.parametrize(
    "text",
    ["go down several steps", "go down a bunch of steps", "walk left a few spaces", "go up steps"],
)
def test_steps_without_a_number_are_refused(predictor: Predictor, text: str) -> None:
    """The model never reads "several" or "bunch": without a number it guessed one step,
    and moved."""
    result = predictor.run(text, classic_state())
    assert result.outcome is Outcome.REFUSED, describe_result(result)
    assert result.trace == (classic_state(),)
    assert "says no number of them" in (result.message or "")


@pytest.mark.parametrize(
    ("text", "moves"),
    [
        ("go down 2 steps", 2),
        ("step down twice", 2),
        ("go down a step", 1),
        ("go down a couple of steps", 2),
    ],
)
def test_steps_with_a_number_are_taken(predictor: Predictor, text: str, moves: int) -> None:
    result = predictor.run(text, classic_state())
    assert result.success and len(result.actions) == moves, describe_result(result)


def test_unknown_words_are_ignored_and_listed(predictor: Predictor) -> None:
    result = predictor.run("go to the red room xyzzy", classic_state())
    assert result.success
    assert result.ignored == ("xyzzy",)
    assert "ignored word(s) it does not know: 'xyzzy'" in describe_result(result)


def test_run_json_carries_outcome_and_corrections(default_model_dir, capsys) -> None:
    code = main(["run", "go lfet two steps", "--model", str(default_model_dir), "--json"])
    payload = json.loads(capsys.readouterr().out)
    assert code == 0
    assert payload["outcome"] == "cut_short"
    assert payload["corrections"] == [{"typed": "lfet", "read_as": "left"}]
    assert payload["steps"][0]["outcome"] == "cut_short"


@given(st.lists(st.sampled_from(MOVE_ACTIONS), min_size=1, max_size=12))
def test_movement_message_counts_the_moves_that_went_somewhere(actions: list[Action]) -> None:
    start = classic_state()
    states = start.run(actions)[1:]
    positions = [(s.agent.x, s.agent.y) for s in [start, *states]]
    moved = sum(a != b for a, b in itertools.pairwise(positions))
    message = movement_message(start, states)
    if moved == len(actions):
        assert message is None
    else:
        assert message is not None and message.startswith(f"moved {moved} of {len(actions)}")


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        (
            "put the chair in the blue room and the basket in the green room",
            "blockInRoom block1 room3 blockInRoom block0 room2",
        ),
        (
            "take the yellow chair to the red room, then push the blue backpack into the "
            "magenta room",
            "blockInRoom block1 room0 blockInRoom block3 room4",
        ),
    ],
)
def test_two_blocks_in_one_sentence_both_end_where_they_were_sent(predictor, text, goal) -> None:
    world = load_world("examples/layouts/five_rooms.json")
    result = predictor.run(text, world)
    assert result.success, describe_result(result)
    assert len(result.steps) == 2
    assert result.steps[-1].goal == Goal.parse(goal)  # the second goal keeps the first block
    assert Goal.parse(goal).holds(result.final_state)


def test_an_unsure_robot_asks_with_readings_the_world_can_carry_out(default_model_dir) -> None:
    from draggn.pipeline import PredictorSettings

    unsure = Predictor.from_directory(default_model_dir, PredictorSettings(min_confidence=1.01))
    result = unsure.run("go to the green room", classic_state())
    assert result.outcome is Outcome.UNSURE
    assert result.trace == (classic_state(),)
    assert 1 <= len(result.alternatives) <= 3
    rooms = {"roomIsRed", "roomIsGreen", "roomIsBlue"}
    for reading in result.alternatives:
        step = reading.task.steps[0]
        assert step.kind.value == "action" or set(step.arguments) <= rooms
    assert result.alternatives[0].step.surface() == "go to the green room"
    payload = result.to_dict()
    assert payload["outcome"] == "unsure"
    assert payload["alternatives"][0]["says"] == "go to the green room"
    assert "Did you mean 'go to the green room'" in (result.message or "")
