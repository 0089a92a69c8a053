"""The predictor says what really happened: corrections, walls, goals already true, blocks the
world lacks, counts too large; and a command it cannot fully carry out never moves the robot."""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.cli.main import main
from draggn.constants import MOVE_ACTIONS, Action, Outcome
from draggn.language.anchors import BLOCK_WORDS, names_a_block
from draggn.language.lexicon import COLOR_NAMES, HEADING, ROOM_NAMES
from draggn.language.schema import CallableUnit, Slot, Step, Task, parse_label
from draggn.models.calibration import scaled_confidence
from draggn.models.outputs import Prediction
from draggn.models.reading import Reading
from draggn.models.understanding import SegmentReading, Understanding, _with_stated_rooms
from draggn.pipeline import Predictor, describe_result
from draggn.pipeline.execution import movement_message
from draggn.world import Goal, State, classic_state, load_world

pytestmark = pytest.mark.xdist_group("default_model")

#: words that name no block: colours, rooms, directions, fillers ("1" would: "the red 1")
NON_BLOCK_WORDS = (
    frozenset(COLOR_NAMES) | ROOM_NAMES | frozenset(HEADING)
    | {"go", "to", "the", "and", "then", "push", "take", "over", "please", "2"}
) - BLOCK_WORDS  # fmt: skip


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
        ("go down a step", 1),
        ("go down a couple of steps", 2),
    ],
)
def test_steps_with_a_number_are_taken(predictor: Predictor, text: str, moves: int) -> None:
    result = predictor.run(text, classic_state())
    assert result.success and len(result.actions) == moves, describe_result(result)


def test_twice_is_taken_or_asked_about_with_the_right_reading(predictor: Predictor) -> None:
    """The model splits "step down twice" between 2 steps and 1 (goDown(2) at 0.45 with 16
    NumPy masks, 0.59 with 32): it may ask, but then without moving, and offering the
    reading meant."""
    result = predictor.run("step down twice", classic_state())
    if result.success:
        assert [a.label for a in result.actions] == ["south", "south"]
        return
    assert result.outcome is Outcome.UNSURE, describe_result(result)
    assert result.trace == (classic_state(),)
    offered = [alt.task.label() for step in result.steps for alt in step.alternatives]
    assert "Down 2" in offered, describe_result(result)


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


@pytest.mark.parametrize(
    "text", ["move the basket", "push the basket 2 steps", "move the basket 3 steps"]
)
def test_a_movement_that_names_no_direction_is_refused(predictor: Predictor, text: str) -> None:
    result = predictor.run(text, classic_state())
    assert result.outcome is Outcome.REFUSED, describe_result(result)
    assert result.trace == (classic_state(),)
    assert "says no direction" in (result.message or "")


def _understood(text: str, label: str, confidence: float = 0.99) -> Understanding:
    """``text`` as if the model had read it as ``label``, sure of it."""
    tokens = tuple(text.split())
    task = parse_label(label)
    prediction = Prediction(task, confidence, confidence, (1.0,) * len(task.steps[0].arguments))
    return Understanding(text, Reading(tokens), (SegmentReading(text, tokens, prediction),))


@pytest.mark.parametrize(
    ("text", "label", "refusal"),
    [
        ("push over to the green room", "blockInRegion roomIsGreen", "names no block"),
        ("move over to the green room", "agentInRegion roomIsGreen blockInRegion roomIsGreen",
         "names no block"),
        ("put the basket next to the door", "blockInRegion roomIsGreen", "names no room"),
        ("go over there", "agentInRegion roomIsGreen", "names no room"),
        ("take the basket to the green room", "blockInRegion roomIsGreen", None),
        ("take it to the green room", "blockInRegion roomIsGreen", None),
        ("take the red one to the green room", "blockInRegion roomIsGreen", None),
        ("take the red 1 to the green room", "blockInRegion roomIsGreen", None),
        ("go to the green room", "agentInRegion roomIsGreen", None),
        ("push the can into the green room", "blockInRegion roomIsGreen", None),
        ("can you push over to the green room", "blockInRegion roomIsGreen", "names no block"),
        ("bring the basket to this room", "blockInRegion roomIsBlue", None),
    ],
)  # fmt: skip
def test_a_goal_needs_the_words_for_what_it_moves_and_where(
    predictor: Predictor, text: str, label: str, refusal: str | None
) -> None:
    """A goal whose block or room no word names is a guess: refused before the robot moves,
    however sure the model was of it."""
    result = predictor.carry_out(_understood(text, label), classic_state())
    if refusal is None:
        assert result.success, describe_result(result)
        return
    assert result.outcome is Outcome.REFUSED, describe_result(result)
    assert result.trace == (classic_state(),)
    assert refusal in (result.message or "")


@given(
    words=st.lists(st.sampled_from(sorted(NON_BLOCK_WORDS)), max_size=8),
    block=st.sampled_from(sorted(BLOCK_WORDS)),
    at=st.integers(0, 8),
)
def test_names_a_block_is_any_block_word(words: list[str], block: str, at: int) -> None:
    assert not names_a_block(words)
    assert names_a_block([*words[:at], block, *words[at:]])


@pytest.mark.parametrize(
    ("text", "room"),
    [
        ("go to the white room", "white room"),
        ("head over to the brown room real quick", "brown room"),
        ("take the basket to the living room", "living room"),
        ("go to the red room and then the grey room", "grey room"),
    ],
)
def test_a_room_named_by_a_word_the_model_lacks_is_refused(predictor, text, room) -> None:
    """The model reads "go to the white room" as "go to the room" and picks one; the robot
    must say the world has no such room instead."""
    result = predictor.run(text, classic_state())
    assert result.outcome is Outcome.REFUSED, describe_result(result)
    assert result.trace == (classic_state(),)
    assert f"there is no {room} here; the rooms are red, green, blue" in (result.message or "")


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        ("um, could you kindly go to the green room, thanks!", "agentInRoom agent0 room1"),
        ("hey bot, basket to the green room plz", "blockInRoom block0 room1"),
        ("red room, please & thank you :)", "agentInRoom agent0 room0"),
        ("get the basket into the room you're in right now", "blockInRoom block0 room2"),
        ("go into the green coloured room", "agentInRoom agent0 room1"),
    ],
)
def test_words_that_only_wrap_a_request_do_not_stop_it(predictor, text, goal) -> None:
    result = predictor.run(text, classic_state())
    assert result.success, describe_result(result)
    assert result.grounded_goal == goal


@pytest.mark.parametrize("text", ["rush over to the yellow room", "i like the red room"])
def test_real_words_are_not_corrected_into_others(predictor, text) -> None:
    """ "rush" is not a slip of "push", nor "like" of "lime" (a verb of going may be read as
    "go", which is what it means)."""
    result = predictor.run(text, load_world("examples/layouts/four_rooms.json"))
    read = {c.typed: c.read_as for c in result.corrections}
    assert read.get("rush", "go") == "go" and "like" not in read


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("four", "Is it possible for you to go to the green room? I'd appreciate it.",
         "agentInRoom agent0 room2"),
        ("classic", "Can the robot go to the red room?", "agentInRoom agent0 room0"),
        ("classic", "id like u to go to the green room thx", "agentInRoom agent0 room1"),
        ("four", "bring the chair to the yellow room and remain there with it",
         "blockInRoom block0 room1 agentInRoom agent0 room1"),
        ("five", "The chair and the basket both need to go to the blue room.",
         "blockInRoom block1 room3 blockInRoom block0 room3"),
    ],
)  # fmt: skip
def test_requests_wrapped_in_frames_and_courtesies(predictor, world, text, goal) -> None:
    """ "I'd appreciate *it*" is no block to move; "can the robot" moves no block either."""
    result = predictor.run(text, _world(world))
    assert result.success, describe_result(result)
    assert Goal.parse(goal).holds(result.final_state)


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("four", "Go to the red room without passing through the green room or the yellow room."),
        ("five", "Get to the yellow room without entering the red room or the magenta room."),
    ],
)
def test_a_route_kept_out_of_two_rooms_never_goes_through_one(predictor, world, text):
    """ "without ... or ..." keeps out of both rooms (read once as a route *through* one, the
    reading sure to be wrong). Here every way to the room passes one of them, so the robot
    says so and stays."""
    result = predictor.run(text, load_world(f"examples/layouts/{world}_rooms.json"))
    assert len(result.trace) == 1, describe_result(result)
    assert result.outcome is Outcome.FAILED
    assert "cannot be reached from here" in result.message
    assert all(Slot.VIA_ROOM not in step.step.unit.slots for step in result.steps)
    assert all(len(step.keep_out) == 1 for step in result.steps)  # the second room kept out


@pytest.mark.parametrize(
    ("text", "moves"),
    [
        ("go twice to the west and then once to the north", ["west", "west", "north"]),
        ("3x left", ["west", "west", "west"]),
    ],
)
def test_a_count_in_the_words_is_the_count_taken(predictor, text, moves) -> None:
    """The model read "go twice to the west" as one step; the words say two."""
    result = predictor.run(text, load_world("examples/layouts/four_rooms.json"))
    assert result.success, describe_result(result)
    assert [a.label for a in result.actions] == moves


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        ("rush over to the yellow room", "agentInRoom agent0 room1"),
        ("why don't you pop into the yellow room", "agentInRoom agent0 room1"),
        ("how about the green room?", "agentInRoom agent0 room2"),
    ],
)
def test_verbs_of_going_the_model_lacks_read_as_go(predictor, text, goal) -> None:
    result = predictor.run(text, load_world("examples/layouts/four_rooms.json"))
    assert result.success, describe_result(result)
    assert result.grounded_goal == goal


def test_a_room_named_by_a_number_is_refused(predictor) -> None:
    result = predictor.run("go to room 9", load_world("examples/layouts/five_rooms.json"))
    assert result.outcome is Outcome.REFUSED and len(result.trace) == 1
    assert "there is no room 9 here" in (result.message or "")


@pytest.mark.parametrize(
    ("reached", "avoided", "asked"),
    [("roomIsYellow", "roomIsRed", True), ("roomIsRed", "roomIsYellow", False)],
)
def test_a_route_keeping_out_of_the_room_it_should_reach_is_asked(
    predictor, reached, avoided, asked
) -> None:
    """ "never enter the yellow room, but end up in the red room" read as reach yellow, avoid
    red, however sure: the robot asks, offering the rooms the other way round."""
    text = "never enter the yellow room , but do go in the red room"
    step = Step(CallableUnit.REACH_AVOIDING, (reached, avoided))
    prediction = Prediction(Task((step,)), 0.9, 0.9, (1.0, 1.0))
    tokens = tuple(text.split())
    understood = Understanding(text, Reading(tokens), (SegmentReading(text, tokens, prediction),))
    world = load_world("examples/layouts/five_rooms.json")
    result = predictor.carry_out(understood, world)
    if not asked:
        assert result.success, describe_result(result)
        return
    assert result.outcome is Outcome.UNSURE and len(result.trace) == 1, describe_result(result)
    assert [a.step.arguments for a in result.alternatives] == [(avoided, reached)]


def test_two_blocks_then_put_them_are_two_goals(predictor) -> None:
    text = "take the basket and the bag and put them both in the blue room"
    result = predictor.run(text, load_world("examples/layouts/five_rooms.json"))
    assert result.success, describe_result(result)
    assert Goal.parse("blockInRoom block0 room3 blockInRoom block2 room3").holds(result.final_state)


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        ("go to the red, no wait, the green room", "agentInRoom agent0 room1"),
        (
            "Hey robot! I'd really love it if you went into the room that's red. Thanks!!",
            "agentInRoom agent0 room0",
        ),
    ],
)
def test_a_room_taken_back_and_a_past_tense_are_read_as_meant(predictor, text, goal) -> None:
    result = predictor.run(text, classic_state())
    assert result.success, describe_result(result)
    assert result.grounded_goal == goal


def test_a_colour_no_room_has_is_not_corrected_into_a_keyword(predictor) -> None:
    """ "black" is one letter from "back"; the robot says there is no black room."""
    result = predictor.run("go to the black room", load_world("examples/layouts/five_rooms.json"))
    assert result.outcome is Outcome.REFUSED and len(result.trace) == 1
    assert "there is no black room here" in (result.message or "")


AVOIDED = {
    "never enter the yellow room , but do go in the red room": ("red", "yellow"),
    "go to the green room , and don't go into the magenta room": ("green", "magenta"),
    "reach the magenta room while clear of the green room": ("magenta", "green"),
    "avoid the red room and head to the blue room": ("blue", "red"),
    "stay out of the green room on the way to the yellow room": ("yellow", "green"),
}


@pytest.mark.parametrize("text", sorted(AVOIDED))
@pytest.mark.parametrize("swapped", [False, True])
@pytest.mark.parametrize("unit_probability", [0.3, 0.9])
def test_the_words_say_which_room_a_route_keeps_out_of(text, swapped, unit_probability) -> None:
    """Whichever way round the model read the rooms, and however sure of them, the room
    after the keep-out words is avoided and the other reached; the confidence is the
    unit's, on the goals' scale."""
    reached, avoided = (f"roomIs{c.capitalize()}" for c in AVOIDED[text])
    arguments = (avoided, reached) if swapped else (reached, avoided)
    step = Step(CallableUnit.REACH_AVOIDING, arguments)
    prediction = Prediction(Task((step,)), 0.2, unit_probability, (0.5, 0.4))
    segment = SegmentReading(text, tuple(text.split()), prediction)
    ((read,), corrections) = _with_stated_rooms((segment,), 0.54)
    assert read.prediction.task.steps[0].arguments == (reached, avoided)
    assert read.prediction.confidence == pytest.approx(scaled_confidence(unit_probability, 0.54))
    assert len(corrections) == swapped


@pytest.mark.parametrize(
    "text",
    [
        "go to the red room then the green room",  # nothing kept out of
        "avoid the red room and the green room and go to the blue room",  # three rooms
        "go to the pink room but avoid the green room",  # "pink": the world decides
    ],
)
def test_rooms_the_words_do_not_order_are_the_models(text: str) -> None:
    step = Step(CallableUnit.REACH_AVOIDING, ("roomIsGreen", "roomIsRed"))
    prediction = Prediction(Task((step,)), 0.4, 0.8, (0.7, 0.7))
    segment = SegmentReading(text, tuple(text.split()), prediction)
    assert _with_stated_rooms((segment,), 0.54) == ((segment,), [])


@pytest.mark.parametrize(
    ("text", "moved"),
    [
        ("put the purple bag in the red room", None),  # the bag is green: no such bag
        ("put the blue bag in the red room", None),  # the backpack is no bag where a bag is
        ("put the bag in the red room", "block2"),
        ("put the blue backpack in the red room", "block3"),
    ],
)
def test_a_shape_called_by_its_own_name_is_that_shape(
    predictor, refuses: Callable[[str, str, str], None], worlds: dict[str, State], text, moved
) -> None:
    if moved is None:
        refuses("five", text, "there is no")
        return
    result = predictor.run(text, worlds["five"])
    assert result.success, describe_result(result)
    assert result.grounded_goal == f"blockInRoom {moved} room0"


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        ("four", "go into the room on your left", "agentInRoom agent0 room2"),
        ("five", "go to the room to your right", "agentInRoom agent0 room4"),
        ("classic", "drive into the room below you", "agentInRoom agent0 room0"),
        ("four", "take the chair to the room above it", "blockInRoom block0 room2"),
        ("five", "go to whichever room the backpack is in", "agentInRoom agent0 room2"),
        ("five", "take the object in the magenta room down to the red room",
         "blockInRoom block2 room0"),
        ("classic", "go to the green room, not the red one", "agentInRoom agent0 room1"),
        ("classic", "Would you mind going down to the red room?", "agentInRoom agent0 room0"),
        ("four", "go to red", "agentInRoom agent0 room0"),
    ],
)  # fmt: skip
def test_everyday_ways_of_naming_the_room_meant(predictor, world, text, goal) -> None:
    result = predictor.run(text, _world(world))
    assert result.success, describe_result(result)
    assert result.grounded_goal == goal


def _world(name: str) -> State:
    """The classic world, or the four- or five-room one of ``examples/layouts``."""
    return (
        classic_state() if name == "classic" else load_world(f"examples/layouts/{name}_rooms.json")
    )
