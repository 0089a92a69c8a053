"""The HTTP API through FastAPI's test client, with the default model."""

from __future__ import annotations

import asyncio
import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from draggn.pipeline import Predictor
from draggn.server.app import create_app
from draggn.server.guard import MAX_BODY_BYTES, MAX_JSON_DEPTH, BodyGuard
from draggn.world import classic_state
from draggn.world.io import world_to_dict

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.fixture(scope="module")
def client(default_model_dir: Path) -> TestClient:
    predictor = Predictor.from_directory(default_model_dir)
    return TestClient(create_app(lambda: predictor))


def test_page_is_served(client: TestClient) -> None:
    response = client.get("/")
    assert response.status_code == 200
    assert "text/html" in response.headers["content-type"]
    assert "/api/run" in response.text


def test_world_endpoint(client: TestClient) -> None:
    response = client.post("/api/world", json={"layout": "classic"})
    assert response.status_code == 200
    payload = response.json()
    assert payload["world"] == world_to_dict(classic_state())
    assert "agentInRoom agent0 room2" in payload["true_propositions"]


def test_run_returns_result_and_trace(client: TestClient) -> None:
    response = client.post("/api/run", json={"text": "go to the red room"})
    assert response.status_code == 200
    payload = response.json()
    assert payload["success"] is True
    assert payload["grounded_goal"] == "agentInRoom agent0 room0"
    assert len(payload["trace"]) == len(payload["actions"]) + 1
    assert payload["trace"][-1] == payload["final_state"]


def test_run_in_a_posted_layout(client: TestClient) -> None:
    layout = world_to_dict(classic_state().with_block_at("block0", 6, 2))
    response = client.post(
        "/api/run", json={"text": "take the basket to the green room", "layout": layout}
    )
    payload = response.json()
    assert payload["success"] is True
    assert payload["trace"][0]["blocks"][0]["x"] == 6


def test_disturbance_makes_the_robot_replan(client: TestClient) -> None:
    wind = [{"before_step": 6, "block": "block0", "x": 7, "y": 3}]
    payload = client.post(
        "/api/run", json={"text": "take the basket to the green room", "disturbances": wind}
    ).json()
    assert payload["success"] is True
    assert payload["replans"] >= 1


@pytest.mark.parametrize(
    ("body", "status", "fragment"),
    [
        ({"text": "go up", "layout": "/etc/passwd"}, 400, "unknown built-in layout"),
        ({"text": "go up", "layout": {"name": "x"}}, 400, "request layout"),
        ({"text": "x" * 5000}, 422, "text"),
        ({}, 422, "text"),
        ({"text": "go up", "disturbances": [{"before_step": -1}]}, 422, "before_step"),
    ],
)
def test_bad_requests_get_clear_errors(
    client: TestClient, body: dict, status: int, fragment: str
) -> None:
    response = client.post("/api/run", json=body)
    assert response.status_code == status
    assert fragment in response.json()["error"]


def test_ungroundable_command_is_an_answer(client: TestClient) -> None:
    payload = client.post("/api/run", json={"text": "go to the yellow room"}).json()
    assert payload["success"] is False
    assert "yellow" in payload["message"]


@pytest.mark.parametrize("path", ["/favicon.svg", "/favicon.ico"])
def test_favicon_is_served(client: TestClient, path: str) -> None:
    response = client.get(path)
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("image/svg+xml")
    assert response.text.startswith("<svg")


# -- every error is {"error": ...}, with one status per kind of mistake -----------------


@pytest.mark.parametrize(
    ("body", "content_type", "status", "fragment"),
    [
        (b"{bad", "application/json", 400, "not valid JSON"),
        (b'{"text": "go up"', "application/json", 400, "not valid JSON"),
        (b"\xff\xfe{}", "application/json", 400, "not UTF-8"),
        (b"[" * 5000 + b"]" * 5000, "application/json", 400, f"deeper than {MAX_JSON_DEPTH}"),
        (b'{"text": ' + b"[" * 40 + b"]" * 40 + b"}", "application/json", 400, "deeper"),
        (b"", "application/json", 400, "empty"),
        (b"text=go+up", "application/x-www-form-urlencoded", 415, "application/json"),
        (b"[]", "application/json", 422, "body"),
        (b'{"text": 3}', "application/json", 422, "text"),
    ],
)
def test_unreadable_bodies_get_errors_not_details(
    client: TestClient, body: bytes, content_type: str, status: int, fragment: str
) -> None:
    for path in ("/api/run", "/api/world"):
        response = client.post(path, content=body, headers={"content-type": content_type})
        if path == "/api/world" and status == 422 and b"text" in body:
            continue  # /api/world has no text field
        assert response.status_code == status, (path, response.text)
        payload = response.json()
        assert set(payload) == {"error"}
        assert fragment in payload["error"]


def test_brackets_inside_strings_do_not_count_as_depth(client: TestClient) -> None:
    response = client.post("/api/world", json={"layout": "[" * 100})
    assert response.status_code == 400
    assert "unknown built-in layout" in response.json()["error"]


def test_oversize_body_is_refused_by_its_length(client: TestClient) -> None:
    body = json.dumps({"text": "go up", "layout": "x" * MAX_BODY_BYTES}).encode()
    response = client.post("/api/run", content=body, headers={"content-type": "application/json"})
    assert response.status_code == 413
    assert response.json() == {"error": f"the request body is larger than {MAX_BODY_BYTES} bytes"}


def test_oversize_body_is_refused_while_it_arrives() -> None:
    """No Content-Length (chunked): the guard stops reading once the cap is passed."""
    seen: list[int] = []

    async def inner(scope, receive, send):  # pragma: no cover - never reached
        raise AssertionError("the app got an oversize body")

    chunks = [b'{"text": "' + b"x" * 1000] + [b"x" * 65536] * 20 + [b'"}']

    async def receive():
        seen.append(1)
        chunk = chunks[len(seen) - 1]
        return {"type": "http.request", "body": chunk, "more_body": len(seen) < len(chunks)}

    sent: list[dict] = []

    async def send(message):
        sent.append(message)

    scope = {"type": "http", "method": "POST", "headers": [(b"content-type", b"application/json")]}
    asyncio.run(BodyGuard(inner)(scope, receive, send))
    assert sent[0]["status"] == 413
    assert len(seen) < len(chunks)  # it stopped reading
    assert len(seen) * 65536 <= MAX_BODY_BYTES + 2 * 65536


def test_body_within_the_cap_reaches_the_app(client: TestClient) -> None:
    body = json.dumps({"text": "go up", "layout": "x" * (MAX_BODY_BYTES - 100)}).encode()
    assert len(body) <= MAX_BODY_BYTES
    response = client.post("/api/run", content=body, headers={"content-type": "application/json"})
    assert response.status_code == 400
    assert "unknown built-in layout" in response.json()["error"]


def test_unknown_paths_and_methods(client: TestClient) -> None:
    missing = client.get("/api/nothing")
    assert missing.status_code == 404
    assert missing.json() == {"error": "no such path: /api/nothing"}
    wrong = client.get("/api/run")
    assert wrong.status_code == 405
    assert wrong.json() == {"error": "/api/run does not take GET; use POST"}
    assert client.get("/docs-assets/nothing.js").json() == {
        "error": "no such path: /docs-assets/nothing.js"
    }


def test_server_faults_are_errors_too(default_model_dir: Path) -> None:
    def broken() -> Predictor:
        raise RuntimeError("boom")

    faulty = TestClient(create_app(broken), raise_server_exceptions=False)
    response = faulty.post("/api/run", json={"text": "go up"})
    assert response.status_code == 500
    assert response.json() == {"error": "internal error: RuntimeError"}


# -- health and documentation ------------------------------------------------------------


def test_health_reports_the_model_directory_and_metrics(default_model_dir: Path) -> None:
    predictor = Predictor.from_directory(default_model_dir)
    app = create_app(lambda: predictor, model_directory=default_model_dir)
    health = TestClient(app).get("/api/health").json()
    assert health["status"] == "ok"
    model = health["model"]
    assert model["directory"] == str(default_model_dir)
    assert model["default"] is False
    metrics = json.loads((default_model_dir / "metrics.json").read_text())
    assert model["metrics"]["epochs_trained"] == len(metrics["epochs"])
    assert model["metrics"]["last_epoch"] == metrics["epochs"][-1]
    assert model["metrics"]["arch"] == metrics["arch"]
    assert model["metrics"]["shortfall"] is None
    assert "epochs" not in model["metrics"]
    assert health["limits"]["max_body_bytes"] == MAX_BODY_BYTES
    # documented as it is: every field of the answer is in the schema
    schema = TestClient(app).get("/openapi.json").json()["components"]["schemas"]
    assert set(schema["ModelInfo"]["properties"]) == set(model)
    assert set(schema["Health"]["properties"]) == set(health)


def test_health_of_the_default_app_names_the_default_directory(draggn_home: Path) -> None:
    from draggn.pipeline.default_model import default_model_dir

    health = TestClient(create_app()).get("/api/health").json()
    assert health["model"]["directory"] == str(default_model_dir())
    assert health["model"]["default"] is True
    assert health["model"]["loaded"] is False  # asking for health does not train the model


def test_health_says_when_metrics_cannot_be_read(tmp_path: Path) -> None:
    (tmp_path / "metrics.json").write_text("{not json")
    health = TestClient(create_app(lambda: None, model_directory=tmp_path)).get("/api/health")
    model = health.json()["model"]
    assert model["metrics"] is None
    assert "metrics.json cannot be read" in model["metrics_error"]


@pytest.mark.parametrize(
    ("path", "assets"),
    [
        ("/docs", ["/docs-assets/swagger-ui-bundle.js", "/docs-assets/swagger-ui.css"]),
        ("/redoc", ["/docs-assets/redoc.js"]),
    ],
)
def test_docs_use_only_local_assets(client: TestClient, path: str, assets: list[str]) -> None:
    page = client.get(path)
    assert page.status_code == 200
    assert "http://" not in page.text and "https://" not in page.text
    assert "default-src 'self'" in page.headers["content-security-policy"]
    for asset in assets:
        assert asset in page.text
        served = client.get(asset)
        assert served.status_code == 200
        assert b"cdn.redoc.ly" not in served.content


# -- layouts: examples, random worlds, pasted text ------------------------------------------


def test_layouts_lists_the_examples(client: TestClient) -> None:
    listing = client.get("/api/layouts").json()
    assert listing["builtin"] == ["classic", "four-rooms"]
    ids = {example["id"] for example in listing["examples"]}
    assert "example:five_rooms" in ids
    five = client.post("/api/world", json={"layout": "example:five_rooms"}).json()
    assert five["world"]["name"] == "five_rooms"


@pytest.mark.parametrize(
    ("layout", "fragment"),
    [
        ("example:../../etc/passwd", "unknown example layout"),
        ("example:nothing", "unknown example layout"),
        ("random:1:9:1", "1 to 8 rooms"),
        ("random:1:3:9", "0 to 6 blocks"),
        ("random:x", "unknown built-in layout"),
    ],
)
def test_bad_layout_names(client: TestClient, layout: str, fragment: str) -> None:
    response = client.post("/api/world", json={"layout": layout})
    assert response.status_code == 400
    assert fragment in response.json()["error"]


def test_random_worlds_are_seeded(client: TestClient) -> None:
    one = client.post("/api/world", json={"layout": "random:3"}).json()
    again = client.post("/api/world", json={"layout": "random:3:3:1"}).json()
    other = client.post("/api/world", json={"layout": "random:4"}).json()
    assert one == again
    assert one["world"] != other["world"]


def test_layout_text_is_read_like_a_file(client: TestClient) -> None:
    text = json.dumps(world_to_dict(classic_state()))
    assert client.post("/api/world", json={"layout_text": text}).json()["world"]["name"]
    response = client.post("/api/world", json={"layout_text": '{"a": 1, "a": 2}'})
    assert response.status_code == 400
    assert response.json()["error"].startswith("pasted layout: invalid JSON at line 1")


def test_run_answers_its_final_world(client: TestClient) -> None:
    first = client.post("/api/run", json={"text": "go to the red room"}).json()
    assert first["final_world"]["agent"] == {k: v for k, v in first["final_state"]["agent"].items()}
    again = client.post(
        "/api/run", json={"text": "go to the red room", "layout": first["final_world"]}
    ).json()
    assert again["trace"][0] == first["final_state"]


def test_run_as_a_gif(client: TestClient) -> None:
    import io

    from PIL import Image

    body = {"text": "go to the red room"}
    response = client.post("/api/run.gif", json=body)
    assert response.status_code == 200
    assert response.headers["content-type"] == "image/gif"
    trace = client.post("/api/run", json=body).json()["trace"]
    with Image.open(io.BytesIO(response.content)) as gif:
        assert gif.n_frames == len(trace)
    assert (
        client.post("/api/run.gif", json={"text": "x", "layout": "nowhere"})
        .json()["error"]
        .startswith("unknown built-in layout")
    )


def test_the_default_server_bounds_each_plan_tighter_than_the_command_line(
    default_model_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A web request at the layout limit must answer in about 2 s, not the CLI's 20."""
    import draggn.pipeline.execution as execution
    from draggn.pipeline.predictor import SERVER_SETTINGS, PredictorSettings

    budgets: list[float | None] = []
    original = execution.execute

    def recording(*args, **kwargs):
        budgets.append(kwargs.get("timeout"))
        return original(*args, **kwargs)

    monkeypatch.setattr(execution, "execute", recording)
    trained = default_model_dir
    monkeypatch.setattr(
        "draggn.pipeline.default_model.ensure_default_model", lambda progress=True: trained
    )
    answer = TestClient(create_app()).post("/api/run", json={"text": "go to the red room"})
    assert answer.status_code == 200
    assert budgets == [SERVER_SETTINGS.plan_timeout]
    assert SERVER_SETTINGS.plan_timeout < PredictorSettings().plan_timeout
