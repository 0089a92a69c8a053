"""Tokenizer properties and the vocabulary's encoding and JSON persistence."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.errors import ModelError
from draggn.language.tokenize import NUMBER_WORDS, Vocabulary, tokenize


@given(st.text())
def test_tokenize_never_raises_and_gives_clean_tokens(text: str) -> None:
    for normalize in (False, True):
        tokens = tokenize(text, normalize_numbers=normalize)
        assert all(token and token.strip() for token in tokens)
        assert all(token == token.lower() for token in tokens)
        assert all(not any(ch.isspace() for ch in token) for token in tokens)


@given(st.lists(st.sampled_from(["go", "up", "three", "3", ",", "steps", "."]), max_size=12))
def test_tokenize_inverts_space_joining_of_tokens(tokens: list[str]) -> None:
    assert tokenize(" ".join(tokens)) == tokens


def test_punctuation_is_split_off_and_case_folded() -> None:
    assert tokenize("Go UP, then Left.") == ["go", "up", ",", "then", "left", "."]
    assert tokenize("don't stop!") == ["don't", "stop", "!"]


def test_digits_split_from_letters() -> None:
    assert tokenize("3x left x5") == ["3", "x", "left", "x", "5"]


@pytest.mark.parametrize(("word", "value"), sorted(NUMBER_WORDS.items()))
def test_number_words_and_digits_normalise_to_the_same_token(word: str, value: str) -> None:
    with_word = tokenize(f"go up {word} steps", normalize_numbers=True)
    with_digits = tokenize(f"go up {int(value)} steps", normalize_numbers=True)
    assert with_word == with_digits == ["go", "up", value, "steps"]
    assert tokenize(f"go up {word} steps") == ["go", "up", word, "steps"]  # raw setting kept


def test_leading_zeros_normalise() -> None:
    assert tokenize("left 03", normalize_numbers=True) == ["left", "3"]


def test_vocabulary_specials_and_unknown() -> None:
    vocabulary = Vocabulary.build([["go", "up"], ["go", "down"]])
    assert vocabulary.decode([Vocabulary.PAD, Vocabulary.UNK]) == ["<pad>", "<unk>"]
    assert len(vocabulary) == 5
    assert "go" in vocabulary and "left" not in vocabulary
    ids = vocabulary.encode(["go", "left", "down"])
    assert ids[1] == Vocabulary.UNK
    assert vocabulary.decode(ids) == ["go", "<unk>", "down"]
    # the most frequent token gets the first ordinary id
    assert vocabulary.encode(["go"]) == [2]


def test_vocabulary_min_count_drops_rare_tokens() -> None:
    vocabulary = Vocabulary.build([["a", "b"], ["a"]], min_count=2)
    assert "a" in vocabulary and "b" not in vocabulary


def test_vocabulary_decode_rejects_foreign_ids() -> None:
    vocabulary = Vocabulary.build([["a"]])
    with pytest.raises(ValueError, match="outside vocabulary"):
        vocabulary.decode([len(vocabulary)])


@given(st.lists(st.lists(st.text(min_size=1, max_size=6), max_size=6), max_size=8))
def test_vocabulary_json_round_trip(token_lists: list[list[str]]) -> None:
    vocabulary = Vocabulary.build(token_lists)
    rebuilt = Vocabulary.from_json(json.loads(json.dumps(vocabulary.to_json())))
    assert rebuilt == vocabulary
    for tokens in token_lists:
        assert rebuilt.encode(tokens) == vocabulary.encode(tokens)


def test_vocabulary_build_is_deterministic_under_input_order() -> None:
    lists = [["b", "a"], ["c"], ["a"]]
    assert Vocabulary.build(lists).tokens == Vocabulary.build(lists[::-1]).tokens


def test_vocabulary_save_load(tmp_path: Path) -> None:
    vocabulary = Vocabulary.build([["go", "up", "ünïcode"]])
    path = tmp_path / "sub" / "vocab.json"
    vocabulary.save(path)
    assert Vocabulary.load(path) == vocabulary
    assert [p.name for p in path.parent.iterdir()] == ["vocab.json"]  # no temp file left


@pytest.mark.parametrize(
    ("payload", "message"),
    [
        ([], "JSON object"),
        ({"format": "other", "version": 1, "tokens": []}, "not a vocabulary"),
        ({"format": "draggn-vocabulary", "version": 9, "tokens": []}, "version"),
        ({"format": "draggn-vocabulary", "version": 1, "tokens": "abc"}, "list of strings"),
        ({"format": "draggn-vocabulary", "version": 1, "tokens": ["<pad>", 3]}, "strings"),
        ({"format": "draggn-vocabulary", "version": 1, "tokens": ["a", "b"]}, "must start"),
        (
            {"format": "draggn-vocabulary", "version": 1, "tokens": ["<pad>", "<unk>", "a", "a"]},
            "twice",
        ),
    ],
)
def test_vocabulary_from_json_rejects_bad_input(payload: object, message: str) -> None:
    with pytest.raises(ModelError, match=message):
        Vocabulary.from_json(payload)


def test_vocabulary_load_reports_the_file(tmp_path: Path) -> None:
    broken = tmp_path / "vocab.json"
    broken.write_text("{not json", encoding="utf-8")
    with pytest.raises(ModelError, match=r"vocab\.json"):
        Vocabulary.load(broken)
    with pytest.raises(ModelError, match="not found"):
        Vocabulary.load(tmp_path / "missing.json")
