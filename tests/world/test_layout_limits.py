"""Layout size limits: refused from the numbers alone, before any per-cell structure exists."""

from __future__ import annotations

import json
import random
import re
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any
from unittest.mock import patch

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.cli.main import main
from draggn.errors import LayoutError
from draggn.world import random_world, world_from_dict
from draggn.world.io import MAX_CELLS, MAX_OBJECTS, LayoutLimits, load_world
from draggn.world.layout import Layout
from draggn.world.objects import Region


def classic_dict(**top: Any) -> dict[str, Any]:
    """The classic world as a dict, with top-level fields overridden by ``top``."""
    world: dict[str, Any] = {
        "name": "big",
        "rooms": [
            {"name": "room0", "top": 4, "left": 0, "bottom": 0, "right": 8, "color": "red"},
            {"name": "room1", "top": 8, "left": 0, "bottom": 4, "right": 4, "color": "green"},
            {"name": "room2", "top": 8, "left": 4, "bottom": 4, "right": 8, "color": "blue"},
        ],
        "doors": [{"name": "door0", "top": 4, "left": 6, "bottom": 4, "right": 6}],
        "agent": {"x": 6, "y": 6, "direction": "south"},
        "blocks": [{"name": "block0", "x": 2, "y": 2, "color": "red", "shape": "basket"}],
    }
    world.update(top)
    return world


def _no_cells(*_: object, **__: object) -> None:
    raise AssertionError("a per-cell structure was built before the size check")


@contextmanager
def no_per_cell_work() -> Iterator[None]:
    """Fail the test if anything lists a region's cells or builds a Layout's cell tables."""
    with (
        patch.object(Region, "cells", _no_cells),
        patch.object(Region, "interior_cells", _no_cells),
        patch.object(Region, "boundary_cells", _no_cells),
        patch.object(Layout, "__post_init__", _no_cells),
    ):
        yield


@given(
    width=st.integers(1, 10**12),
    height=st.integers(1, 10**12),
)
def test_an_oversize_grid_is_refused_before_any_cell_is_listed(width: int, height: int) -> None:
    world = classic_dict(width=width, height=height)
    if width * height <= MAX_CELLS:
        return  # not oversize; other tests cover what such worlds do
    with no_per_cell_work(), pytest.raises(LayoutError) as caught:
        world_from_dict(world, source="big.json")
    message = str(caught.value)
    assert message.startswith(f"big.json: grid {width} x {height} has {width * height} cells")
    assert f"at most {MAX_CELLS} allowed" in message and "\n" not in message


@given(right=st.integers(100, 10**9), top=st.integers(100, 10**9))
def test_a_grid_inferred_from_a_huge_room_is_refused_before_any_cell_is_listed(
    right: int, top: int
) -> None:
    world = classic_dict()
    world["rooms"].append(
        {"name": "huge", "top": top, "left": 0, "bottom": 8, "right": right, "color": "yellow"}
    )
    with no_per_cell_work(), pytest.raises(LayoutError, match=r"cells; at most 10000 allowed"):
        world_from_dict(world)


@given(
    kind=st.sampled_from(["rooms", "doors", "blocks"]),
    extra=st.integers(1, 3 * MAX_OBJECTS),
)
def test_too_many_objects_are_refused_before_any_is_read(kind: str, extra: int) -> None:
    world = classic_dict()
    # not even valid objects: the count is checked before any of them is looked at
    world[kind] = world[kind] + [{"bogus": True}] * (MAX_OBJECTS + extra)
    with no_per_cell_work(), pytest.raises(LayoutError) as caught:
        world_from_dict(world, source="many.json")
    assert f"objects; at most {MAX_OBJECTS} allowed" in str(caught.value)


def test_a_grid_exactly_at_the_limit_loads() -> None:
    state = world_from_dict(classic_dict(width=100, height=100))
    assert state.layout.width * state.layout.height == MAX_CELLS


def test_own_limits_lift_or_tighten_the_defaults() -> None:
    world = classic_dict(width=101, height=100)
    with pytest.raises(LayoutError, match="at most 10000"):
        world_from_dict(world)
    assert world_from_dict(world, limits=LayoutLimits(max_cells=101 * 100)).layout.width == 101
    with pytest.raises(LayoutError, match="5 objects; at most 4 allowed"):
        world_from_dict(classic_dict(), limits=LayoutLimits(max_objects=4))


@pytest.mark.parametrize(
    ("room", "expected"),
    [
        ({"top": 4, "left": -3, "bottom": 0, "right": 8}, "cell (-3, 0) lies outside"),
        ({"top": 4, "left": 0, "bottom": -1, "right": 8}, "cell (0, -1) lies outside"),
        ({"top": 4, "left": 0, "bottom": 0, "right": 12}, "cell (9, 0) lies outside"),
        ({"top": 11, "left": 2, "bottom": 0, "right": 8}, "cell (2, 9) lies outside"),
        ({"top": 10**9, "left": 2, "bottom": 0, "right": 8}, "cell (2, 9) lies outside"),
    ],
)
def test_regions_outside_the_grid_are_found_by_arithmetic(
    room: dict[str, int], expected: str
) -> None:
    world = classic_dict(width=9, height=9)
    world["rooms"][0].update(room)
    with (
        patch.object(Region, "cells", _no_cells),
        pytest.raises(LayoutError, match=re.escape(expected)),
    ):
        world_from_dict(world)


def test_random_world_side_over_the_limit_is_refused_at_once() -> None:
    with no_per_cell_work(), pytest.raises(LayoutError, match=r"100000 x 100000 has"):
        random_world(random.Random(0), 2, 1, 100_000)
    with pytest.raises(LayoutError, match="objects; at most"):
        random_world(random.Random(0), 150, 60)
    assert random_world(random.Random(0), 2, 1, 21, LayoutLimits(max_cells=441)).layout.width == 21


def test_cli_random_world_side_is_one_line_and_overridable(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["random-world", "--seed", "1", "--rooms", "2", "--side", "100000"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "at most 10000 allowed" in err and "--max-cells" in err
    argv = ["random-world", "--seed", "1", "--rooms", "2", "--side", "101", "--json"]
    assert main([*argv, "--max-cells", str(101 * 101)]) == 0
    assert json.loads(capsys.readouterr().out)["width"] == 101


def test_cli_layout_file_over_the_limit(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "big.json"
    path.write_text(json.dumps(classic_dict(width=150, height=150)), encoding="utf-8")
    assert main(["show", "--layout", str(path)]) == 2
    err = capsys.readouterr().err
    assert err == (
        f"error: {path}: grid 150 x 150 has 22500 cells; at most 10000 allowed "
        "(--max-cells raises the limit on the command line)\n"
    )
    assert main(["show", "--layout", str(path), "--max-cells", "22500", "--json"]) == 0
    assert load_world(path, LayoutLimits(max_cells=22_500)).layout.height == 150


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ('{"name": ' + "[" * 3000 + "]" * 3000 + "}", "nested deeper than 64 levels"),
        ('{"name": "a", "name": "b"}', 'duplicate key "name"'),
    ],
)
def test_layout_json_too_deep_or_with_a_repeated_key(
    tmp_path: Path, text: str, expected: str
) -> None:
    path = tmp_path / "deep.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(LayoutError, match=f"{re.escape(str(path))}: invalid JSON at line 1"):
        load_world(path)
    with pytest.raises(LayoutError, match=expected):
        load_world(path)


def test_an_oversize_layout_file_is_refused_unread(tmp_path: Path) -> None:
    from draggn.world.io import MAX_LAYOUT_BYTES

    path = tmp_path / "huge.json"
    with path.open("wb") as stream:
        stream.truncate(MAX_LAYOUT_BYTES + 1)  # sparse: nothing written
    with pytest.raises(LayoutError, match=f"larger than {MAX_LAYOUT_BYTES} bytes"):
        load_world(path)
