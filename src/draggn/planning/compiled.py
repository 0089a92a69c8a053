"""A layout compiled into integer tables, so planners can expand states fast.

The reference dynamics (:mod:`draggn.world.dynamics`) work on frozen dataclasses, which is
clear but slow for search. Here a cell is one int (``y * width + x``), a neighbour is a table
look-up (``-1`` for a wall or the grid edge) and a search state is a small tuple
``(agent_cell, agent_direction, block0_cell, block1_cell, ...)``. Stochastic solvers add the
door locks at the end: ``(..., lock0, lock1, ...)`` as :class:`DoorLock` ints.

Every transition here must equal the reference one; ``tests/planning`` property-tests that.
Semantics follow :func:`draggn.world.dynamics.transitions` (a locked door turns a move back).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

from draggn.constants import Action, Direction, DoorLock
from draggn.planning.limits import check_deadline
from draggn.planning.memory import ByteBudgetCache, tuple_bytes
from draggn.world.dynamics import PERPENDICULAR, Dynamics
from draggn.world.layout import Layout
from draggn.world.objects import Agent, Cell
from draggn.world.state import State

#: distance of an unreachable cell in the BFS tables
INF = 1 << 30

#: bytes of derived tables (distances, the abstraction's values, temporal bounds) one
#: compiled layout keeps; a distance table of a 100 x 100 layout is 80-400 KB
MAX_TABLE_BYTES = 64 * 1024 * 1024
#: bytes all cached compiled layouts keep together, their tables included: past it the least
#: recently planned-for layouts are dropped (see :mod:`draggn.planning.memory`)
MAX_CACHE_BYTES = 160 * 1024 * 1024
#: estimated bytes per grid cell of a compiled layout's own tables and of its Layout's
#: look-ups (neighbours, ``near`` sets, door and wall maps), measured with tracemalloc
BYTES_PER_CELL = 900

#: ``OPPOSITE[d]`` for directions numbered as :class:`Direction`
OPPOSITE: tuple[int, ...] = tuple(int(Direction(d).opposite) for d in range(4))
PULL = int(Action.PULL)
_UNKNOWN, _UNLOCKED, _LOCKED = int(DoorLock.UNKNOWN), int(DoorLock.UNLOCKED), int(DoorLock.LOCKED)

SearchState = tuple[int, ...]
Successors = Callable[[SearchState], list[tuple[int, SearchState]]]


@dataclass(frozen=True, eq=False)
class CompiledLayout:
    """Static tables of one layout: free cells, neighbours, door membership."""

    layout: Layout
    width: int
    height: int
    #: ``neighbour[d][c]``: the cell one step from ``c`` in direction ``d``, or -1 (wall/edge)
    neighbour: tuple[tuple[int, ...], ...]
    #: door index of each cell (boundary included), or -1
    door_of: tuple[int, ...]
    #: derived tables of this layout, keyed ``(owner, ...)`` by the module that owns them,
    #: within :data:`MAX_TABLE_BYTES`
    tables: ByteBudgetCache[Hashable, Any] = field(
        default_factory=lambda: ByteBudgetCache(MAX_TABLE_BYTES), repr=False
    )

    @property
    def nbytes(self) -> int:
        """Estimated bytes this compiled layout holds, its cached tables included."""
        return BYTES_PER_CELL * self.n_cells + self.tables.nbytes

    @cached_property
    def near(self) -> tuple[frozenset[int], ...]:
        """``near[c]``: the free neighbours of cell ``c``."""
        neighbour = self.neighbour
        return tuple(frozenset(t[c] for t in neighbour if t[c] >= 0) for c in range(self.n_cells))

    @property
    def n_cells(self) -> int:
        return self.width * self.height

    def index(self, cell: Cell) -> int:
        return cell[1] * self.width + cell[0]

    def cell(self, index: int) -> Cell:
        return (index % self.width, index // self.width)

    def free(self, index: int) -> bool:
        x, y = self.cell(index)
        return not self.layout.is_wall(x, y)

    def region_indices(self, cells: Iterable[Cell]) -> frozenset[int]:
        """The free cells among ``cells``, as indices (cells off the grid are dropped)."""
        return frozenset(self.index(c) for c in cells if not self.layout.is_wall(c[0], c[1]))

    def locked_cells(self, locks: tuple[int, ...] | tuple[DoorLock, ...]) -> frozenset[int]:
        """Cells of the doors whose lock is ``LOCKED``."""
        if not locks:
            return frozenset()
        locked_doors = {i for i, lock in enumerate(locks) if int(lock) == _LOCKED}
        return frozenset(c for c, door in enumerate(self.door_of) if door in locked_doors)

    def distances(self, sources: frozenset[int], blocked: frozenset[int]) -> tuple[int, ...]:
        """Moves from every cell to the nearest of ``sources`` (multi-source BFS, cached).

        ``blocked`` cells (locked doors) are treated as walls. Unreachable cells get :data:`INF`.
        """
        key = ("distances", sources, blocked)
        cached = self.tables.get(key)
        if cached is not None:
            return cached
        check_deadline("computing distance tables")
        dist = [INF] * self.n_cells
        queue: deque[int] = deque()
        for source in sources:
            if source not in blocked:
                dist[source] = 0
                queue.append(source)
        near = self.near
        popleft, append = queue.popleft, queue.append
        boxed = 0  # distances above 256 are ints of their own (for the size estimate)
        while queue:
            cell = popleft()
            next_distance = dist[cell] + 1
            for other in near[cell]:
                if dist[other] == INF and other not in blocked:
                    dist[other] = next_distance
                    append(other)
                    if next_distance > 256:
                        boxed += 1
        result = tuple(dist)
        self.tables.put(key, result, tuple_bytes(len(result), boxed))
        return result

    def distances_from(self, source: int, blocked: frozenset[int]) -> LazyDistances:
        """Moves between ``source`` and other cells, searched only as far as asked (see
        :class:`LazyDistances`); not cached here, callers keep the ones they reuse."""
        return LazyDistances(self.near, source, blocked)

    # -- state conversion ---------------------------------------------------------------------

    def encode(self, state: State) -> SearchState:
        """Positions only: ``(agent, direction, block cells...)``."""
        agent = state.agent
        return (
            agent.y * self.width + agent.x,
            int(agent.direction),
            *(b.y * self.width + b.x for b in state.blocks),
        )

    def encode_full(self, state: State) -> SearchState:
        """Positions and door locks (one int per door; ``UNLOCKED`` when doors cannot lock)."""
        locks = state.locks or tuple(DoorLock.UNLOCKED for _ in self.layout.doors)
        return (*self.encode(state), *(int(lock) for lock in locks))

    def decode(self, template: State, key: SearchState) -> State:
        """The :class:`State` with ``key``'s positions (and locks, for a full key)."""
        n_blocks = len(template.blocks)
        agent_cell = self.cell(key[0])
        agent = Agent(agent_cell[0], agent_cell[1], Direction(key[1]), name=template.agent.name)
        blocks = tuple(
            block.moved_to(self.cell(key[2 + i])) for i, block in enumerate(template.blocks)
        )
        locks = template.locks
        if len(key) > 2 + n_blocks and template.locks:
            locks = tuple(DoorLock(v) for v in key[2 + n_blocks :])
        return replace(template, agent=agent, blocks=blocks, locks=locks)


class LazyDistances:
    """Moves from one cell to others, found by a breadth-first search that goes only as far
    as the farthest cell asked about so far.

    The heuristic asks how far the agent is from a block (or a side of it), and the agent
    is usually a step or two away: a whole table per block cell cost a search of the whole
    world (15-20 ms at 100 x 100) where a few cells would do. Moves are reversible, so the
    distance from ``source`` to a cell is also the distance back.
    """

    __slots__ = ("_blocked", "_dist", "_near", "_queue", "reached")

    def __init__(self, near: tuple[frozenset[int], ...], source: int, blocked: frozenset[int]):
        self._near = near
        self._blocked = blocked
        self._dist = [INF] * len(near)
        self._queue: deque[int] = deque()
        #: cells whose distance is known so far
        self.reached = 0
        if source not in blocked:
            self._dist[source] = 0
            self._queue.append(source)
            self.reached = 1

    def nbytes(self) -> int:
        return tuple_bytes(len(self._dist), self.reached)

    def __getitem__(self, cell: int) -> int:
        dist = self._dist
        known = dist[cell]
        if known < INF or not self._queue:
            return known
        queue, near, blocked = self._queue, self._near, self._blocked
        reached = self.reached
        while queue:
            here = queue.popleft()
            step = dist[here] + 1
            for other in near[here]:
                if dist[other] == INF and other not in blocked:
                    dist[other] = step
                    queue.append(other)
                    reached += 1
            if dist[cell] < INF:
                break
        self.reached = reached
        return dist[cell]


#: compiled layouts by layout (layouts hash by content), within :data:`MAX_CACHE_BYTES`
_COMPILED: ByteBudgetCache[Layout, CompiledLayout] = ByteBudgetCache(MAX_CACHE_BYTES)


def compile_layout(layout: Layout) -> CompiledLayout:
    """Tables for ``layout``, cached within :data:`MAX_CACHE_BYTES` (see :func:`cached_bytes`).

    A layout is charged for its own tables and for every derived table it gathers later,
    as it gathers them, so the cache drops the least recently used layouts as soon as the
    total passes its budget.
    """
    compiled = _COMPILED.get(layout)
    if compiled is None:
        check_deadline("compiling the layout")
        compiled = _compile(layout)
        _COMPILED.put(layout, compiled, compiled.nbytes)
        # tables gathered later re-charge the layout, and may push older layouts out
        compiled.tables.on_change = lambda delta: _COMPILED.adjust(layout, delta)
    return compiled


def cached_bytes() -> int:
    """Estimated bytes the compiled-layout cache holds, tables included."""
    return _COMPILED.nbytes


def set_cache_budget(max_bytes: int = MAX_CACHE_BYTES) -> None:
    """Bound the compiled-layout cache, tables included, at ``max_bytes`` from now on (a
    server with less memory to spare; tests). Layouts over it are dropped at once."""
    _COMPILED.resize(max_bytes)


def clear_cache() -> None:
    """Forget every compiled layout (tests and benchmarks that measure cold calls)."""
    _COMPILED.clear()


def _compile(layout: Layout) -> CompiledLayout:
    width, height = layout.width, layout.height
    neighbour: list[tuple[int, ...]] = []
    for direction in Direction:
        dx, dy = direction.delta
        row = []
        for y in range(height):
            for x in range(width):
                nx, ny = x + dx, y + dy
                ok = not layout.is_wall(x, y) and not layout.is_wall(nx, ny)
                row.append(ny * width + nx if ok else -1)
        neighbour.append(tuple(row))
    door_of = []
    door_index = {door.name: i for i, door in enumerate(layout.doors)}
    for y in range(height):
        for x in range(width):
            door = layout.door_at(x, y)
            door_of.append(-1 if door is None else door_index[door.name])
    # at most half the whole cache's budget, so one layout's tables never push it out
    tables: ByteBudgetCache[Hashable, Any] = ByteBudgetCache(
        min(MAX_TABLE_BYTES, _COMPILED.max_bytes // 2)
    )
    return CompiledLayout(layout, width, height, tuple(neighbour), tuple(door_of), tables)


def deterministic_successors(compiled: CompiledLayout, locked: frozenset[int]) -> Successors:
    """The successor function of the deterministic world with ``locked`` door cells.

    Returns ``(action, successor)`` pairs; actions that change nothing are left out. A move
    into (or pushing a block into) a locked cell changes nothing, as in the reference.
    """
    north, south, east, west = compiled.neighbour
    tables = ((0, north), (1, south), (2, east), (3, west))
    neighbour = compiled.neighbour
    opposite = OPPOSITE

    def successors(s: SearchState) -> list[tuple[int, SearchState]]:
        a = s[0]
        d = s[1]
        blocks = s[2:]
        out: list[tuple[int, SearchState]] = []
        for act, table in tables:
            n = table[a]
            if n < 0:
                if d != act:
                    out.append((act, (a, act, *blocks)))
            elif n in blocks:
                nn = table[n]
                if nn >= 0 and nn not in blocks:
                    if n in locked or nn in locked:
                        continue
                    i = blocks.index(n)
                    out.append((act, (n, act, *blocks[:i], nn, *blocks[i + 1 :])))
                elif d != act:
                    out.append((act, (a, act, *blocks)))
            elif n not in locked:
                out.append((act, (n, act, *blocks)))
        f = neighbour[d][a]
        if f >= 0 and f in blocks:
            i = blocks.index(f)
            out.append((PULL, (f, opposite[d], *blocks[:i], a, *blocks[i + 1 :])))
        return out

    return successors


# -- stochastic transitions over full keys (positions + locks) --------------------------------


@dataclass(frozen=True)
class StochasticModel:
    """Transitions of the world under :class:`Dynamics`, on full keys (positions + locks)."""

    compiled: CompiledLayout
    n_blocks: int
    dynamics: Dynamics

    def transitions(self, s: SearchState, action: int) -> list[tuple[float, SearchState]]:
        """Outcome distribution, merged per successor, in the reference's order."""
        if action == PULL:
            return [(1.0, self._pull(s))]
        slip = self.dynamics.slip_probability
        weighted = [(1.0 - slip, action)]
        if slip > 0.0:
            weighted += [(slip / 2.0, int(side)) for side in PERPENDICULAR[Direction(action)]]
        merged: dict[SearchState, float] = {}
        for weight, actual in weighted:
            if weight <= 0.0:
                continue
            for probability, successor in self._move_outcomes(s, actual):
                merged[successor] = merged.get(successor, 0.0) + weight * probability
        return [(p, succ) for succ, p in merged.items() if p > 0.0]

    def _pull(self, s: SearchState) -> SearchState:
        a, d = s[0], s[1]
        nb = self.n_blocks
        blocks = s[2 : 2 + nb]
        f = self.compiled.neighbour[d][a]
        if f < 0 or f not in blocks:
            return s
        i = blocks.index(f)
        return (f, OPPOSITE[d], *blocks[:i], a, *blocks[i + 1 :], *s[2 + nb :])

    def _move(self, s: SearchState, d: int) -> tuple[SearchState, list[int]]:
        nb = self.n_blocks
        a = s[0]
        blocks = s[2 : 2 + nb]
        locks = s[2 + nb :]
        table = self.compiled.neighbour[d]
        n = table[a]
        entered: list[int] = []
        moved = False
        if n >= 0 and n in blocks:
            nn = table[n]
            if nn >= 0 and nn not in blocks:
                i = blocks.index(n)
                blocks = (*blocks[:i], nn, *blocks[i + 1 :])
                entered.append(nn)
                moved = True
        elif n >= 0:
            moved = True
        if moved:
            entered.append(n)
            agent = n
        else:
            agent = a
        door_indices: list[int] = []
        if locks and moved:
            for cell in entered:
                door = self.compiled.door_of[cell]
                if door >= 0 and locks[door] != _UNLOCKED and door not in door_indices:
                    door_indices.append(door)
            if door_indices:
                new_locks = list(locks)
                for door in door_indices:
                    if new_locks[door] == _UNKNOWN:
                        new_locks[door] = _UNLOCKED
                locks = tuple(new_locks)
        return (agent, d, *blocks, *locks), door_indices

    def _move_outcomes(self, s: SearchState, d: int) -> list[tuple[float, SearchState]]:
        moved, door_indices = self._move(s, d)
        if not door_indices:
            return [(1.0, moved)]
        base = 2 + self.n_blocks
        if any(s[base + i] == _LOCKED for i in door_indices):
            return [(1.0, s)]
        p_open = (1.0 - self.dynamics.lock_probability) ** len(door_indices)
        outcomes = [(p_open, moved)] if p_open > 0.0 else []
        if p_open < 1.0:
            locked = list(s)
            for i in door_indices:
                locked[base + i] = _LOCKED
            outcomes.append((1.0 - p_open, tuple(locked)))
        return outcomes


#: the direction canonical states use when the agent's facing cannot matter
CANONICAL_DIRECTION = 0


def canonical(compiled: CompiledLayout, s: SearchState) -> SearchState:
    """``s`` with the agent's direction forgotten when no block is next to the agent.

    Facing only matters for ``pull``, which needs a block in the faced cell; with no block
    adjacent, every action's outcome is the same whatever the agent faces (a move sets the
    facing anew, a pull does nothing), and a block cannot come next to the agent without the
    agent moving. States that differ only there are interchangeable for planning, so search
    keeps one of them: up to four times fewer states.
    """
    if s[1] == CANONICAL_DIRECTION or not compiled.near[s[0]].isdisjoint(s[2:]):
        return s
    return (s[0], CANONICAL_DIRECTION, *s[2:])


def canonical_successors(compiled: CompiledLayout, locked: frozenset[int]) -> Successors:
    """:func:`deterministic_successors` on canonical states (see :func:`canonical`).

    Successors are canonical too; a successor equal to its state (turning in place where
    facing does not matter) is left out.
    """
    exact = deterministic_successors(compiled, locked)
    near = compiled.near

    def successors(s: SearchState) -> list[tuple[int, SearchState]]:
        out = []
        for action, t in exact(s):
            if t[1] != CANONICAL_DIRECTION and near[t[0]].isdisjoint(t[2:]):
                t = (t[0], CANONICAL_DIRECTION, *t[2:])
            if t != s:
                out.append((action, t))
        return out

    return successors
