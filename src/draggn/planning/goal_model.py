"""A grounded goal compiled against a state: target cells per object, a test and a heuristic.

A goal is a conjunction, so every proposition about the same object narrows the set of cells
that object may end in (``blockInRoom b r`` and ``blockInDoor b d`` intersect). Attribute
tests (``roomIsRed room1``) do not depend on the state at all and are decided once.

The heuristic is admissible: never above the true plan length. Every action moves the agent
at most one cell and at most one block one cell, through free cells (a pull can take a block
anywhere a push cannot, so the free-cell graph is exact for blocks too). Hence, for the
blocks not yet in their target cells, the plan needs at least the sum of their BFS distances
to their targets of block-moving actions, plus, before the first of them, the agent's walk
to a cell next to one of those blocks. When the agent has a target too, the last of those
block moves leaves the agent next to some block's target cell, from where it still has to
walk to its own target: the least such walk over the constrained blocks is added. The
agent's own distance to its target gives a second bound; ``h`` is the larger of the two.

Two more bounds sharpen it: for each block alone, the exact cost of the
one-block abstraction of :mod:`draggn.planning.abstraction` (walks around the block to
push it round corners included), and, with several blocks to move, a first-touch tour: the
agent must reach every such block in some order and then move the last one all the way.
Each is a lower bound on its own; ``h`` is the largest. The counting bounds are also
consistent; the sharper ones need not be, which is why A* re-opens states it reaches again
more cheaply (:func:`draggn.planning.search.astar`).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from itertools import pairwise, permutations

from draggn.constants import ObjectKind
from draggn.planning.abstraction import Delivery, delivery_values
from draggn.planning.compiled import INF, CompiledLayout, LazyDistances, SearchState
from draggn.planning.memory import SLOT_BYTES, tuple_bytes
from draggn.world.goals import ATTRIBUTE_TESTS, RELATION_SIGNATURE, Goal, Relation
from draggn.world.state import State

Heuristic = Callable[[SearchState], int]

#: the tour bound tries every order of the unplaced blocks, so only for a few of them
MAX_TOUR_BLOCKS = 3
#: bytes of distance tables from block cells one heuristic keeps at hand (the oldest go
#: first): a cached heuristic must not hold unbounded memory
MAX_LOCAL_BYTES = 24 * 1024 * 1024
#: memoised one-block bounds per block before the memo starts again
MAX_MEMO = 1 << 16


def heuristic_bytes(compiled: CompiledLayout, n_blocks: int) -> int:
    """At most what one heuristic of :func:`make_heuristic` holds besides shared tables."""
    n_cells = compiled.n_cells
    tables = min(MAX_LOCAL_BYTES, n_cells * tuple_bytes(n_cells, n_cells))
    return tables + n_blocks * min(MAX_MEMO, n_cells * n_cells) * (SLOT_BYTES + 64)


@dataclass(frozen=True)
class GoalModel:
    """Target cells of the agent (``None``: unconstrained) and of each constrained block."""

    agent_target: frozenset[int] | None
    block_targets: tuple[tuple[int, frozenset[int]], ...]
    #: why the goal cannot hold whatever the agent does, or ``None``
    impossible: str | None

    def goal_test(self) -> Callable[[SearchState], bool]:
        """Whether a key has the agent and every constrained block in their targets (fast)."""
        agent_target = self.agent_target
        targets = tuple((2 + i, cells) for i, cells in self.block_targets)
        if agent_target is None:
            return lambda s: all(s[k] in cells for k, cells in targets)
        if not targets:
            return lambda s: s[0] in agent_target
        return lambda s: s[0] in agent_target and all(s[k] in cells for k, cells in targets)


def compile_goal(goal: Goal, state: State, compiled: CompiledLayout) -> GoalModel:
    """Target cell sets for ``goal`` in ``state``'s world (objects must have been checked)."""
    layout = state.layout
    block_index = {b.name: i for i, b in enumerate(state.blocks)}
    agent_target: frozenset[int] | None = None
    block_sets: dict[int, frozenset[int]] = {}
    impossible: str | None = None
    for proposition in goal:
        if proposition.predicate in ATTRIBUTE_TESTS:
            if not proposition.holds(state) and impossible is None:
                impossible = f"{proposition} is false (attributes never change)"
            continue
        relation = Relation(proposition.predicate)
        subject, region_name = proposition.args
        if RELATION_SIGNATURE[relation][1] is ObjectKind.ROOM:
            cells = compiled.region_indices(layout.room(region_name).interior_cells())
        else:
            cells = compiled.region_indices(layout.door(region_name).cells())
        if relation in (Relation.AGENT_IN_ROOM, Relation.AGENT_IN_DOOR):
            agent_target = cells if agent_target is None else agent_target & cells
            if not agent_target and impossible is None:
                impossible = f"no free cell satisfies every condition on {subject}"
        else:
            index = block_index[subject]
            current = block_sets.get(index)
            block_sets[index] = cells if current is None else current & cells
            if not block_sets[index] and impossible is None:
                impossible = f"no free cell satisfies every condition on {subject}"
    if impossible is None:
        impossible = _crowded(agent_target, block_sets, state)
    return GoalModel(agent_target, tuple(sorted(block_sets.items())), impossible)


def _crowded(
    agent_target: frozenset[int] | None, block_sets: dict[int, frozenset[int]], state: State
) -> str | None:
    """Pigeonhole: more objects must share one target set than it has cells."""
    demand: Counter[frozenset[int]] = Counter(block_sets.values())
    if agent_target is not None:
        demand[agent_target] += 1
    for cells, count in demand.items():
        if count > len(cells):
            return f"{count} objects must fit in a region of {len(cells)} free cell(s)"
    return None


def make_heuristic(
    model: GoalModel,
    compiled: CompiledLayout,
    blocked: frozenset[int],
    max_states: int | None = None,
) -> Heuristic:
    """The admissible heuristic of the module docstring; :data:`INF` marks dead states.

    ``blocked`` cells (locked doors) count as walls in the distance tables: nothing can
    enter them, provided no object stands in one to begin with (callers pass an empty set
    then). ``max_states`` caps the work of the one-block abstraction per block (a caller's
    node budget: the set-up must not outlast the search it serves); past it that bound is
    weaker but still admissible.
    """
    agent_dist = (
        None if model.agent_target is None else compiled.distances(model.agent_target, blocked)
    )
    block_dists = tuple(
        (2 + i, compiled.distances(cells, blocked)) for i, cells in model.block_targets
    )
    deliveries: tuple[Delivery, ...] = tuple(
        delivery_values(compiled, cells, model.agent_target, blocked, max_states)
        for _, cells in model.block_targets
    )
    finish = 0
    if agent_dist is not None and model.block_targets:
        finish = min(
            max(0, min((agent_dist[c] for c in cells), default=INF) - 1)
            for _, cells in model.block_targets
        )
    from_cell: dict[int, LazyDistances] = {}
    local_tables = max(16, MAX_LOCAL_BYTES // tuple_bytes(compiled.n_cells, compiled.n_cells))
    neighbour = compiled.neighbour

    def distances_from(cell: int) -> LazyDistances:
        table = from_cell.get(cell)
        if table is None:
            if len(from_cell) >= local_tables:
                del from_cell[next(iter(from_cell))]  # the oldest goes
            table = from_cell[cell] = compiled.distances_from(cell, blocked)
        return table

    def delivery(found: Delivery, a: int, b: int) -> int:
        """Least over the block's sides of walking there plus the abstract delivery."""
        values, floor = found.values, found.floor
        best = INF
        for table in neighbour:
            side = table[b]
            if side < 0:
                continue
            value = values.get((b, side), floor)
            if value < INF:
                total = value + distances_from(side)[a]
                if total < best:
                    best = total
        return best

    def tour(a: int, pending: list[tuple[int, int]]) -> int:
        """First-touch tour: reach every pending block's side in some order, then push."""
        best = INF
        for order in permutations(pending):
            first = order[0][0]
            total = distances_from(first)[a] - 1
            for (b, _), (c, _) in pairwise(order):
                gap = distances_from(b)[c] - 2
                if gap > 0:
                    total += gap
            total += order[-1][1]
            if total < best:
                best = total
        return best

    # delivery() depends on the agent and that one block only: memoise it per block
    delivered: list[dict[int, int]] = [{} for _ in deliveries]
    n_cells = compiled.n_cells

    def heuristic(s: SearchState) -> int:
        a = s[0]
        h = 0 if agent_dist is None else agent_dist[a]
        h_blocks = 0
        approach = INF
        pending: list[tuple[int, int]] = []
        for n, (k, table) in enumerate(block_dists):
            b = s[k]
            d = table[b]
            if d:
                if d >= INF:
                    return INF
                h_blocks += d
                walk = distances_from(b)[a] - 1
                if walk < approach:
                    approach = walk
                memo = delivered[n]
                single = memo.get(a * n_cells + b)
                if single is None:
                    if len(memo) >= MAX_MEMO:
                        memo.clear()
                    single = memo[a * n_cells + b] = delivery(deliveries[n], a, b)
                if single >= INF:
                    return INF
                if single > h:
                    h = single
                pending.append((b, n))
        if h_blocks:
            if approach >= INF - 1:
                return INF
            h_blocks += approach + finish
            if h_blocks > h:
                h = h_blocks
            if 1 < len(pending) <= MAX_TOUR_BLOCKS:
                touring = tour(a, [(b, block_dists[n][1][b]) for b, n in pending])
                if touring > h:
                    h = touring
        return h

    return heuristic
