"""Shortest-plan search on compiled states: A* with the goal heuristic, and plain BFS.

Both share one contract: given a start key, a successor function and a goal test, return the
action sequence of a shortest plan, ``None`` when the reachable space is exhausted, or raise
:class:`BudgetExceeded` when the caller's node or time budget runs out. Both count expanded
nodes (states whose successors were generated).

A time budget covers the whole planner call, not only the search (see
:mod:`draggn.planning.limits`): the searches here stop at the earlier of their own timeout
and the call's :func:`time_limit`.
"""

from __future__ import annotations

import heapq
import time
from collections import deque
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from draggn.planning.compiled import INF, SearchState, Successors
from draggn.planning.limits import BudgetExceeded, current_limit

#: how many expansions pass between two looks at the clock
CLOCK_EVERY = 64


@dataclass(frozen=True)
class Budget:
    """Limits of one search: expanded nodes, wall-clock seconds and states held at once
    (``None``: unlimited; see :func:`~draggn.planning.limits.search_state_limit`)."""

    max_nodes: int | None = None
    timeout: float | None = None
    max_states: int | None = None

    def deadline(self) -> float | None:
        """When the search must stop: its own timeout or the call's :func:`time_limit`."""
        own = None if self.timeout is None else time.perf_counter() + self.timeout
        limit = current_limit()
        if limit is None:
            return own
        return limit[0] if own is None else min(own, limit[0])


@dataclass(frozen=True)
class SearchOutcome:
    actions: tuple[int, ...] | None
    expanded: int


def _check(expanded: int, budget: Budget, deadline: float | None, held: int = 0) -> None:
    if budget.max_nodes is not None and expanded >= budget.max_nodes:
        raise BudgetExceeded(expanded, f"node budget of {budget.max_nodes} expanded nodes spent")
    if budget.max_states is not None and held >= budget.max_states:
        raise BudgetExceeded(
            expanded, f"memory budget of {budget.max_states} search states held at once spent"
        )
    if deadline is not None and expanded % CLOCK_EVERY == 0 and time.perf_counter() > deadline:
        limit = current_limit()
        seconds = budget.timeout if limit is None else limit[1]
        raise BudgetExceeded(expanded, f"time budget of {seconds} s spent")


@contextmanager
def _counting(expanded: Callable[[], int]) -> Iterator[None]:
    """Give a deadline hit inside a successor or heuristic call the search's node count."""
    try:
        yield
    except BudgetExceeded as stop:
        if stop.expanded:
            raise
        raise BudgetExceeded(expanded(), stop.reason) from None


def _path(
    parents: dict[SearchState, tuple[SearchState, int] | None], end: SearchState
) -> tuple[int, ...]:
    actions: list[int] = []
    link = parents[end]
    while link is not None:
        previous, action = link
        actions.append(action)
        link = parents[previous]
    actions.reverse()
    return tuple(actions)


def bfs(
    start: SearchState,
    successors: Successors,
    is_goal: Callable[[SearchState], bool],
    budget: Budget = Budget(),
) -> SearchOutcome:
    """Breadth-first search: the reference for plan length (goal tested on generation)."""
    if is_goal(start):
        return SearchOutcome((), 0)
    deadline = budget.deadline()
    parents: dict[SearchState, tuple[SearchState, int] | None] = {start: None}
    frontier: deque[SearchState] = deque((start,))
    expanded = 0
    with _counting(lambda: expanded):
        while frontier:
            _check(expanded, budget, deadline, len(parents))
            s = frontier.popleft()
            expanded += 1
            for action, successor in successors(s):
                if successor in parents:
                    continue
                parents[successor] = (s, action)
                if is_goal(successor):
                    return SearchOutcome(_path(parents, successor), expanded)
                frontier.append(successor)
    return SearchOutcome(None, expanded)


def astar(
    start: SearchState,
    successors: Successors,
    is_goal: Callable[[SearchState], bool],
    heuristic: Callable[[SearchState], int],
    budget: Budget = Budget(),
    weight: float = 1.0,
) -> SearchOutcome:
    """A* with an admissible heuristic; states with heuristic :data:`INF` are dead and pruned.

    ``weight`` > 1 makes it weighted A* (``f = g + weight * h``): much faster on hard
    problems, and its plans are at most ``weight`` times longer than the shortest.

    Ties on ``f`` go to the smaller ``h`` (the deeper node), then to insertion order, so the
    result is deterministic. A state reached again more cheaply is re-opened, so plans stay
    shortest even where the heuristic is admissible but not consistent.
    """
    h0 = heuristic(start)
    if h0 >= INF:
        return SearchOutcome(None, 0)
    deadline = budget.deadline()
    parents: dict[SearchState, tuple[SearchState, int] | None] = {start: None}
    g_of: dict[SearchState, int] = {start: 0}
    h_of: dict[SearchState, int] = {start: h0}
    counter = 0
    heap: list[tuple[float, int, int, int, SearchState]] = [(weight * h0, h0, 0, 0, start)]
    expanded = 0
    push = heapq.heappush
    pop = heapq.heappop
    with _counting(lambda: expanded):
        while heap:
            _f, _h, _order, g, s = pop(heap)
            if g > g_of[s]:
                continue  # a stale entry: s was reached more cheaply since
            if is_goal(s):
                return SearchOutcome(_path(parents, s), expanded)
            _check(expanded, budget, deadline, len(g_of))
            expanded += 1
            g += 1
            for action, successor in successors(s):
                known = g_of.get(successor)
                if known is not None and known <= g:
                    continue
                h = h_of.get(successor)
                if h is None:
                    h = heuristic(successor)
                    h_of[successor] = h
                if h >= INF:
                    continue
                g_of[successor] = g
                parents[successor] = (s, action)
                counter += 1
                push(heap, (g + weight * h, h, counter, g, successor))
    return SearchOutcome(None, expanded)
