"""Independent DRAGGN (paper section 4.3): unit and arguments independent given the text.

The text is embedded and encoded twice, by two disjoint embedding matrices and GRUs: one for
the callable unit, one for the binding arguments. Design decision: the argument encoder is
**shared by the slot heads** (steps, agent_room, block_room) and each slot has its own
feed-forward head. The paper has one argument encoder; a slot is a different question about
the same words (a number or a colour), and sharing keeps the model at two GRUs, which matters
for the reproduction's time budget. Units and arguments still share no parameter at all.
"""

from __future__ import annotations

from torch import Tensor, nn

from draggn.models.config import Architecture, IDraggnConfig
from draggn.models.layers import Encoder, FeedForward, summed_cross_entropy
from draggn.models.layouts import layout_for


class IDraggn(nn.Module):
    """``head_sizes`` is ``(number of units, values of slot 1, values of slot 2, ...)``."""

    def __init__(self, config: IDraggnConfig, vocab_size: int, head_sizes: tuple[int, ...]):
        super().__init__()
        c = config
        num_units, *slot_sizes = head_sizes
        self.unit_encoder = Encoder(vocab_size, c.embedding_size, c.hidden_size, c.dropout)
        self.unit_head = FeedForward(c.hidden_size, c.head_hidden_size, num_units, c.dropout)
        self.argument_encoder = Encoder(vocab_size, c.embedding_size, c.hidden_size, c.dropout)
        self.argument_heads = nn.ModuleList(
            FeedForward(c.hidden_size, c.head_hidden_size, size, c.dropout) for size in slot_sizes
        )
        self.layout = layout_for(Architecture.I_DRAGGN, len(head_sizes))

    def forward(
        self, tokens: Tensor, lengths: Tensor, targets: Tensor | None = None
    ) -> tuple[list[Tensor], Tensor | None]:
        # tokens (B, T) ids, lengths (B,), targets (B, 1 + slots): unit, then slot values
        unit_state = self.unit_encoder(tokens, lengths)  # (B, H)
        argument_state = self.argument_encoder(tokens, lengths)  # (B, H)
        logits = [self.unit_head(unit_state)]  # [(B, U)]
        logits += [head(argument_state) for head in self.argument_heads]  # + [(B, V_slot)]
        loss = None if targets is None else summed_cross_entropy(logits, targets)
        return logits, loss
