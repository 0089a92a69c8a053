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
cached on the compiled layout.
"""

from __future__ import annotations

import heapq
from collections import deque

from draggn.planning.compiled import INF, CompiledLayout

AbstractValues = dict[tuple[int, int], int]


def side_walks(
    compiled: CompiledLayout, block: int, blocked: frozenset[int]
) -> dict[tuple[int, int], int]:
    """Shortest walks between the free sides of ``block`` that avoid the block's cell."""
    cache = _walk_cache(compiled, blocked)
    known = cache.get(block)
    if known is not None:
        return known
    sides = [t[block] for t in compiled.neighbour if t[block] >= 0 and t[block] not in blocked]
    walks: dict[tuple[int, int], int] = {}
    for i, start in enumerate(sides):
        targets = set(sides[i + 1 :])
        if not targets:
            continue
        dist = {start: 0}
        queue: deque[int] = deque((start,))
        while queue and targets:
            cell = queue.popleft()
            if cell in targets:
                targets.discard(cell)
                walks[(start, cell)] = walks[(cell, start)] = dist[cell]
            for table in compiled.neighbour:
                other = table[cell]
                if other >= 0 and other != block and other not in dist and other not in blocked:
                    dist[other] = dist[cell] + 1
                    queue.append(other)
    cache[block] = walks
    return walks


def _walk_cache(
    compiled: CompiledLayout, blocked: frozenset[int]
) -> dict[int, dict[tuple[int, int], int]]:
    walks = compiled.caches.setdefault("side_walks", {})
    cache = walks.get(blocked)
    if cache is None:
        if len(walks) > 64:
            walks.clear()
        cache = walks[blocked] = {}
    return cache


def delivery_values(
    compiled: CompiledLayout,
    target: frozenset[int],
    agent_target: frozenset[int] | None,
    blocked: frozenset[int],
) -> AbstractValues:
    """Cost-to-go of every abstract state ``(block, agent)`` that can reach the goal.

    The goal is the block in ``target`` and then, if ``agent_target`` is given, the agent
    walking there (its plain distance). States missing from the result cannot reach it.
    """
    cache = compiled.caches.setdefault("delivery_values", {})
    key = (target, agent_target, blocked)
    cached = cache.get(key)
    if cached is not None:
        return cached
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
    while heap:
        cost, block, agent = heapq.heappop(heap)
        if (block, agent) in values:
            continue
        values[(block, agent)] = cost
        step = cost + 1
        # a pull from (agent, block) swapped into this state
        if (agent, block) not in values:
            heapq.heappush(heap, (step, agent, block))
        # a push from (agent, agent - d) where d = block - agent moved the block here
        behind = 2 * agent - block
        if behind in near[agent] and behind not in blocked and (agent, behind) not in values:
            heapq.heappush(heap, (step, agent, behind))
        # a walk around the block from another side
        for (start, end), walk in side_walks(compiled, block, blocked).items():
            if end == agent and (block, start) not in values:
                heapq.heappush(heap, (cost + walk, block, start))
    if len(cache) > 256:
        cache.clear()
    cache[key] = values
    return values
