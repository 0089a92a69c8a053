"""Joint DRAGGN (paper section 4.2): one embedding + GRU "DRAGGN core" whose final state feeds
a Callable Unit Network and one Binding Argument Network per slot.

The shared core couples unit and arguments (the joint objective), which helps on goal language
with its overlapping vocabulary and hurts on unseen unit-argument combinations.
"""

from __future__ import annotations

from torch import Tensor, nn

from draggn.models.config import Architecture, JDraggnConfig
from draggn.models.layers import Encoder, FeedForward, summed_cross_entropy
from draggn.models.layouts import layout_for


class JDraggn(nn.Module):
    """``head_sizes`` is ``(number of units, values of slot 1, values of slot 2, ...)``."""

    def __init__(self, config: JDraggnConfig, vocab_size: int, head_sizes: tuple[int, ...]):
        super().__init__()
        c = config
        num_units, *slot_sizes = head_sizes
        self.core = Encoder(vocab_size, c.embedding_size, c.hidden_size, c.dropout)
        self.unit_head = FeedForward(c.hidden_size, c.head_hidden_size, num_units, c.dropout)
        self.argument_heads = nn.ModuleList(
            FeedForward(c.hidden_size, c.head_hidden_size, size, c.dropout) for size in slot_sizes
        )
        self.layout = layout_for(Architecture.J_DRAGGN, len(head_sizes))

    def forward(
        self, tokens: Tensor, lengths: Tensor, targets: Tensor | None = None
    ) -> tuple[list[Tensor], Tensor | None]:
        # tokens (B, T) ids, lengths (B,), targets (B, 1 + slots): unit, then slot values
        core = self.core(tokens, lengths)  # (B, H)
        logits = [self.unit_head(core)]  # [(B, U)]
        logits += [head(core) for head in self.argument_heads]  # + [(B, V_slot)] per slot
        loss = None if targets is None else summed_cross_entropy(logits, targets)
        return logits, loss
