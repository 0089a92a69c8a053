"""The batched trainer: each member is the network it stands for, trained as if alone."""

from __future__ import annotations

import pytest
import torch

from draggn.models import train_model
from draggn.models.network import build_network, pad_batch
from draggn.models.stacked import StackedNetwork, stacked_loss
from draggn.models.training import train_models

ARCHS = ("single-rnn", "j-draggn", "i-draggn")


@pytest.mark.parametrize("arch", ARCHS)
def test_stacked_forward_equals_each_network(arch, trained, train_examples):
    model = trained[arch]
    others = [
        build_network(model.arch, model.config, len(model.vocabulary), model.space.head_sizes)
        for _ in range(2)
    ]
    networks = [model.network, *others]
    for network in networks:
        network.eval()
    stacked = StackedNetwork(networks, dropout=0.0)
    tokens, lengths = pad_batch(model.encode([e.text for e in train_examples[:20]]))
    logits = stacked(tokens.expand(3, -1, -1), lengths.expand(3, -1), None)
    for member, network in enumerate(networks):
        with torch.no_grad():
            expected, _ = network(tokens, lengths)
        for got, want in zip(logits, expected, strict=True):
            torch.testing.assert_close(got[member], want, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("arch", ARCHS)
def test_stacked_loss_equals_the_network_loss(arch, trained, train_examples):
    model = trained[arch]
    examples = train_examples[:16]
    tokens, lengths = pad_batch(model.encode([e.text for e in examples]))
    targets = torch.tensor([model.space.encode(e.task.steps[0]) for e in examples])
    model.network.eval()
    with torch.no_grad():
        _, expected = model.network(tokens, lengths, targets)
        stacked = StackedNetwork([model.network], dropout=0.0)
        got = stacked_loss(stacked(tokens[None], lengths[None], None), targets[None])
    torch.testing.assert_close(got[0], expected)


@pytest.mark.parametrize("arch", ARCHS)
def test_a_member_of_an_ensemble_trains_like_the_seed_alone(
    arch, train_examples, tiny_config, fast
):
    from dataclasses import replace

    config = replace(tiny_config(arch), dropout=0.3)
    ensemble = train_models(
        arch,
        train_examples,
        seeds=[4, 5, 6],
        config=config,
        epochs=3,
        training=fast,
        progress=False,
    )
    alone = train_model(
        arch, train_examples, seed=5, config=config, epochs=3, training=fast, progress=False
    )
    got, want = ensemble[1].network.state_dict(), alone.network.state_dict()
    for name in want:
        # the same computation; batched matrix products may round differently
        torch.testing.assert_close(got[name], want[name], rtol=1e-4, atol=1e-5)
    assert ensemble[1].metrics["seed"] == 5
    assert ensemble[0].metrics["epochs"] != ensemble[1].metrics["epochs"]


def test_ensemble_seeds_must_be_distinct(train_examples):
    from draggn.errors import ModelError

    with pytest.raises(ModelError, match="distinct"):
        train_models("j-draggn", train_examples, seeds=[1, 1], epochs=1, progress=False)
