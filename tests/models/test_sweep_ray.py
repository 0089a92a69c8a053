"""The backend never changes a number: a tiny sweep on the process pool and on a local Ray."""

from __future__ import annotations

import importlib.util

import pytest

from draggn.models.backends import ProcessPoolBackend, RayBackend
from draggn.models.sweep import Grid, data_points, numbers_of, sweep
from draggn.models.table3 import PAPER_ARCHITECTURES

pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("ray") is None,
    reason="ray is not installed (pip install 'draggn[ray]'; make test installs it)",
)

#: every paper architecture, two seeds (trained together), half the data and all of it with
#: synthetic commands added
GRID = Grid(
    archs=PAPER_ARCHITECTURES, seeds=(0, 1), epochs=2, action_texts=("characters",),
    data=(*data_points((0.5,)), *data_points((1.0,), (30,))),
)  # fmt: skip


def test_ray_and_the_process_pool_give_the_same_numbers(tiny_data_dir, tmp_path):
    pool = sweep(tiny_data_dir, tmp_path / "pool", [GRID], backend=ProcessPoolBackend(2),
                 progress=False)  # fmt: skip
    ray = sweep(tiny_data_dir, tmp_path / "ray", [GRID], backend=RayBackend(None, 2),
                progress=False)  # fmt: skip
    assert len(pool["runs"]) == 3 * 2 * 2
    assert numbers_of(ray) == numbers_of(pool)
    assert [g["accuracy"] for g in ray["groups"]] == [g["accuracy"] for g in pool["groups"]]
    assert [g["loss"] for g in ray["groups"]] == [g["loss"] for g in pool["groups"]]
    assert ray["backend"].startswith("on Ray (local, 2 CPUs")
    # a Ray run's folder resumes on the process pool: nothing is trained again
    again = sweep(tiny_data_dir, tmp_path / "ray", [GRID], backend=ProcessPoolBackend(1),
                  progress=False)  # fmt: skip
    assert numbers_of(again) == numbers_of(pool)


def test_a_local_ray_runs_its_workers_at_the_niceness_of_the_pool() -> None:
    """A local Ray started for a sweep must not nice its workers below everything else on
    the cores (Ray's default, 15, made Table 3 29% slower than the process pool)."""
    import ray

    from draggn.models.backends import LOCAL_WORKER_NICENESS, _init_ray

    _init_ray(ray, None, 1)
    try:

        @ray.remote(num_cpus=1)
        def niceness() -> int:
            import os

            return os.nice(0)

        assert ray.get(niceness.remote()) == LOCAL_WORKER_NICENESS == 0
    finally:
        ray.shutdown()
