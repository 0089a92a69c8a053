"""The HTTP API and the web page: type a command, watch the robot do it.

Endpoints (all JSON unless noted):

* ``GET /`` — the page (HTML, no external assets);
* ``GET /api/health`` — ``{"status": "ok", "model": ...}``;
* ``POST /api/world`` — ``{"layout": "classic" | <layout JSON>}`` → the world, its picture
  data and true propositions;
* ``POST /api/run`` — ``{"text", "layout"?, "disturbances"?}`` → the ``draggn run --json``
  payload plus ``trace`` (every state, for animation) and ``world`` (the layout).

Requests go through the same :class:`~draggn.pipeline.Predictor` as the CLI. User mistakes
(bad layout, malformed request) answer 400 or 422 with ``{"error": message}``; nothing a
client sends produces a traceback.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from importlib.resources import files
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse, Response
from pydantic import BaseModel, Field

from draggn.errors import DraggnError
from draggn.models.understanding import MAX_COMMAND_CHARACTERS
from draggn.pipeline import Predictor
from draggn.planning.execute import Disturbance
from draggn.world.goals import true_propositions
from draggn.world.io import BUILTIN_WORLDS, load_world, world_from_dict, world_to_dict
from draggn.world.state import State

#: the page's icon: the robot (a black triangle) on a blue room's floor
FAVICON = (
    '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 32 32">'
    '<rect width="32" height="32" rx="6" fill="#c3d3f7"/>'
    '<path d="M16 4 L27 27 L16 21 L5 27 Z" fill="#111"/></svg>'
)

#: a layout is the name of a built-in world or a layout document
LayoutSpec = str | dict[str, Any]


class DisturbanceRequest(BaseModel):
    before_step: int = Field(ge=0, le=10_000)
    block: str = Field(min_length=1, max_length=100)
    x: int
    y: int


class WorldRequest(BaseModel):
    layout: LayoutSpec = "classic"


class RunRequest(BaseModel):
    text: str = Field(max_length=MAX_COMMAND_CHARACTERS)
    layout: LayoutSpec = "classic"
    disturbances: list[DisturbanceRequest] = Field(default_factory=list, max_length=50)


def resolve_world(layout: LayoutSpec) -> State:
    """A built-in world by name (``classic``, ``four-rooms``; no file paths from the network)."""
    if isinstance(layout, dict):
        return world_from_dict(layout, source="request layout")
    if layout not in BUILTIN_WORLDS:
        names = " or ".join(repr(name) for name in BUILTIN_WORLDS)
        raise DraggnError(f"unknown built-in layout {layout!r}; send {names} or a layout JSON")
    return load_world(layout)


def world_payload(state: State) -> dict[str, Any]:
    return {
        "world": world_to_dict(state),
        "state": state.to_dict(),
        "true_propositions": true_propositions(state),
    }


class PredictorHolder:
    """Builds the predictor on first use (training the default model can take a while)."""

    def __init__(self, factory: Callable[[], Predictor]):
        self._factory = factory
        self._predictor: Predictor | None = None
        self._lock = threading.Lock()

    def get(self) -> Predictor:
        with self._lock:
            if self._predictor is None:
                self._predictor = self._factory()
            return self._predictor


def create_app(factory: Callable[[], Predictor] | None = None) -> FastAPI:
    """The application; ``factory`` makes the predictor (default: the embedded model)."""
    holder = PredictorHolder(factory or (lambda: Predictor.default(progress=False)))
    app = FastAPI(title="draggn", summary="Command a robot in plain English (DRAGGN).")

    @app.exception_handler(DraggnError)
    async def user_error(_request: Request, error: DraggnError) -> JSONResponse:
        return JSONResponse({"error": str(error)}, status_code=400)

    @app.exception_handler(RequestValidationError)
    async def bad_request(_request: Request, error: RequestValidationError) -> JSONResponse:
        problems = [
            f"{'.'.join(str(p) for p in issue['loc'][1:]) or 'body'}: {issue['msg']}"
            for issue in error.errors()
        ]
        return JSONResponse({"error": "; ".join(problems)}, status_code=422)

    html = files("draggn.server").joinpath("page.html").read_text(encoding="utf-8")

    @app.get("/", response_class=HTMLResponse)
    def page() -> str:
        return html  # read once, when the app is made

    @app.get("/favicon.svg", include_in_schema=False)
    @app.get("/favicon.ico", include_in_schema=False)
    def favicon() -> Response:
        return Response(FAVICON, media_type="image/svg+xml")

    @app.get("/api/health")
    def health() -> dict[str, Any]:
        return {"status": "ok"}

    @app.post("/api/world")
    def world(request: WorldRequest) -> dict[str, Any]:
        return world_payload(resolve_world(request.layout))

    @app.post("/api/run")
    def run(request: RunRequest) -> dict[str, Any]:
        state = resolve_world(request.layout)
        disturbances = [
            Disturbance(d.before_step, d.block, (d.x, d.y)) for d in request.disturbances
        ]
        result = holder.get().run(request.text, state, disturbances=disturbances)
        payload = result.to_dict()
        payload["trace"] = [s.to_dict() for s in result.trace]
        payload["world"] = world_to_dict(state)
        return payload

    return app
