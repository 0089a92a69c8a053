"""Which network class each architecture uses, and the tensors they read.

Text becomes ``(tokens, lengths)``: ids padded at the end with :attr:`Vocabulary.PAD`, as
every network's encoder expects.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import Tensor, nn

from draggn.models.config import Architecture, GroundingConfig
from draggn.models.i_draggn import IDraggn
from draggn.models.j_draggn import JDraggn
from draggn.models.single_rnn import SingleRNN

NETWORK_CLASSES: dict[Architecture, type[nn.Module]] = {
    Architecture.SINGLE_RNN: SingleRNN,
    Architecture.J_DRAGGN: JDraggn,
    Architecture.I_DRAGGN: IDraggn,
}


def build_network(
    arch: Architecture, config: GroundingConfig, vocab_size: int, head_sizes: tuple[int, ...]
) -> nn.Module:
    return NETWORK_CLASSES[arch](config, vocab_size, head_sizes)


def pad_batch(id_lists: Sequence[Sequence[int]]) -> tuple[Tensor, Tensor]:
    """Pad id lists into ``(tokens (B, T), lengths (B,))``; an empty list reads one pad."""
    lengths = [max(1, len(ids)) for ids in id_lists]
    width = max(lengths, default=1)
    rows = [list(ids) + [0] * (width - len(ids)) for ids in id_lists]
    return torch.tensor(rows, dtype=torch.long), torch.tensor(lengths, dtype=torch.long)
