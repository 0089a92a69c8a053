"""The NumPy forward pass (``inference.py``) against the PyTorch networks it reads.

The PyTorch modules are the reference: for random networks of every layout architecture,
random texts and every Monte Carlo setting, the NumPy reader gives the same scores to float
precision and the same predictions. Then the part users see: a loaded model grounds, and
the predictor runs a command, without PyTorch ever being imported.
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.models import GroundingModel, load_model
from draggn.models.config import Architecture, default_config
from draggn.models.decoding import decoding_logits as torch_decoding_logits
from draggn.models.inference import LayoutNetwork, dropout_masks
from draggn.models.inference import decoding_logits as numpy_decoding_logits
from draggn.models.layouts import layout_for, weight_shapes
from draggn.models.network import build_network, network_input, network_weight_shapes
from draggn.models.outputs import Allowed

LAYOUT_ARCHS = (Architecture.SINGLE_RNN, Architecture.J_DRAGGN, Architecture.I_DRAGGN)
TOLERANCE = 2e-5

sizes = st.integers(min_value=1, max_value=12)


def _config(arch: Architecture, embedding: int, hidden: int, head: int, **more: object):
    return replace(
        default_config(arch), embedding_size=embedding, hidden_size=hidden,
        head_hidden_size=head, **more,
    )  # fmt: skip


def _head_sizes(arch: Architecture, sizes_drawn: list[int]) -> tuple[int, ...]:
    return (sizes_drawn[0],) if arch is Architecture.SINGLE_RNN else tuple(sizes_drawn)


@settings(max_examples=40, deadline=None)
@given(
    arch=st.sampled_from(LAYOUT_ARCHS), vocab=st.integers(2, 30), embedding=sizes,
    hidden=sizes, head=sizes, heads=st.lists(st.integers(1, 9), min_size=1, max_size=5),
)  # fmt: skip
def test_weight_shapes_are_those_of_the_built_network(arch, vocab, embedding, hidden, head, heads):
    config = _config(arch, embedding, hidden, head)
    head_sizes = _head_sizes(arch, heads)
    layout = layout_for(arch, len(head_sizes))
    assert layout is not None
    expected = network_weight_shapes(arch, config, vocab, head_sizes)
    assert weight_shapes(layout, config, vocab, head_sizes) == expected


def test_h_draggn_has_no_layout():
    assert layout_for(Architecture.H_DRAGGN, 4) is None


def _random_network(arch: Architecture, config, vocab: int, head_sizes, seed: int):
    torch.manual_seed(seed)
    network = build_network(arch, config, vocab, head_sizes)
    with torch.no_grad():  # larger than the initialisation, so the gates saturate too
        for parameter in network.parameters():
            parameter.mul_(3.0)
    return network.eval()


def _reader(arch, network, head_sizes) -> LayoutNetwork:
    layout = layout_for(arch, len(head_sizes))
    assert layout is not None
    weights = {k: v.detach().numpy() for k, v in network.state_dict().items()}
    return LayoutNetwork(layout, weights)


texts = st.lists(st.lists(st.integers(1, 19), min_size=0, max_size=9), min_size=1, max_size=6)


@settings(max_examples=60, deadline=None)
@given(
    arch=st.sampled_from(LAYOUT_ARCHS), embedding=sizes, hidden=sizes, head=sizes,
    heads=st.lists(st.integers(1, 7), min_size=1, max_size=4), id_lists=texts,
    mc_samples=st.sampled_from([0, 1, 5]), dropout=st.sampled_from([0.0, 0.3, 0.5]),
    temperature=st.sampled_from([1.0, 0.7, 2.5]), seed=st.integers(0, 2**16),
)  # fmt: skip
def test_the_numpy_reader_scores_as_the_pytorch_network(
    arch, embedding, hidden, head, heads, id_lists, mc_samples, dropout, temperature, seed
):
    config = _config(
        arch, embedding, hidden, head, mc_samples=mc_samples, dropout=dropout,
        temperature=temperature,
    )  # fmt: skip
    head_sizes = _head_sizes(arch, heads)
    network = _random_network(arch, config, 20, head_sizes, seed)
    inputs = network_input(arch, id_lists, [["w"] * len(ids) for ids in id_lists])
    with torch.inference_mode():
        reference = torch_decoding_logits(network, inputs, config)
    fast = numpy_decoding_logits(_reader(arch, network, head_sizes), id_lists, config)
    assert len(fast) == len(reference)
    for mine, theirs in zip(fast, reference, strict=True):
        assert mine.shape == tuple(theirs.shape)
        np.testing.assert_allclose(mine, theirs.numpy(), rtol=TOLERANCE, atol=TOLERANCE)


@settings(max_examples=30, deadline=None)
@given(
    encoders=st.integers(1, 2), heads=st.integers(1, 4), embedding=sizes, head=sizes,
    dropout=st.sampled_from([0.0, 0.2, 0.5, 0.9]), samples=st.integers(1, 8),
    short=st.integers(1, 6), extra=st.integers(0, 6),
)  # fmt: skip
def test_dropout_masks_are_seeded_per_position(
    encoders, heads, embedding, head, dropout, samples, short, extra
):
    """A token's masks do not depend on the text's length; values are 0 or 1 / keep."""
    arch = Architecture.I_DRAGGN if encoders == 2 else Architecture.J_DRAGGN
    layout = layout_for(arch, heads)
    assert layout is not None
    small = dropout_masks(layout, embedding, head, dropout, samples, short)
    large = dropout_masks(layout, embedding, head, dropout, samples, short + extra)
    again = dropout_masks(layout, embedding, head, dropout, samples, short)
    for mask_small, mask_large, mask_again in zip(
        small.embedding, large.embedding, again.embedding, strict=True
    ):
        assert mask_small.shape == (samples, short, embedding)
        np.testing.assert_array_equal(mask_small, mask_large[:, :short])
        np.testing.assert_array_equal(mask_small, mask_again)
    for mask_small, mask_large in zip(small.heads, large.heads, strict=True):
        assert mask_small.shape == (samples, head)
        np.testing.assert_array_equal(mask_small, mask_large)
    values = np.unique(np.concatenate([m.ravel() for m in (*small.embedding, *small.heads)]))
    assert set(values.tolist()) <= {0.0, np.float32(1.0 / (1.0 - dropout))}


def test_masks_keep_about_the_keep_probability():
    layout = layout_for(Architecture.I_DRAGGN, 4)
    assert layout is not None
    masks = dropout_masks(layout, 40, 48, 0.5, 16, 50)
    kept = np.mean([float((m > 0).mean()) for m in (*masks.embedding, *masks.heads)])
    assert 0.47 < kept < 0.53
    assert not np.array_equal(masks.embedding[0], masks.embedding[1])  # streams of their own


@pytest.mark.parametrize("arch", ["single-rnn", "j-draggn", "i-draggn"])
@pytest.mark.parametrize("mc_samples", [0, 8])
def test_a_loaded_model_predicts_as_its_pytorch_network(trained, tmp_path, arch, mc_samples):
    model, original = trained[arch], trained[arch].config
    model.config = replace(original, mc_samples=mc_samples)
    try:
        model.save(tmp_path / "model")
    finally:
        model.config = original
    loaded = load_model(tmp_path / "model")
    texts = ["go up three steps", "take the basket to the green room", "go to the red room"]
    fast = loaded.predict(texts)
    tokens = [loaded.tokens(text) for text in texts]
    with torch.inference_mode():
        inputs = network_input(loaded.arch, [loaded.vocabulary.encode(t) for t in tokens], tokens)
        scores = torch_decoding_logits(loaded.network, inputs, loaded.config)
    reference = loaded.space.decode(scores, Allowed())
    for mine, theirs in zip(fast, reference, strict=True):
        assert mine.task == theirs.task
        assert mine.confidence == pytest.approx(theirs.confidence, abs=1e-5)
        assert [a.task for a in mine.alternatives] == [a.task for a in theirs.alternatives]


def test_a_model_trained_in_process_reads_its_current_weights(trained):
    """The NumPy reader of a model that holds a PyTorch network follows its weights."""
    model: GroundingModel = trained["j-draggn"]
    before = model.predict(["go up three steps"])[0]
    saved = {k: v.clone() for k, v in model.network.state_dict().items()}
    try:
        with torch.no_grad():
            for parameter in model.network.parameters():
                parameter.zero_()
        after = model.predict(["go up three steps"])[0]
    finally:
        model.network.load_state_dict(saved)
    assert after.unit_probability < before.unit_probability
    assert after.unit_probability == pytest.approx(1 / len(model.space.units), abs=1e-6)


GROUND_WITHOUT_TORCH = """
import json, sys
from draggn.pipeline import Predictor
from draggn.world import classic_state
predictor = Predictor.from_directory(sys.argv[1])
result = predictor.run("take the basket to the green room", classic_state())
print(json.dumps({"steps": len(result.steps), "torch": "torch" in sys.modules}))
"""


def test_the_predictor_runs_a_command_without_importing_pytorch(trained, tmp_path: Path):
    trained["i-draggn"].save(tmp_path / "model")
    done = subprocess.run(
        [sys.executable, "-c", GROUND_WITHOUT_TORCH, str(tmp_path / "model")],
        capture_output=True, text=True, check=True, timeout=120,
    )  # fmt: skip
    report = json.loads(done.stdout.strip().splitlines()[-1])
    assert report["steps"] >= 1  # the command was grounded by the model
    assert report["torch"] is False
