"""Pictures of Cleanup World: a PNG of a state, an RGB array for Gymnasium, a GIF of a run.

North is up. Room floors are pale versions of the room colour, walls are dark, doors are
wooden planks in the wall (a dark cross when locked, a keyhole while the lock is unknown),
the agent is a dark triangle pointing the way it faces, and each block shape has its own
glyph in the block's colour: a chair in side view, a tied sack (bag), a backpack with a
pocket, and a wide basket with a handle.

The grid is drawn at :data:`SUPERSAMPLE` times the requested size and scaled down, which gives
smooth edges without an anti-aliasing library. The static background of a layout is cached,
so rendering every step of an episode (``render_mode="rgb_array"``) stays cheap.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from functools import lru_cache
from io import BytesIO
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from draggn.constants import COLOR_RGB, Color, Direction, DoorLock, Shape
from draggn.fileio import write_bytes_atomic

if TYPE_CHECKING:
    from draggn.world.layout import Layout
    from draggn.world.objects import Block, Door
    from draggn.world.state import State

RGB = tuple[int, int, int]
Box = tuple[float, float, float, float]

SUPERSAMPLE = 2
DEFAULT_CELL = 32
WALL_RGB: RGB = (52, 54, 62)
OUTSIDE_RGB: RGB = (236, 236, 236)
DOOR_RGB: RGB = (178, 132, 82)
AGENT_RGB: RGB = (30, 30, 36)
TEXT_RGB: RGB = (20, 20, 24)
BAND_RGB: RGB = (250, 250, 250)
LOCKED_RGB: RGB = (170, 20, 20)


# -- public API ---------------------------------------------------------------------------------


def render_image(
    state: State, *, cell: int = DEFAULT_CELL, title: str | None = None, caption: str | None = None
) -> Image.Image:
    """The state as an RGB image of ``cell`` pixels per grid cell, with optional text bands."""
    if cell < 4:
        raise ValueError(f"cell must be at least 4 pixels, got {cell}")
    scale = cell * SUPERSAMPLE
    grid = _background(state.layout, scale).copy()
    draw = ImageDraw.Draw(grid)
    height = state.layout.height
    for door, lock in _door_locks(state):
        for x, y in door.cells():
            _draw_lock(draw, _box(x, y, height, scale), lock)
    for block in state.blocks:
        if state.layout.in_grid(block.x, block.y):
            draw_block(draw, _box(block.x, block.y, height, scale), block)
    agent = state.agent
    if state.layout.in_grid(agent.x, agent.y):
        _draw_agent(draw, _box(agent.x, agent.y, height, scale), agent.direction)
    small = grid.resize(
        (grid.width // SUPERSAMPLE, grid.height // SUPERSAMPLE), Image.Resampling.LANCZOS
    )
    if title is None and caption is None:
        return small
    return _with_bands(small, cell, title, caption)


def render_png(
    state: State,
    path: str | Path | None = None,
    *,
    cell: int = DEFAULT_CELL,
    title: str | None = None,
) -> Image.Image:
    """The state as an image; written to ``path`` as PNG (atomically) when one is given."""
    image = render_image(state, cell=cell, title=title)
    if path is not None:
        write_bytes_atomic(Path(path), _encode(image, "PNG"))
    return image


def render_rgb(state: State, *, cell: int = 16) -> np.ndarray:
    """The state as an ``(height * cell, width * cell, 3)`` uint8 array (north up)."""
    return np.asarray(render_image(state, cell=cell), dtype=np.uint8)


def save_gif(
    states: Sequence[State],
    path: str | os.PathLike[str],
    captions: Sequence[str] | None = None,
    ms_per_frame: int = 400,
    *,
    cell: int = DEFAULT_CELL,
    title: str | None = None,
) -> Path:
    """An animated GIF of a trajectory, one frame per state, looping; returns the path.

    ``captions`` (one per state, e.g. the action that led there) are written under each frame.
    """
    if not states:
        raise ValueError("save_gif needs at least one state")
    if captions is not None and len(captions) != len(states):
        raise ValueError(f"got {len(captions)} captions for {len(states)} states; need one each")
    if ms_per_frame < 10:
        raise ValueError(f"ms_per_frame must be at least 10, got {ms_per_frame}")
    frames = [
        render_image(state, cell=cell, title=title, caption=None if captions is None else text)
        for state, text in zip(states, captions or [None] * len(states), strict=True)  # type: ignore[list-item]
    ]
    target = Path(path)
    data = _encode(
        frames[0],
        "GIF",
        save_all=True,
        append_images=frames[1:],
        duration=ms_per_frame,
        loop=0,
        disposal=1,
    )
    write_bytes_atomic(target, data)
    return target


# -- background -------------------------------------------------------------------------------


def floor_rgb(color: Color) -> RGB:
    """The pale floor colour of a room: its colour mixed with white."""
    return _mix(COLOR_RGB[color], (255, 255, 255), 0.55)


@lru_cache(maxsize=32)
def _background(layout: Layout, scale: int) -> Image.Image:
    """Floors, walls and door planks of a layout: everything that never moves."""
    image = Image.new("RGB", (layout.width * scale, layout.height * scale), OUTSIDE_RGB)
    draw = ImageDraw.Draw(image)
    line = max(1, scale // 32)
    for y in range(layout.height):
        for x in range(layout.width):
            box = _box(x, y, layout.height, scale)
            if layout.door_at(x, y) is not None:
                _draw_door(draw, box, layout, x, y)
            elif (x, y) in layout.walls:
                draw.rectangle(box, fill=WALL_RGB)
            else:
                room = layout.room_at(x, y)
                fill = floor_rgb(room.color) if room is not None else OUTSIDE_RGB
                draw.rectangle(box, fill=fill, outline=_mix(fill, (0, 0, 0), 0.1), width=line)
    return image


def _draw_door(draw: ImageDraw.ImageDraw, box: Box, layout: Layout, x: int, y: int) -> None:
    """A plank across the doorway, with the wall's jambs on either side."""
    left, top, right, bottom = box
    size = right - left
    draw.rectangle(box, fill=_mix(DOOR_RGB, (255, 255, 255), 0.55))
    horizontal_wall = layout.is_wall(x - 1, y) or layout.is_wall(x + 1, y)
    inset = size * 0.3
    if horizontal_wall:  # the wall runs east-west; one walks through north-south
        plank = (left, top + inset, right, bottom - inset)
    else:
        plank = (left + inset, top, right - inset, bottom)
    draw.rectangle(plank, fill=DOOR_RGB, outline=_mix(DOOR_RGB, (0, 0, 0), 0.4), width=2)


def _draw_lock(draw: ImageDraw.ImageDraw, box: Box, lock: DoorLock) -> None:
    left, top, right, bottom = box
    size = right - left
    if lock is DoorLock.LOCKED:
        m = size * 0.2
        width = max(2, int(size * 0.1))
        draw.line((left + m, top + m, right - m, bottom - m), fill=LOCKED_RGB, width=width)
        draw.line((left + m, bottom - m, right - m, top + m), fill=LOCKED_RGB, width=width)
    elif lock is DoorLock.UNKNOWN:
        cx, cy, r = (left + right) / 2, (top + bottom) / 2, size * 0.1
        draw.ellipse((cx - r, cy - r * 1.6, cx + r, cy + r * 0.4), fill=AGENT_RGB)
        draw.polygon([(cx, cy), (cx - r, cy + r * 2), (cx + r, cy + r * 2)], fill=AGENT_RGB)


# -- movers -----------------------------------------------------------------------------------


def _draw_agent(draw: ImageDraw.ImageDraw, box: Box, direction: Direction) -> None:
    left, top, right, bottom = box
    size = right - left
    m = size * 0.14
    cx, cy = (left + right) / 2, (top + bottom) / 2
    tips: dict[Direction, list[tuple[float, float]]] = {
        Direction.NORTH: [(cx, top + m), (right - m, bottom - m), (left + m, bottom - m)],
        Direction.SOUTH: [(cx, bottom - m), (left + m, top + m), (right - m, top + m)],
        Direction.EAST: [(right - m, cy), (left + m, top + m), (left + m, bottom - m)],
        Direction.WEST: [(left + m, cy), (right - m, bottom - m), (right - m, top + m)],
    }
    draw.polygon(tips[direction], fill=AGENT_RGB, outline=(255, 255, 255), width=max(2, int(m / 3)))


def draw_block(draw: ImageDraw.ImageDraw, box: Box, block: Block) -> None:
    """The glyph of ``block``'s shape in its colour, inside the cell ``box``."""
    fill = COLOR_RGB[block.color]
    outline = _mix(fill, (0, 0, 0), 0.55)
    SHAPE_DRAWERS[block.shape](draw, box, fill, outline)


def _chair(draw: ImageDraw.ImageDraw, box: Box, fill: RGB, outline: RGB) -> None:
    """Side view: a tall back on the left, a seat, two legs."""
    left, top, right, bottom = box
    s = right - left
    w = max(2, int(s * 0.04))
    back = (left + s * 0.22, top + s * 0.1, left + s * 0.36, bottom - s * 0.1)
    seat = (left + s * 0.22, top + s * 0.5, right - s * 0.18, top + s * 0.62)
    leg = (right - s * 0.32, top + s * 0.5, right - s * 0.18, bottom - s * 0.1)
    for part in (back, leg, seat):
        draw.rectangle(part, fill=fill, outline=outline, width=w)


def _bag(draw: ImageDraw.ImageDraw, box: Box, fill: RGB, outline: RGB) -> None:
    """A round sack with a tied neck."""
    left, top, right, bottom = box
    s = right - left
    w = max(2, int(s * 0.04))
    cx = (left + right) / 2
    neck = [
        (cx - s * 0.1, top + s * 0.38),
        (cx - s * 0.2, top + s * 0.14),
        (cx + s * 0.2, top + s * 0.14),
        (cx + s * 0.1, top + s * 0.38),
    ]
    draw.polygon(neck, fill=fill, outline=outline, width=w)
    draw.ellipse(
        (left + s * 0.16, top + s * 0.34, right - s * 0.16, bottom - s * 0.08),
        fill=fill,
        outline=outline,
        width=w,
    )
    draw.line((cx - s * 0.13, top + s * 0.32, cx + s * 0.13, top + s * 0.32), fill=outline, width=w)


def _backpack(draw: ImageDraw.ImageDraw, box: Box, fill: RGB, outline: RGB) -> None:
    """An upright pack with a carrying loop on top and a front pocket."""
    left, top, right, bottom = box
    s = right - left
    w = max(2, int(s * 0.04))
    cx = (left + right) / 2
    draw.arc(
        (cx - s * 0.12, top + s * 0.04, cx + s * 0.12, top + s * 0.28),
        180,
        360,
        fill=outline,
        width=w,
    )
    body = (left + s * 0.22, top + s * 0.14, right - s * 0.22, bottom - s * 0.08)
    draw.rounded_rectangle(body, radius=s * 0.16, fill=fill, outline=outline, width=w)
    pocket = (left + s * 0.3, top + s * 0.55, right - s * 0.3, bottom - s * 0.16)
    draw.rounded_rectangle(
        pocket, radius=s * 0.06, fill=_mix(fill, (0, 0, 0), 0.2), outline=outline, width=w
    )


def _basket(draw: ImageDraw.ImageDraw, box: Box, fill: RGB, outline: RGB) -> None:
    """A wide basket, broader at the rim, with a tall handle and a woven band."""
    left, top, right, bottom = box
    s = right - left
    w = max(2, int(s * 0.05))
    draw.arc(
        (left + s * 0.2, top + s * 0.1, right - s * 0.2, top + s * 0.9),
        180,
        360,
        fill=outline,
        width=w,
    )
    body = [
        (left + s * 0.08, top + s * 0.48),
        (right - s * 0.08, top + s * 0.48),
        (right - s * 0.22, bottom - s * 0.1),
        (left + s * 0.22, bottom - s * 0.1),
    ]
    draw.polygon(body, fill=fill, outline=outline, width=w)
    band = top + s * 0.66
    draw.line((left + s * 0.14, band, right - s * 0.14, band), fill=outline, width=w)


SHAPE_DRAWERS = {
    Shape.CHAIR: _chair,
    Shape.BAG: _bag,
    Shape.BACKPACK: _backpack,
    Shape.BASKET: _basket,
}


# -- helpers -----------------------------------------------------------------------------------


def _door_locks(state: State) -> list[tuple[Door, DoorLock]]:
    if not state.locks:
        return []
    return list(zip(state.layout.doors, state.locks, strict=True))


def _box(x: int, y: int, grid_height: int, scale: int) -> Box:
    """Pixel box of cell (x, y); y grows north, image rows grow down."""
    row = grid_height - 1 - y
    return (x * scale, row * scale, (x + 1) * scale - 1, (row + 1) * scale - 1)


def _mix(a: RGB, b: RGB, t: float) -> RGB:
    """``a`` moved a fraction ``t`` towards ``b``."""
    return (
        round(a[0] + (b[0] - a[0]) * t),
        round(a[1] + (b[1] - a[1]) * t),
        round(a[2] + (b[2] - a[2]) * t),
    )


@lru_cache(maxsize=8)
def _font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    try:
        return ImageFont.load_default(size=size)
    except (TypeError, OSError):  # Pillow without FreeType: the fixed bitmap font
        return ImageFont.load_default()


def _with_bands(
    grid: Image.Image, cell: int, title: str | None, caption: str | None
) -> Image.Image:
    """``grid`` with a title band above and/or a caption band below."""
    band = max(14, int(cell * 0.8))
    font = _font(max(10, int(band * 0.55)))
    top = band if title is not None else 0
    bottom = band if caption is not None else 0
    width = max(grid.width, 4 * band)
    image = Image.new("RGB", (width, grid.height + top + bottom), BAND_RGB)
    image.paste(grid, ((width - grid.width) // 2, top))
    draw = ImageDraw.Draw(image)
    if title is not None:
        draw.text((width / 2, top / 2), title, fill=TEXT_RGB, font=font, anchor="mm")
    if caption is not None:
        y = top + grid.height + bottom / 2
        draw.text((width / 2, y), caption, fill=TEXT_RGB, font=font, anchor="mm")
    return image


def _encode(image: Image.Image, image_format: str, **options: object) -> bytes:
    buffer = BytesIO()
    image.save(buffer, format=image_format, **options)
    return buffer.getvalue()
