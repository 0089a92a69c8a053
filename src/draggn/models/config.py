"""Hyper-parameters of the grounding networks: one frozen config dataclass per architecture.

Defaults are the sizes of the authors' released code (embedding 30, GRU 30, feed-forward
hidden 32, dropout 0.5). The tokeniser settings live here too, so that a loaded model
tokenises text exactly as it was trained (:meth:`GroundingConfig.tokens`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from enum import StrEnum
from typing import Any

from draggn.errors import ModelError
from draggn.language.normalize import normalize_text as normalized
from draggn.language.schema import UnitKind
from draggn.language.tokenize import characters, tokenize

#: why a model reading action commands as characters cannot ground text of unknown kind
NEEDS_KIND = (
    "this model reads action-oriented commands character by character (action_characters, "
    "the released code's input treatment used to reproduce Table 3), so it can only ground "
    "texts whose kind is known in advance, as in a split's separate action and goal test "
    "sets (draggn evaluate --data DIR --split S); train a model without it to ground free text"
)


#: largest width any layer may have (embedding, GRU, head, character and attention sizes): the
#: default model uses 48; a bound keeps a mistyped or hostile config from asking for terabytes
MAX_LAYER_SIZE = 4096


class Architecture(StrEnum):
    """The paper's three grounding models and H-DRAGGN (names as on the command line)."""

    SINGLE_RNN = "single-rnn"
    J_DRAGGN = "j-draggn"
    I_DRAGGN = "i-draggn"
    #: hybrid DRAGGN (not in the paper): word + character features, attention per head
    H_DRAGGN = "h-draggn"

    @classmethod
    def parse(cls, text: str) -> Architecture:
        try:
            return cls(text.strip().lower())
        except ValueError:
            allowed = ", ".join(a.value for a in cls)
            raise ModelError(f"unknown architecture {text!r}; allowed: {allowed}") from None


@dataclass(frozen=True)
class GroundingConfig:
    """Sizes shared by every architecture; subclasses exist so each model has its own type."""

    embedding_size: int = 30
    hidden_size: int = 30
    head_hidden_size: int = 32
    dropout: float = 0.5
    normalize_numbers: bool = False
    #: read action-oriented texts as characters, goal-oriented ones as words: what the
    #: authors' released code did (see :func:`~draggn.language.tokenize.characters`)
    action_characters: bool = False
    #: softmax temperature of every head when decoding: confidences only, never the argmax;
    #: fitted on the validation split when training has one (see ``calibration.py``)
    temperature: float = 1.0
    #: read text after :func:`~draggn.language.normalize.normalize_text` (Unicode, case,
    #: punctuation runs, emoji) with number words as digits, in training and at inference
    normalize_text: bool = False
    #: words seen fewer times in training are left out of the vocabulary (read as unknown):
    #: with typo noise in a corpus, 1 keeps every slip as a "known" word the spelling
    #: corrector would then never correct
    min_word_count: int = 1
    #: read unknown words through the spelling corrector, in training and at inference
    #: (see :mod:`draggn.models.reading`)
    correct_spelling: bool = False
    #: confidence by Monte Carlo dropout: the softmax averaged over this many seeded dropout
    #: masks (0: the plain softmax); see :func:`~draggn.models.calibration.decoding_logits`
    mc_samples: int = 0
    #: a goal reading's confidence has its log-odds multiplied by this (1: as the model
    #: says); fit on real goal sentences the model never trained on, since a model trained
    #: on clean synthetic sentences is too sure of the crowd's (see ``calibration.py``)
    goal_confidence_scale: float = 1.0

    def __post_init__(self) -> None:
        _check_positive_ints(
            self, ("embedding_size", "hidden_size", "head_hidden_size", "min_word_count")
        )
        _check_layer_sizes(self, ("embedding_size", "hidden_size", "head_hidden_size"))
        samples = self.mc_samples
        if not isinstance(samples, int) or isinstance(samples, bool) or not 0 <= samples <= 256:
            raise ModelError(f"config mc_samples must be an integer in 0..256, got {samples!r}")
        if not isinstance(self.dropout, int | float) or not 0.0 <= self.dropout < 1.0:
            raise ModelError(f"config dropout must be in [0, 1), got {self.dropout!r}")
        for name in ("temperature", "goal_confidence_scale"):
            value = getattr(self, name)
            if (
                not isinstance(value, int | float)
                or isinstance(value, bool)
                or not math.isfinite(value)
                or value <= 0
            ):
                raise ModelError(f"config {name} must be a positive number, got {value!r}")
        _check_flags(
            self, ("normalize_numbers", "action_characters", "normalize_text", "correct_spelling")
        )

    def tokens(self, text: str, kind: UnitKind | None = None) -> list[str]:
        """The tokens a model with this config reads for ``text`` of the given unit kind.

        ``kind`` matters only with :attr:`action_characters`; there ``None`` (free text of
        unknown kind) is a :class:`~draggn.errors.ModelError`.
        """
        if self.action_characters:
            if kind is None:
                raise ModelError(NEEDS_KIND)
            if kind is UnitKind.ACTION:
                return characters(text)
        if self.normalize_text:
            return tokenize(normalized(text), normalize_numbers=True)
        return tokenize(text, normalize_numbers=self.normalize_numbers)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: Any) -> GroundingConfig:
        """Rebuild a config, refusing unknown or missing fields with a clear message."""
        if not isinstance(data, dict):
            raise ModelError(f"model config must be a JSON object, got {type(data).__name__}")
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ModelError(
                f"unknown model config field(s) {', '.join(unknown)}; "
                f"allowed: {', '.join(sorted(known))}"
            )
        return cls(**data)


@dataclass(frozen=True)
class SingleRNNConfig(GroundingConfig):
    """Single-RNN (Arumugam et al. 2017): one GRU, one softmax over seen unit-argument pairs."""


@dataclass(frozen=True)
class JDraggnConfig(GroundingConfig):
    """J-DRAGGN: one shared embedding + GRU core feeding unit and per-slot argument heads."""


@dataclass(frozen=True)
class IDraggnConfig(GroundingConfig):
    """I-DRAGGN: a unit encoder and an argument encoder (shared by the slot heads)."""


@dataclass(frozen=True)
class HDraggnConfig(GroundingConfig):
    """H-DRAGGN (``h_draggn.py``): word + character features, bidirectional GRU encoders and
    attention pooling per head. Wider than the paper's models (64, not 30); dropout stays
    0.5: on a development split carved from the training data, 0.3 lost 4 points on goals.
    """

    embedding_size: int = 64
    hidden_size: int = 64
    head_hidden_size: int = 64
    dropout: float = 0.5
    #: size of each character's embedding
    char_embedding_size: int = 16
    #: character features per token (filters of the character CNN)
    char_features: int = 32
    #: characters the CNN filters span (odd, so a filter is centred on a character)
    char_kernel: int = 3
    #: size of the attention scoring layer of each head's pooling
    attention_size: int = 32
    #: one encoder for the unit and the arguments (J-DRAGGN-like) instead of two
    shared_encoder: bool = False
    #: heads attend over each token's own features as well as its encoder state, meant to let
    #: a word read the same in a context never seen in training; off: no clear gain measured
    pool_features: bool = False
    #: slot heads read the token features (word + characters) where their attention points,
    #: not the encoder states: the encoder decides where to look, the word what is read, so
    #: a count reads the same after any direction
    arguments_read_features: bool = False

    def __post_init__(self) -> None:
        super().__post_init__()
        sizes = ("char_embedding_size", "char_features", "char_kernel", "attention_size")
        _check_positive_ints(self, sizes)
        _check_layer_sizes(self, sizes)
        if self.char_kernel % 2 == 0:
            raise ModelError(f"config char_kernel must be odd, got {self.char_kernel}")
        _check_flags(self, ("shared_encoder", "pool_features", "arguments_read_features"))


def _check_positive_ints(config: GroundingConfig, names: tuple[str, ...]) -> None:
    for name in names:
        value = getattr(config, name)
        if not isinstance(value, int) or isinstance(value, bool) or value < 1:
            raise ModelError(f"config {name} must be a positive integer, got {value!r}")


def _check_layer_sizes(config: GroundingConfig, names: tuple[str, ...]) -> None:
    """Refuse layer widths over :data:`MAX_LAYER_SIZE` (run after the positive-int check)."""
    for name in names:
        value = getattr(config, name)
        if value > MAX_LAYER_SIZE:
            raise ModelError(f"config {name} must be at most {MAX_LAYER_SIZE}, got {value}")


def _check_flags(config: GroundingConfig, names: tuple[str, ...]) -> None:
    for name in names:
        value = getattr(config, name)
        if not isinstance(value, bool):
            raise ModelError(f"config {name} must be true or false, got {value!r}")


CONFIG_CLASSES: dict[Architecture, type[GroundingConfig]] = {
    Architecture.SINGLE_RNN: SingleRNNConfig,
    Architecture.J_DRAGGN: JDraggnConfig,
    Architecture.I_DRAGGN: IDraggnConfig,
    Architecture.H_DRAGGN: HDraggnConfig,
}


def default_config(arch: Architecture) -> GroundingConfig:
    return CONFIG_CLASSES[arch]()


#: how a model reads action-oriented commands (the ``--action-text`` choices)
ACTION_TEXT_WORDS = "words"
ACTION_TEXT_CHARACTERS = "characters"
ACTION_TEXTS = (ACTION_TEXT_WORDS, ACTION_TEXT_CHARACTERS)


def reads_characters(action_text: str) -> bool:
    """Whether an ``--action-text`` choice means reading action commands as characters."""
    if action_text not in ACTION_TEXTS:
        raise ModelError(
            f"unknown action text reading {action_text!r}; allowed: {', '.join(ACTION_TEXTS)}"
        )
    return action_text == ACTION_TEXT_CHARACTERS


def config_for_action_text(arch: Architecture, action_text: str) -> GroundingConfig:
    """The default config of ``arch`` reading action commands as ``action_text`` says."""
    return replace(default_config(arch), action_characters=reads_characters(action_text))
