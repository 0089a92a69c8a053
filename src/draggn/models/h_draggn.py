"""Hybrid DRAGGN (not in the paper): word + character features, attention pooling per head.

The paper's models read each word through one embedding and keep the GRU state after the
last word. H-DRAGGN changes three things, read top to bottom below:

1. **Characters.** Every token is read twice: its word embedding, and features of its
   characters (a small CNN with max-pooling over the token's characters), concatenated.
   A typo ("gren") or an unseen spelling is unknown to the word vocabulary, but its
   characters still look like the word's. Character ids come from the token *strings*
   through a fixed character set (:data:`CHARSET`, so no extra file in the model
   directory), never from the word vocabulary: an out-of-vocabulary token keeps them.
2. **Bidirectional GRU encoders**; padding never reaches a real position in either
   direction. Like I-DRAGGN, the unit and the arguments have an encoder each
   (``shared_encoder`` merges them); both read the same token features.
3. **Attention pooling per head.** The unit head and every argument-slot head score the
   encoder states with a learned query of their own and read their weighted mean, so the
   ``steps`` head can look at the count and the ``block_room`` head at the colour after
   "basket", whatever else the sentence says.

The output space is the factored one of J- and I-DRAGGN (unit head + one head per slot,
decoded by :meth:`~draggn.models.outputs.FactoredSpace.decode`); the loss is the same summed
cross-entropy. There is no stacked (batched-seeds) layout: training runs this module's own
``forward`` (the plain path of ``training.py``).
"""

from __future__ import annotations

import string
from collections.abc import Sequence
from typing import ClassVar

import torch
from torch import Tensor, nn

from draggn.errors import ModelError
from draggn.models.config import GroundingConfig, HDraggnConfig
from draggn.models.layers import FeedForward, summed_cross_entropy

# -- characters ----------------------------------------------------------------------------

#: the characters with an id of their own; anything else (accents, emoji) is CHAR_UNK.
#: Fixed rather than learned from the data, so a model directory needs no character file
#: and every character a test sentence can contain has a defined id.
CHARSET = string.ascii_lowercase + string.digits + string.punctuation + " "
CHAR_PAD, CHAR_UNK = 0, 1
NUM_CHARS = len(CHARSET) + 2
#: a token's characters past this many are not read (bounds the tensor for junk input)
MAX_TOKEN_CHARS = 24
_CHAR_IDS = {char: index + 2 for index, char in enumerate(CHARSET)}


def char_ids(token: str) -> list[int]:
    """The character ids of one token, lower-cased, at most :data:`MAX_TOKEN_CHARS`."""
    return [_CHAR_IDS.get(char, CHAR_UNK) for char in token.lower()[:MAX_TOKEN_CHARS]]


def pad_characters(token_lists: Sequence[Sequence[str]], width: int) -> Tensor:
    """Character ids ``(B, width, C)`` of each text's tokens, padded with :data:`CHAR_PAD`.

    ``width`` is the padded token count of the matching ``(B, T)`` word-id tensor; pad
    tokens have no characters. ``C`` is the longest token's length (at least 1).
    """
    rows = [[char_ids(token) for token in tokens[:width]] for tokens in token_lists]
    chars = max((len(ids) for row in rows for ids in row), default=1) or 1
    blank = [CHAR_PAD] * chars
    padded = [
        [ids + [CHAR_PAD] * (chars - len(ids)) for ids in row] + [blank] * (width - len(row))
        for row in rows
    ]
    return torch.tensor(padded, dtype=torch.long).view(len(rows), width, chars)


class CharFeatures(nn.Module):
    """Per token: embed its characters, convolve, max-pool over its real characters."""

    def __init__(self, embedding_size: int, features: int, kernel: int):
        super().__init__()
        self.embedding = nn.Embedding(NUM_CHARS, embedding_size, padding_idx=CHAR_PAD)
        # zero padding at the edges equals the (zero) embedding of a pad character, so a
        # token's features do not depend on how wide the batch's character axis is
        self.conv = nn.Conv1d(embedding_size, features, kernel, padding=kernel // 2)

    def forward(self, chars: Tensor) -> Tensor:
        batch, width, length = chars.shape  # (B, T, C)
        flat = chars.reshape(batch * width, length)  # (B*T, C)
        x = self.embedding(flat).transpose(1, 2)  # (B*T, D, C)
        h = torch.relu(self.conv(x))  # (B*T, F, C), all >= 0
        h = h.masked_fill((flat == CHAR_PAD).unsqueeze(1), 0.0)  # 0 never wins a max of >= 0
        return h.amax(dim=2).view(batch, width, -1)  # (B, T, F)


# -- encoder and pooling -------------------------------------------------------------------


class BiGRUs(nn.Module):
    """``count`` bidirectional GRU encoders (``torch.nn.GRU`` equations) run as one recurrence.

    Every encoder direction is one *stack* of weights (stack ``2k`` reads encoder ``k``
    forwards, ``2k + 1`` backwards), so a time step is one batched matrix product for all of
    them instead of ``2 * count`` separate recurrences: the networks are small and a step's
    cost is dispatch overhead, so this halves the training time. The backward stacks read
    each text reversed within its own length, so padding stays at the end for every stack and
    a real position never sees a pad in either direction (pad positions hold junk that the
    attention masks out).
    """

    def __init__(self, count: int, in_size: int, hidden_size: int):
        super().__init__()
        stacks, gates = 2 * count, 3 * hidden_size
        bound = hidden_size**-0.5  # torch.nn.GRU's initialisation
        self.count, self.hidden_size = count, hidden_size
        self.weight_ih = nn.Parameter(torch.empty(stacks, in_size, gates).uniform_(-bound, bound))
        self.weight_hh = nn.Parameter(
            torch.empty(stacks, hidden_size, gates).uniform_(-bound, bound)
        )
        self.bias_ih = nn.Parameter(torch.empty(stacks, 1, gates).uniform_(-bound, bound))
        self.bias_hh = nn.Parameter(torch.empty(stacks, 1, gates).uniform_(-bound, bound))

    def forward(self, x: Tensor, lengths: Tensor) -> Tensor:
        batch, width, size = x.shape  # (B, T, D)
        stacks, hidden = 2 * self.count, self.hidden_size
        position = torch.arange(width)
        inside = position < lengths.unsqueeze(1)  # (B, T)
        reverse = torch.where(inside, lengths.unsqueeze(1) - 1 - position, position)  # (B, T)
        backwards = x.gather(1, reverse.unsqueeze(2).expand(-1, -1, size))  # (B, T, D)
        inputs = torch.stack([x, backwards] * self.count)  # (S, B, T, D)
        gi = torch.baddbmm(self.bias_ih, inputs.view(stacks, batch * width, size), self.weight_ih)
        gi = gi.view(stacks, batch, width, 3 * hidden).permute(2, 0, 1, 3)  # (T, S, B, 3H)
        gi_rz, gi_n = gi.split([2 * hidden, hidden], dim=-1)  # (T, S, B, 2H), (T, S, B, H)
        h = x.new_zeros(stacks, batch, hidden)  # (S, B, H)
        states = []
        for rz_in, n_in in zip(gi_rz.unbind(0), gi_n.unbind(0), strict=True):
            gh_rz, gh_n = torch.baddbmm(self.bias_hh, h, self.weight_hh).split(
                [2 * hidden, hidden], dim=-1
            )
            r, z = torch.sigmoid(rz_in + gh_rz).chunk(2, dim=-1)  # reset, update gates
            n = torch.tanh(torch.addcmul(n_in, r, gh_n))  # candidate state
            h = torch.lerp(n, h, z)  # (1 - z) * n + z * h
            states.append(h)
        out = torch.stack(states, dim=2).view(self.count, 2, batch, width, hidden)
        forwards, backwards_out = out.unbind(1)  # (K, B, T, H) each
        index = reverse.view(1, batch, width, 1).expand(self.count, -1, -1, hidden)
        backwards_out = backwards_out.gather(2, index)  # back into reading order
        return torch.cat([forwards, backwards_out], dim=-1)  # (K, B, T, 2H)


class AttentionPool(nn.Module):
    """A learned query scores each state (additive attention); returns their weighted mean."""

    def __init__(self, state_size: int, attention_size: int):
        super().__init__()
        self.key = nn.Linear(state_size, attention_size)
        self.query = nn.Parameter(torch.randn(attention_size) / attention_size**0.5)

    def forward(self, states: Tensor, mask: Tensor, values: Tensor | None = None) -> Tensor:
        # states (B, T, S) scored, mask (B, T) true at real tokens, values (B, T, V) averaged
        # (default: the states themselves)
        scores = torch.tanh(self.key(states)) @ self.query  # (B, T)
        weights = torch.softmax(scores.masked_fill(~mask, float("-inf")), dim=1)  # (B, T)
        read = states if values is None else values
        return (weights.unsqueeze(1) @ read).squeeze(1)  # (B, S or V)


# -- the network ---------------------------------------------------------------------------


class HDraggn(nn.Module):
    """``head_sizes`` is ``(number of units, values of slot 1, values of slot 2, ...)``."""

    #: callers must pass ``chars`` (see :func:`draggn.models.network.network_input`)
    reads_token_characters: ClassVar[bool] = True

    def __init__(self, config: GroundingConfig, vocab_size: int, head_sizes: tuple[int, ...]):
        super().__init__()
        if not isinstance(config, HDraggnConfig):
            raise ModelError(f"H-DRAGGN needs an HDraggnConfig, got {type(config).__name__}")
        c = config
        num_units, *slot_sizes = head_sizes
        self.words = nn.Embedding(vocab_size, c.embedding_size, padding_idx=0)
        self.chars = CharFeatures(c.char_embedding_size, c.char_features, c.char_kernel)
        self.dropout = nn.Dropout(c.dropout)
        features = c.embedding_size + c.char_features
        # encoder 0 reads for the unit, the last one for the arguments (the same if shared)
        self.encoders = BiGRUs(1 if c.shared_encoder else 2, features, c.hidden_size)
        self.pool_features = c.pool_features
        state = 2 * c.hidden_size + (features if c.pool_features else 0)
        self.unit_pool = AttentionPool(state, c.attention_size)
        self.unit_head = FeedForward(state, c.head_hidden_size, num_units, c.dropout)
        self.argument_pools = nn.ModuleList(
            AttentionPool(state, c.attention_size) for _ in slot_sizes
        )
        self.arguments_read_features = c.arguments_read_features
        read = features if c.arguments_read_features else state
        self.argument_heads = nn.ModuleList(
            FeedForward(read, c.head_hidden_size, size, c.dropout) for size in slot_sizes
        )

    def forward(
        self,
        tokens: Tensor,
        lengths: Tensor,
        targets: Tensor | None = None,
        *,
        chars: Tensor | None = None,
    ) -> tuple[list[Tensor], Tensor | None]:
        # tokens (B, T) word ids, lengths (B,), chars (B, T, C) character ids,
        # targets (B, 1 + slots): unit, then slot values
        if chars is None or chars.shape[:2] != tokens.shape:
            raise ModelError("H-DRAGGN reads characters: pass chars of shape (B, T, C)")
        mask = torch.arange(tokens.shape[1]) < lengths.unsqueeze(1)  # (B, T)
        x = torch.cat([self.words(tokens), self.chars(chars)], dim=-1)  # (B, T, E + F)
        x = self.dropout(x)
        states = self.encoders(x, lengths)  # (K, B, T, 2H), K = 1 or 2 encoders
        unit_states, argument_states = states[0], states[-1]  # (B, T, 2H) each
        if self.pool_features:  # + each token's context-free features: (B, T, 2H + E + F)
            unit_states = torch.cat([unit_states, x], dim=-1)
            argument_states = torch.cat([argument_states, x], dim=-1)
        logits = [self.unit_head(self.unit_pool(unit_states, mask))]  # [(B, U)]
        values = x if self.arguments_read_features else None  # (B, T, E + F) or the states
        for pool, head in zip(self.argument_pools, self.argument_heads, strict=True):
            logits.append(head(pool(argument_states, mask, values)))  # + (B, V_slot)
        loss = None if targets is None else summed_cross_entropy(logits, targets)
        return logits, loss
