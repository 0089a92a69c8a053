"""The request guards: a body size cap enforced while the body arrives, then UTF-8 and JSON;
and requested wind that the world cannot take, refused the same way for every command.

Every ``POST`` body is read in chunks and refused with 413 as soon as it passes
:data:`MAX_BODY_BYTES` (at once when its ``Content-Length`` says so), so an oversize body
is never held whole. A body within the cap must be a JSON document in UTF-8 nested at most
:data:`MAX_JSON_DEPTH` deep; anything else is refused with 400 (415 when it is declared as
something other than JSON). Refusals are ``{"error": message}`` like every other error of
the API. A body that passes is handed on unchanged.

A disturbance ("wind") the world cannot take is a 400 whatever the command: one naming a
block the world lacks or a cell that is a wall or off the grid is refused before anything
runs (:func:`requested_disturbances`); one whose cell is taken when its step comes (the
agent or another block is there) stops the run with :class:`WindRefused`, which the API
answers with 400 too. Before, a goal command turned either into a 200 "failed" result while
a movement command answered 400.
"""

from __future__ import annotations

import json
from collections.abc import Awaitable, Callable, MutableMapping, Sequence
from dataclasses import dataclass
from typing import Any

from starlette.responses import JSONResponse

from draggn.errors import DraggnError, LayoutError
from draggn.planning.execute import Disturbance
from draggn.world.state import State

#: the largest request body the API reads (bytes); a layout JSON of a big world is ~20 KB
MAX_BODY_BYTES = 256 * 1024
#: the deepest nesting of arrays and objects a request body may have (a layout needs 4)
MAX_JSON_DEPTH = 32

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]


class BodyRefused(Exception):
    def __init__(self, status: int, message: str):
        super().__init__(message)
        self.status = status
        self.message = message


def json_depth(text: str) -> int:
    """How deep the arrays and objects of a JSON text nest (brackets in strings ignored)."""
    depth = deepest = 0
    in_string = escaped = False
    for ch in text:
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif ch in "]}":
            depth -= 1
    return deepest


def check_json_body(body: bytes) -> None:
    """Raises :class:`BodyRefused` unless ``body`` is a JSON document the API can read."""
    if not body.strip():
        raise BodyRefused(400, "the request body is empty; send a JSON object")
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as error:
        raise BodyRefused(
            400, f"the request body is not UTF-8 text (byte {error.start}: {error.reason})"
        ) from None
    if json_depth(text) > MAX_JSON_DEPTH:
        raise BodyRefused(400, f"the request body nests deeper than {MAX_JSON_DEPTH} levels")
    try:
        json.loads(text)
    except json.JSONDecodeError as error:
        raise BodyRefused(
            400,
            f"the request body is not valid JSON: {error.msg} "
            f"(line {error.lineno}, column {error.colno})",
        ) from None
    except RecursionError:  # pragma: no cover - the depth check comes first
        raise BodyRefused(400, "the request body nests too deep") from None


def _header(scope: Scope, name: bytes) -> str | None:
    for key, value in scope.get("headers", []):
        if key.lower() == name:
            return value.decode("latin-1")
    return None


class BodyGuard:
    """ASGI middleware: caps, reads and checks the bodies of requests that carry one."""

    METHODS = frozenset({"POST", "PUT", "PATCH"})

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] not in self.METHODS:
            await self.app(scope, receive, send)
            return
        try:
            body = await self._read(scope, receive)
            check_json_body(body)
        except BodyRefused as refusal:
            response = JSONResponse({"error": refusal.message}, status_code=refusal.status)
            await response(scope, receive, send)
            return
        delivered = False

        async def replay() -> Message:
            nonlocal delivered
            if not delivered:
                delivered = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)

    @staticmethod
    async def _read(scope: Scope, receive: Receive) -> bytes:
        kind = (_header(scope, b"content-type") or "application/json").split(";")[0].strip()
        if kind.lower() != "application/json" and not kind.lower().endswith("+json"):
            raise BodyRefused(415, f"send the body as application/json, not {kind}")
        length = _header(scope, b"content-length")
        too_big = f"the request body is larger than {MAX_BODY_BYTES} bytes"
        if length is not None and length.strip().isdigit() and int(length) > MAX_BODY_BYTES:
            raise BodyRefused(413, too_big)
        chunks: list[bytes] = []
        size = 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                raise BodyRefused(400, "the client went away before sending the whole body")
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > MAX_BODY_BYTES:
                raise BodyRefused(413, too_big)
            chunks.append(chunk)
            if not message.get("more_body", False):
                return b"".join(chunks)


# -- requested wind ---------------------------------------------------------------------------


class WindRefused(Exception):
    """A requested disturbance could not happen when its step came (its cell was taken).

    Not a :class:`DraggnError` on purpose: the predictor turns those into a failed step of a
    goal command, and this must reach the API as the same 400 for every kind of command.
    """


@dataclass(frozen=True, slots=True)
class RequestedWind(Disturbance):
    """A disturbance from a request, which says which one it was when it cannot happen."""

    index: int = 0
    requested_step: int = 0

    def apply(self, state: State) -> State:
        try:
            return Disturbance.apply(self, state)
        except LayoutError as error:
            raise WindRefused(
                f"disturbances[{self.index}] (before action {self.requested_step}): {error}"
            ) from None


def requested_disturbances(
    items: Sequence[tuple[int, str, int, int]], state: State
) -> list[Disturbance]:
    """``(before_step, block, x, y)`` items as disturbances, checked against ``state``'s world.

    Raises :class:`DraggnError` (400) for an unknown block or a cell that is a wall or off
    the grid, whether or not the run would get that far.
    """
    names = [block.name for block in state.blocks]
    layout = state.layout
    wind: list[Disturbance] = []
    for index, (step, block, x, y) in enumerate(items):
        where = f"disturbances[{index}]"
        if block not in names:
            known = ", ".join(names) or "none"
            raise DraggnError(f"{where}: no block named {block!r}; blocks: {known}")
        if not layout.in_grid(x, y):
            raise DraggnError(
                f"{where}: ({x}, {y}) is outside the {layout.width} x {layout.height} grid"
            )
        if layout.is_wall(x, y):
            raise DraggnError(f"{where}: cannot move {block} to ({x}, {y}): that cell is a wall")
        wind.append(RequestedWind(step, block, (x, y), index=index, requested_step=step))
    return wind


# -- GIF size ---------------------------------------------------------------------------------

#: the largest grid ``/api/run.gif`` draws (cells): the renderer supersamples every frame
#: and keeps each layout's background, 12 KB per cell (a 100 x 100 world's is 123 MB)
MAX_GIF_CELLS = 32 * 32
#: the frames of one GIF together, at 32 pixels a cell, in RGB before encoding
MAX_GIF_BYTES = 128 * 1024 * 1024
#: bytes of one cell of one frame (32 x 32 pixels of RGB)
GIF_CELL_BYTES = 32 * 32 * 3


def check_gif_world(state: State) -> None:
    """Refuse, before anything runs, a world too large to draw as a GIF (a 400)."""
    layout = state.layout
    cells = layout.width * layout.height
    if cells > MAX_GIF_CELLS:
        raise DraggnError(
            f"a {layout.width} x {layout.height} world is too large to draw as a GIF "
            f"(at most {MAX_GIF_CELLS} cells); POST /api/run answers its trace"
        )


def check_gif_frames(state: State, frames: int) -> None:
    """Refuse a run with too many frames to draw within :data:`MAX_GIF_BYTES` (a 400)."""
    layout = state.layout
    size = frames * layout.width * layout.height * GIF_CELL_BYTES
    if size > MAX_GIF_BYTES:
        most = MAX_GIF_BYTES // (layout.width * layout.height * GIF_CELL_BYTES)
        raise DraggnError(
            f"the run has {frames} frames; a GIF of this world holds at most {most}; "
            "POST /api/run answers its trace"
        )
