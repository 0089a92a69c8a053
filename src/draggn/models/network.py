"""Which network class each architecture uses, and the tensors they read.

Text becomes ``(tokens, lengths)``: ids padded at the end with :attr:`Vocabulary.PAD`, as
every network's encoder expects. A network whose class sets ``reads_token_characters``
(H-DRAGGN) also reads the characters of each token, ``chars (B, T, C)``, built from the
token strings; :class:`NetworkInput` carries both and :func:`run_network` passes on what the
network reads, so callers need not know which kind they hold.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import torch
from torch import Tensor, nn
from torch.overrides import TorchFunctionMode

from draggn.models.config import Architecture, GroundingConfig
from draggn.models.h_draggn import HDraggn, pad_characters
from draggn.models.i_draggn import IDraggn
from draggn.models.inference import pad_ids
from draggn.models.j_draggn import JDraggn
from draggn.models.single_rnn import SingleRNN

NETWORK_CLASSES: dict[Architecture, type[nn.Module]] = {
    Architecture.SINGLE_RNN: SingleRNN,
    Architecture.J_DRAGGN: JDraggn,
    Architecture.I_DRAGGN: IDraggn,
    Architecture.H_DRAGGN: HDraggn,
}


def build_network(
    arch: Architecture, config: GroundingConfig, vocab_size: int, head_sizes: tuple[int, ...]
) -> nn.Module:
    return NETWORK_CLASSES[arch](config, vocab_size, head_sizes)


def reads_token_characters(arch: Architecture) -> bool:
    """Whether ``arch``'s network needs the characters of each token besides the word ids."""
    return bool(getattr(NETWORK_CLASSES[arch], "reads_token_characters", False))


def pad_batch(id_lists: Sequence[Sequence[int]]) -> tuple[Tensor, Tensor]:
    """Pad id lists into ``(tokens (B, T), lengths (B,))``; an empty list reads one pad
    (:func:`draggn.models.inference.pad_ids`, as tensors)."""
    tokens, lengths = pad_ids(id_lists)
    return torch.from_numpy(tokens), torch.from_numpy(lengths)


@dataclass(frozen=True)
class NetworkInput:
    """A padded batch; ``chars`` only for networks that read token characters."""

    tokens: Tensor  # (B, T) word ids
    lengths: Tensor  # (B,)
    chars: Tensor | None = None  # (B, T, C) character ids


def network_input(
    arch: Architecture, id_lists: Sequence[Sequence[int]], token_lists: Sequence[Sequence[str]]
) -> NetworkInput:
    """The padded batch ``arch``'s network reads for these texts (ids and their tokens)."""
    tokens, lengths = pad_batch(id_lists)
    if not reads_token_characters(arch):
        return NetworkInput(tokens, lengths)
    return NetworkInput(tokens, lengths, pad_characters(token_lists, tokens.shape[1]))


def run_network(
    network: nn.Module, inputs: NetworkInput, targets: Tensor | None = None
) -> tuple[list[Tensor], Tensor | None]:
    """``network(tokens, lengths, targets)``, plus ``chars=`` for a character-reading one."""
    if inputs.chars is None:
        return network(inputs.tokens, inputs.lengths, targets)
    return network(inputs.tokens, inputs.lengths, targets, chars=inputs.chars)


def network_weight_shapes(
    arch: Architecture, config: GroundingConfig, vocab_size: int, head_sizes: tuple[int, ...]
) -> dict[str, tuple[int, ...]]:
    """Every weight's shape in the network ``config`` describes, allocating nothing: the
    network is built on the ``meta`` device, whose tensors have shapes but no storage."""
    with torch.device("meta"), _SkipInitialisation():
        network = build_network(arch, config, vocab_size, head_sizes)
    return {name: tuple(tensor.shape) for name, tensor in network.state_dict().items()}


class _SkipInitialisation(TorchFunctionMode):
    """Turn ``torch.nn.init`` calls into no-ops while a network is built for its shapes.

    Random initialisation of a ``meta`` tensor does no work, but PyTorch routes it through a
    Python decomposition that imports ``torch._dynamo``: 1.7 s of every model load, more than
    the rest of a warm ``draggn run``. The values are never read, so nothing is lost.
    """

    def __torch_function__(self, func, types, args=(), kwargs=None):
        if getattr(func, "__module__", None) == "torch.nn.init":
            return args[0] if args else next(iter((kwargs or {}).values()))
        return func(*args, **(kwargs or {}))
