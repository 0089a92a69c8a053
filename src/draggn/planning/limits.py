"""Time limits of a whole planner call, set-up included.

A time budget must cover the whole planner call, not only the search: compiling the layout
and the heuristic's set-up (distance tables, the one-block abstraction of
:mod:`draggn.planning.abstraction`) took seconds on a large world before the search, and
its clock, started. :func:`time_limit` opens a deadline for the calling thread (a context
variable, so the server's worker threads each have their own) and the set-up work calls
:func:`check_deadline` between its steps, so ``plan(..., timeout=2)`` ends within about
2 s wherever the time went, with ``BUDGET_EXCEEDED`` and the reason.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

__all__ = [
    "MAX_SEARCH_BYTES",
    "BudgetExceeded",
    "check_deadline",
    "current_limit",
    "search_state_limit",
    "time_limit",
]

#: bytes the states one search holds may take (its open list, parents and costs): a search
#: over 197 blocks held 3.6 GB after 500 000 expansions, so a node budget alone is no bound
MAX_SEARCH_BYTES = 160 * 1024 * 1024
#: what one stored search state costs besides its key's ints: dict slots in the parent,
#: cost and heuristic maps, the parent link, a heap entry (measured: 450-550 bytes)
STATE_OVERHEAD_BYTES = 520


def search_state_limit(key_length: int, max_bytes: int = MAX_SEARCH_BYTES) -> int:
    """How many states of ``key_length`` ints a search may hold within ``max_bytes``."""
    return max(1, max_bytes // (STATE_OVERHEAD_BYTES + 8 * key_length))


class BudgetExceeded(Exception):
    """The search stopped on its budget; carries how many nodes it expanded."""

    def __init__(self, expanded: int, reason: str) -> None:
        super().__init__(reason)
        self.expanded = expanded
        self.reason = reason


#: the deadline of the planner call running in this thread: (perf_counter time, timeout)
_DEADLINE: ContextVar[tuple[float, float] | None] = ContextVar("draggn_deadline", default=None)


@contextmanager
def time_limit(timeout: float | None) -> Iterator[float | None]:
    """A deadline ``timeout`` seconds from now for the work of this thread (``None``: none).

    Nested limits keep the earlier deadline, so an executor's limit also bounds the planner
    calls it makes. Yields the deadline (``time.perf_counter`` seconds) in force.
    """
    outer = _DEADLINE.get()
    limit = outer
    if timeout is not None:
        mine = (time.perf_counter() + timeout, timeout)
        limit = mine if outer is None or mine[0] < outer[0] else outer
    token = _DEADLINE.set(limit)
    try:
        yield None if limit is None else limit[0]
    finally:
        _DEADLINE.reset(token)


def current_limit() -> tuple[float, float] | None:
    """The deadline in force in this thread and the timeout it came from, if any."""
    return _DEADLINE.get()


def check_deadline(what: str) -> None:
    """Raise :class:`BudgetExceeded` if this thread's deadline has passed, naming ``what``
    the time was spent on (``"building the heuristic"``)."""
    limit = _DEADLINE.get()
    if limit is not None and time.perf_counter() > limit[0]:
        raise BudgetExceeded(0, f"time budget of {limit[1]} s spent ({what})")
