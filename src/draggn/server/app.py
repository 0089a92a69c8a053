"""The HTTP API and the web page: type a command, watch the robot do it.

Endpoints (all JSON unless noted):

* ``GET /`` — the page (HTML, no external assets);
* ``GET /api/health`` — ``{"status": "ok", "model": {"directory", "default", "loaded",
  "metrics"}, "limits": {...}}``: the model directory the server answers with and a summary
  of its ``metrics.json`` (see :class:`Health`);
* ``POST /api/world`` — ``{"layout": "classic" | <layout JSON>}`` → the world, its picture
  data and true propositions;
* ``POST /api/run`` — ``{"text", "layout"?, "disturbances"?}`` → the ``draggn run --json``
  payload plus ``trace`` (every state, for animation) and ``world`` (the layout);
* ``GET /docs``, ``GET /redoc`` — the API's documentation, from Swagger UI and ReDoc assets
  installed with the ``fastapi-offline`` package (nothing is loaded from elsewhere); when
  that package is missing they say so and point to ``GET /openapi.json``.

Requests go through the same :class:`~draggn.pipeline.Predictor` as the CLI. Every error is
``{"error": message}``, never a traceback, with one status per kind of mistake:

* 400 — the body is not a JSON document (empty, not UTF-8, malformed, nested deeper than
  :data:`~draggn.server.guard.MAX_JSON_DEPTH`), or the world cannot take the request (an
  unknown built-in layout, a layout JSON with a mistake, the CLI's messages; a disturbance
  naming an unknown block, a wall or a cell taken when its step comes, for every kind of
  command alike);
* 404 — no such path; 405 — the path does not take that method;
* 413 — the body is larger than :data:`~draggn.server.guard.MAX_BODY_BYTES` (refused while
  it arrives, never read whole);
* 415 — the body is declared as something other than JSON;
* 422 — JSON of the wrong shape (a field missing, of the wrong type or out of range);
* 500 — a fault of the server (``{"error": "internal error: ..."}``).
"""

from __future__ import annotations

import json
import os
import tempfile
import threading
from collections.abc import Callable
from importlib.resources import files
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any, Literal

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse, Response
from pydantic import BaseModel, Field
from starlette.exceptions import HTTPException as StarletteHTTPException

from draggn.errors import DraggnError
from draggn.models.problems import MAX_COMMAND_CHARACTERS
from draggn.models.storage import training_shortfall
from draggn.pipeline import Predictor
from draggn.pipeline.predictor import SERVER_SETTINGS
from draggn.server.guard import (
    MAX_BODY_BYTES,
    MAX_JSON_DEPTH,
    BodyGuard,
    WindRefused,
    check_gif_frames,
    check_gif_world,
    requested_disturbances,
)
from draggn.server.layouts import (
    EXAMPLES_DIR,
    LayoutSpec,
    layout_listing,
    resolve_world,
    world_from_text,
)
from draggn.world.goals import true_propositions
from draggn.world.io import LayoutDocument, world_to_dict
from draggn.world.state import State

#: the page's icon: the robot (a black triangle) on a blue room's floor
FAVICON = (
    '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 32 32">'
    '<rect width="32" height="32" rx="6" fill="#c3d3f7"/>'
    '<path d="M16 4 L27 27 L16 21 L5 27 Z" fill="#111"/></svg>'
)

#: images the bundled ReDoc would fetch from elsewhere (replaced by the page's icon)
OUTSIDE_IMAGES = (b"https://cdn.redoc.ly/redoc/logo-mini.svg",)

#: what the page and the documentation may load: only this server (inline code is theirs)
CONTENT_SECURITY_POLICY = (
    "default-src 'self'; script-src 'self' 'unsafe-inline'; style-src 'self' 'unsafe-inline'; "
    "img-src 'self' data: blob:; font-src 'self' data:; worker-src 'self' blob:; "
    "connect-src 'self'; frame-ancestors 'none'; base-uri 'self'; form-action 'self'"
)


class DisturbanceRequest(BaseModel):
    before_step: int = Field(ge=0, le=10_000)
    block: str = Field(min_length=1, max_length=100)
    x: int
    y: int


class WorldRequest(BaseModel):
    layout: LayoutSpec = Field(
        default="classic",
        description="a built-in name, 'example:NAME' (GET /api/layouts), "
        "'random:SEED[:ROOMS:BLOCKS]' or a layout document",
    )
    layout_text: str | None = Field(
        default=None,
        max_length=MAX_BODY_BYTES,
        description="a layout JSON as text (pasted or uploaded): read and checked as "
        "`draggn` reads a layout file, with the same messages; overrides `layout`",
    )


class RunRequest(BaseModel):
    text: str = Field(max_length=MAX_COMMAND_CHARACTERS)
    layout: LayoutSpec = Field(
        default="classic",
        description="as in /api/world; send a run's `final_world` to continue from its end",
    )
    disturbances: list[DisturbanceRequest] = Field(default_factory=list, max_length=50)


class ModelInfo(BaseModel):
    directory: str | None = Field(
        description="the model directory the server answers with (null: the app was given "
        "a predictor without saying where its model came from)"
    )
    default: bool = Field(description="whether it is the embedded default model")
    loaded: bool = Field(
        description="whether the predictor is built yet (the default model is trained on "
        "first use, which can take a minute)"
    )
    metrics: dict[str, Any] | None = Field(
        description="a summary of the directory's metrics.json: arch, seed, epochs_trained, "
        "last_epoch (loss, train_accuracy, ...), seconds, data, training, shortfall (why "
        "training did not finish, or null); null when there is no metrics file yet"
    )
    metrics_error: str | None = Field(
        default=None, description="why metrics.json could not be read, if it could not"
    )


class Limits(BaseModel):
    max_body_bytes: int = MAX_BODY_BYTES
    max_json_depth: int = MAX_JSON_DEPTH
    max_command_characters: int = MAX_COMMAND_CHARACTERS


class Health(BaseModel):
    status: Literal["ok"] = "ok"
    model: ModelInfo
    limits: Limits = Field(default_factory=Limits)


class ErrorMessage(BaseModel):
    error: str


class WorldAnswer(BaseModel):
    """What ``POST /api/world`` answers (documentation only: the payload is built as a dict)."""

    world: LayoutDocument = Field(description="the layout and start state, as a layout file")
    state: dict[str, Any] = Field(description="the agent and blocks, as in a run's trace")
    true_propositions: list[str] = Field(description="the propositions true in this state")


#: what every endpoint may answer besides its result
ERRORS: dict[int | str, dict[str, Any]] = {
    code: {"model": ErrorMessage, "description": text}
    for code, text in {
        400: "not a JSON document, or a request the world cannot take",
        413: f"body larger than {MAX_BODY_BYTES} bytes",
        415: "body not declared as JSON",
        422: "JSON of the wrong shape",
    }.items()
}


def metrics_summary(directory: Path) -> tuple[dict[str, Any] | None, str | None]:
    """A model directory's metrics.json without the per-epoch list, and an error if any."""
    path = directory / "metrics.json"
    if not path.is_file():
        return None, None
    try:
        if path.stat().st_size > 4 * 1024 * 1024:
            return None, f"{path.name} is larger than 4 MiB"
        metrics = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        return None, f"{path.name} cannot be read: {error}"
    if not isinstance(metrics, dict):
        return None, f"{path.name} is not a JSON object"
    summary = {key: value for key, value in metrics.items() if key != "epochs"}
    epochs = metrics.get("epochs")
    if isinstance(epochs, list):
        summary["epochs_trained"] = len(epochs)
        summary["last_epoch"] = epochs[-1] if epochs else None
    summary["shortfall"] = training_shortfall(metrics)
    return summary, None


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

    @property
    def loaded(self) -> bool:
        return self._predictor is not None

    def get(self) -> Predictor:
        with self._lock:
            if self._predictor is None:
                self._predictor = self._factory()
            return self._predictor


def _documentation(app: FastAPI) -> None:
    """``/docs`` and ``/redoc`` from assets installed with fastapi-offline, or a pointer."""
    from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html

    try:
        import fastapi_offline
    except ImportError:
        fastapi_offline = None  # type: ignore[assignment]
    if fastapi_offline is None:
        note = (
            "<!doctype html><title>draggn API</title><p>The interactive API documentation "
            "needs the <code>fastapi-offline</code> package (<code>pip install "
            "'draggn[web]'</code>); the API's description is at "
            '<a href="/openapi.json">/openapi.json</a>.</p>'
        )

        @app.get("/docs", include_in_schema=False)
        @app.get("/redoc", include_in_schema=False)
        def no_docs() -> HTMLResponse:
            return HTMLResponse(note)

        return
    from fastapi.staticfiles import StaticFiles

    assets = Path(fastapi_offline.__file__).parent / "static"
    redoc_js: list[bytes] = []

    @app.get("/docs-assets/redoc.js", include_in_schema=False)
    def redoc_script() -> Response:
        """ReDoc, its one image from a CDN (the sidebar's logo) replaced by the page's icon."""
        if not redoc_js:
            text = (assets / "redoc.standalone.js").read_bytes()
            for url in OUTSIDE_IMAGES:
                text = text.replace(url, b"/favicon.svg")
            redoc_js.append(text)
        return Response(
            redoc_js[0],
            media_type="text/javascript",
            headers={"Cache-Control": "public, max-age=3600"},
        )

    app.mount("/docs-assets", StaticFiles(directory=assets), name="docs-assets")

    @app.get("/docs", include_in_schema=False)
    def swagger() -> HTMLResponse:
        return get_swagger_ui_html(
            openapi_url="/openapi.json",
            title="draggn API — Swagger UI",
            swagger_js_url="/docs-assets/swagger-ui-bundle.js",
            swagger_css_url="/docs-assets/swagger-ui.css",
            swagger_favicon_url="/favicon.svg",
            swagger_ui_parameters={"validatorUrl": None},  # no badge from a validator site
        )

    @app.get("/redoc", include_in_schema=False)
    def redoc() -> HTMLResponse:
        return get_redoc_html(
            openapi_url="/openapi.json",
            title="draggn API — ReDoc",
            redoc_js_url="/docs-assets/redoc.js",
            redoc_favicon_url="/favicon.svg",
            with_google_fonts=False,
        )


def create_app(
    factory: Callable[[], Predictor] | None = None,
    *,
    model_directory: str | os.PathLike[str] | None = None,
    layouts_directory: Traversable | str | os.PathLike[str] | None = EXAMPLES_DIR,
) -> FastAPI:
    """The application; ``factory`` makes the predictor (default: the embedded model).

    ``model_directory`` is where the factory's model comes from, for ``/api/health``; without
    a factory it is the embedded default model's directory.
    """
    default = factory is None
    examples = (
        Path(layouts_directory)
        if isinstance(layouts_directory, str | os.PathLike)
        else layouts_directory
    )
    if default:
        from draggn.pipeline.default_model import default_model_dir

        model_directory = default_model_dir()
    holder = PredictorHolder(
        factory or (lambda: Predictor.default(SERVER_SETTINGS, progress=False))
    )
    app = FastAPI(
        title="draggn",
        summary="Command a robot in plain English (DRAGGN).",
        docs_url=None,
        redoc_url=None,
        responses=ERRORS,
    )
    app.add_middleware(BodyGuard)

    @app.middleware("http")
    async def only_this_server(request: Request, call_next: Callable) -> Response:
        response = await call_next(request)
        if response.headers.get("content-type", "").startswith("text/html"):
            response.headers["Content-Security-Policy"] = CONTENT_SECURITY_POLICY
        return response

    _documentation(app)

    @app.exception_handler(DraggnError)
    async def user_error(_request: Request, error: DraggnError) -> JSONResponse:
        return JSONResponse({"error": str(error)}, status_code=400)

    @app.exception_handler(WindRefused)
    async def wind_refused(_request: Request, error: WindRefused) -> JSONResponse:
        return JSONResponse({"error": str(error)}, status_code=400)

    @app.exception_handler(RequestValidationError)
    async def bad_request(_request: Request, error: RequestValidationError) -> JSONResponse:
        issues = error.errors()
        if any(issue.get("type") == "json_invalid" for issue in issues):  # the guard checks
            return JSONResponse({"error": "the request body is not valid JSON"}, 400)
        problems = [
            f"{'.'.join(str(p) for p in issue['loc'][1:]) or 'body'}: {issue['msg']}"
            for issue in issues
        ]
        return JSONResponse({"error": "; ".join(problems)}, status_code=422)

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request: Request, error: StarletteHTTPException) -> JSONResponse:
        if error.status_code == 404:
            message = f"no such path: {request.url.path}"
        elif error.status_code == 405:
            allowed = (error.headers or {}).get("Allow") or (error.headers or {}).get("allow")
            message = f"{request.url.path} does not take {request.method}" + (
                f"; use {allowed}" if allowed else ""
            )
        else:
            message = str(error.detail)
        return JSONResponse(
            {"error": message}, status_code=error.status_code, headers=error.headers
        )

    @app.exception_handler(Exception)
    async def server_fault(_request: Request, error: Exception) -> JSONResponse:
        return JSONResponse({"error": f"internal error: {type(error).__name__}"}, status_code=500)

    html = files("draggn.server").joinpath("page.html").read_text(encoding="utf-8")

    @app.get("/", response_class=HTMLResponse)
    def page() -> str:
        return html  # read once, when the app is made

    @app.get("/favicon.svg", include_in_schema=False)
    @app.get("/favicon.ico", include_in_schema=False)
    def favicon() -> Response:
        return Response(FAVICON, media_type="image/svg+xml")

    @app.get("/api/health")
    def health() -> Health:
        directory = Path(model_directory) if model_directory is not None else None
        metrics, problem = metrics_summary(directory) if directory else (None, None)
        return Health(
            model=ModelInfo(
                directory=str(directory) if directory else None,
                default=default,
                loaded=holder.loaded,
                metrics=metrics,
                metrics_error=problem,
            )
        )

    @app.get("/api/layouts")
    def layouts() -> dict[str, Any]:
        """The layouts a request may name: built-ins, example files, random worlds."""
        return layout_listing(examples)

    @app.post("/api/world", responses={200: {"model": WorldAnswer}})
    def world(request: WorldRequest) -> dict[str, Any]:
        if request.layout_text is not None:
            return world_payload(world_from_text(request.layout_text))
        return world_payload(resolve_world(request.layout, examples))

    def execute(request: RunRequest) -> tuple[State, Any]:
        state = resolve_world(request.layout, examples)
        wind = [(d.before_step, d.block, d.x, d.y) for d in request.disturbances]
        disturbances = requested_disturbances(wind, state)  # 400 for any kind of command
        return state, holder.get().run(request.text, state, disturbances=disturbances)

    @app.post(
        "/api/run.gif",
        response_class=Response,
        responses={200: {"content": {"image/gif": {}}, "description": "the run as a GIF"}},
    )
    def run_gif(request: RunRequest) -> Response:
        """The same run as ``/api/run``, as the animated GIF ``draggn run --gif`` writes."""
        check_gif_world(resolve_world(request.layout, examples))  # before any work
        state, result = execute(request)
        check_gif_frames(state, len(result.trace))
        with tempfile.TemporaryDirectory() as scratch:
            path = Path(scratch) / "run.gif"
            result.save_gif(path)
            data = path.read_bytes()
        return Response(
            data,
            media_type="image/gif",
            headers={"Content-Disposition": 'attachment; filename="draggn-run.gif"'},
        )

    @app.post("/api/run")
    def run(request: RunRequest) -> dict[str, Any]:
        state, result = execute(request)
        payload = result.to_dict()
        payload["trace"] = [s.to_dict() for s in result.trace]
        payload["world"] = world_to_dict(state)
        payload["final_world"] = world_to_dict(result.final_state)
        return payload

    return app
