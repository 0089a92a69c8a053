"""Single-RNN, J- and I-DRAGGN read in NumPy: how a model grounds commands without PyTorch.

A warm ``draggn run`` spent nine tenths of its time importing PyTorch (1.9 of 2.2 s) to run
networks of a few thousand weights, and a command's Monte Carlo dropout cost more in
PyTorch's per-call overhead than in arithmetic. The paper's networks are only embeddings,
one-layer GRUs and two-layer ReLU heads (:mod:`draggn.models.layouts`), so this module runs
them from the weight arrays themselves; :meth:`GroundingModel.predict` uses it for every
model with a layout, in evaluation as in the predictor, and PyTorch is imported only to
train, or for H-DRAGGN.

The PyTorch modules stay the reference: ``tests/models/test_inference.py`` proves this
forward pass equal to theirs (to float precision, same predictions), with and without the
Monte Carlo masks, which both draw from :func:`dropout_masks`.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cache, lru_cache

import numpy as np
from threadpoolctl import ThreadpoolController

from draggn.errors import ModelError
from draggn.models.config import GroundingConfig
from draggn.models.layouts import ENCODER_WEIGHTS, HEAD_WEIGHTS, Layout

#: the seed of the Monte Carlo dropout masks: the same text always gets the same confidence
MC_DROPOUT_SEED = 0
Array = np.ndarray


@dataclass(frozen=True)
class DropoutMasks:
    """One text's Monte Carlo dropout masks, already divided by the keep probability."""

    embedding: Array  # (K, S, T, E): encoder k's masks are embedding[k]
    heads: tuple[Array, ...]  # per head (S, hidden)


def dropout_masks(
    layout: Layout, embedding_size: int, head_hidden_size: int, dropout: float,
    samples: int, width: int, seed: int = MC_DROPOUT_SEED,
) -> DropoutMasks:  # fmt: skip
    """The masks of ``samples`` passes over a text of ``width`` tokens.

    Every encoder and head draws from a stream of its own (seeded by ``seed`` and its
    index), position by position, so a token's masks do not depend on how long the text is
    or on the other modules.
    """
    keep = 1.0 - dropout
    embedding = np.stack(
        [
            _keep_mask([seed, k], (width, samples, embedding_size), keep).transpose(1, 0, 2)
            for k in range(len(layout.encoders))
        ]
    )
    first_head = len(layout.encoders)
    heads = tuple(
        _keep_mask([seed, first_head + h], (samples, head_hidden_size), keep)
        for h in range(len(layout.heads))
    )
    return DropoutMasks(embedding, heads)


def _keep_mask(seed: list[int], shape: tuple[int, ...], keep: float) -> Array:
    if keep >= 1.0:
        return np.ones(shape, dtype=np.float32)
    draws = np.random.default_rng(seed).random(shape, dtype=np.float32)
    return (draws < keep).astype(np.float32) / np.float32(keep)


@dataclass(frozen=True)
class _Encoders:
    """The network's encoders (embedding + one-layer GRU each, ``torch.nn.GRU``'s equations,
    gates in r, z, n order) run as one recurrence: a time step is one batched matrix product
    for all of them, as the networks are small enough that a step's cost is the calls.

    Two rewrites save work in every step: the reset and update gates' hidden biases are added
    to their input projections once (equal in exact arithmetic, not bit for bit), and their
    weights and biases are halved (exact in binary floating point), so that ``sigmoid(x) =
    0.5 + 0.5 * tanh(x / 2)`` needs no scaling of its own.
    """

    embeddings: Array  # (K, V, E)
    weight_ih: Array  # (K, E, 3H), transposed for x @ W; r and z columns halved
    weight_hh: Array  # (K, H, 3H); r and z columns halved
    bias_i: Array  # (K, 1, 1, 3H): both biases of r and z (halved), the input bias of n
    bias_hn: Array  # (K, 1, H): the hidden bias of n, which the reset gate scales

    def final_states(self, tokens: Array, lengths: Array, masks: Array | None) -> Array:
        """Each encoder's GRU state after each text's last real token: (K, B, H)."""
        x = self.embeddings[:, tokens]  # (K, B, T, E)
        if masks is not None:  # (K, B, T, E)
            x = x * masks
        count, batch, width, size = x.shape
        hidden = self.weight_hh.shape[1]
        gi = np.matmul(x.reshape(count, batch * width, size), self.weight_ih)
        gi = gi.reshape(count, batch, width, 3 * hidden) + self.bias_i  # (K, B, T, 3H)
        h = np.zeros((count, batch, hidden), dtype=np.float32)
        final = h
        last = lengths - 1
        ragged = bool((last != width - 1).any())  # else the final state is h at the end
        for t in range(width):
            gh = np.matmul(h, self.weight_hh)  # (K, B, 3H)
            step = gi[:, :, t]
            rz = np.tanh(step[..., : 2 * hidden] + gh[..., : 2 * hidden])
            rz *= 0.5
            rz += 0.5  # sigmoid of the unhalved pre-activation
            r, z = rz[..., :hidden], rz[..., hidden:]
            n = np.tanh(step[..., 2 * hidden :] + r * (gh[..., 2 * hidden :] + self.bias_hn))
            h = n + z * (h - n)  # (1 - z) * n + z * h
            if ragged:
                final = np.where((last == t)[None, :, None], h, final)
        return final if ragged else h


@dataclass(frozen=True)
class _Heads:
    """The two-layer ReLU heads that read one encoder, run as two matrix products: their
    hidden layers side by side, their output layers as one block-diagonal matrix."""

    source: int  # the encoder they read
    members: tuple[int, ...]  # their positions among the network's heads
    hidden_weight: Array  # (H, n * F)
    hidden_bias: Array  # (n * F,)
    out_weight: Array  # (n * F, sum of V), block-diagonal
    out_bias: Array  # (sum of V,)
    splits: tuple[int, ...]  # where one head's logits end and the next one's begin

    def logits(self, state: Array, mask: Array | None) -> list[Array]:
        hidden = np.maximum(state @ self.hidden_weight + self.hidden_bias, 0)
        if mask is not None:  # (B, n * F)
            hidden = hidden * mask
        return np.split(hidden @ self.out_weight + self.out_bias, self.splits, axis=1)


class LayoutNetwork:
    """A network with a :class:`Layout`, run from its weights (names as in its state dict)."""

    def __init__(self, layout: Layout, weights: Mapping[str, Array]):
        self.layout = layout
        self.encoders = _encoders(weights, layout.encoders)
        self.head_groups = [
            _heads(weights, layout, source, members) for source, members in _groups(layout)
        ]
        self.embedding_size = self.encoders.embeddings.shape[2]
        self.head_hidden_size = _weight(weights, f"{layout.heads[0][0]}.hidden.bias").shape[0]

    def logits(
        self, tokens: Array, lengths: Array, masks: _GroupedMasks | None = None
    ) -> list[Array]:
        """Every head's logits for padded ``tokens`` (B, T) of ``lengths`` (B,); ``masks``
        (from :meth:`masks`, B = the samples) turn dropout on."""
        states = self.encoders.final_states(
            tokens, lengths, None if masks is None else masks.embedding
        )
        logits: list[Array] = [np.empty(0)] * len(self.layout.heads)
        for g, group in enumerate(self.head_groups):
            mask = None if masks is None else masks.groups[g]
            for position, head_logits in zip(
                group.members, group.logits(states[group.source], mask), strict=True
            ):
                logits[position] = head_logits
        return logits

    def masks(self, dropout: float, samples: int, width: int) -> _GroupedMasks:
        """The Monte Carlo masks of a text of ``width`` tokens (see :func:`dropout_masks`),
        the heads' side by side as their groups read them."""
        return _grouped_masks(
            self.layout, self.embedding_size, self.head_hidden_size, dropout, samples, width,
            MC_DROPOUT_SEED,
        )  # fmt: skip


def _groups(layout: Layout) -> list[tuple[int, tuple[int, ...]]]:
    """Each encoder that heads read, with the positions of the heads that read it."""
    sources = sorted({source for _, source in layout.heads})
    return [
        (source, tuple(i for i, (_, s) in enumerate(layout.heads) if s == source))
        for source in sources
    ]


@dataclass(frozen=True)
class _GroupedMasks:
    """:class:`DropoutMasks` as the reader applies them: per head group, side by side."""

    embedding: Array  # (K, S, T, E)
    groups: tuple[Array, ...]  # per head group (S, n * F)


@lru_cache(maxsize=256)
def _grouped_masks(
    layout: Layout, embedding_size: int, head_hidden_size: int, dropout: float,
    samples: int, width: int, seed: int,
) -> _GroupedMasks:  # fmt: skip
    masks = dropout_masks(layout, embedding_size, head_hidden_size, dropout, samples, width, seed)
    groups = tuple(
        np.concatenate([masks.heads[h] for h in members], axis=1) for _, members in _groups(layout)
    )
    return _GroupedMasks(masks.embedding, groups)


def _weight(weights: Mapping[str, Array], name: str) -> Array:
    try:
        return np.ascontiguousarray(weights[name], dtype=np.float32)
    except KeyError:
        raise ModelError(f"the network's weights lack {name}") from None


def _encoders(weights: Mapping[str, Array], paths: Sequence[str]) -> _Encoders:
    parts = [[_weight(weights, f"{path}.{n}") for n in ENCODER_WEIGHTS] for path in paths]
    embedding, w_ih, w_hh, b_ih, b_hh = (np.stack(column) for column in zip(*parts, strict=True))
    gates = 2 * w_hh.shape[2]  # the r and z rows of (K, 3H, ...) weights
    half = np.ones(w_ih.shape[1], dtype=np.float32)
    half[:gates] = 0.5
    bias_i = b_ih.copy()
    bias_i[:, :gates] += b_hh[:, :gates]
    return _Encoders(
        embedding,
        np.ascontiguousarray((w_ih * half[None, :, None]).transpose(0, 2, 1)),
        np.ascontiguousarray((w_hh * half[None, :, None]).transpose(0, 2, 1)),
        (bias_i * half)[:, None, None, :],
        b_hh[:, None, gates:],
    )


def _heads(
    weights: Mapping[str, Array], layout: Layout, source: int, members: tuple[int, ...]
) -> _Heads:
    parts = [[_weight(weights, f"{layout.heads[h][0]}.{n}") for n in HEAD_WEIGHTS] for h in members]
    hidden_w, hidden_b, out_w, out_b = (list(column) for column in zip(*parts, strict=True))
    sizes = [w.shape[0] for w in out_w]
    block = np.zeros((sum(w.shape[1] for w in out_w), sum(sizes)), dtype=np.float32)
    row = column = 0
    for w in out_w:  # (V, F) each
        block[row : row + w.shape[1], column : column + w.shape[0]] = w.T
        row, column = row + w.shape[1], column + w.shape[0]
    return _Heads(
        source,
        members,
        np.ascontiguousarray(np.concatenate(hidden_w).T),
        np.concatenate(hidden_b),
        block,
        np.concatenate(out_b),
        tuple(int(x) for x in np.cumsum(sizes)[:-1]),
    )


def pad_ids(id_lists: Sequence[Sequence[int]]) -> tuple[Array, Array]:
    """``(tokens (B, T), lengths (B,))`` padded at the end with 0 (``Vocabulary.PAD``); an
    empty list reads one pad."""
    lengths = np.array([max(1, len(ids)) for ids in id_lists], dtype=np.int64)
    tokens = np.zeros((len(id_lists), int(lengths.max(initial=1))), dtype=np.int64)
    for row, ids in enumerate(id_lists):
        tokens[row, : len(ids)] = ids
    return tokens, lengths


def decoding_logits(
    network: LayoutNetwork, id_lists: Sequence[Sequence[int]], config: GroundingConfig
) -> list[Array]:
    """The per-head scores decoding reads: logits over ``config.temperature``, or, with
    ``config.mc_samples``, the log of the softmax of the tempered logits averaged over that
    many dropout masks (Monte Carlo dropout, Gal and Ghahramani 2016), each text alone."""
    with one_blas_thread():
        return _decoding_logits(network, id_lists, config)


def _decoding_logits(
    network: LayoutNetwork, id_lists: Sequence[Sequence[int]], config: GroundingConfig
) -> list[Array]:
    if not config.mc_samples:
        tokens, lengths = pad_ids(id_lists)
        logits = network.logits(tokens, lengths)
        return [head / np.float32(config.temperature) for head in logits]
    rows = [_mc_row(network, ids, config) for ids in id_lists]
    return [np.concatenate(heads) for heads in zip(*rows, strict=True)]


@contextmanager
def one_blas_thread() -> Iterator[None]:
    """NumPy's matrix products on one BLAS thread while the block runs.

    These matrices are tiny: on two cores, waking a second BLAS thread for each of a
    command's few hundred products made grounding it with 64 Monte Carlo masks take 7.2 ms
    instead of 3.1 (measured on 2026-12-18, machine under load), as it did for PyTorch's
    threads (``decoding.one_thread``). Limiting costs about 10 microseconds.
    """
    with _blas_threads().limit(limits=1, user_api="blas"):
        yield


@cache
def _blas_threads() -> ThreadpoolController:
    return ThreadpoolController()


def _mc_row(network: LayoutNetwork, ids: Sequence[int], config: GroundingConfig) -> list[Array]:
    """One text's Monte Carlo dropout scores: [(1, V)] per head."""
    samples = config.mc_samples
    tokens, lengths = pad_ids([ids])
    masks = network.masks(config.dropout, samples, tokens.shape[1])
    logits = network.logits(np.repeat(tokens, samples, axis=0), np.repeat(lengths, samples), masks)
    return [_log_mean_softmax(head / np.float32(config.temperature)) for head in logits]


def _log_mean_softmax(logits: Array) -> Array:
    """log of the softmax of (S, V) logits averaged over S: (1, V)."""
    shifted = np.exp(logits - logits.max(axis=1, keepdims=True))
    mean = (shifted / shifted.sum(axis=1, keepdims=True)).mean(axis=0, keepdims=True)
    return np.log(np.maximum(mean, np.float32(1e-30)))
