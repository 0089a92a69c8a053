"""The fuzz and abuse suite: its helpers importable, and every test marked ``fuzz``.

Every property here says: whatever arrives, draggn answers with a result or one of its own
errors (a :class:`~draggn.errors.DraggnError` subclass, or ``{"error": ...}`` with a 4xx
status), within a time bound, never with an uncaught exception. The examples are
derandomized (the same ones every run, so a noisy machine or a new seed cannot make the
suite flaky), there is no per-example deadline, and ``fuzzing.time_bound`` fails an example
only when it hangs far past anything legitimate.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

_HERE = str(Path(__file__).resolve().parent)
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Every test here is marked ``fuzz`` (select with ``-m fuzz``, skip with ``-m 'not fuzz'``)."""
    for item in items:
        if "/fuzz/" in str(item.fspath):
            item.add_marker(pytest.mark.fuzz)


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "fuzz: the fuzz and abuse suite (tests/fuzz)")
