"""Stochastic worlds (lockable doors, action slip): policies by value iteration or RTDP.

The objective is a stochastic shortest path: every action costs 1, goal states are absorbing
with value 0, so the optimal value of a state is minus its expected number of steps to the
goal. A state from which no goal state is reachable (a dead end, e.g. after the only door
locked) is absorbing with value ``-dead_end_cost``: a finite penalty that keeps the problem
well posed and makes policies prefer risky-but-possible routes to giving up.

* :func:`value_iteration` enumerates every reachable state (small worlds) and iterates the
  Bellman operator vectorised with numpy (one ``bincount`` per sweep).
* :func:`rtdp` (real-time dynamic programming) runs greedy trials from the start with values
  initialised from the admissible A* heuristic, so it only ever touches states that matter;
  it suits worlds too large to enumerate.

Both return a :class:`Policy`: the greedy action for every state they valued. On
deterministic worlds value iteration's start value is exactly minus the A* plan length.
"""

from __future__ import annotations

import random
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

from draggn.constants import Action, PlanStatus
from draggn.errors import DraggnError
from draggn.planning.compiled import INF, SearchState, StochasticModel, compile_layout
from draggn.planning.goal_model import Heuristic, make_heuristic
from draggn.planning.planner import heuristic_walls, prepare
from draggn.world.dynamics import DETERMINISTIC, Dynamics
from draggn.world.goals import Goal
from draggn.world.state import State

N_ACTIONS = len(Action)
DEFAULT_DEAD_END_COST = 1000.0


class MdpMethod(StrEnum):
    """Solvers :func:`solve_mdp` offers; ``auto`` enumerates small worlds, else RTDP."""

    AUTO = "auto"
    VALUE_ITERATION = "vi"
    RTDP = "rtdp"


@dataclass(frozen=True)
class Policy:
    """Greedy actions and values of the states a solver valued.

    :meth:`action` is ``None`` for a state the solver never reached (an executor re-plans
    then) and for goal states.
    """

    goal: Goal
    method: MdpMethod
    status: PlanStatus
    start_value: float
    n_states: int
    iterations: int
    seconds: float
    converged: bool
    dead_end_cost: float
    _template: State = field(repr=False)
    _actions: dict[SearchState, int] = field(repr=False, default_factory=dict)
    _values: dict[SearchState, float] = field(repr=False, default_factory=dict)

    def _key(self, state: State) -> SearchState:
        return compile_layout(state.layout).encode_full(state)

    def action(self, state: State) -> Action | None:
        action = self._actions.get(self._key(state))
        return None if action is None else Action(action)

    def value(self, state: State) -> float | None:
        return self._values.get(self._key(state))

    def covers(self, state: State) -> bool:
        return self._key(state) in self._values

    @property
    def expected_steps(self) -> float:
        """Expected steps to the goal from the start under the policy (``-start_value``)."""
        return -self.start_value


def solve_mdp(
    state: State,
    goal: Goal,
    *,
    dynamics: Dynamics = DETERMINISTIC,
    method: str | MdpMethod = MdpMethod.AUTO,
    max_states: int = 200_000,
    tolerance: float = 1e-6,
    max_iterations: int = 10_000,
    dead_end_cost: float = DEFAULT_DEAD_END_COST,
    rng: random.Random | None = None,
    max_trials: int = 2_000,
    rtdp_tolerance: float = 1e-4,
) -> Policy:
    """A policy for ``goal`` from ``state`` under ``dynamics``.

    ``max_states`` caps enumeration for value iteration (``auto`` then falls back to RTDP);
    ``tolerance`` is value iteration's Bellman residual, ``rtdp_tolerance`` RTDP's.
    ``rng`` drives RTDP's trials (default: a generator seeded with 0, so results repeat).
    """
    try:
        chosen = MdpMethod(str(method).strip().lower())
    except ValueError:
        allowed = ", ".join(m.value for m in MdpMethod)
        raise DraggnError(f"unknown MDP method {method!r}; allowed: {allowed}") from None
    if dead_end_cost <= 0:
        raise DraggnError(f"dead_end_cost must be positive, got {dead_end_cost}")
    if chosen is not MdpMethod.RTDP:
        policy = value_iteration(
            state,
            goal,
            dynamics=dynamics,
            max_states=max_states,
            tolerance=tolerance,
            max_iterations=max_iterations,
            dead_end_cost=dead_end_cost,
        )
        if chosen is MdpMethod.VALUE_ITERATION or policy.status is not PlanStatus.BUDGET_EXCEEDED:
            return policy
    return rtdp(
        state,
        goal,
        dynamics=dynamics,
        rng=rng or random.Random(0),
        max_trials=max_trials,
        tolerance=rtdp_tolerance,
        dead_end_cost=dead_end_cost,
    )


# -- value iteration --------------------------------------------------------------------------


def value_iteration(
    state: State,
    goal: Goal,
    *,
    dynamics: Dynamics = DETERMINISTIC,
    max_states: int = 200_000,
    tolerance: float = 1e-6,
    max_iterations: int = 10_000,
    dead_end_cost: float = DEFAULT_DEAD_END_COST,
) -> Policy:
    """Exact values over every state reachable from ``state`` (see the module docstring)."""
    started = time.perf_counter()
    problem = prepare(state, goal)
    model = StochasticModel(problem.compiled, len(state.blocks), dynamics)
    is_goal = problem.model.goal_test()
    start = problem.compiled.encode_full(state)

    def finish(status: PlanStatus, **kwargs: object) -> Policy:
        return Policy(
            goal=goal,
            method=MdpMethod.VALUE_ITERATION,
            status=status,
            seconds=time.perf_counter() - started,
            dead_end_cost=dead_end_cost,
            _template=state,
            **kwargs,  # type: ignore[arg-type]
        )

    if problem.model.impossible is not None:
        return finish(
            PlanStatus.UNSATISFIABLE,
            start_value=-dead_end_cost,
            n_states=0,
            iterations=0,
            converged=True,
        )
    enumerated = _enumerate(start, model, is_goal, max_states)
    if enumerated is None:
        return finish(
            PlanStatus.BUDGET_EXCEEDED,
            start_value=float("nan"),
            n_states=max_states,
            iterations=0,
            converged=False,
        )
    keys, goal_mask, src, dst, prob = enumerated
    n = len(keys)
    dead = ~_can_reach_goal(n, goal_mask, src // N_ACTIONS, dst)
    values = np.zeros(n)
    values[dead] = -dead_end_cost
    q: np.ndarray = np.zeros((n, N_ACTIONS))
    converged = False
    iterations = 0
    for iterations in range(1, max_iterations + 1):  # noqa: B007 - count is reported
        q = (np.bincount(src, weights=prob * values[dst], minlength=n * N_ACTIONS) - 1.0).reshape(
            n, N_ACTIONS
        )
        new_values = q.max(axis=1)
        new_values[goal_mask] = 0.0
        new_values[dead] = -dead_end_cost
        delta = float(np.max(np.abs(new_values - values))) if n else 0.0
        values = new_values
        if delta < tolerance:
            converged = True
            break
    greedy = q.argmax(axis=1)
    live = ~(goal_mask | dead)
    actions = {keys[i]: int(greedy[i]) for i in np.flatnonzero(live)}
    value_of = {key: float(values[i]) for i, key in enumerate(keys)}
    start_value = value_of[start]
    status = PlanStatus.UNSATISFIABLE if dead[0] else PlanStatus.SOLVED
    if not converged and status is PlanStatus.SOLVED:
        status = PlanStatus.BUDGET_EXCEEDED
    return finish(
        status,
        start_value=start_value,
        n_states=n,
        iterations=iterations,
        converged=converged,
        _actions=actions,
        _values=value_of,
    )


def _enumerate(
    start: SearchState,
    model: StochasticModel,
    is_goal: Callable[[SearchState], bool],
    max_states: int,
) -> tuple[list[SearchState], np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    """Reachable states (start first) and the flat transition arrays; None past the cap.

    ``src`` is ``state * N_ACTIONS + action``; goal states are absorbing and get no rows.
    """
    index: dict[SearchState, int] = {start: 0}
    keys = [start]
    goal_flags: list[bool] = []
    src: list[int] = []
    dst: list[int] = []
    prob: list[float] = []
    queue: deque[SearchState] = deque((start,))
    while queue:
        s = queue.popleft()
        i = index[s]
        reached = is_goal(s)
        goal_flags.append(reached)
        if reached:
            continue
        for action in range(N_ACTIONS):
            for p, successor in model.transitions(s, action):
                j = index.get(successor)
                if j is None:
                    j = len(keys)
                    if j >= max_states:
                        return None
                    index[successor] = j
                    keys.append(successor)
                    queue.append(successor)
                src.append(i * N_ACTIONS + action)
                dst.append(j)
                prob.append(p)
    return (
        keys,
        np.array(goal_flags, dtype=bool),
        np.array(src, dtype=np.int64),
        np.array(dst, dtype=np.int64),
        np.array(prob, dtype=float),
    )


def _can_reach_goal(
    n: int, goal_mask: np.ndarray, src_state: np.ndarray, dst: np.ndarray
) -> np.ndarray:
    """States from which some goal state is reachable with positive probability."""
    order = np.argsort(dst, kind="stable")
    sorted_dst = dst[order]
    sorted_src = src_state[order]
    starts = np.searchsorted(sorted_dst, np.arange(n + 1))
    reach = goal_mask.copy()
    queue = deque(int(i) for i in np.flatnonzero(goal_mask))
    while queue:
        j = queue.popleft()
        for i in sorted_src[starts[j] : starts[j + 1]]:
            if not reach[i]:
                reach[i] = True
                queue.append(int(i))
    return reach


# -- RTDP -------------------------------------------------------------------------------------


def rtdp(
    state: State,
    goal: Goal,
    *,
    dynamics: Dynamics = DETERMINISTIC,
    rng: random.Random,
    max_trials: int = 2_000,
    max_depth: int | None = None,
    tolerance: float = 1e-4,
    dead_end_cost: float = DEFAULT_DEAD_END_COST,
) -> Policy:
    """Labeled RTDP (Bonet and Geffner 2003) from ``state``, values starting at minus the A*
    heuristic.

    Trials follow the greedy policy from the start, backing values up; after each trial the
    states it visited are labeled solved, from the end back, once every state their greedy
    policy can reach has a Bellman residual under ``tolerance``. It stops when the start is
    solved (converged: the policy is then defined on every state it can lead to) or after
    ``max_trials``.
    """
    started = time.perf_counter()
    problem = prepare(state, goal)
    model = StochasticModel(problem.compiled, len(state.blocks), dynamics)
    is_goal = problem.model.goal_test()
    compiled = problem.compiled
    base = 2 + len(state.blocks)
    heuristics: dict[frozenset[int], Heuristic] = {}

    locked_of: dict[tuple[int, ...], frozenset[int]] = {}

    def heuristic(s: SearchState) -> int:
        """The A* heuristic with the key's own locked doors as walls (so dead ends show)."""
        locks = s[base:]
        locked = locked_of.get(locks)
        if locked is None:
            locked = locked_of[locks] = compiled.locked_cells(locks)
        walls = heuristic_walls(locked, s[:1] + s[2:base])
        h = heuristics.get(walls)
        if h is None:
            h = heuristics[walls] = make_heuristic(problem.model, compiled, walls)
        return h(s)

    start = compiled.encode_full(state)
    depth_cap = max_depth or 10 * problem.compiled.n_cells
    values: dict[SearchState, float] = {}
    #: the outcome distribution of each action, for every state backed up so far
    successors_of: dict[SearchState, list[list[tuple[float, SearchState]]]] = {}

    def value(s: SearchState) -> float:
        v = values.get(s)
        if v is None:
            if is_goal(s):
                v = 0.0
            else:
                h = heuristic(s)
                v = -dead_end_cost if h >= INF else -float(min(h, dead_end_cost))
            values[s] = v
        return v

    def q_values(s: SearchState) -> list[float]:
        distributions = successors_of.get(s)
        if distributions is None:
            distributions = [model.transitions(s, action) for action in range(N_ACTIONS)]
            successors_of[s] = distributions
        result = []
        for distribution in distributions:
            total = -1.0
            for p, successor in distribution:
                v = values.get(successor)
                total += p * (value(successor) if v is None else v)
            result.append(total)
        return result

    def greedy(s: SearchState) -> tuple[int, float]:
        qs = q_values(s)
        best = max(range(N_ACTIONS), key=qs.__getitem__)
        return best, max(qs[best], -dead_end_cost)

    def terminal(s: SearchState) -> bool:
        return is_goal(s) or value(s) <= -dead_end_cost

    solved: set[SearchState] = set()

    def check_solved(root: SearchState) -> bool:
        """Labeling: mark root's greedy envelope solved if every residual is small."""
        consistent = True
        pending = [root]
        seen = {root}
        closed: list[SearchState] = []
        while pending:
            s = pending.pop()
            closed.append(s)
            if terminal(s):
                continue
            best, new_value = greedy(s)
            if abs(new_value - values[s]) > tolerance:
                consistent = False
                continue
            for _, successor in successors_of[s][best]:
                if successor not in solved and successor not in seen:
                    seen.add(successor)
                    pending.append(successor)
        if consistent:
            solved.update(closed)
        else:
            for s in reversed(closed):
                if not terminal(s):
                    values[s] = greedy(s)[1]
        return consistent

    impossible = problem.model.impossible is not None or value(start) <= -dead_end_cost
    trials = 0
    while not impossible and start not in solved and trials < max_trials:
        trials += 1
        s = start
        visited: list[SearchState] = []
        for _ in range(depth_cap):
            if s in solved:
                break
            visited.append(s)
            if terminal(s):
                break
            best, values[s] = greedy(s)
            s = _draw(successors_of[s][best], rng)
        while visited and check_solved(visited.pop()):
            pass
    actions: dict[SearchState, int] = {}
    for s in list(successors_of):
        if not is_goal(s) and values[s] > -dead_end_cost:
            qs = q_values(s)
            actions[s] = max(range(N_ACTIONS), key=qs.__getitem__)
    converged = start in solved
    if impossible:
        status = PlanStatus.UNSATISFIABLE
    else:
        status = PlanStatus.SOLVED if converged else PlanStatus.BUDGET_EXCEEDED
    return Policy(
        goal=goal,
        method=MdpMethod.RTDP,
        status=status,
        start_value=value(start),
        n_states=len(values),
        iterations=trials,
        seconds=time.perf_counter() - started,
        converged=converged,
        dead_end_cost=dead_end_cost,
        _template=state,
        _actions=actions,
        _values=dict(values),
    )


def _draw(distribution: list[tuple[float, SearchState]], rng: random.Random) -> SearchState:
    if len(distribution) == 1:
        return distribution[0][1]
    roll = rng.random()
    cumulative = 0.0
    for p, successor in distribution:
        cumulative += p
        if roll < cumulative:
            return successor
    return distribution[-1][1]
