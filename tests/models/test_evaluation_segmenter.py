"""Evaluation columns, execution-level equality, and the rule-based segmenter."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.readers import load_split
from draggn.language.schema import parse_label
from draggn.language.tokenize import tokenize
from draggn.models import evaluate, evaluate_split, same_execution, segment, understand


@pytest.mark.parametrize(
    ("text", "segments"),
    [
        ("go down four left one up three", ["go down four", "left one", "up three"]),
        ("go down then go right then go up", ["go down", "then go right", "then go up"]),
        (
            "move south five times, move west five times",
            ["move south five times", ", move west five times"],
        ),
        ("turn right then go forward one spot", ["turn right then go forward one spot"]),
        ("go south until you hit the wall", ["go south until you hit the wall"]),
        ("go down and then left", ["go down", "and then left"]),
        ("step once to the west", ["step once to the west"]),
    ],
)
def test_segmenter_cuts_at_connectives_and_new_directions(text, segments):
    assert segment(text) == segments


SEGMENT_WORDS = ("go", "up", "down", "left", "then", "and", ",", "two", "steps", "the", "room")


@given(st.lists(st.sampled_from(SEGMENT_WORDS), max_size=12))
def test_segments_keep_every_token_in_order(words):
    text = " ".join(words)
    pieces = segment(text)
    assert [t for piece in pieces for t in tokenize(piece)] == tokenize(text)
    assert all(pieces)


@pytest.mark.parametrize(
    ("a", "b", "same"),
    [
        ("Down 1 | Down 1", "Down 2", True),
        ("Down 2 | Left 1", "Down 1 | Down 1 | Left 1", True),
        ("Down 2 | Left 1", "Left 1 | Down 2", False),
        ("agentInRegion roomIsRed", "agentInRegion roomIsRed", True),
        ("agentInRegion roomIsRed", "blockInRegion roomIsRed", False),
        ("agentInRegion roomIsYellow", "agentInRegion roomIsYellow", False),  # no yellow room
        ("Up 1", "agentInRegion roomIsRed", False),
    ],
)
def test_same_execution_compares_behaviour_not_spelling(a, b, same):
    assert same_execution(parse_label(a), parse_label(b)) is same


@pytest.mark.parametrize(
    ("split", "action", "goal"),
    [("standard", "action", "goal"), ("unseen", "unseen", "unseen_goal")],
)
def test_evaluate_split_columns(trained, tiny_data_dir, split, action, goal):
    data = load_split(tiny_data_dir, split)
    report = evaluate_split(trained["j-draggn"], data)
    assert list(report.columns) == [action, goal]
    assert report.columns[action].total == len(data.test_actions)
    assert report.columns[goal].total == len(data.test_goals)
    wrong = sum(s.total - s.correct for s in report.columns.values())
    assert len(report.errors) == wrong


def test_evaluate_counts_agree_with_predictions(trained, train_examples):
    model = trained["i-draggn"]
    report = evaluate(model, train_examples, segmenter=None)
    predicted = model.predict([e.text for e in train_examples])
    expected = sum(p.task == e.task for p, e in zip(predicted, train_examples, strict=True))
    assert report.columns["exact"].correct == expected
    assert report.columns["primitive"].correct >= expected
    payload = report.to_json()
    assert set(payload) == {"columns", "errors"}
    assert set(payload["columns"]["exact"]) == {"correct", "total", "accuracy"}


def test_compound_commands_are_grounded_step_by_step(trained):
    model = trained["i-draggn"]
    (understood,) = understand(model, ["go up two steps then move three down"])
    assert len(understood.segments) == 2
    assert understood.task is not None and len(understood.task.steps) == 2
    assert understood.confidence == min(s.confidence for s in understood.segments)


COMMANDS = [
    "go to the red room then walk into the blue room",
    "walk two steps west then go to the blue room",
    "Go Up Three Steps!!!",
    "take the basket to the green room",
    "the quick brown fox",
    "",
]


@pytest.mark.parametrize("text", COMMANDS)
def test_evaluation_scores_what_the_predictor_runs(trained, text):
    """One grounding path: the task evaluation scores is the task the predictor executes."""
    from draggn.pipeline import Predictor

    model = trained["i-draggn"]
    (understood,) = understand(model, [text])
    result = Predictor(model).interpret(text)
    if understood.task is None:
        assert not result.success and not result.steps
    else:
        assert tuple(s.step for s in result.steps) == understood.task.steps
