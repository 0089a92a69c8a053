"""End to end through the predictor: text in, behaviour out, in the classic world."""

from __future__ import annotations

import pytest

from draggn.constants import Action, CommandKind
from draggn.language.schema import CallableUnit, Step, Task, UnitKind, all_steps, parse_label
from draggn.pipeline import Predictor
from draggn.world import Goal, State, classic_state
from draggn.world.four_rooms import four_rooms_state
from draggn.world.ltl import Formula, holds_on_run

pytestmark = pytest.mark.xdist_group("default_model")

N, S, E, W = Action.NORTH, Action.SOUTH, Action.EAST, Action.WEST


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        ("go to the red room", "agentInRoom agent0 room0"),
        ("take the basket to the green room", "blockInRoom block0 room1"),
        ("walk into the green room", "agentInRoom agent0 room1"),
        ("move the basket to the blue room", "blockInRoom block0 room2"),
        ("Go to the red room.", "agentInRoom agent0 room0"),
        ("take the basket to the green room!", "blockInRoom block0 room1"),
    ],
)
def test_common_goal_commands(predictor: Predictor, text: str, goal: str) -> None:
    result = predictor.run(text, classic_state())
    assert result.kind is CommandKind.GOAL
    assert result.grounded_goal == goal
    assert result.success, result.message
    assert Goal.parse(goal).holds(result.final_state), str(result.final_state)


@pytest.mark.parametrize(
    ("text", "actions"),
    [
        ("go up three steps", (N, N, N)),
        ("move south two times", (S, S)),
        ("go left", (W,)),
        ("take four steps east", (E, E, E, E)),
        ("go up three steps.", (N, N, N)),
    ],
)
def test_common_action_commands(predictor: Predictor, text: str, actions: tuple) -> None:
    result = predictor.run(text, classic_state())
    assert result.kind is CommandKind.ACTION
    assert result.actions == actions
    assert result.success
    assert result.final_state == classic_state().run(list(actions))[-1]


def test_mixed_compound_command(predictor: Predictor) -> None:
    result = predictor.run("walk two steps west then go to the blue room", classic_state())
    assert result.kind is CommandKind.COMPOUND
    assert [str(s.step) for s in result.steps] == ["goLeft(2)", "agentInRoom(roomIsBlue)"]
    assert result.actions[:2] == (W, W)
    assert result.success
    assert Goal.parse("agentInRoom agent0 room2").holds(result.final_state)


def test_trace_replays_actions(predictor: Predictor) -> None:
    result = predictor.run("go down two steps then go to the green room", classic_state())
    assert len(result.trace) == len(result.actions) + 1
    assert result.trace[-1] == classic_state().run(list(result.actions))[-1]


def _label_tasks() -> list[Task]:
    """Every single-step label of the schema that the classic world can ground."""
    classic_colors = {"roomIsRed", "roomIsGreen", "roomIsBlue"}
    tasks = []
    for step in all_steps():
        if step.unit.is_temporal:
            continue  # test_every_temporal_unit_executes_in_four_rooms
        if step.kind is UnitKind.GOAL and not set(step.arguments) <= classic_colors:
            continue
        if step.kind is UnitKind.ACTION and step.steps > 5:
            continue
        tasks.append(Task((step,)))
    return tasks


@pytest.mark.parametrize("task", _label_tasks(), ids=lambda t: t.label())
def test_every_callable_unit_executes(predictor: Predictor, task: Task) -> None:
    state = classic_state()
    result = predictor.execute_task(task, state)
    assert result.success, result.message
    step = task.steps[0]
    if step.kind is UnitKind.ACTION:
        assert result.actions == step.primitive_actions()
    else:
        goal = Goal.parse(result.grounded_goal or "")
        assert goal.holds(result.final_state), str(result.final_state)
        assert not goal.holds(state) or result.actions == ()


@pytest.mark.parametrize(
    "step",
    [
        step
        for step in all_steps()
        if step.unit.is_temporal and "roomIsMagenta" not in step.arguments
    ],
    ids=str,
)
def test_every_temporal_unit_executes_in_four_rooms(predictor: Predictor, step: Step) -> None:
    """Every temporal unit-argument pair runs in the crowd's world: the run satisfies the
    formula, except where the robot starts in the room it must avoid (nothing can help)."""
    state = four_rooms_state()
    result = predictor.execute_task(Task((step,)), state)
    formula = result.steps[0].goal
    assert isinstance(formula, Formula)
    starts_in_avoided = step.unit is CallableUnit.REACH_AVOIDING and step.arguments[1] == (
        "roomIsBlue"  # the four-room world's agent starts in the blue room
    )
    if starts_in_avoided:
        assert not result.success and not result.actions
        assert "cannot" in (result.message or "")
    else:
        assert result.success, result.message
        assert holds_on_run(formula, result.trace)
        assert result.to_dict()["steps"][0]["ltl"] == step.formula().prefix()


def test_compound_label_executes_each_part_in_order(predictor: Predictor) -> None:
    task = parse_label("Down 1 | Left 2 | blockInRegion roomIsGreen")
    result = predictor.execute_task(task, classic_state())
    assert result.kind is CommandKind.COMPOUND
    assert result.actions[:3] == (S, W, W)
    assert Goal.parse("blockInRoom block0 room1").holds(result.final_state)


def test_interpret_does_not_move(predictor: Predictor) -> None:
    result = predictor.interpret("take the basket to the green room", classic_state())
    assert result.trace == (classic_state(),)
    assert result.grounded_goal == "blockInRoom block0 room1"


def test_goal_in_other_state(predictor: Predictor, classic: State) -> None:
    moved = classic.with_block_at("block0", 6, 2)
    result = predictor.run("take the basket to the green room", moved)
    assert result.success
    assert Goal.parse("blockInRoom block0 room1").holds(result.final_state)
