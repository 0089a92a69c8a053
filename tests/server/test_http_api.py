"""The HTTP API through FastAPI's test client, with the default model."""

from __future__ import annotations

from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from draggn.pipeline import Predictor
from draggn.server.app import create_app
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
