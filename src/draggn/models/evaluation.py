"""Evaluation: exact-match accuracy per column, as the paper's Table 3, plus execution-level
("primitive") accuracy for files of commands.

* :func:`evaluate_split` scores a split's two test sets: columns ``action`` and ``goal`` for
  the standard split, ``unseen`` (action-oriented) and ``unseen_goal`` for the unseen split.
* :func:`evaluate` scores any list of examples: ``exact`` (every unit and argument equal, in
  order) and ``primitive`` (the expanded primitive-action sequence equal for action labels;
  the grounded goal in the classic world equal for goal labels); for a file with temporal
  labels (``text<TAB>ltl``) also ``formula``: every goal step's formula equivalent to the
  label's (``F & | R Y F C`` is ``F & | Y R F C``), movements equal.

Commands of a file are understood by :func:`~draggn.models.understanding.understand`, the
grounding path ``Predictor.run`` uses (reading with spelling correction, segmenter, "not
understood" gates, one step per segment), so what is scored is what users run; a refused
command is wrong. The paper's split test sets are segments: each is read the same way and
grounded as one step, as in the paper.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

from draggn.errors import GroundingError
from draggn.language.readers import Example, Split
from draggn.language.schema import Task, UnitKind
from draggn.language.segmentation import segment_command as segment
from draggn.models.calibration import Reliability, reliability
from draggn.models.grounding_model import GroundingModel
from draggn.models.outputs import Allowed
from draggn.models.reading import read_tokens
from draggn.models.understanding import understand
from draggn.world.ltl import equivalent, simplify
from draggn.world.state import State

SPLIT_COLUMNS: dict[str, tuple[str, str]] = {
    "standard": ("action", "goal"),
    "unseen": ("unseen", "unseen_goal"),
}


@dataclass(frozen=True)
class ColumnScore:
    correct: int
    total: int

    @property
    def accuracy(self) -> float:
        return self.correct / self.total if self.total else 0.0

    def to_json(self) -> dict[str, Any]:
        return {"correct": self.correct, "total": self.total, "accuracy": self.accuracy}


@dataclass(frozen=True)
class EvaluationError:
    """One command the model got wrong (on the first column it was scored on)."""

    text: str
    expected: str
    predicted: str

    def to_json(self) -> dict[str, str]:
        return asdict(self)


@dataclass
class EvaluationReport:
    """Scores per column, the commands got wrong, and how well confidence tracks exactness."""

    columns: dict[str, ColumnScore] = field(default_factory=dict)
    errors: list[EvaluationError] = field(default_factory=list)
    calibration: Reliability | None = None

    def to_json(self, *, with_calibration: bool = False) -> dict[str, Any]:
        """``{"columns", "errors"}``; ``with_calibration`` adds ``"calibration"`` (if known)."""
        payload: dict[str, Any] = {
            "columns": {name: score.to_json() for name, score in self.columns.items()},
            "errors": [error.to_json() for error in self.errors],
        }
        if with_calibration and self.calibration is not None:
            payload["calibration"] = self.calibration.to_json()
        return payload


Segmenter = Callable[[str], list[str]]


def _score(
    examples: Sequence[Example], predicted: Sequence[Task | None], equal: Callable = operator.eq
) -> tuple[ColumnScore, list[EvaluationError]]:
    """A refused command (``None``) is never right."""
    correct, errors = 0, []
    for example, task in zip(examples, predicted, strict=True):
        if task is not None and equal(example.task, task):
            correct += 1
        else:
            shown = task.label() if task is not None else "(refused)"
            errors.append(EvaluationError(example.text, example.label, shown))
    return ColumnScore(correct, len(examples)), errors


def evaluate(
    model: GroundingModel,
    examples: Sequence[Example],
    *,
    allowed: Allowed | None = None,
    segmenter: Segmenter | None = segment,
    state: State | None = None,
) -> EvaluationReport:
    """Columns ``exact`` and ``primitive`` over ``examples``, understood as users' commands.

    ``segmenter`` cuts each command's read text into steps (the rule-based segmenter by
    default; ``None`` grounds every command as one step). ``state`` is the world they are
    read for, as the predictor reads them (see :func:`understand`).
    """
    texts = [e.text for e in examples]
    understood = understand(model, texts, allowed=allowed, segmenter=segmenter, state=state)
    tasks = [u.task for u in understood]
    exact, errors = _score(examples, tasks)
    primitive, _ = _score(examples, tasks, same_execution)
    columns = {"exact": exact, "primitive": primitive}
    if any(step.unit.is_temporal for example in examples for step in example.task.steps):
        columns["formula"], _ = _score(examples, tasks, same_formula)
    right = [example.task == task for example, task in zip(examples, tasks, strict=True)]
    calibration = reliability([u.confidence for u in understood], right)
    return EvaluationReport(columns, errors, calibration)


def same_formula(expected: Task, predicted: Task) -> bool:
    """Goals done one after another whose formulas (:meth:`Task.formula`) are equivalent
    (one step ``reachThrough(red, green)`` and two steps "red room", "green room" are), or
    step by step: equal movements, and goals whose formulas are equivalent."""
    expected_route, predicted_route = expected.formula(), predicted.formula()
    if expected_route is not None and predicted_route is not None:
        return equivalent(expected_route, predicted_route)
    if len(expected.steps) != len(predicted.steps):
        return False
    for wanted, said in zip(expected.steps, predicted.steps, strict=True):
        if wanted.kind is not said.kind:
            return False
        if wanted.kind is UnitKind.ACTION and wanted != said:
            return False
        if wanted.kind is UnitKind.GOAL and not equivalent(wanted.formula(), said.formula()):
            return False
    return True


def split_test_sets(split: Split) -> list[tuple[str, list[Example], UnitKind]]:
    """A split's two test sets, each with its column name and the kind of its commands."""
    action_column, goal_column = SPLIT_COLUMNS[split.name]
    return [
        (action_column, split.test_actions, UnitKind.ACTION),
        (goal_column, split.test_goals, UnitKind.GOAL),
    ]


def evaluate_split(model: GroundingModel, split: Split) -> EvaluationReport:
    """The paper's exact-match columns on a split's action and goal test sets.

    As in the paper, every test text is grounded as one step (the test sets are segments).
    """
    report = EvaluationReport()
    confidences: list[float] = []
    correct: list[bool] = []
    for column, examples, kind in split_test_sets(split):
        tokens = [
            list(read_tokens(model.config, model.vocabulary, e.text, kind).tokens) for e in examples
        ]
        texts = [e.text for e in examples]
        predictions = model.predict(texts, kind=kind, tokens=tokens) if examples else []
        report.columns[column], errors = _score(examples, [p.task for p in predictions])
        report.errors += errors
        confidences += [p.confidence for p in predictions]
        correct += [p.task == e.task for p, e in zip(predictions, examples, strict=True)]
    report.calibration = reliability(confidences, correct)
    return report


def same_execution(expected: Task, predicted: Task) -> bool:
    """Same behaviour: equal primitive-action expansion, or equal grounded goals."""
    wanted = _execution_signature(expected)
    return wanted is not None and wanted == _execution_signature(predicted)


def _execution_signature(task: Task) -> tuple[Any, ...] | None:
    """Runs of movement steps become their primitive actions; goal steps their grounded goal."""
    from draggn.grounding import ground_step
    from draggn.world import classic_state

    state = classic_state()
    signature: list[Any] = []
    for step in task.steps:
        if step.kind is UnitKind.ACTION:
            if signature and isinstance(signature[-1], list):
                signature[-1].extend(step.primitive_actions())
            else:
                signature.append(list(step.primitive_actions()))
        elif step.unit.is_temporal:  # a constraint on the way: its meaning, not an end state
            signature.append(simplify(step.formula()).key)
        else:
            try:
                goal = ground_step(step, state)
            except (GroundingError, ValueError):
                return None
            signature.append(frozenset(goal.propositions))
    return tuple(tuple(s) if isinstance(s, list) else s for s in signature)
