"""Execution success: does the robot's behaviour do what the labelled command meant?

Label accuracy asks whether the model's words are right. This asks whether the robot ends
up doing the right thing through the whole pipeline: segmenter, "not understood" gate,
model, Grounding Module, planner and executor. The label sets the reference:

* a goal label: its grounded goal (the Grounding Module applied to the world) must hold when
  the robot stops, whatever route it took;
* a temporal goal label (``& F C G ! R``): its bound formula must hold on the whole run the
  robot made, from the start state on (it reached the green room *and* never entered the
  red one);
* an action label (or a sequence with movements): the robot must execute exactly the
  primitive actions that executing the label gives.

A run that fails or is refused never counts, even where the goal already held at the start.
Column ``asked`` counts the commands the robot did not act on because it was unsure of its
reading (it asks "did you mean ...?" instead); they count as not executed. Column
``label_executed`` applies the same test to the executed labels themselves: below
100% only where a label cannot be carried out in the world (a room colour it lacks, a goal
out of reach), which makes those examples unfair to any model.

The compound file's ``reward_function`` (the goal its demonstration reached) is not used: the
demonstrations started from positions the file does not record, and from the classic start
only 317 of its 622 labels reach that goal (measured), so it says nothing about the robot
here.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from draggn.constants import Action, Outcome
from draggn.language.readers import Example
from draggn.language.schema import UnitKind
from draggn.models import ColumnScore
from draggn.pipeline.predictor import Predictor
from draggn.pipeline.result import CommandResult
from draggn.world.classic import classic_state
from draggn.world.goals import Goal, true_propositions
from draggn.world.ltl import Formula, holds_on_run, parse_formula, say
from draggn.world.state import State


@dataclass(frozen=True)
class Unreachable:
    """A goal label this world cannot ground (a room colour it lacks): nothing can meet it."""

    why: str


Reference = Goal | Formula | tuple[Action, ...] | Unreachable


@dataclass(frozen=True)
class ExecutionFailure:
    """One command whose execution missed its reference: what was wanted, what happened."""

    text: str
    expected: str
    happened: str
    #: the run itself, to look at (``run.save_gif(path)``)
    run: CommandResult | None = field(default=None, compare=False, repr=False)

    def to_json(self) -> dict[str, str]:
        return {"text": self.text, "expected": self.expected, "happened": self.happened}


@dataclass(frozen=True)
class ExecutionReport:
    """Columns ``executed`` (the robot's behaviour) and ``label_executed`` (the labels').

    With a ``name`` (a test set's column, e.g. ``goal``) they are ``goal_executed`` and
    ``goal_label_executed``, so that several reports sit side by side.
    """

    executed: ColumnScore
    label_executed: ColumnScore
    failures: tuple[ExecutionFailure, ...]
    name: str = ""
    #: commands the robot did not act on because it was unsure (it asked instead)
    asked: ColumnScore | None = None

    @property
    def columns(self) -> dict[str, ColumnScore]:
        prefix = f"{self.name}_" if self.name else ""
        columns = {
            f"{prefix}executed": self.executed,
            f"{prefix}label_executed": self.label_executed,
        }
        if self.asked is not None:
            columns[f"{prefix}asked"] = self.asked
        return columns

    def to_json(self) -> dict[str, Any]:
        return {
            "columns": {name: score.to_json() for name, score in self.columns.items()},
            "failures": [failure.to_json() for failure in self.failures],
        }


def execution_success(
    predictor: Predictor,
    examples: Sequence[Example],
    state: State | None = None,
    *,
    name: str = "",
) -> ExecutionReport:
    """Run every example's text and its label in ``state`` (the classic world by default)."""
    start = state if state is not None else classic_state()
    executed = label_executed = asked = 0
    failures: list[ExecutionFailure] = []
    for example in examples:
        label_run = predictor.execute_task(example.task, start, text=example.text)
        reference = _reference(example, label_run)
        run = predictor.run(example.text, start)
        if _meets(run, reference):
            executed += 1
        else:
            failure = ExecutionFailure(example.text, _describe(reference), _happened(run), run)
            failures.append(failure)
        label_executed += _meets(label_run, reference)
        asked += run.outcome is Outcome.UNSURE
    total = len(examples)
    return ExecutionReport(
        ColumnScore(executed, total),
        ColumnScore(label_executed, total),
        tuple(failures),
        name,
        ColumnScore(asked, total),
    )


def _reference(example: Example, label_run: CommandResult) -> Reference:
    """A goal label: the goal its own run grounded (with the command's block words)."""
    steps = example.task.steps
    if len(steps) == 1 and steps[0].kind is UnitKind.GOAL:
        goal = label_run.steps[0].goal
        if goal is None:
            reason = label_run.message or "it cannot be grounded"
            return Unreachable(f"{example.label}, which this world cannot carry out: {reason}")
        return goal
    return label_run.actions


def _meets(run: CommandResult, reference: Reference) -> bool:
    if not run.success or isinstance(reference, Unreachable):
        return False
    if isinstance(reference, Goal):
        return reference.holds(run.final_state)
    if isinstance(reference, Formula):
        return holds_on_run(reference, run.trace)
    return run.actions == reference


def _describe(reference: Reference) -> str:
    if isinstance(reference, Goal):
        return str(reference)
    if isinstance(reference, Formula):
        return f"a run on which {reference.readable()} holds ({say(reference)})"
    if isinstance(reference, Unreachable):
        return reference.why
    return "actions: " + (", ".join(a.label for a in reference) or "none")


def _happened(run: CommandResult) -> str:
    if not run.success:
        return f"failed: {run.message}"
    where = [p for p in true_propositions(run.final_state) if "InRoom " in p]
    actions = ", ".join(a.label for a in run.actions) or "none"
    return f"actions: {actions}; ended with {' and '.join(where) or 'nothing in a room'}"


def carried_out_as_meant(result: CommandResult, meant: str) -> bool:
    """Whether a run did what a command means, said as the everyday benchmark's files say it
    (``benchmarks/data/everyday_commands.tsv``): ``goal:`` facts that must hold when the robot
    stops (``goal:agentInRoom agent0 room1``), ``ltl:`` a formula that must hold on the whole
    run (``ltl:F red & G !green``), ``actions:`` the primitive actions it must take
    (``actions:south,south``), or ``refuse``: the robot must not move. Raises ``ValueError``
    for any other kind."""
    moved = len(result.trace) > 1
    if meant == "refuse":
        return not moved and not result.success
    kind, _, value = meant.partition(":")
    if kind not in ("goal", "ltl", "actions"):
        raise ValueError(f"unknown meaning {meant!r}: say goal:, ltl:, actions: or refuse")
    if not result.success:
        return False
    if kind == "goal":
        return Goal.parse(value).holds(result.final_state)
    if kind == "ltl":
        return holds_on_run(parse_formula(value), result.trace)
    return [action.label for action in result.actions] == value.split(",")
