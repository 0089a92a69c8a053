"""PNG / RGB / GIF rendering: sizes, colours where the layout puts them, glyphs, frames."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from draggn.constants import COLOR_RGB, Action, Color, Direction, DoorLock, Shape
from draggn.world import Agent, Block, State, classic_state
from draggn.world.render import (
    AGENT_RGB,
    LOCKED_RGB,
    WALL_RGB,
    floor_rgb,
    render_png,
    render_rgb,
    save_gif,
)

CELL = 24


def cell_pixels(image: np.ndarray, state: State, x: int, y: int, cell: int = CELL) -> np.ndarray:
    """The pixels of grid cell (x, y) (north up, so image row = height - 1 - y)."""
    row = state.layout.height - 1 - y
    return image[row * cell : (row + 1) * cell, x * cell : (x + 1) * cell]


def near(pixels: np.ndarray, rgb: tuple[int, int, int], tolerance: int = 12) -> np.ndarray:
    return np.all(np.abs(pixels.astype(int) - np.array(rgb)) <= tolerance, axis=-1)


def test_png_size_follows_grid_and_cell(classic: State) -> None:
    image = render_png(classic, cell=CELL)
    assert image.size == (9 * CELL, 9 * CELL) and image.mode == "RGB"
    titled = render_png(classic, cell=CELL, title="classic")
    assert titled.width == image.width and titled.height > image.height


def test_walls_and_floors_have_their_colours(classic: State) -> None:
    image = render_rgb(classic, cell=CELL)
    centre = CELL // 2
    assert near(cell_pixels(image, classic, 0, 0)[centre, centre], WALL_RGB, 2)  # a corner wall
    for room in classic.layout.rooms:
        free = next(
            c for c in room.interior_cells() if c != classic.agent.cell and not classic.block_at(*c)
        )
        pixel = cell_pixels(image, classic, *free)[centre, centre]
        assert near(pixel, floor_rgb(room.color), 3), (room.name, pixel)


def test_doors_are_not_drawn_as_walls(classic: State) -> None:
    image = render_rgb(classic, cell=CELL)
    for door in classic.layout.doors:
        pixels = cell_pixels(image, classic, door.left, door.bottom)
        assert near(pixels, WALL_RGB, 4).mean() < 0.05


@pytest.mark.parametrize("direction", list(Direction))
def test_agent_triangle_points_where_it_faces(classic: State, direction: Direction) -> None:
    state = replace(classic, agent=Agent(6, 6, direction))
    pixels = cell_pixels(render_rgb(state, cell=CELL), state, 6, 6)
    dark = near(pixels, AGENT_RGB, 40)
    assert dark.mean() > 0.15
    rows, cols = np.nonzero(dark)
    # A triangle's centroid sits towards its base, away from the tip it points with.
    offset_east = cols.mean() - (CELL - 1) / 2
    offset_north = (CELL - 1) / 2 - rows.mean()
    dx, dy = direction.delta
    assert offset_east * dx + offset_north * dy < -1.0


def test_each_shape_has_its_own_glyph(classic: State) -> None:
    crops = []
    for shape in Shape:
        state = replace(classic, blocks=(Block("block0", 2, 2, Color.YELLOW, shape),))
        crops.append(cell_pixels(render_rgb(state, cell=CELL), state, 2, 2).astype(int))
    for i in range(len(crops)):
        for j in range(i + 1, len(crops)):
            differing = np.any(np.abs(crops[i] - crops[j]) > 30, axis=-1).mean()
            assert differing > 0.05, (list(Shape)[i], list(Shape)[j])


@pytest.mark.parametrize("color", list(Color))
def test_block_is_drawn_in_its_colour(classic: State, color: Color) -> None:
    state = replace(classic, blocks=(Block("block0", 6, 2, color, Shape.BACKPACK),))
    pixels = cell_pixels(render_rgb(state, cell=CELL), state, 6, 2)
    assert near(pixels, COLOR_RGB[color], 8).mean() > 0.1
    empty = cell_pixels(render_rgb(classic, cell=CELL), classic, 6, 2)
    assert near(empty, COLOR_RGB[color], 8).mean() == 0.0  # pale floors are not block colours


def test_lock_states_are_visible(classic: State) -> None:
    door = classic.layout.doors[0]
    locked = replace(classic, locks=(DoorLock.LOCKED, DoorLock.UNLOCKED))
    unknown = replace(classic, locks=(DoorLock.UNKNOWN, DoorLock.UNLOCKED))
    open_ = replace(classic, locks=(DoorLock.UNLOCKED, DoorLock.UNLOCKED))
    crops = {
        name: cell_pixels(render_rgb(s, cell=CELL), s, door.left, door.bottom)
        for name, s in (("locked", locked), ("unknown", unknown), ("open", open_))
    }
    assert near(crops["locked"], LOCKED_RGB, 40).mean() > 0.05
    assert near(crops["open"], LOCKED_RGB, 40).mean() == 0.0
    assert near(crops["unknown"], AGENT_RGB, 30).mean() > 0.01
    assert near(crops["open"], AGENT_RGB, 30).mean() == 0.0


def test_rgb_array_matches_png_and_is_deterministic(classic: State) -> None:
    array = render_rgb(classic, cell=16)
    assert array.shape == (9 * 16, 9 * 16, 3) and array.dtype == np.uint8
    assert np.array_equal(array, np.asarray(render_png(classic, cell=16)))
    assert np.array_equal(array, render_rgb(classic_state(), cell=16))


def test_png_file_is_written_atomically(tmp_path: Path, classic: State) -> None:
    path = tmp_path / "world.png"
    image = render_png(classic, path, cell=CELL, title="classic")
    with Image.open(path) as loaded:
        assert loaded.format == "PNG" and loaded.size == image.size
    assert [p.name for p in tmp_path.iterdir()] == ["world.png"]


def test_gif_has_one_frame_per_state(tmp_path: Path, classic: State) -> None:
    actions = [Action.SOUTH, Action.SOUTH, Action.WEST, Action.PULL]
    states = classic.run(actions)
    captions = ["start", *(a.label for a in actions)]
    path = save_gif(states, tmp_path / "run.gif", captions=captions, ms_per_frame=250, cell=16)
    with Image.open(path) as gif:
        assert gif.format == "GIF"
        assert gif.n_frames == len(states)
        assert gif.info["duration"] == 250
        first = np.asarray(gif.convert("RGB"))
        gif.seek(len(states) - 1)
        last = np.asarray(gif.convert("RGB"))
    assert not np.array_equal(first, last)  # the agent moved


@pytest.mark.parametrize(
    ("states_count", "captions", "message"),
    [(0, None, "at least one state"), (2, ["only one"], "1 captions for 2 states")],
)
def test_gif_rejects_bad_arguments(
    tmp_path: Path, classic: State, states_count: int, captions: list[str] | None, message: str
) -> None:
    with pytest.raises(ValueError, match=message):
        save_gif([classic] * states_count, tmp_path / "x.gif", captions=captions)
    assert not (tmp_path / "x.gif").exists()
