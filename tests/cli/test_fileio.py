"""Atomic writes: whole files with ordinary permissions, clear errors, no litter."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.errors import DraggnError
from draggn.fileio import write_bytes_atomic, write_text_atomic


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
