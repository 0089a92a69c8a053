"""Fixtures of the language tests."""

from __future__ import annotations

import pickle
from collections.abc import Callable
from pathlib import Path

import pytest

#: rows of each split part as the original pickles hold them: (text, label), goal texts as
#: token lists
ReleaseRows = dict[str, list[tuple[str | list[str], str]]]
WriteRelease = Callable[[Path, ReleaseRows], None]


def _write_release(root: Path, parts: ReleaseRows) -> None:
    """The same tiny release in both layouts: ``root/tsv`` folders and ``root/original``
    pickles. Both splits get the same rows."""
    for split, (folder, prefix) in {
        "standard": ("vanilla", ""),
        "unseen": ("unseen", "unseen_"),
    }.items():
        (root / "tsv" / split).mkdir(parents=True)
        (root / "original" / folder).mkdir(parents=True, exist_ok=True)
        for part, rows in parts.items():
            lines = ["text\tlabel"] + [
                f"{' '.join(t) if isinstance(t, list) else t}\t{' '.join(label.split())}"
                for t, label in rows
            ]
            (root / "tsv" / split / f"{part}.tsv").write_text(
                "\n".join(lines) + "\n", encoding="utf-8"
            )
            (root / "original" / folder / f"{prefix}{part}.pik").write_bytes(
                pickle.dumps(rows, protocol=0)
            )


@pytest.fixture()
def write_release() -> WriteRelease:
    """``write_release(root, parts)`` writes a tiny release (see :func:`_write_release`)."""
    return _write_release
