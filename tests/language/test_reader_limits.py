"""Reader limits: oversize files and pickles that spell out more text than they hold."""

from __future__ import annotations

import pickle
import tempfile
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.errors import DataError
from draggn.language import readers
from draggn.language.readers import (
    MAX_PICKLE_BYTES,
    MAX_PICKLE_CHARACTERS,
    read_file,
    read_pickle,
    read_tsv,
)

MEGABYTE_STRING = "a" * 1_000_000


def test_a_pickle_over_the_size_limit_is_refused_unread(tmp_path: Path) -> None:
    path = tmp_path / "big.pik"
    with path.open("wb") as stream:
        stream.truncate(MAX_PICKLE_BYTES + 1)  # sparse: nothing written
    with pytest.raises(DataError, match=f"larger than {MAX_PICKLE_BYTES} bytes"):
        read_pickle(path)


def test_a_tsv_over_the_size_limit_is_refused(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(readers, "MAX_TEXT_FILE_BYTES", 100)
    path = tmp_path / "big.tsv"
    path.write_text("text\tlabel\n" + "go up\tUp 1\n" * 20, encoding="utf-8")
    with pytest.raises(DataError, match=r"big\.tsv: larger than 100 bytes.*text data file"):
        read_tsv(path)
    with pytest.raises(DataError, match="larger than 100 bytes"):
        read_file(path)


@pytest.mark.parametrize(
    "payload",
    [
        # one record whose token list is one megabyte string, referenced 40 times
        [([MEGABYTE_STRING] * 40, "Up 1")],
        # the same string as the text of 40 records
        [(MEGABYTE_STRING, "Up 1")] * 40,
    ],
    ids=["tokens", "texts"],
)
def test_shared_references_cannot_spell_out_unbounded_text(tmp_path: Path, payload: list) -> None:
    path = tmp_path / "shared.pik"
    path.write_bytes(pickle.dumps(payload, protocol=2))
    assert path.stat().st_size < 1_100_000  # the string is stored once
    with pytest.raises(DataError, match=f"more than {MAX_PICKLE_CHARACTERS} characters"):
        read_pickle(path)


def test_the_issue_s_twenty_thousand_references_fail_before_joining(tmp_path: Path) -> None:
    path = tmp_path / "issue.pik"
    path.write_bytes(pickle.dumps([([MEGABYTE_STRING] * 20_000, "Up 1")], protocol=2))
    with pytest.raises(DataError, match=r"issue\.pik:1: the texts and labels add up"):
        read_pickle(path)


@given(copies=st.integers(1, 60), length=st.integers(1, 50), limit=st.integers(1, 2000))
def test_the_character_budget_is_exact(copies: int, length: int, limit: int) -> None:
    text = "x" * length
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "p.pik"
        path.write_bytes(pickle.dumps([(text, "Up 1")] * copies, protocol=2))
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(readers, "MAX_PICKLE_CHARACTERS", limit)
            if copies * (length + len("Up 1")) > limit:
                with pytest.raises(DataError, match=f"more than {limit} characters"):
                    read_pickle(path)
            else:
                assert len(read_pickle(path)) == copies


def test_a_deeply_nested_record_is_described_without_recursing(tmp_path: Path) -> None:
    depth = 100_000
    # protocol 2 by hand: EMPTY_LIST x depth, APPEND x (depth - 1), STOP
    path = tmp_path / "deep.pik"
    path.write_bytes(b"\x80\x02" + b"]" * depth + b"a" * (depth - 1) + b".")
    with pytest.raises(
        DataError, match=r"deep\.pik:1: expected a \(text, label\) pair, got a list"
    ):
        read_pickle(path)


def test_an_overlong_label_is_refused_without_quoting_it(tmp_path: Path) -> None:
    path = tmp_path / "label.pik"
    path.write_bytes(pickle.dumps([("go up", MEGABYTE_STRING)], protocol=2))
    with pytest.raises(DataError) as caught:
        read_pickle(path)
    message = str(caught.value)
    assert "label.pik:1: label is 1000000 characters long; at most 1000 allowed" in message
    assert len(message) < 500
