"""Training options: validation and early stopping, interruption, input checks, bucketing."""

from __future__ import annotations

import pytest
import torch

from draggn.errors import DataError, ModelError
from draggn.language.readers import Example
from draggn.language.schema import parse_label
from draggn.models import TrainingConfig, train_model
from draggn.models.training import epoch_batches


def test_validation_split_and_early_stopping(train_examples, tiny_config, fast):
    training = TrainingConfig(
        epochs=200,
        batch_size=8,
        learning_rate=fast.learning_rate,
        validation_fraction=0.25,
        patience=3,
    )
    model = train_model(
        "j-draggn",
        train_examples,
        seed=0,
        config=tiny_config("j-draggn"),
        training=training,
        progress=False,
    )
    metrics = model.metrics
    assert metrics["stopped_early"]
    assert len(metrics["epochs"]) < 200
    assert metrics["data"]["validation"] == round(len(train_examples) * 0.25)
    assert metrics["data"]["train"] + metrics["data"]["validation"] == len(train_examples)
    scores = [e["validation_accuracy"] for e in metrics["epochs"]]
    assert metrics["best_validation_accuracy"] == max(scores)
    assert scores.index(max(scores)) + 1 == metrics["best_epoch"]


def test_ctrl_c_returns_a_usable_model(train_examples, tiny_config, ctrl_c_at_fifth_step):
    model = train_model(
        "i-draggn",
        train_examples,
        seed=0,
        config=tiny_config("i-draggn"),
        epochs=50,
        progress=False,
    )
    assert model.metrics["interrupted"]
    assert len(model.metrics["epochs"]) < 50
    assert len(model.predict(["go up two steps"])) == 1


def test_metrics_describe_the_run(trained, train_examples):
    metrics = trained["single-rnn"].metrics
    assert metrics["seed"] == 3 and metrics["arch"] == "single-rnn"
    assert metrics["data"]["examples"] == len(train_examples)
    assert len(metrics["epochs"]) == metrics["training"]["epochs"]
    assert metrics["seconds"] > 0
    assert all(0 <= e["train_accuracy"] <= 1 for e in metrics["epochs"])


def test_segmented_compound_examples_train_on_their_segments(tiny_config):
    steps = parse_label("Down 2 | Left 3")
    segments = ("go down two", "then left three")
    compound = Example("go down two then left three", steps, segments=segments)
    model = train_model(
        "j-draggn", [compound], seed=0, config=tiny_config("j-draggn"), epochs=1, progress=False
    )
    assert model.metrics["data"]["examples"] == 2


@pytest.mark.parametrize(
    ("examples", "message"),
    [
        ([], "no training examples"),
        ([Example("down two then left", parse_label("Down 2 | Left 1"))], "without segments"),
    ],
)
def test_unusable_training_data_is_refused(examples, message):
    with pytest.raises(DataError, match=message):
        train_model("i-draggn", examples, seed=0, epochs=1, progress=False)


@pytest.mark.parametrize(
    "options",
    [
        {"epochs": 0},
        {"batch_size": 0},
        {"learning_rate": 0},
        {"validation_fraction": 1.0},
        {"patience": 2},
    ],
)
def test_bad_training_settings_are_refused(options):
    with pytest.raises(ModelError):
        TrainingConfig(**options)


def test_unknown_architecture_is_refused(train_examples):
    with pytest.raises(ModelError, match="allowed: single-rnn, j-draggn, i-draggn"):
        train_model("lstm", train_examples, seed=0)


@pytest.mark.parametrize("bucket", [True, False])
def test_every_example_is_in_exactly_one_batch_per_epoch(bucket):
    lengths = torch.randint(1, 40, (1000,), generator=torch.Generator().manual_seed(0))
    batches = epoch_batches(lengths, 16, torch.Generator().manual_seed(1), bucket)
    assert all(len(b) <= 16 for b in batches)
    assert sorted(torch.cat(batches).tolist()) == list(range(1000))


def test_bucketing_reduces_padding():
    lengths = torch.randint(1, 40, (1000,), generator=torch.Generator().manual_seed(0))

    def padded(bucket: bool) -> int:
        batches = epoch_batches(lengths, 16, torch.Generator().manual_seed(1), bucket)
        return sum(int(lengths[b].max()) * len(b) for b in batches)

    assert padded(True) < padded(False)
