"""Caches bounded by bytes, not entries: what planning keeps between calls must come back.

A count of entries bounds nothing when entries differ in size by four orders of magnitude:
a distance table of the classic world is 100 ints, one of a 100 x 100 world is 10 000, and
sixteen compiled 1000 x 1000 layouts held 1.6 GB. So every cache here charges each entry
an estimate of the bytes it holds (:func:`estimate_bytes`, conservative: CPython's object
headers and one boxed int per large value included) and evicts the least recently used
entries until the total is within its budget.

The estimates are cheap (no walk of nested objects beyond one level) and deliberately on the
high side; ``tests/planning/test_cache_memory.py`` checks the process's resident size stays
under a ceiling while a sequence of large distinct worlds is served.
"""

from __future__ import annotations

import sys
import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Generic, TypeVar

K = TypeVar("K", bound=Hashable)
V = TypeVar("V")

#: bytes of one boxed ``int`` outside CPython's small-int cache (values above 256)
BOXED_INT_BYTES = 32
#: what a set or dict slot costs beyond its key's own object (hash, pointers, spare room)
SLOT_BYTES = 48


def tuple_bytes(length: int, boxed: int) -> int:
    """A tuple of ``length`` ints, ``boxed`` of which are not shared small ints."""
    return 56 + 8 * length + BOXED_INT_BYTES * boxed


def estimate_bytes(value: object) -> int:
    """A conservative size of a cached value: a tuple or set of ints, a dict of int pairs.

    Anything else is charged its shallow ``sys.getsizeof``; callers that cache objects
    holding more (closures with their own tables) pass an explicit size instead.
    """
    if isinstance(value, tuple):
        boxed = sum(1 for v in value if not isinstance(v, int) or not -5 <= v <= 256)
        return tuple_bytes(len(value), boxed)
    if isinstance(value, frozenset | set):
        return 216 + len(value) * (SLOT_BYTES + BOXED_INT_BYTES)
    if isinstance(value, dict):
        # keys are small tuples of ints (about 120 bytes with their ints), values ints
        return 232 + len(value) * (SLOT_BYTES + 120 + BOXED_INT_BYTES)
    return sys.getsizeof(value)


class ByteBudgetCache(Generic[K, V]):
    """A least-recently-used map whose entries together stay within ``max_bytes``.

    Safe to share between threads (the HTTP server plans in a thread pool). An entry larger
    than the whole budget is not kept at all: computing it again is the price of a bound.
    """

    def __init__(self, max_bytes: int, on_change: Callable[[int], None] | None = None) -> None:
        """``on_change(delta)`` hears of every change of :attr:`nbytes` (a cache that holds
        this one as part of an entry re-charges that entry)."""
        if max_bytes < 0:
            raise ValueError(f"max_bytes must be at least 0, got {max_bytes}")
        self.max_bytes = max_bytes
        self.on_change = on_change
        self._entries: OrderedDict[K, tuple[V, int]] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()

    @property
    def nbytes(self) -> int:
        """The estimated bytes the entries hold now."""
        return self._bytes

    def __len__(self) -> int:
        return len(self._entries)

    def held(self) -> list[K]:
        """The keys held, least recently used first (a copy)."""
        with self._lock:
            return list(self._entries)

    def get(self, key: K) -> V | None:
        """The value for ``key`` (now the most recently used), or ``None``."""
        with self._lock:
            entry = self._entries.get(key)
            if entry is None:
                return None
            self._entries.move_to_end(key)
            return entry[0]

    def put(self, key: K, value: V, nbytes: int | None = None) -> V:
        """Keep ``value`` (charged ``nbytes``, default :func:`estimate_bytes`); returns it.

        Putting a key again replaces its charge, so a value that grew is re-measured.
        Least recently used entries go until the total fits.
        """
        size = estimate_bytes(value) if nbytes is None else nbytes
        with self._lock:
            before = self._bytes
            old = self._entries.pop(key, None)
            if old is not None:
                self._bytes -= old[1]
            if size <= self.max_bytes:
                self._entries[key] = (value, size)
                self._bytes += size
                self._evict(keep=key)
            delta = self._bytes - before
        if delta and self.on_change is not None:
            self.on_change(delta)
        return value

    def adjust(self, key: K, delta: int) -> None:
        """Add ``delta`` to the charge of ``key``'s entry (it grew); others go if need be.

        An entry that alone outgrows the budget goes too.
        """
        with self._lock:
            entry = self._entries.get(key)
            if entry is None:
                return
            self._entries[key] = (entry[0], entry[1] + delta)
            self._bytes += delta
            self._evict(keep=key)
            if self._bytes > self.max_bytes:
                _, freed = self._entries.pop(key)
                self._bytes -= freed

    def _evict(self, keep: K) -> None:
        """Drop least recently used entries other than ``keep`` until the total fits."""
        while self._bytes > self.max_bytes and len(self._entries) > 1:
            oldest = next(iter(self._entries))
            if oldest == keep:
                self._entries.move_to_end(keep)
                oldest = next(iter(self._entries))
            _, freed = self._entries.pop(oldest)
            self._bytes -= freed

    def resize(self, max_bytes: int) -> None:
        """A new budget; least recently used entries go until the total fits it."""
        if max_bytes < 0:
            raise ValueError(f"max_bytes must be at least 0, got {max_bytes}")
        with self._lock:
            self.max_bytes = max_bytes
            before = self._bytes
            while self._bytes > max_bytes and self._entries:
                _, (_, freed) = self._entries.popitem(last=False)
                self._bytes -= freed
            delta = self._bytes - before
        if delta and self.on_change is not None:
            self.on_change(delta)

    def clear(self) -> None:
        with self._lock:
            delta = -self._bytes
            self._entries.clear()
            self._bytes = 0
        if delta and self.on_change is not None:
            self.on_change(delta)
