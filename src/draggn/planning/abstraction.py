"""A one-block abstraction of Cleanup World: exact costs of delivering one block, cheaply.

The abstract state is ``(block cell, agent cell)`` with the agent next to the block; its
facing direction and every other block are forgotten. Transitions, each at its real cost:

* push: the agent on the side opposite ``d`` moves the block one cell in ``d`` (cost 1);
* pull: agent and block swap cells (cost 1);
* walk around: the agent goes from one side of the block to another without touching it
  (cost: the shortest such walk).

Forgetting facing only removes costs (a pull needs the agent to face the block), and other
blocks can only get in the way (moving or swapping with one still moves the agent one cell),
so the abstract cost-to-go is a lower bound on the real one: an admissible heuristic. Unlike
the plain block distance it counts the walks needed to push a block round a corner or
through a door, which is where most of the search effort went.

Values come from one backward Dijkstra per (target cells, agent target, locked cells),
cached on the compiled layout. The Dijkstra may be cut short (a node budget smaller than the
abstraction, or the call's deadline): the values settled by then are exact, and every state
not settled yet costs at least the last value settled, which :class:`Delivery` keeps as its
``floor`` — still a lower bound, so the heuristic stays admissible, only weaker.

Most walks around a block are the two- or four-step walks round its corner cells; those are
read off the neighbour tables (:func:`_local_walk`), and only the others searched for.
"""

from __future__ import annotations

import heapq
from collections import deque
from dataclasses import dataclass

from draggn.planning.compiled import INF, CompiledLayout
from draggn.planning.limits import check_deadline
from draggn.planning.memory import BOXED_INT_BYTES, SLOT_BYTES

AbstractValues = dict[tuple[int, int], int]
#: the longest walk round a block searched for: a longer (or impossible) one is charged
#: ``MAX_WALK + 1``, a lower bound on it, so a block in a doorway of a large world does not
#: cost a search of the whole world per cell
MAX_WALK = 32
#: estimated bytes of one block cell's side walks (up to 12 entries of int pairs)
WALKS_BYTES = 1200
#: abstract states settled between two looks at the clock
CLOCK_EVERY = 2048


@dataclass(frozen=True)
class Delivery:
    """Cost-to-go of abstract states ``(block, agent)``; a missing state costs ``floor``.

    ``floor`` is :data:`INF` when the Dijkstra ran to the end (a missing state cannot reach
    the goal), else the last cost it settled (a lower bound for every unsettled state).
    """

    values: AbstractValues
    floor: int = INF

    @property
    def complete(self) -> bool:
        return self.floor >= INF

    def nbytes(self) -> int:
        return 232 + len(self.values) * (SLOT_BYTES + 120 + BOXED_INT_BYTES)


def _local_walk(compiled: CompiledLayout, d1: int, first: int, d2: int, second: int) -> int | None:
    """The walk between two sides of a block (``first`` in direction ``d1`` of it,
    ``second`` in ``d2``) round its corner cells, or ``None``.

    Two perpendicular sides are at least 2 moves apart (4 for opposite ones, which must
    step off the block's line and back); when the corner cells allow that walk it is the
    shortest. Locked cells are not checked here: callers with any use :func:`side_walks`'
    search.
    """
    neighbour = compiled.neighbour
    north, south, east, west = neighbour
    if d1 // 2 != d2 // 2:  # perpendicular: first -> corner -> second
        corner = neighbour[d2][first]
        return 2 if corner >= 0 and neighbour[d1 ^ 1][corner] == second else None
    # opposite sides (north/south or east/west): round either side of the block
    across = (east, west) if d1 < 2 else (north, south)
    back = neighbour[d2]
    for out, home in ((across[0], across[1]), (across[1], across[0])):
        a = out[first]
        b = back[a] if a >= 0 else -1
        c = back[b] if b >= 0 else -1
        if c >= 0 and home[c] == second:
            return 4
    return None


def side_walks(
    compiled: CompiledLayout, block: int, blocked: frozenset[int]
) -> dict[tuple[int, int], int]:
    """Shortest walks between the free sides of ``block`` that avoid the block's cell.

    :func:`delivery_values` keeps them per layout, with its values.
    """
    sides = [
        (d, t[block])
        for d, t in enumerate(compiled.neighbour)
        if t[block] >= 0 and t[block] not in blocked
    ]
    walks: dict[tuple[int, int], int] = {}
    for i, (d1, start) in enumerate(sides):
        targets = set()
        for d2, end in sides[i + 1 :]:
            walk = None if blocked else _local_walk(compiled, d1, start, d2, end)
            if walk is None:
                targets.add(end)
            else:
                walks[(start, end)] = walks[(end, start)] = walk
        if targets:
            _search_walks(compiled, block, blocked, start, targets, walks)
    return walks


def _search_walks(
    compiled: CompiledLayout,
    block: int,
    blocked: frozenset[int],
    start: int,
    targets: set[int],
    walks: dict[tuple[int, int], int],
) -> None:
    """Breadth-first walks from ``start`` to the ``targets`` sides, round ``block``.

    Walks longer than :data:`MAX_WALK`, or impossible, are charged ``MAX_WALK + 1``: never
    more than the real walk, so the abstraction stays a lower bound.
    """
    dist = {start: 0}
    queue: deque[int] = deque((start,))
    near = compiled.near
    while queue and targets:
        cell = queue.popleft()
        here = dist[cell]
        if cell in targets:
            targets.discard(cell)
            walks[(start, cell)] = walks[(cell, start)] = here
        if here >= MAX_WALK:
            continue
        for other in near[cell]:
            if other != block and other not in dist and other not in blocked:
                dist[other] = here + 1
                queue.append(other)
    for end in targets:
        walks[(start, end)] = walks[(end, start)] = MAX_WALK + 1


def delivery_values(
    compiled: CompiledLayout,
    target: frozenset[int],
    agent_target: frozenset[int] | None,
    blocked: frozenset[int],
    max_states: int | None = None,
) -> Delivery:
    """Cost-to-go of every abstract state ``(block, agent)`` that can reach the goal.

    The goal is the block in ``target`` and then, if ``agent_target`` is given, the agent
    walking there (its plain distance). States missing from a complete result cannot reach
    it. ``max_states`` caps the states settled (the result is then partial, see
    :class:`Delivery`); the call's deadline is checked as it goes.
    """
    key = ("delivery_values", target, agent_target, blocked)
    cached = compiled.tables.get(key)
    if cached is not None and (cached.complete or max_states is None):
        return cached
    check_deadline("building the heuristic")
    neighbour = compiled.neighbour
    near = compiled.near  # free neighbours: also guards ``behind`` against row wrap-around
    agent_dist = None if agent_target is None else compiled.distances(agent_target, blocked)
    values: AbstractValues = {}
    heap: list[tuple[int, int, int]] = []
    for block in target:
        if block in blocked:
            continue
        for table in neighbour:
            side = table[block]
            if side < 0 or side in blocked:
                continue
            cost = 0 if agent_dist is None else agent_dist[side]
            if cost < INF:
                heap.append((cost, block, side))
    heapq.heapify(heap)
    limit = INF if max_states is None else max_states
    walks_key = ("side_walks", blocked)
    walks_of: dict[int, dict[tuple[int, int], int]] = compiled.tables.get(walks_key) or {}
    while heap:
        if len(values) >= limit:
            compiled.tables.put(walks_key, walks_of, 232 + len(walks_of) * WALKS_BYTES)
            return Delivery(values, heap[0][0])  # partial: not cached
        cost, block, agent = heapq.heappop(heap)
        if (block, agent) in values:
            continue
        values[(block, agent)] = cost
        if len(values) % CLOCK_EVERY == 0:
            check_deadline("building the heuristic")
        step = cost + 1
        # a pull from (agent, block) swapped into this state
        if (agent, block) not in values:
            heapq.heappush(heap, (step, agent, block))
        # a push from (agent, agent - d) where d = block - agent moved the block here
        behind = 2 * agent - block
        if behind in near[agent] and behind not in blocked and (agent, behind) not in values:
            heapq.heappush(heap, (step, agent, behind))
        # a walk around the block from another side
        walks = walks_of.get(block)
        if walks is None:
            walks = walks_of[block] = side_walks(compiled, block, blocked)
        for (start, end), walk in walks.items():
            if end == agent and (block, start) not in values:
                heapq.heappush(heap, (cost + walk, block, start))
    result = Delivery(values)
    compiled.tables.put(key, result, result.nbytes())
    compiled.tables.put(walks_key, walks_of, 232 + len(walks_of) * WALKS_BYTES)
    return result
