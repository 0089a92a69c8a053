"""Tokenisation of commands and the word vocabulary that models index them with.

The paper's models read the workers' words as they typed them (lower-cased, punctuation
split off): that is the default here, kept for faithful reproduction. Optional number
normalisation maps number words and digits onto one canonical form (digits: ``"three"`` and
``"3"`` both become ``"3"``), so a model that saw "go up three" also understands "go up 3".

The vocabulary is built from training data only; every word it has not seen becomes the
unknown token, so evaluation never leaks test words into the model.
"""

from __future__ import annotations

import json
import os
import re
from collections import Counter
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from draggn.errors import ModelError
from draggn.fileio import parse_json, read_text_bounded, write_text_atomic

#: largest vocabulary.json read: 64 MiB, millions of words (the default model's is 20 kB)
MAX_VOCABULARY_BYTES = 64 * 1024 * 1024

#: number words and their canonical digit form (the data uses one to five; we cover more)
_NUMBER_WORD_LIST = (
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
    "fifteen sixteen seventeen eighteen nineteen twenty"
)
NUMBER_WORDS: dict[str, str] = {
    word: str(value) for value, word in enumerate(_NUMBER_WORD_LIST.split(" "))
}

# A token is a run of digits, a run of letters (with inner apostrophes: "can't"), or any
# other single non-space character. Digits and letters are split apart ("3x" -> "3", "x")
# so that counts glued to words still read as counts.
_TOKEN = re.compile(r"\d+|[^\W\d_]+(?:'[^\W\d_]+)*|[^\s]", re.UNICODE)


def canonical_number(token: str) -> str:
    """The digit form of a number word or digit string, else the token unchanged."""
    if token in NUMBER_WORDS:
        return NUMBER_WORDS[token]
    if token.isdecimal() and token.isascii():
        return str(int(token))
    return token


def tokenize(text: str, *, normalize_numbers: bool = False) -> list[str]:
    """Split a command into lower-case tokens; punctuation becomes separate tokens.

    >>> tokenize("Go up THREE steps, then left 2.")
    ['go', 'up', 'three', 'steps', ',', 'then', 'left', '2', '.']
    >>> tokenize("Go up three steps", normalize_numbers=True)
    ['go', 'up', '3', 'steps']
    """
    tokens = [token.lower() for token in _TOKEN.findall(text)]
    # lower() can change length or produce combining marks; keep only non-blank pieces
    tokens = [token for token in tokens if token.strip()]
    if normalize_numbers:
        tokens = [canonical_number(token) for token in tokens]
    return tokens


def characters(text: str) -> list[str]:
    """Every character of ``text`` as typed, one space between words kept as a token.

    This is how the authors' released code read action-oriented segments: they were stored
    as strings and its encoder iterated over them, so the "words" were characters (goal
    sentences were stored as word lists). :attr:`GroundingConfig.action_characters` opts in.

    >>> characters("Go  up 3")
    ['G', 'o', ' ', 'u', 'p', ' ', '3']
    """
    return list(" ".join(text.split()))


class Vocabulary:
    """Maps tokens to integer ids; id 0 is padding and id 1 the unknown token."""

    PAD = 0
    UNK = 1
    PAD_TOKEN = "<pad>"
    UNK_TOKEN = "<unk>"
    FORMAT = "draggn-vocabulary"
    VERSION = 1

    def __init__(self, tokens: Sequence[str]) -> None:
        """``tokens`` are the ordinary tokens, in id order starting at 2."""
        self._tokens: tuple[str, ...] = (self.PAD_TOKEN, self.UNK_TOKEN, *tokens)
        #: hashed once: readers look a model's spelling corrector up by its vocabulary on
        #: every command
        self._hash = hash(self._tokens)
        self._index: dict[str, int] = {}
        for position, token in enumerate(self._tokens):
            if token in self._index:
                raise ModelError(f"vocabulary lists token {token!r} twice")
            self._index[token] = position

    @classmethod
    def build(cls, token_lists: Iterable[Sequence[str]], min_count: int = 1) -> Vocabulary:
        """A vocabulary of every token seen at least ``min_count`` times.

        Ordered by descending frequency, ties alphabetically, so the same data always gives
        the same ids.
        """
        if min_count < 1:
            raise ValueError(f"min_count must be at least 1, got {min_count}")
        counts: Counter[str] = Counter()
        for tokens in token_lists:
            counts.update(tokens)
        for special in (cls.PAD_TOKEN, cls.UNK_TOKEN):
            counts.pop(special, None)
        kept = [token for token, count in counts.items() if count >= min_count]
        kept.sort(key=lambda token: (-counts[token], token))
        return cls(kept)

    # -- mapping ---------------------------------------------------------------------------

    def encode(self, tokens: Iterable[str]) -> list[int]:
        """Token ids; a token not in the vocabulary becomes :attr:`UNK`."""
        return [self._index.get(token, self.UNK) for token in tokens]

    def decode(self, ids: Iterable[int]) -> list[str]:
        """Tokens of ``ids``; an id outside the vocabulary is a ``ValueError``."""
        tokens = []
        for token_id in ids:
            if not 0 <= token_id < len(self._tokens):
                raise ValueError(f"token id {token_id} outside vocabulary of {len(self)}")
            tokens.append(self._tokens[token_id])
        return tokens

    def __len__(self) -> int:
        return len(self._tokens)

    def __contains__(self, token: object) -> bool:
        return token in self._index

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Vocabulary) and self._tokens == other._tokens

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        return f"Vocabulary({len(self)} tokens)"

    @property
    def tokens(self) -> tuple[str, ...]:
        """Every token in id order, the two special tokens first."""
        return self._tokens

    # -- persistence -----------------------------------------------------------------------

    def to_json(self) -> dict[str, Any]:
        return {"format": self.FORMAT, "version": self.VERSION, "tokens": list(self._tokens)}

    @classmethod
    def from_json(cls, data: Any) -> Vocabulary:
        """Rebuild from :meth:`to_json` output, refusing anything else with a ``ModelError``."""
        if not isinstance(data, dict):
            raise ModelError(f"vocabulary must be a JSON object, got {type(data).__name__}")
        if data.get("format") != cls.FORMAT:
            raise ModelError(
                f"not a vocabulary: format is {data.get('format')!r}, not {cls.FORMAT!r}"
            )
        if data.get("version") != cls.VERSION:
            raise ModelError(
                f"unsupported vocabulary version {data.get('version')!r}; "
                f"this draggn reads version {cls.VERSION}"
            )
        tokens = data.get("tokens")
        if not isinstance(tokens, list) or not all(isinstance(t, str) for t in tokens):
            raise ModelError("vocabulary 'tokens' must be a list of strings")
        if tokens[:2] != [cls.PAD_TOKEN, cls.UNK_TOKEN]:
            raise ModelError(
                f"vocabulary must start with {cls.PAD_TOKEN!r} and {cls.UNK_TOKEN!r}, "
                f"got {tokens[:2]!r}"
            )
        return cls(tokens[2:])

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write as JSON atomically: a crash never leaves a half-written file behind."""
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        text = json.dumps(self.to_json(), ensure_ascii=False, indent=0)
        write_text_atomic(target, text + "\n")

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Vocabulary:
        source = Path(path)
        try:
            text = read_text_bounded(source, MAX_VOCABULARY_BYTES, "a vocabulary file")
            data = parse_json(text)
        except FileNotFoundError:
            raise ModelError(f"{source}: vocabulary file not found") from None
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
            raise ModelError(f"{source}: cannot read vocabulary: {error}") from None
        try:
            return cls.from_json(data)
        except ModelError as error:
            raise ModelError(f"{source}: {error}") from None
