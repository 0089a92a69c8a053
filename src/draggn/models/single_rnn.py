"""Single-RNN baseline (Arumugam et al. 2017): one GRU, one softmax over whole tasks.

Its output space is the set of unit-argument pairs seen in training, so it cannot emit a pair
it never saw: the behaviour the paper's "unseen" column measures.
"""

from __future__ import annotations

from torch import Tensor, nn

from draggn.models.config import Architecture, SingleRNNConfig
from draggn.models.layers import Encoder, FeedForward, summed_cross_entropy
from draggn.models.layouts import layout_for


class SingleRNN(nn.Module):
    """``head_sizes`` is ``(number of seen pairs,)``."""

    def __init__(self, config: SingleRNNConfig, vocab_size: int, head_sizes: tuple[int, ...]):
        super().__init__()
        (num_pairs,) = head_sizes
        c = config
        self.encoder = Encoder(vocab_size, c.embedding_size, c.hidden_size, c.dropout)
        self.pair_head = FeedForward(c.hidden_size, c.head_hidden_size, num_pairs, c.dropout)
        self.layout = layout_for(Architecture.SINGLE_RNN, len(head_sizes))

    def forward(
        self, tokens: Tensor, lengths: Tensor, targets: Tensor | None = None
    ) -> tuple[list[Tensor], Tensor | None]:
        # tokens (B, T) ids, lengths (B,), targets (B, 1) pair index
        state = self.encoder(tokens, lengths)  # (B, H)
        logits = [self.pair_head(state)]  # [(B, P)]
        loss = None if targets is None else summed_cross_entropy(logits, targets)
        return logits, loss
