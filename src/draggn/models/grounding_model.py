"""A trained grounding model: architecture, config, vocabulary, output space and weights.

This is the object the rest of draggn uses: :meth:`GroundingModel.predict` turns command
texts into :class:`~draggn.models.outputs.Prediction` values, :meth:`save` writes a model
directory and :func:`draggn.models.storage.load_model` reads one back.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np

from draggn.errors import GroundingError
from draggn.language.schema import Task, UnitKind
from draggn.language.tokenize import Vocabulary
from draggn.models import inference
from draggn.models.calibration import scaled_confidence
from draggn.models.config import Architecture, GroundingConfig
from draggn.models.layouts import layout_for
from draggn.models.outputs import NO_LIMIT, Allowed, OutputSpace, Prediction

if TYPE_CHECKING:
    from torch import nn

    from draggn.models.network import NetworkInput

#: texts per forward pass when predicting (bounds memory on long inputs)
PREDICT_BATCH = 512
#: tokenised texts -> every head's (B, V) scores for decoding (NumPy arrays or tensors)
Scores = Callable[[Sequence[Sequence[str]]], Sequence[Any]]


class GroundingModel:
    """Everything needed to ground text: built by training or by loading a directory.

    The weights live in one of two forms. Training hands over a PyTorch ``network``; loading
    a model directory hands over the ``weights`` as NumPy arrays, and the PyTorch network is
    built from them only when something asks for :attr:`network` (fine-tuning, H-DRAGGN).
    A model with a layout (Single-RNN, J-, I-DRAGGN) grounds through the NumPy forward pass
    of :mod:`draggn.models.inference` either way, so grounding a command never needs
    PyTorch. Without either, a freshly initialised network is built.
    """

    def __init__(
        self,
        arch: Architecture,
        config: GroundingConfig,
        vocabulary: Vocabulary,
        space: OutputSpace,
        network: nn.Module | None = None,
        metrics: dict[str, Any] | None = None,
        *,
        weights: Mapping[str, np.ndarray] | None = None,
    ):
        self.arch = arch
        self.config = config
        self.vocabulary = vocabulary
        self.space = space
        self.metrics: dict[str, Any] = metrics if metrics is not None else {}
        self._network = network
        self._weights = weights
        self._reader: inference.LayoutNetwork | None = None
        self._reader_version: tuple[tuple[int, int], ...] = ()
        if network is None and weights is None:
            self._network = self._built_network()

    @property
    def network(self) -> nn.Module:
        """The PyTorch network (built from the loaded weights on first use)."""
        if self._network is None:
            import torch

            network = self._built_network()
            network.load_state_dict(
                {k: torch.from_numpy(v) for k, v in self.weight_arrays().items()}
            )
            network.eval()
            self._network, self._weights, self._reader = network, None, None
        return self._network

    def _built_network(self) -> nn.Module:
        from draggn.models.network import build_network

        return build_network(self.arch, self.config, len(self.vocabulary), self.space.head_sizes)

    def weight_arrays(self) -> dict[str, np.ndarray]:
        """Every weight by name as a float32 array (the PyTorch network's share its memory)."""
        if self._network is not None:
            return {k: v.detach().numpy() for k, v in self._network.state_dict().items()}
        assert self._weights is not None
        return dict(self._weights)

    def _layout_reader(self) -> inference.LayoutNetwork | None:
        """The NumPy reader of a network with a layout; None for one without (H-DRAGGN) or a
        PyTorch network whose forward pass may differ from its class's (a subclass)."""
        layout = layout_for(self.arch, len(self.space.head_sizes))
        if layout is None:
            return None
        version: tuple[tuple[int, int], ...] = ()  # loaded arrays never change
        if self._network is not None:
            from draggn.models.stacked import can_stack

            if not can_stack(self._network):
                return None
            # training changes the tensors in place (their version counts up) or replaces them
            version = tuple((id(t), t._version) for t in self._network.state_dict().values())
        if self._reader is None or version != self._reader_version:
            self._reader = inference.LayoutNetwork(layout, self.weight_arrays())
            self._reader_version = version
        return self._reader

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
        """The padded batch the PyTorch network reads for tokenised texts (word ids, and
        characters for a network that reads them: those come from the strings, so an unknown
        word keeps its characters)."""
        from draggn.models.network import network_input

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
        scores = self._scores_of()
        for start in range(0, len(order), PREDICT_BATCH):
            chunk = order[start : start + PREDICT_BATCH]
            logits = scores([token_lists[i] for i in chunk])
            for i, prediction in zip(chunk, self.space.decode(logits, limit), strict=True):
                results[i] = self._calibrated(prediction)
        return [r for r in results if r is not None]

    def _calibrated(self, prediction: Prediction) -> Prediction:
        """``prediction`` with goal readings' confidences on the config's log-odds scale
        (:attr:`GroundingConfig.goal_confidence_scale`): its own, and its alternatives'."""
        scale = self.config.goal_confidence_scale
        if scale == 1.0:
            return prediction

        def confidence(task: Task, value: float) -> float:
            goal = task.steps[0].kind is UnitKind.GOAL
            return scaled_confidence(value, scale) if goal else value

        alternatives = tuple(
            replace(a, confidence=confidence(a.task, a.confidence)) for a in prediction.alternatives
        )
        return replace(
            prediction,
            confidence=confidence(prediction.task, prediction.confidence),
            alternatives=alternatives,
        )

    def _scores_of(self) -> Scores:
        """A function from tokenised texts to the per-head scores decoding reads: the NumPy
        reader's for a network with a layout, else the PyTorch network's."""
        reader = self._layout_reader()
        if reader is not None:
            return lambda token_lists: inference.decoding_logits(
                reader, [self.vocabulary.encode(tokens) for tokens in token_lists], self.config
            )
        import torch

        from draggn.models.decoding import decoding_logits, one_thread

        network = self.network
        network.eval()

        def scores(token_lists: Sequence[Sequence[str]]) -> Sequence[Any]:
            with torch.inference_mode(), one_thread():  # tiny networks: one thread is fastest
                return decoding_logits(network, self.network_input(token_lists), self.config)

        return scores

    def save(self, directory: str | os.PathLike[str]) -> None:
        """Write the model directory atomically (see :mod:`draggn.models.storage`)."""
        from draggn.models.storage import save_model

        save_model(self, directory)
