"""Atomic writes: whole files with ordinary permissions, clear errors, no litter."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.errors import DraggnError
from draggn.fileio import MAX_JSON_DEPTH, parse_json, write_bytes_atomic, write_text_atomic


@settings(max_examples=30)
@given(st.binary(max_size=5000), st.binary(max_size=5000))
def test_last_write_wins_and_nothing_is_left_behind(first: bytes, second: bytes) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        target = Path(folder) / "out.bin"
        write_bytes_atomic(target, first)
        write_bytes_atomic(target, second)
        assert target.read_bytes() == second
        assert os.listdir(folder) == ["out.bin"]


def test_permissions_follow_the_umask(tmp_path: Path) -> None:
    old = os.umask(0o022)
    try:
        write_text_atomic(tmp_path / "layout.json", "{}\n")
    finally:
        os.umask(old)
    mode = stat.S_IMODE((tmp_path / "layout.json").stat().st_mode)
    assert mode == 0o644


def test_missing_directory_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(DraggnError, match="does not exist"):
        write_text_atomic(tmp_path / "nowhere" / "file.txt", "x")


def test_text_is_utf8(tmp_path: Path) -> None:
    write_text_atomic(tmp_path / "t.txt", "café → room\n")
    assert (tmp_path / "t.txt").read_bytes() == "café → room\n".encode()


# -- bounded JSON reads ---------------------------------------------------------------------


@given(depth=st.integers(MAX_JSON_DEPTH + 1, 20_000), opener=st.sampled_from(["[", '{"a":']))
def test_json_nested_too_deep_is_a_decode_error_not_recursion(depth: int, opener: str) -> None:
    closer = "]" if opener == "[" else "}"
    text = opener * depth + "1" + closer * depth
    with pytest.raises(json.JSONDecodeError, match=f"nested deeper than {MAX_JSON_DEPTH}"):
        parse_json(text)


@given(depth=st.integers(1, MAX_JSON_DEPTH))
def test_json_within_the_depth_limit_parses(depth: int) -> None:
    assert parse_json("[" * depth + "]" * depth) is not None


def test_brackets_inside_strings_do_not_count() -> None:
    text = json.dumps({"text": "[" * 5000, "quote": '\\"[{'})
    assert parse_json(text)["text"] == "[" * 5000


@pytest.mark.parametrize(
    ("text", "line", "column"),
    [('{"a": 1, "a": 2}', 1, 10), ('{\n "x": {"b": 1,\n  "b": 2}}', 3, 3)],
)
def test_duplicate_keys_are_refused_where_they_repeat(text: str, line: int, column: int) -> None:
    with pytest.raises(json.JSONDecodeError, match="duplicate key") as caught:
        parse_json(text)
    assert (caught.value.lineno, caught.value.colno) == (line, column)


@pytest.mark.parametrize("text", ['"\\' * 200_000, '"' + "a" * 1_000_000, '["\\"' * 100_000])
def test_unterminated_strings_are_scanned_once(text: str) -> None:
    """Each unclosed quote is scanned to its end once, not again from every later quote (a
    regular expression that backtracked there took hours on these)."""
    with pytest.raises(json.JSONDecodeError):
        parse_json(text)
