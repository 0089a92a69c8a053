"""Building blocks shared by the three grounding networks (PyTorch modules).

Every network reads word ids through an :class:`Encoder` (embedding, dropout, GRU) and ends in
:class:`FeedForward` heads; :func:`summed_cross_entropy` is the training objective of all of
them (the paper's summed cross-entropy over heads).
"""

from __future__ import annotations

import torch
from torch import Tensor, nn
from torch.nn import functional as F

from draggn.models.layouts import Layout
from draggn.models.outputs import IGNORE


class Dropout(nn.Dropout):
    """``nn.Dropout``, except that a trainer may hand it the mask to use for one step.

    The trainer of :mod:`draggn.models.training` draws every dropout mask of a training step
    itself, from the run's own generator and in the layout the stacked trainer draws them
    (``stacked.draw_member_masks``), so that training the network as written and training it
    stacked are the same computation; Monte Carlo dropout hands it the masks the NumPy reader
    draws (``decoding._layout_masks``). Without a mask (inference, a network the trainer has
    no layout for) this is plain ``nn.Dropout``. A mask is drawn for
    a full batch; a shorter batch uses its first rows. An input the mask does not fit (an
    edited ``forward`` that feeds this module something else) gets plain ``nn.Dropout``.
    """

    def __init__(self, p: float):
        super().__init__(p)
        self.mask: Tensor | None = None

    def forward(self, x: Tensor) -> Tensor:
        mask = self.mask
        if self.training and mask is not None and _fits(mask, x):
            return x * mask[: x.shape[0]]
        return super().forward(x)


def _fits(mask: Tensor, x: Tensor) -> bool:
    return mask.shape[1:] == x.shape[1:] and x.shape[0] <= mask.shape[0]


class Encoder(nn.Module):
    """Embedding + GRU; the GRU state after the last real token represents the text.

    Padding is at the end (id 0), so the GRU output at position ``length - 1`` never saw a pad:
    gathering it is exact and cheaper than packing for these short sequences.
    """

    def __init__(self, vocab_size: int, embedding_size: int, hidden_size: int, dropout: float):
        super().__init__()
        self.embedding = nn.Embedding(vocab_size, embedding_size, padding_idx=0)
        self.dropout = Dropout(dropout)
        self.gru = nn.GRU(embedding_size, hidden_size, batch_first=True)

    def forward(self, tokens: Tensor, lengths: Tensor) -> Tensor:
        x = self.dropout(self.embedding(tokens))  # (B, T, E)
        out, _ = self.gru(x)  # (B, T, H)
        last = (lengths - 1).clamp(min=0)  # (B,)
        return out[torch.arange(out.shape[0]), last]  # (B, H)


class FeedForward(nn.Module):
    """The paper's two-layer ReLU network ending in logits (softmax is applied by the loss)."""

    def __init__(self, in_size: int, hidden_size: int, out_size: int, dropout: float):
        super().__init__()
        self.hidden = nn.Linear(in_size, hidden_size)
        self.dropout = Dropout(dropout)
        self.out = nn.Linear(hidden_size, out_size)

    def forward(self, x: Tensor) -> Tensor:
        return self.out(self.dropout(F.relu(self.hidden(x))))  # (B, out_size)


def layout_of(network: nn.Module) -> Layout | None:
    """``network.layout`` if it has one (Single-RNN, J-, I-DRAGGN), else None (H-DRAGGN)."""
    layout = getattr(network, "layout", None)
    return layout if isinstance(layout, Layout) else None


def layout_modules(network: nn.Module) -> tuple[list[Encoder], list[FeedForward]] | None:
    """The encoders and heads ``network``'s layout names, in its order; None without a
    layout or when a named module is not an :class:`Encoder` / :class:`FeedForward`."""
    layout = layout_of(network)
    if layout is None:
        return None
    encoders = [network.get_submodule(path) for path in layout.encoders]
    heads = [network.get_submodule(path) for path, _ in layout.heads]
    typed_encoders = [e for e in encoders if isinstance(e, Encoder)]
    typed_heads = [h for h in heads if isinstance(h, FeedForward)]
    if len(typed_encoders) != len(encoders) or len(typed_heads) != len(heads):
        return None
    return typed_encoders, typed_heads


def summed_cross_entropy(logits: list[Tensor], targets: Tensor) -> Tensor:
    """Sum over heads of the mean cross-entropy over the examples that head has a label for.

    ``targets`` is (B, heads); :data:`IGNORE` marks a head without a label (a slot the gold
    unit does not use). A head with no labelled example in the batch contributes 0, not NaN.
    """
    total = logits[0].new_zeros(())
    for head, head_logits in enumerate(logits):
        column = targets[:, head]  # (B,)
        summed = F.cross_entropy(head_logits, column, ignore_index=IGNORE, reduction="sum")
        total = total + summed / (column != IGNORE).sum().clamp(min=1)
    return total
