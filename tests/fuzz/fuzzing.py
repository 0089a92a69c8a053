"""Shared by the fuzz tests: Hypothesis settings and a guard against hangs.

The examples are derandomized (the same ones every run, so neither a noisy machine nor a new
seed can make the suite flaky) and have no per-example deadline; :func:`time_bound` fails an
example only when it hangs far past anything legitimate.
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager

from hypothesis import HealthCheck, settings

#: per example: far above what any input takes (the layout limit plans in about 1 s), so
#: only a hang or an unbounded computation trips it
HANG_SECONDS = 30

#: settings for every fuzz property: the same examples each run, no wall-clock deadline
FUZZ = settings(
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[
        HealthCheck.too_slow,
        HealthCheck.data_too_large,
        HealthCheck.filter_too_much,
        HealthCheck.function_scoped_fixture,
    ],
)


def fuzz(max_examples: int) -> settings:
    """:data:`FUZZ` with ``max_examples`` examples (sized so the suite takes seconds)."""
    return settings(FUZZ, max_examples=max_examples)


class Hang(AssertionError):
    """An input kept draggn busy past :data:`HANG_SECONDS`."""


@contextmanager
def time_bound(seconds: float = HANG_SECONDS) -> Iterator[None]:
    """Fail with :class:`Hang` if the block runs longer than ``seconds`` (main thread only;
    elsewhere it only runs the block)."""
    try:
        previous = signal.signal(signal.SIGALRM, _hang)
    except ValueError:  # not the main thread: no alarm available
        yield
        return
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _hang(_signum: int, _frame: object) -> None:
    raise Hang(f"still busy after {HANG_SECONDS} s")
