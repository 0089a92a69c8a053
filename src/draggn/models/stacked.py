"""Several independent copies of one architecture trained as one batched computation.

An opt-in speed-up (``TrainingConfig(stack_seeds=True)``): training runs the networks as
written by default (the plain path of :mod:`draggn.models.training`), and this module must
reproduce them, which ``tests/models/test_stacked_training.py`` checks (same weights to float
precision, same predictions). An edit to ``SingleRNN``, ``JDraggn`` or ``IDraggn``'s forward
pass has to be made here too, or those tests fail; a subclass never stacks
(:func:`can_stack`).

The networks are tiny, so a training step costs Python and dispatch overhead far more than
arithmetic. :class:`StackedNetwork` holds the weights of ``E`` networks of one architecture
stacked on a leading *member* axis and runs them together with batched matrix products
(``baddbmm``), so one step trains all ``E`` for little more than the price of one. I-DRAGGN's
two encoders are stacked the same way, as ``2E`` members of one recurrence.

Each member is exactly the network of ``network.py`` (same parameter names and shapes, GRU
equations as ``torch.nn.GRU``): members never share a number, Adam is element-wise, and the
loss is a sum of per-member losses, so member ``e`` follows the same trajectory as training
it alone. Dropout masks come from each member's own generator, drawn at shapes that depend
only on that member's batch; a run of one member uses this same code, which makes
"seed s alone" and "seed s inside an ensemble" the same computation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import torch
from torch import Tensor, nn
from torch.nn import functional as F

from draggn.errors import ModelError
from draggn.models.i_draggn import IDraggn
from draggn.models.j_draggn import JDraggn
from draggn.models.layers import IGNORE, Layout, layout_modules, layout_of
from draggn.models.single_rnn import SingleRNN


@dataclass
class Masks:
    """Dropout masks (already divided by the keep probability) for one batched step."""

    embedding: Tensor  # (K*E, B, T, D), encoder-major like the stacked encoders
    heads: list[Tensor]  # per head (E, B, hidden)


class StackedNetwork(nn.Module):
    """``E`` networks of one architecture with their weights stacked on dimension 0."""

    def __init__(self, members: Sequence[nn.Module], dropout: float):
        super().__init__()
        first = members[0]
        layout, modules = layout_of(first), layout_modules(first)
        if layout is None or modules is None:
            raise ModelError(f"{type(first).__name__} has no stacked layout")
        self.layout: Layout = layout
        self.count = len(members)
        self.keep = 1.0 - dropout
        self.names = list(first.state_dict())
        states = [m.state_dict() for m in members]
        # One flat parameter holds everything (one tensor for Adam and zero_grad). It is cut
        # into *blocks*: for each encoder weight, the K encoders' stacks side by side, so a
        # block is directly the (K*E, ...) tensor of the stacked recurrence; for each head
        # weight, its (E, ...) stack.
        prefixes = self.layout.encoders
        suffixes = [
            n[len(prefixes[0]) + 1 :] for n in self.names if n.startswith(prefixes[0] + ".")
        ]
        self.block_names: list[tuple[str, ...]] = [
            tuple(f"{prefix}.{suffix}" for prefix in prefixes) for suffix in suffixes
        ]
        in_blocks = {name for block in self.block_names for name in block}
        self.block_names += [(name,) for name in self.names if name not in in_blocks]
        blocks = [
            torch.cat([torch.stack([state[n].detach() for state in states]) for n in block])
            for block in self.block_names
        ]
        self.block_shapes = [tuple(b.shape) for b in blocks]
        self.block_sizes = [b.numel() for b in blocks]
        self.flat = nn.Parameter(torch.cat([b.reshape(-1) for b in blocks]))
        self._block_of = {block[0]: i for i, block in enumerate(self.block_names)}
        self._blocks: list[Tensor] = []
        encoders, heads = modules
        self.vocab_size, self.embedding_size = encoders[0].embedding.weight.shape
        self.hidden_size = encoders[0].gru.hidden_size
        self.head_sizes = [h.hidden.out_features for h in heads]

    def _cut(self) -> None:
        """Views of the flat parameter, one per block (one split: one gradient ``cat``)."""
        pieces = self.flat.split(self.block_sizes)
        self._blocks = [p.view(shape) for p, shape in zip(pieces, self.block_shapes, strict=True)]

    def weight(self, name: str) -> Tensor:
        """A head weight's (E, ...) stack."""
        return self._blocks[self._block_of[name]]

    def _encoder_weight(self, suffix: str) -> Tensor:
        """An encoder weight of all K encoders: (K*E, ...), encoder-major."""
        return self._blocks[self._block_of[f"{self.layout.encoders[0]}.{suffix}"]]

    def member_state(self, member: int) -> dict[str, Tensor]:
        """Member ``member``'s weights under the single network's parameter names."""
        flat = self.flat.detach()
        state: dict[str, Tensor] = {}
        offset = 0
        for block, shape, size in zip(
            self.block_names, self.block_shapes, self.block_sizes, strict=True
        ):
            stacked = flat[offset : offset + size].view(len(block), self.count, *shape[1:])
            for k, name in enumerate(block):
                state[name] = stacked[k, member].clone()
            offset += size
        return state

    def forward(self, tokens: Tensor, lengths: Tensor, masks: Masks | None) -> list[Tensor]:
        # tokens (E, B, T), lengths (E, B) -> per head logits (E, B, V_head)
        self._cut()
        members, batch, _ = tokens.shape
        encoders = len(self.layout.encoders)
        stacked = encoders * members
        vocab, dim = self.vocab_size, self.embedding_size
        table = self._encoder_weight("embedding.weight").reshape(stacked * vocab, dim)
        offsets = (torch.arange(stacked) * vocab).view(stacked, 1, 1)
        ids = (tokens.repeat(encoders, 1, 1) if encoders > 1 else tokens) + offsets
        x = F.embedding(ids, table)  # (K*E, B, T, D)
        if masks is not None:
            x = x * masks.embedding
        state = self._gru(x, lengths.repeat(encoders, 1) if encoders > 1 else lengths)
        state = state.view(encoders, members, batch, self.hidden_size)  # (K, E, B, H)
        logits = []
        for i, (path, source) in enumerate(self.layout.heads):
            w1 = self.weight(f"{path}.hidden.weight").transpose(1, 2)  # (E, H, hidden)
            b1 = self.weight(f"{path}.hidden.bias").unsqueeze(1)  # (E, 1, hidden)
            hidden = torch.relu(torch.baddbmm(b1, state[source], w1))  # (E, B, hidden)
            if masks is not None:
                hidden = hidden * masks.heads[i]
            w2 = self.weight(f"{path}.out.weight").transpose(1, 2)  # (E, hidden, V)
            b2 = self.weight(f"{path}.out.bias").unsqueeze(1)
            logits.append(torch.baddbmm(b2, hidden, w2))  # (E, B, V)
        return logits

    def _gru(self, x: Tensor, lengths: Tensor) -> Tensor:
        """``torch.nn.GRU`` equations (gates r, z, n), batched over stacked members."""
        stacked, batch, width, dim = x.shape
        hidden = self.hidden_size
        w_ih = self._encoder_weight("gru.weight_ih_l0").transpose(1, 2)  # (S, D, 3H)
        w_hh = self._encoder_weight("gru.weight_hh_l0").transpose(1, 2)  # (S, H, 3H)
        b_ih = self._encoder_weight("gru.bias_ih_l0").unsqueeze(1)  # (S, 1, 3H)
        b_hh = self._encoder_weight("gru.bias_hh_l0").unsqueeze(1)
        gi = torch.baddbmm(b_ih, x.reshape(stacked, batch * width, dim), w_ih)  # (S, B*T, 3H)
        gi = gi.view(stacked, batch, width, 3 * hidden).permute(2, 0, 1, 3)  # (T, S, B, 3H)
        # split and unbind once (each has one cheap backward); indexing gi[t] or slicing per
        # step would allocate a full-size gradient buffer every time
        splits = [2 * hidden, hidden]
        gi_rz_all, gi_n_all = gi.split(splits, dim=-1)
        gi_rz = gi_rz_all.unbind(0)  # T x (S, B, 2H)
        gi_n = gi_n_all.unbind(0)  # T x (S, B, H)
        h = x.new_zeros(stacked, batch, hidden)
        outputs = []
        for t in range(width):
            gh_rz, gh_n = torch.baddbmm(b_hh, h, w_hh).split(splits, dim=-1)  # (S, B, 2H | H)
            r, z = torch.sigmoid(gi_rz[t] + gh_rz).chunk(2, dim=-1)
            n = torch.tanh(torch.addcmul(gi_n[t], r, gh_n))  # tanh(gi_n + r * gh_n)
            h = torch.lerp(n, h, z)  # n + z * (h - n) = (1 - z) * n + z * h
            outputs.append(h)
        out = torch.stack(outputs, dim=2)  # (S, B, T, H)
        last = (lengths - 1).clamp(min=0).view(stacked, batch, 1, 1).expand(-1, -1, 1, hidden)
        return out.gather(2, last).squeeze(2)  # (S, B, H)

    def draw_masks(
        self, generators: Sequence[torch.Generator], batch: int, widths: Sequence[int], width: int
    ) -> Masks | None:
        """One draw per member, shaped by that member's own batch width only."""
        if self.keep >= 1.0:
            return None
        shape = MaskShape(len(self.layout.encoders), batch, self.embedding_size, self.head_sizes)
        embeddings, heads = [], []
        for generator, own in zip(generators, widths, strict=True):
            embedding, head = draw_member_masks(generator, self.keep, shape, own)
            embeddings.append(F.pad(embedding, (0, 0, 0, width - own)))
            heads.append(head)
        scale = 1.0 / self.keep
        stacked = torch.stack(embeddings, dim=1)  # (K, E, B, T, D), encoder-major
        embedding_mask = stacked.view(-1, batch, width, self.embedding_size) * scale
        head_mask = torch.stack(heads) * scale  # (E, B, sum hidden)
        return Masks(embedding_mask, list(head_mask.split(self.head_sizes, dim=-1)))


@dataclass(frozen=True)
class MaskShape:
    """What one member's dropout masks of a step cover: ``encoders`` embedding outputs of
    ``(batch, width, embedding_size)`` and the hidden layers of heads of ``head_sizes``."""

    encoders: int
    batch: int
    embedding_size: int
    head_sizes: list[int]


def draw_member_masks(
    generator: torch.Generator, keep: float, shape: MaskShape, width: int
) -> tuple[Tensor, Tensor]:
    """One member's boolean keep-masks for one step, drawn from its own generator.

    ``(embedding (encoders, batch, width, dim), heads (batch, sum of head sizes))``, in one
    uniform draw (uniform < keep is the Bernoulli draw, several times faster than
    ``bernoulli_``). The stacked trainer and the plain one both draw through here, which is
    what makes the two paths see the same masks; their shapes depend on this member's batch
    width only, never on the other members'.
    """
    n_embedding = shape.encoders * shape.batch * width * shape.embedding_size
    n_heads = shape.batch * sum(shape.head_sizes)
    flat = torch.rand(n_embedding + n_heads, generator=generator) < keep
    embedding = flat[:n_embedding].view(shape.encoders, shape.batch, width, shape.embedding_size)
    return embedding, flat[n_embedding:].view(shape.batch, -1)


def stacked_loss(logits: list[Tensor], targets: Tensor) -> Tensor:
    """Per-member summed cross-entropy (E,), each head averaged over its labelled rows.

    Equal, member by member, to :func:`~draggn.models.layers.summed_cross_entropy`.
    """
    members, batch = targets.shape[:2]
    total = logits[0].new_zeros(members)
    for head, head_logits in enumerate(logits):
        column = targets[..., head]  # (E, B)
        flat = F.cross_entropy(
            head_logits.reshape(members * batch, -1), column.reshape(-1),
            ignore_index=IGNORE, reduction="none",
        ).view(members, batch)  # fmt: skip
        total = total + flat.sum(dim=1) / (column != IGNORE).sum(dim=1).clamp(min=1)
    return total


def stacked_exact_matches(logits: list[Tensor], targets: Tensor) -> Tensor:
    """Per member, how many real rows have every labelled head right (E,)."""
    real = targets[..., 0] != IGNORE  # padding rows have no label at all
    ok = real.clone()
    for head, head_logits in enumerate(logits):
        column = targets[..., head]
        ok &= (head_logits.argmax(dim=-1) == column) | (column == IGNORE)
    return ok.sum(dim=1)


def can_stack(network: nn.Module) -> bool:
    """Whether ``network`` is exactly a class whose forward pass :class:`StackedNetwork`
    reproduces. A subclass may have changed ``forward``, and H-DRAGGN has no stacked layout:
    both train on the plain path."""
    return type(network) in _STACKABLE


_STACKABLE: tuple[type[nn.Module], ...] = (SingleRNN, JDraggn, IDraggn)
