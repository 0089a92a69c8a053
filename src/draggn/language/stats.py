"""Counts that describe a command data set: sizes, vocabulary, out-of-vocabulary rates, labels.

Both layouts of a release (TSV folders or the original pickles) give identical numbers,
except that the original layout has no compound commands (``compound`` is then ``None``).
Vocabulary sizes count distinct word types (the two special tokens of a
:class:`~draggn.language.tokenize.Vocabulary` are not included).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from draggn.errors import DataError
from draggn.language.readers import (
    SPLIT_NAMES,
    Example,
    PathLike,
    compound_file,
    detect_layout,
    load_split,
    read_file,
    read_tsv,
)
from draggn.language.schema import UnitKind
from draggn.language.tokenize import tokenize


def kind_name(example: Example) -> str:
    kind = example.kind
    return kind if isinstance(kind, str) else kind.value


def kind_counts(examples: Iterable[Example]) -> dict[str, int]:
    counts = Counter(kind_name(example) for example in examples)
    base = {UnitKind.ACTION.value: 0, UnitKind.GOAL.value: 0}
    return {**base, **dict(sorted(counts.items()))}


def _tokens(examples: Iterable[Example], normalize_numbers: bool) -> list[str]:
    """Every token of every example's text, in order."""
    return [
        token
        for example in examples
        for token in tokenize(example.text, normalize_numbers=normalize_numbers)
    ]


def vocabulary_of(examples: Iterable[Example], *, normalize_numbers: bool = False) -> set[str]:
    return set(_tokens(examples, normalize_numbers))


def oov_rate(
    vocabulary: set[str], examples: Iterable[Example], *, normalize_numbers: bool = False
) -> float:
    """Fraction of the tokens of ``examples`` that are not in ``vocabulary`` (0 when empty)."""
    tokens = _tokens(examples, normalize_numbers)
    if not tokens:
        return 0.0
    return sum(token not in vocabulary for token in tokens) / len(tokens)


def label_counts(examples: Iterable[Example]) -> dict[str, int]:
    counts = Counter(example.label for example in examples)
    return dict(sorted(counts.items(), key=lambda item: (-item[1], item[0])))


def aliased_rows(examples: Iterable[Example]) -> list[dict[str, Any]]:
    """Every example whose label went through the alias table, with where it is."""
    return [
        {"source": e.source, "line": e.line, "label": e.aliased_from, "read_as": e.label}
        for e in examples
        if e.aliased_from is not None
    ]


def dataset_stats(data_dir: PathLike, *, normalize_numbers: bool = False) -> dict[str, Any]:
    """Statistics of a whole release directory (TSV or original layout).

    ``vocabulary`` is the standard train split's; ``oov_rate`` is per split and test part,
    against that split's own train vocabulary; ``labels`` counts labels over the standard
    split (train and test). Rows of the compound file that cannot be used are counted in
    ``compound.skipped`` and listed in ``skipped``.
    """
    layout = detect_layout(data_dir)
    splits: dict[str, Any] = {}
    oov: dict[str, Any] = {}
    aliased: list[dict[str, Any]] = []
    standard_vocabulary: set[str] = set()
    labels: dict[str, int] = {}
    for name in SPLIT_NAMES:
        split = load_split(data_dir, name)
        splits[name] = {"train": kind_counts(split.train), "test": kind_counts(split.test)}
        vocabulary = vocabulary_of(split.train, normalize_numbers=normalize_numbers)
        oov[name] = {
            "action": oov_rate(vocabulary, split.test_actions, normalize_numbers=normalize_numbers),
            "goal": oov_rate(vocabulary, split.test_goals, normalize_numbers=normalize_numbers),
            "all": oov_rate(vocabulary, split.test, normalize_numbers=normalize_numbers),
        }
        aliased += aliased_rows([*split.train, *split.test])
        if name == "standard":
            standard_vocabulary = vocabulary
            labels = label_counts([*split.train, *split.test])
    skipped: list[DataError] = []
    compound_path = compound_file(data_dir)
    if compound_path is None:
        splits["compound"] = None
    else:
        compound = read_tsv(compound_path, skipped=skipped)
        splits["compound"] = {"all": len(compound), "skipped": len(skipped)}
        aliased += aliased_rows(compound)
    return {
        "data": str(Path(data_dir)),
        "layout": layout,
        "splits": splits,
        "vocabulary": len(standard_vocabulary),
        "oov_rate": oov,
        "labels": labels,
        "aliased": aliased,
        "skipped": [str(error) for error in skipped],
    }


def file_stats(path: PathLike, *, normalize_numbers: bool = False) -> dict[str, Any]:
    """Statistics of one ``.tsv``, ``.pik`` or ``.en`` file; unusable TSV rows are listed."""
    source = Path(path)
    skipped: list[DataError] = []
    examples = read_file(source, skipped=skipped)
    return {
        "file": str(source),
        "examples": len(examples),
        "kinds": kind_counts(examples),
        "vocabulary": len(vocabulary_of(examples, normalize_numbers=normalize_numbers)),
        "labels": label_counts(examples),
        "aliased": aliased_rows(examples),
        "skipped": [str(error) for error in skipped],
    }
