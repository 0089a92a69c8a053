"""The compiled dynamics used by the planners equal the reference dynamics, state by state."""

from __future__ import annotations

import random
from dataclasses import replace

from hypothesis import given, settings
from hypothesis import strategies as st
from strategies_planning import small_worlds

from draggn.constants import Action, DoorLock
from draggn.planning.compiled import (
    StochasticModel,
    canonical,
    canonical_successors,
    compile_layout,
    deterministic_successors,
)
from draggn.world import DETERMINISTIC, Dynamics, State, classic_state, sample, transitions


def _walk(state: State, rng: random.Random, steps: int, dynamics: Dynamics) -> list[State]:
    """States along a random walk: a varied sample of reachable states."""
    visited = [state]
    for _ in range(steps):
        state = sample(state, rng.choice(list(Action)), rng, dynamics)
        visited.append(state)
    return visited


@settings(max_examples=40)
@given(world=small_worlds(max_blocks=3), seed=st.integers(0, 1000))
def test_deterministic_successors_equal_reference(world: State, seed: int) -> None:
    compiled = compile_layout(world.layout)
    rng = random.Random(seed)
    for state in _walk(world, rng, 30, DETERMINISTIC):
        successors = deterministic_successors(compiled, frozenset())
        compiled_next = dict(successors(compiled.encode(state)))
        for action in Action:
            (outcome,) = transitions(state, action)
            expected = compiled.encode(outcome.state)
            if expected == compiled.encode(state):
                assert action not in compiled_next, f"{action} should be a no-op\n{state}"
            else:
                assert compiled_next[action] == expected, f"{action} from\n{state}"


@settings(max_examples=40)
@given(
    world=small_worlds(max_blocks=2),
    seed=st.integers(0, 1000),
    lock=st.sampled_from([0.0, 0.3, 1.0]),
    slip=st.sampled_from([0.0, 0.2]),
)
def test_stochastic_transitions_equal_reference(
    world: State, seed: int, lock: float, slip: float
) -> None:
    dynamics = Dynamics(lock_probability=lock, slip_probability=slip)
    compiled = compile_layout(world.layout)
    model = StochasticModel(compiled, len(world.blocks), dynamics)
    rng = random.Random(seed)
    for state in _walk(world.with_lockable_doors(), rng, 25, dynamics):
        for action in Action:
            expected = {
                compiled.encode_full(o.state): o.probability
                for o in transitions(state, action, dynamics)
            }
            got = dict(
                (key, p) for p, key in model.transitions(compiled.encode_full(state), action)
            )
            assert got.keys() == expected.keys(), f"{action} from\n{state}"
            for key, probability in expected.items():
                assert abs(got[key] - probability) < 1e-12


def test_locked_door_is_a_wall_for_moves_in_compiled_search() -> None:
    state = classic_state()
    locked = replace(state, locks=(DoorLock.LOCKED, DoorLock.UNKNOWN))
    compiled = compile_layout(state.layout)
    successors = deterministic_successors(compiled, compiled.locked_cells(locked.locks))
    # agent at (6, 5) facing south, door0 at (6, 4) locked: moving south changes nothing
    at_door = locked.run([Action.SOUTH])[-1]
    assert at_door.agent.cell == (6, 5)
    compiled_next = dict(successors(compiled.encode(at_door)))
    (outcome,) = transitions(at_door, Action.SOUTH)
    assert outcome.state == at_door
    assert Action.SOUTH not in compiled_next


def test_encode_decode_round_trip(classic: State) -> None:
    compiled = compile_layout(classic.layout)
    for state in _walk(classic.with_lockable_doors(), random.Random(3), 40, Dynamics(0.5, 0.1)):
        assert compiled.decode(state, compiled.encode_full(state)) == state


@settings(max_examples=30)
@given(world=small_worlds(max_blocks=3), seed=st.integers(0, 1000))
def test_canonical_successors_are_the_canonical_reference_successors(
    world: State, seed: int
) -> None:
    compiled = compile_layout(world.layout)
    successors = canonical_successors(compiled, frozenset())
    for state in _walk(world, random.Random(seed), 30, DETERMINISTIC):
        key = canonical(compiled, compiled.encode(state))
        got = dict(successors(key))
        # the same successors, action by action, whichever way the agent actually faces
        expected = {}
        for action in Action:
            (outcome,) = transitions(compiled.decode(state, key), action)
            successor = canonical(compiled, compiled.encode(outcome.state))
            if successor != key:
                expected[action] = successor
        assert got == expected, str(state)
        for action in Action:  # forgetting the facing never changes where an action leads
            (real,) = transitions(state, action)
            (canon,) = transitions(compiled.decode(state, key), action)
            assert canonical(compiled, compiled.encode(real.state)) == canonical(
                compiled, compiled.encode(canon.state)
            ), f"{action} from\n{state}"
