"""Train -> save -> load -> identical predictions, and seeded determinism, for every model."""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch

from draggn.models import load_model, train_model

ARCHS = ("single-rnn", "j-draggn", "i-draggn")


@pytest.mark.parametrize("arch", ARCHS)
def test_save_load_gives_identical_predictions(
    arch, trained, train_examples, held_out_examples, tmp_path
):
    model = trained[arch]
    texts = [e.text for e in train_examples + held_out_examples] + ["go sideways fast", "?"]
    model.save(tmp_path / "model")
    loaded = load_model(tmp_path / "model")
    assert loaded.arch == model.arch
    assert loaded.config == model.config
    assert loaded.vocabulary == model.vocabulary
    assert loaded.metrics == model.metrics
    assert loaded.predict(texts) == model.predict(texts)


@pytest.mark.parametrize("arch", ARCHS)
def test_trained_model_fits_its_training_data(arch, trained, train_examples):
    predictions = trained[arch].predict([e.text for e in train_examples])
    correct = sum(p.task == e.task for p, e in zip(predictions, train_examples, strict=True))
    assert correct / len(train_examples) >= 0.9


@pytest.mark.parametrize("arch", ARCHS)
def test_same_seed_same_weights_and_other_seed_differs(arch, train_examples, tiny_config, fast):
    config = replace(tiny_config(arch), dropout=0.5)  # dropout draws random numbers too

    def weights(seed: int) -> dict[str, torch.Tensor]:
        model = train_model(
            arch, train_examples, seed=seed, config=config, epochs=2, training=fast, progress=False
        )
        return model.network.state_dict()

    first, again, other = weights(11), weights(11), weights(12)
    assert first.keys() == again.keys()
    assert all(torch.equal(first[k], again[k]) for k in first)
    assert any(not torch.equal(first[k], other[k]) for k in first)


def test_training_leaves_global_random_state_alone(train_examples):
    torch.manual_seed(123)
    expected = torch.rand(3)
    torch.manual_seed(123)
    train_model("j-draggn", train_examples, seed=0, epochs=1, progress=False)
    assert torch.equal(torch.rand(3), expected)


def test_i_draggn_grounds_held_out_pairs(trained, held_out_examples, held_out_labels):
    """The factored model can compose a unit and a count never seen together in training."""
    predictions = trained["i-draggn"].predict([e.text for e in held_out_examples])
    labels = {p.task.label() for p in predictions}
    assert labels & set(held_out_labels)
