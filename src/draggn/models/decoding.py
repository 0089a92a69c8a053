"""Decoding scores and temperature fitting with PyTorch: training, H-DRAGGN, and the reference.

:func:`decoding_logits` is what decoding reads from a PyTorch network: the logits over the
temperature, or the Monte Carlo dropout average. A model with a layout (Single-RNN, J-,
I-DRAGGN) grounds through the NumPy forward pass of :mod:`draggn.models.inference` instead;
for those networks this module is the reference it is proven equal to, with the same masks
(:func:`~draggn.models.inference.dropout_masks`, handed to the networks' ``Dropout``
modules). H-DRAGGN has no layout and draws its masks from PyTorch's generator.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import torch
from torch import Tensor

from draggn.errors import ModelError
from draggn.models.config import GroundingConfig
from draggn.models.inference import MC_DROPOUT_SEED, dropout_masks
from draggn.models.layers import IGNORE, Dropout, layout_modules, layout_of, summed_cross_entropy
from draggn.models.network import NetworkInput, run_network

#: temperatures searched by :func:`fit_temperature` (log-uniform bounds)
MIN_TEMPERATURE, MAX_TEMPERATURE = 0.05, 20.0
_SEARCH_STEPS = 60
_GOLDEN = (math.sqrt(5) - 1) / 2


def fit_temperature(logits: Sequence[Tensor], targets: Tensor) -> float:
    """The temperature minimising the summed cross-entropy of ``targets`` under ``logits / T``.

    ``logits`` are the heads' (N, V) outputs, ``targets`` (N, heads) with :data:`IGNORE` for a
    head without a label. The loss is unimodal in log T in practice; a golden-section search
    over [:data:`MIN_TEMPERATURE`, :data:`MAX_TEMPERATURE`] finds it deterministically.
    """
    if not (targets != IGNORE).any():
        raise ModelError("fitting a temperature needs at least one labelled example")

    def loss(log_temperature: float) -> float:
        scale = math.exp(-log_temperature)
        return float(summed_cross_entropy([head * scale for head in logits], targets))

    low, high = math.log(MIN_TEMPERATURE), math.log(MAX_TEMPERATURE)
    inner_low, inner_high = high - _GOLDEN * (high - low), low + _GOLDEN * (high - low)
    loss_low, loss_high = loss(inner_low), loss(inner_high)
    for _ in range(_SEARCH_STEPS):
        if loss_low <= loss_high:
            high, inner_high, loss_high = inner_high, inner_low, loss_low
            inner_low = high - _GOLDEN * (high - low)
            loss_low = loss(inner_low)
        else:
            low, inner_low, loss_low = inner_low, inner_high, loss_high
            inner_high = low + _GOLDEN * (high - low)
            loss_high = loss(inner_high)
    return math.exp((low + high) / 2)


def decoding_logits(
    network: torch.nn.Module, inputs: NetworkInput, config: GroundingConfig
) -> list[Tensor]:
    """The per-head scores decoding reads: logits over the temperature, or, with
    ``config.mc_samples``, the log of the softmax averaged over that many dropout masks
    (Monte Carlo dropout, Gal and Ghahramani 2016) of the tempered logits.

    Each text gets its own seeded masks, drawn as if it were alone, so a text's confidence
    does not depend on the batch it came in: for a network with a layout, the masks of
    :func:`~draggn.models.inference.dropout_masks`; for another, PyTorch's generator seeded
    with :data:`~draggn.models.inference.MC_DROPOUT_SEED` (the caller's random state is kept).
    Run it on one thread (:func:`one_thread`), as ``GroundingModel.predict`` does.
    """
    if not config.mc_samples:
        network.eval()
        logits, _ = run_network(network, inputs)
        if config.temperature != 1.0:
            logits = [head / config.temperature for head in logits]
        return logits
    with _dropout_only(network):
        rows = [_mc_row(network, inputs, row, config) for row in range(inputs.tokens.shape[0])]
    return [torch.cat(heads) for heads in zip(*rows, strict=True)]


@contextmanager
def one_thread() -> Iterator[None]:
    """Run torch on one intra-op thread, restoring the caller's count afterwards.

    These networks are tiny: on two cores, waking a second thread for every small matrix
    product made Monte Carlo dropout and decoding 30-50 times slower (90 ms instead of 1.4 ms
    per command, measured with ``benchmarks/bench_pipeline.py``).
    """
    previous = torch.get_num_threads()
    if previous == 1:
        yield
        return
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(previous)


@contextmanager
def _dropout_only(network: torch.nn.Module) -> Iterator[None]:
    """Dropout modules on (cheaper than ``network.train()`` and all that a network in eval
    mode needs for Monte Carlo dropout), and the default generator's state restored after."""
    dropouts = [m for m in network.modules() if isinstance(m, torch.nn.Dropout)]
    saved = torch.get_rng_state()
    try:
        for module in dropouts:
            module.train()
        yield
    finally:
        for module in dropouts:
            module.eval()
        torch.set_rng_state(saved)


def _mc_row(
    network: torch.nn.Module, inputs: NetworkInput, row: int, config: GroundingConfig
) -> list[Tensor]:
    """One text's Monte Carlo dropout scores: [(1, V)] per head."""
    samples, width = config.mc_samples, int(inputs.lengths[row])
    alone = NetworkInput(
        inputs.tokens[row : row + 1, :width].repeat(samples, 1),
        inputs.lengths[row : row + 1].repeat(samples),
        None if inputs.chars is None else inputs.chars[row : row + 1, :width].repeat(samples, 1, 1),
    )
    with _layout_masks(network, config, width):
        logits, _ = run_network(network, alone)
    averaged = []
    for head in logits:  # (S, V)
        mean = torch.softmax(head / config.temperature, dim=-1).mean(dim=0, keepdim=True)
        averaged.append(torch.log(mean.clamp_min(1e-30)))  # (1, V)
    return averaged


@contextmanager
def _layout_masks(network: torch.nn.Module, config: GroundingConfig, width: int) -> Iterator[None]:
    """Hand the network's ``Dropout`` modules the Monte Carlo masks of a text of ``width``
    tokens (the NumPy reader's, see :func:`~draggn.models.inference.dropout_masks`); a
    network without a layout gets PyTorch's generator seeded instead."""
    layout, modules = layout_of(network), layout_modules(network)
    if layout is None or modules is None:
        torch.default_generator.manual_seed(MC_DROPOUT_SEED)
        yield
        return
    masks = dropout_masks(
        layout, config.embedding_size, config.head_hidden_size, config.dropout,
        config.mc_samples, width,
    )  # fmt: skip
    encoders, heads = modules
    given: list[tuple[Dropout, Tensor]] = [
        (encoder.dropout, torch.from_numpy(mask))
        for encoder, mask in zip(encoders, masks.embedding, strict=True)
    ]
    given += [
        (head.dropout, torch.from_numpy(mask))
        for head, mask in zip(heads, masks.heads, strict=True)
    ]
    try:
        for module, mask in given:
            module.mask = mask
        yield
    finally:
        for module, _ in given:
            module.mask = None
