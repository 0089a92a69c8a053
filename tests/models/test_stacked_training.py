"""The stacked trainer is an opt-in speed-up: it trains the model the plain path trains.

The plain path (the default) runs each network's own ``forward``; the stacked path runs
several seeds as one batched network with a hand-written GRU. Both draw the same batches and
dropout masks, so for the same seed they give the same model to float precision (the batched
GRU rounds differently from ``torch.nn.GRU``, about 1e-7 per step): these tests hold them to
that, and check that a difference as small as one seed apart is far outside it.
"""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch

from draggn.errors import ModelError
from draggn.models import train_model
from draggn.models.layers import Dropout
from draggn.models.network import build_network, pad_batch
from draggn.models.stacked import StackedNetwork, stacked_loss
from draggn.models.training import train_models

ARCHS = ("single-rnn", "j-draggn", "i-draggn")
#: how far the two paths may drift apart in a few epochs (measured: at most 5e-6)
WEIGHT_TOLERANCE = {"rtol": 1e-4, "atol": 2e-5}


def _max_difference(a: dict[str, torch.Tensor], b: dict[str, torch.Tensor]) -> float:
    return max(float((a[name] - b[name]).abs().max()) for name in a)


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
@pytest.mark.parametrize(("dropout", "batch_size"), [(0.3, 8), (0.5, 5), (0.0, 16)])
def test_stacked_and_plain_paths_train_the_same_model(
    arch, dropout, batch_size, train_examples, held_out_examples, tiny_config, fast
):
    """Same seed, same data: same weights to float precision, same history, same answers.
    Batch 5 leaves a short last batch (the stacked path fills it with label-less rows)."""
    config = replace(tiny_config(arch), dropout=dropout)
    training = replace(fast, epochs=4, batch_size=batch_size)
    plain, stacked = (
        train_model(
            arch,
            train_examples,
            seed=5,
            config=config,
            progress=False,
            training=replace(training, stack_seeds=stack_seeds),
        )
        for stack_seeds in (False, True)
    )
    assert (plain.metrics["path"], stacked.metrics["path"]) == ("plain", "stacked")
    want, got = plain.network.state_dict(), stacked.network.state_dict()
    for name in want:
        torch.testing.assert_close(got[name], want[name], **WEIGHT_TOLERANCE)
    for mine, theirs in zip(plain.metrics["epochs"], stacked.metrics["epochs"], strict=True):
        # the same count of right examples (the stacked path divides in float32)
        assert mine["train_accuracy"] == pytest.approx(theirs["train_accuracy"], abs=1e-6)
        assert mine["loss"] == pytest.approx(theirs["loss"], rel=1e-5)
    texts = [e.text for e in [*train_examples, *held_out_examples]]
    assert [p.task for p in plain.predict(texts)] == [p.task for p in stacked.predict(texts)]


@pytest.mark.parametrize("arch", ARCHS)
def test_the_tolerance_tells_models_apart(arch, train_examples, tiny_config, fast):
    """One seed apart is far outside the tolerance the paths are held to, so passing it means
    the paths trained the same model, not merely similar ones."""
    config = replace(tiny_config(arch), dropout=0.3)
    training = replace(fast, epochs=4)
    one, other = (
        train_model(
            arch, train_examples, seed=seed, config=config, training=training, progress=False
        )
        for seed in (5, 6)
    )
    assert _max_difference(one.network.state_dict(), other.network.state_dict()) > 1e-2


def test_dropout_masks_differ_from_step_to_step_and_are_cleared(train_examples, tiny_config, fast):
    """The plain path really drops units (a run without dropout ends elsewhere), and after
    training the layout's dropout modules are plain ``nn.Dropout`` again."""
    runs = [
        train_model(
            "i-draggn",
            train_examples,
            seed=5,
            progress=False,
            config=replace(tiny_config("i-draggn"), dropout=dropout),
            training=replace(fast, epochs=3),
        )
        for dropout in (0.0, 0.3)
    ]
    assert _max_difference(runs[0].network.state_dict(), runs[1].network.state_dict()) > 1e-3
    modules = [m for m in runs[1].network.modules() if isinstance(m, Dropout)]
    assert modules and all(m.mask is None for m in modules)


@pytest.mark.parametrize("arch", ARCHS)
def test_a_member_of_a_stacked_ensemble_trains_like_the_seed_alone(
    arch, train_examples, tiny_config, fast
):
    config = replace(tiny_config(arch), dropout=0.3)
    training = replace(fast, epochs=3)
    ensemble = train_models(
        arch, train_examples, seeds=[4, 5, 6], config=config, progress=False,
        training=replace(training, stack_seeds=True),
    )  # fmt: skip
    alone = train_model(
        arch, train_examples, seed=5, config=config, training=training, progress=False
    )
    assert alone.metrics["path"] == "plain"
    assert [m.metrics["path"] for m in ensemble] == ["stacked"] * 3
    got, want = ensemble[1].network.state_dict(), alone.network.state_dict()
    for name in want:
        torch.testing.assert_close(got[name], want[name], **WEIGHT_TOLERANCE)
    assert ensemble[1].metrics["seed"] == 5
    assert ensemble[0].metrics["epochs"] != ensemble[1].metrics["epochs"]


def test_plain_seeds_train_one_after_another_bit_for_bit(train_examples, tiny_config, fast):
    """On the plain path, seed 7 in a list of seeds is seed 7 alone, to the last bit."""
    config = replace(tiny_config("j-draggn"), dropout=0.3)
    training = replace(fast, epochs=2)
    several = train_models(
        "j-draggn", train_examples, seeds=[8, 7], config=config, training=training,
        progress=False,
    )  # fmt: skip
    alone = train_model(
        "j-draggn", train_examples, seed=7, config=config, training=training, progress=False
    )
    got, want = several[1].network.state_dict(), alone.network.state_dict()
    assert all(torch.equal(got[name], want[name]) for name in want)


def test_ensemble_seeds_must_be_distinct(train_examples):
    with pytest.raises(ModelError, match="distinct"):
        train_models("j-draggn", train_examples, seeds=[1, 1], epochs=1, progress=False)


@pytest.mark.parametrize(
    ("rows", "width", "uses_mask"), [(4, 3, True), (2, 3, True), (2, 5, False), (5, 3, False)]
)
def test_a_given_mask_is_used_where_it_fits(rows, width, uses_mask):
    """A training Dropout uses the trainer's mask (its first rows for a shorter batch); an
    input the mask does not fit gets ordinary dropout, at the module's own rate."""
    module = Dropout(0.5).train()
    module.mask = torch.tensor([[2.0, 0.0, 2.0]] * 4)
    x = torch.ones(rows, width)
    out = module(x)
    if uses_mask:
        assert torch.equal(out, module.mask[:rows])
    else:
        assert set(out.unique().tolist()) <= {0.0, 2.0}
    module.mask = None
    assert torch.equal(module.eval()(x), x)
