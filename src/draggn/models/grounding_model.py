"""A trained grounding model: architecture, config, vocabulary, output space and weights.

This is the object the rest of draggn uses: :meth:`GroundingModel.predict` turns command
texts into :class:`~draggn.models.outputs.Prediction` values, :meth:`save` writes a model
directory and :func:`draggn.models.storage.load_model` reads one back.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import torch
from torch import nn

from draggn.errors import GroundingError
from draggn.language.schema import UnitKind
from draggn.language.tokenize import Vocabulary
from draggn.models.calibration import decoding_logits, one_thread
from draggn.models.config import Architecture, GroundingConfig
from draggn.models.network import NetworkInput, build_network, network_input
from draggn.models.outputs import NO_LIMIT, Allowed, OutputSpace, Prediction

#: texts per forward pass when predicting (bounds memory on long inputs)
PREDICT_BATCH = 512


class GroundingModel:
    """Everything needed to ground text: built by training or by loading a directory."""

    def __init__(
        self,
        arch: Architecture,
        config: GroundingConfig,
        vocabulary: Vocabulary,
        space: OutputSpace,
        network: nn.Module | None = None,
        metrics: dict[str, Any] | None = None,
    ):
        self.arch = arch
        self.config = config
        self.vocabulary = vocabulary
        self.space = space
        self.network = network or build_network(arch, config, len(vocabulary), space.head_sizes)
        self.metrics: dict[str, Any] = metrics if metrics is not None else {}

    def __repr__(self) -> str:
        return f"GroundingModel({self.arch.value}, vocabulary={len(self.vocabulary)})"

    @property
    def needs_kind(self) -> bool:
        """Whether :meth:`predict` must be told the unit kind of its texts (action or goal)."""
        return self.config.action_characters

    def tokens(self, text: str, kind: UnitKind | None = None) -> list[str]:
        """The tokens the model reads, tokenised as it was trained."""
        return self.config.tokens(text, kind)

    def encode(self, texts: Sequence[str], kind: UnitKind | None = None) -> list[list[int]]:
        return [self.vocabulary.encode(self.tokens(text, kind)) for text in texts]

    def network_input(self, token_lists: Sequence[Sequence[str]]) -> NetworkInput:
        """The padded batch the network reads for tokenised texts (word ids, and characters
        for a network that reads them: those come from the strings, so an unknown word keeps
        its characters)."""
        ids = [self.vocabulary.encode(tokens) for tokens in token_lists]
        return network_input(self.arch, ids, token_lists)

    def predict(
        self,
        texts: Sequence[str],
        *,
        allowed: Allowed | None = None,
        kind: UnitKind | None = None,
        tokens: Sequence[list[str]] | None = None,
    ) -> list[Prediction]:
        """Ground each text to one step: the most probable unit, then its best valid arguments.

        ``allowed`` restricts units and slot values (e.g. :meth:`Allowed.for_state`); an empty
        text is a :class:`~draggn.errors.GroundingError`. ``kind`` says that every text is
        action- or goal-oriented; only a model that :attr:`needs_kind` reads it, and for such
        a model it is required. ``tokens``, the texts already tokenised by :meth:`tokens`,
        saves a caller that needed them anyway from tokenising twice.
        """
        if isinstance(texts, str):
            raise TypeError("predict() takes a list of texts, not one string")
        token_lists = [self.tokens(text, kind) for text in texts] if tokens is None else tokens
        for position, (text, row) in enumerate(zip(texts, token_lists, strict=True)):
            if not row:
                raise GroundingError(f"command {position + 1} ({text!r}) has no words to ground")
        limit = allowed or NO_LIMIT
        # similar lengths together
        order = sorted(range(len(token_lists)), key=lambda i: len(token_lists[i]))
        results: list[Prediction | None] = [None] * len(token_lists)
        self.network.eval()
        with torch.inference_mode(), one_thread():  # tiny networks: one thread is fastest
            for start in range(0, len(order), PREDICT_BATCH):
                chunk = order[start : start + PREDICT_BATCH]
                inputs = self.network_input([token_lists[i] for i in chunk])
                logits = decoding_logits(self.network, inputs, self.config)
                for i, prediction in zip(chunk, self.space.decode(logits, limit), strict=True):
                    results[i] = prediction
        return [r for r in results if r is not None]

    def save(self, directory: str | os.PathLike[str]) -> None:
        """Write the model directory atomically (see :mod:`draggn.models.storage`)."""
        from draggn.models.storage import save_model

        save_model(self, directory)
