"""What the paper's three networks are made of, said without PyTorch.

Single-RNN, J- and I-DRAGGN are all one or two :class:`~draggn.models.layers.Encoder`
modules (embedding, dropout, GRU) read by :class:`~draggn.models.layers.FeedForward` heads.
Their :class:`Layout` names those modules; the networks set theirs from :func:`layout_for`,
and two readers use it: the stacked trainer (``stacked.py``) and the NumPy forward pass of
``inference.py``, which is what lets a loaded model ground commands without importing
PyTorch. :func:`weight_shapes` is every weight's name and shape in such a network, what the
model loader checks a weights file against before reading a number
(``tests/models/test_inference.py`` proves it equal to the shapes of the built network).
"""

from __future__ import annotations

from dataclasses import dataclass

from draggn.models.config import Architecture, GroundingConfig


@dataclass(frozen=True)
class Layout:
    """Which submodules a network is made of.

    ``encoders`` are the attribute paths of its :class:`Encoder` modules; ``heads`` the paths
    of its :class:`FeedForward` heads, in output order, each with the index of the encoder
    it reads.
    """

    encoders: tuple[str, ...]
    heads: tuple[tuple[str, int], ...]


def layout_for(arch: Architecture, head_count: int) -> Layout | None:
    """The layout of ``arch``'s network with ``head_count`` heads (unit head + one per
    slot, or Single-RNN's one pair head); None for H-DRAGGN, which has none."""
    slots = range(head_count - 1)
    if arch is Architecture.SINGLE_RNN:
        return Layout(encoders=("encoder",), heads=(("pair_head", 0),))
    if arch is Architecture.J_DRAGGN:
        slot_heads = tuple((f"argument_heads.{i}", 0) for i in slots)
        return Layout(encoders=("core",), heads=(("unit_head", 0), *slot_heads))
    if arch is Architecture.I_DRAGGN:
        slot_heads = tuple((f"argument_heads.{i}", 1) for i in slots)
        return Layout(
            encoders=("unit_encoder", "argument_encoder"), heads=(("unit_head", 0), *slot_heads)
        )
    return None


#: the weights of one encoder and of one head, by their names inside the module
ENCODER_WEIGHTS = (
    "embedding.weight", "gru.weight_ih_l0", "gru.weight_hh_l0", "gru.bias_ih_l0",
    "gru.bias_hh_l0",
)  # fmt: skip
HEAD_WEIGHTS = ("hidden.weight", "hidden.bias", "out.weight", "out.bias")


def weight_shapes(
    layout: Layout, config: GroundingConfig, vocab_size: int, head_sizes: tuple[int, ...]
) -> dict[str, tuple[int, ...]]:
    """Every weight of the network ``layout`` describes, by name, with its shape
    (``torch.nn.GRU`` and ``torch.nn.Linear`` conventions: a weight is (out, in))."""
    embedding, hidden, head_hidden = (
        config.embedding_size,
        config.hidden_size,
        config.head_hidden_size,
    )
    gates = 3 * hidden
    shapes: dict[str, tuple[int, ...]] = {}
    for path in layout.encoders:
        encoder = ((vocab_size, embedding), (gates, embedding), (gates, hidden), (gates,), (gates,))
        shapes.update({f"{path}.{n}": s for n, s in zip(ENCODER_WEIGHTS, encoder, strict=True)})
    for (path, _), size in zip(layout.heads, head_sizes, strict=True):
        head = ((head_hidden, hidden), (head_hidden,), (size, head_hidden), (size,))
        shapes.update({f"{path}.{n}": s for n, s in zip(HEAD_WEIGHTS, head, strict=True)})
    return shapes
