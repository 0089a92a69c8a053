"""Training options: validation and early stopping, interruption, input checks, bucketing."""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch

from draggn.errors import DataError, ModelError
from draggn.language.readers import Example, parse_label_with_alias
from draggn.language.schema import parse_label
from draggn.models import Architecture, GroundingModel, TrainingConfig, train_model
from draggn.models.j_draggn import JDraggn
from draggn.models.layers import summed_cross_entropy
from draggn.models.network import NETWORK_CLASSES
from draggn.models.training import RELEASED_CODE_LEARNING_RATE, drop_aliased_rows, epoch_batches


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


class _DoubledCore(JDraggn):
    """J-DRAGGN with one edit to ``forward``: the heads read twice the core's state."""

    def forward(self, tokens, lengths, targets=None):
        core = 2.0 * self.core(tokens, lengths)
        logits = [self.unit_head(core), *(head(core) for head in self.argument_heads)]
        loss = None if targets is None else summed_cross_entropy(logits, targets)
        return logits, loss


@pytest.mark.parametrize("stack_seeds", [False, True])
def test_an_edit_to_forward_is_what_training_runs(
    stack_seeds, monkeypatch, train_examples, tiny_config, fast
):
    """Training runs the network class's own forward; asked to stack, a class the stacked
    layout does not know (here a subclass) still trains as written, on the plain path."""
    config = replace(tiny_config("j-draggn"), dropout=0.3)
    training = replace(fast, epochs=3, stack_seeds=stack_seeds)

    def run() -> GroundingModel:
        return train_model(
            "j-draggn", train_examples, seed=2, config=config, training=training, progress=False
        )

    original = run()
    monkeypatch.setitem(NETWORK_CLASSES, Architecture.J_DRAGGN, _DoubledCore)
    edited = run()
    assert isinstance(edited.network, _DoubledCore)
    assert edited.metrics["path"] == "plain"
    before, after = original.network.state_dict(), edited.network.state_dict()
    assert max(float((before[n] - after[n]).abs().max()) for n in before) > 1e-3
    # the edit, not chance: the same edited run again is the same model bit for bit
    again = run().network.state_dict()
    assert all(torch.equal(again[n], after[n]) for n in after)


def test_defaults_are_the_reproduction_recipe():
    training = TrainingConfig()
    assert training.learning_rate == RELEASED_CODE_LEARNING_RATE == 1e-3
    assert (training.epochs, training.batch_size, training.stack_seeds) == (125, 16, False)


def test_aliased_rows_are_dropped():
    """A row whose label went through the alias table (``West 3`` read as ``Left 3``) is left
    out; the same label written as ``Left 3`` stays."""
    rows = []
    for line, (text, label) in enumerate([("go west three", "West 3"), ("go left 3", "Left 3")]):
        task, aliased_from = parse_label_with_alias(label, f"t.tsv:{line}")
        rows.append(Example(text, task, "t.tsv", line, aliased_from=aliased_from))
    kept, dropped = drop_aliased_rows(rows)
    assert [e.text for e in kept] == ["go left 3"]
    assert [(e.text, e.aliased_from) for e in dropped] == [("go west three", "West 3")]
    assert kept[0].task == dropped[0].task
