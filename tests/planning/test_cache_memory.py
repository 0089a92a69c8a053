"""Memory that comes back: planning's caches are bounded by bytes, and a process planning
for a sequence of large distinct worlds stays under a ceiling."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.planning.memory import ByteBudgetCache, estimate_bytes, tuple_bytes


@given(
    budget=st.integers(0, 5_000),
    puts=st.lists(st.tuples(st.integers(0, 20), st.integers(0, 2_000)), max_size=60),
)
def test_a_byte_budget_cache_never_holds_more_than_its_budget(
    budget: int, puts: list[tuple[int, int]]
) -> None:
    cache: ByteBudgetCache[int, str] = ByteBudgetCache(budget)
    charged: dict[int, int] = {}
    for key, size in puts:
        cache.put(key, f"v{key}", size)
        charged[key] = size
        assert cache.nbytes <= budget
        assert cache.nbytes == sum(charged[k] for k in cache.held())
        if size <= budget:
            assert cache.get(key) == f"v{key}"  # the newest entry that fits is kept
            assert cache.held()[-1] == key
        else:
            assert cache.get(key) is None  # larger than the whole budget: not kept


def test_the_least_recently_used_entry_goes_first() -> None:
    cache: ByteBudgetCache[str, int] = ByteBudgetCache(300)
    for name in "abc":
        cache.put(name, 1, 100)
    assert cache.get("a") == 1  # a is now the most recent
    cache.put("d", 1, 100)
    assert cache.held() == ["c", "a", "d"]
    cache.put("a", 2, 250)  # re-charged larger: it pushes the others out
    assert cache.held() == ["a"] and cache.nbytes == 250


@given(values=st.lists(st.integers(-10, 10**6), max_size=200))
def test_a_tuple_is_charged_at_least_its_size(values: list[int]) -> None:
    table = tuple(values)
    assert estimate_bytes(table) >= sys.getsizeof(table)
    boxed = sum(1 for v in values if not -5 <= v <= 256)
    assert estimate_bytes(table) == tuple_bytes(len(values), boxed)


#: planned for in a child process: distinct 100 x 100 worlds, each with a far goal; the
#: child prints its resident size after each and the compiled-layout cache's charge
CHILD = textwrap.dedent(
    """
    import json, random, sys
    from draggn.planning import execute
    from draggn.planning.compiled import cached_bytes, set_cache_budget
    from draggn.world import Goal, random_world

    def rss_mb():
        with open("/proc/self/statm") as statm:
            return int(statm.read().split()[1]) * 4096 / 2**20

    set_cache_budget(int(sys.argv[1]))
    report = []
    for seed in range(int(sys.argv[2])):
        state = random_world(random.Random(seed), 12, 2, side=100)
        rooms = state.layout.rooms
        goal = Goal.parse(f"blockInRoom block0 {rooms[-1].name}")
        run = execute(state, goal, max_nodes=100_000, timeout=5, fallback=False)
        report.append({"rss": rss_mb(), "cached": cached_bytes(), "status": run.status.value})
    print(json.dumps(report))
    """
)


@pytest.mark.slow
def test_planning_for_large_distinct_worlds_keeps_memory_bounded() -> None:
    """Each 100 x 100 world leaves about 27 MB of tables (estimated; 17-20 MB of resident
    size); what stays is the cache's budget, no more.

    The child runs with a 48 MiB budget, so the second world already fills it. Measured:
    with the budget the resident size stays within 13 MB of where the first world left it
    over seven worlds; with an unbounded budget it grew by 99 MB (and the entry-counted
    cache before held 1.6 GB after four 1000 x 1000 worlds).
    """
    budget = 48 * 1024 * 1024
    done = subprocess.run(
        [sys.executable, "-c", CHILD, str(budget), "7"],
        capture_output=True,
        text=True,
        timeout=300,
        env={"OMP_NUM_THREADS": "1", "PATH": ""},
    )
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert all(entry["cached"] <= budget for entry in report)
    assert max(entry["cached"] for entry in report) > budget // 2  # the worlds did fill it
    first = report[0]["rss"]
    peak = max(entry["rss"] for entry in report)
    assert peak - first < 45, f"resident size grew {peak - first:.0f} MB: {report}"
