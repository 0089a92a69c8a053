"""A movement's way taken from its words where the model reads another, the way back walked
only as far as the robot really went, and the smaller readings of this session: "back east
one to where you started", "refrain from", "just kidding", "out of the house"."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.language import lexicon as lx
from draggn.models.understanding import understand
from draggn.pipeline import Predictor, carried_out_as_meant, describe_result
from draggn.pipeline.execution import moves_made
from draggn.planning import plan
from draggn.world import Goal, State, classic_state

#: how each compass word is walked
_WAYS = {"north": "north", "south": "south", "east": "east", "west": "west"}
#: words before and after a movement that name no way and ask for nothing more
_OPENERS = ["", "okay,", "robot,", "now then,", "go on,"]
_ASIDES = ["", ", non-stop", ", here we go!", ", nice and easy", ", come on", "!!"]


@pytest.mark.xdist_group("default_model")
@settings(max_examples=40)
@given(
    st.sampled_from(sorted(_WAYS)),
    st.integers(1, 5),
    st.sampled_from(_OPENERS),
    st.sampled_from(_ASIDES),
)
def test_a_movement_goes_the_one_way_its_words_name(
    predictor: Predictor, way: str, count: int, opener: str, aside: str
) -> None:
    """Whatever surrounds it, "N steps west" is read as west: where the model leans to
    another way, the words' way is taken and reported."""
    text = f"{opener} {count} steps {way}{aside}".strip()
    [understood] = understand(predictor.model, [text], state=classic_state())
    assert understood.refusal is None, understood.refusal
    steps = [s.prediction.task.steps[0] for s in understood.segments]
    assert [step.unit.primitive for step in steps] == [lx.HEADING[way]], (text, steps)


@pytest.mark.xdist_group("default_model")
@settings(max_examples=40)
@given(
    st.lists(st.tuples(st.sampled_from(sorted(_WAYS)), st.integers(1, 6)), min_size=1, max_size=2),
    st.sampled_from(
        ["and come back", ", then come back here", "then go back to where you started"]
    ),
)
def test_coming_back_after_movements_ends_where_the_robot_started(
    predictor: Predictor, moves: list[tuple[str, int]], ending: str
) -> None:
    """Walls cut moves short in the classic world (six cells up from the start is a wall):
    the way back walks only the moves really made, so the robot ends in its own cell."""
    state = classic_state()
    said = " , then ".join(f"go {way} {count} steps" for way, count in moves)
    result = predictor.run(f"{said} {ending}", state)
    assert result.success or "cut short" in (result.message or ""), result.message
    assert result.trace[-1].agent.cell == state.agent.cell, [a.label for a in result.actions]


@pytest.mark.xdist_group("default_model")
def test_a_move_that_went_nowhere_is_not_walked_back(predictor: Predictor) -> None:
    """One step north from the start reaches the wall: the second move goes nowhere, and
    coming back is one step south, said so."""
    state = classic_state()
    result = predictor.run("go north 1 step , then north 2 steps and come back", state)
    *_, back_again, back = result.steps
    made = [moves_made(state, result.trace[1:2]), moves_made(result.trace[1], result.trace[2:4])]
    assert made == [1, 0]
    assert back_again.actions == () and "nothing to walk back" in (back_again.message or "")
    assert [a.label for a in back.actions] == ["south"]
    assert result.trace[-1].agent.cell == state.agent.cell


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("classic", "walk east once, then right back west where you were", "actions:east,west"),
        ("classic", "step south two, then back north two to where you started",
         "actions:south,south,north,north"),
        ("four", "go to the red room. just kidding, the green room",
         "goal:agentInRoom agent0 room2"),
        ("classic", "go to the green room. No. The red room.", "goal:agentInRoom agent0 room0"),
        ("classic", "go south 2 steps then go back to where you started",
         "actions:south,south,north,north"),
        # a goal before it: the start room, as the paper's data labels it
        ("classic", "go to the red room then go back to where you started",
         "goal:agentInRoom agent0 room2"),
        # fetching and bringing with no room said: to whoever asks, the robot's room
        ("five", "fetch the red basket, please", "goal:blockInRoom block0 room3"),
        ("five", "could you fetch me the blue backpack", "goal:blockInRoom block3 room3"),
        ("four", "grab the chair and bring it back over here", "goal:blockInRoom block0 room3"),
        ("classic", "bring the basket", "goal:blockInRoom block0 room2"),
        # where the other block stands in the room named: the room says it all
        ("five", "put the bag in the yellow room beside the chair",
         "goal:blockInRoom block2 room1"),
        # the block named first, where it stands, then the errand
        ("five", "basket currently in red room, please move to the green room",
         "goal:blockInRoom block0 room2"),
        ("five", "go to the magenta room but you can't go through the yellow room",
         "ltl:F magenta & G !yellow"),
        ("five", "head to the magenta room but first swing by the yellow room",
         "ltl:F (yellow & F magenta)"),
        ("four", "get to the red room, avoid the yellow room like the plague",
         "ltl:F red & G !yellow"),
        ("four", "move the chair to the green room but stay out of the yellow room",
         "ltl:F block0:green & G !yellow"),
        ("five", "swing by the yellow room on the way to the magenta room",
         "ltl:F (yellow & F magenta)"),
        ("classic", "fetch the basket from the red room and bring it here",
         "goal:blockInRoom block0 room2"),
        ("four", "head over to the yellow room and park up", "goal:agentInRoom agent0 room1"),
        ("four", "take the chair to the green room? sorry, only if it's no trouble",
         "goal:blockInRoom block0 room2"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # no step nobody asked for: "wake up", "tidy up", "pencils down", "I left", "the one
        # on the left" ask for no step before or after the goal
        ("five", "robot, wake up. take the bag to the red room", "goal:blockInRoom block2 room0"),
        ("five", "tidy up: chair to the green room", "goal:blockInRoom block1 room2"),
        ("four", "take the chair to the green room. pencils down.",
         "goal:blockInRoom block0 room2"),
        ("classic", "go to the red room please, I left my glasses there",
         "goal:agentInRoom agent0 room0"),
        ("classic", "head to the green room, the one on the left", "goal:agentInRoom agent0 room1"),
        # an errand with a block taken back: the block stays where it is
        ("four", "push the chair to the blue room, no, hang on, leave it, just go to the yellow "
         "room yourself", "goal:agentInRoom agent0 room1 blockInRoom block0 room0"),
        ("classic", "take the basket to - actually, scratch that - just go to the green room",
         "goal:agentInRoom agent0 room1 blockInRoom block0 room0"),
    ],
)  # fmt: skip
def test_carried_out_in_as_few_actions_as_the_goal_needs(
    predictor: Predictor, worlds: dict[str, State], world: str, text: str, meant: str
) -> None:
    """Each reaches its goal by a shortest plan: no step before or after it."""
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert carried_out_as_meant(result, meant), describe_result(result)
    shortest = plan(worlds[world], Goal.parse(meant.removeprefix("goal:"))).length
    assert len(result.actions) == shortest, describe_result(result)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("four", "you must refrain from entering the yellow room", "keep out of"),
        ("five", "abstain from going into the red room", "keep out of"),
        ("five", "take the red basket out of the garage", "no garage"),
        ("classic", "get the basket out of the kitchen", "no kitchen"),
        ("five", "bring me the white chair", "no white chair"),
        ("four", "take the grey chair to the red room", "no grey chair"),
        (
            "five",
            "chair currently in the red room, move it to the blue room",
            "no chair in the red",
        ),
        ("five", "put the bag in the yellow room next to the backpack", "is in the green room"),
        ("five", "go to the green room... nah, forget it, doesn't matter", "takes back"),
        ("four", "move the two chairs into the yellow room", "this world has 1 chair"),
        ("classic", "put both baskets in the green room", "this world has 1 basket"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)
