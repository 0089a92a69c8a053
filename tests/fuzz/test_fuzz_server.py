"""The HTTP API under abuse: any bytes, any JSON, requests almost of the right shape, odd
content types, hostile layouts and wind. Every answer is a result or ``{"error": ...}`` with
a 4xx status, never a 500 or a traceback; the same mistake gets the same status whatever
the command."""

from __future__ import annotations

import json
import random
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from fuzzing import fuzz, time_bound
from hypothesis import given
from hypothesis import strategies as st
from strategies_fuzz import commands, json_values, layout_documents, odd_text

from draggn.pipeline import Predictor
from draggn.server.app import create_app
from draggn.server.guard import MAX_GIF_CELLS
from draggn.world import random_world
from draggn.world.io import world_to_dict

pytestmark = pytest.mark.xdist_group("default_model")

#: the statuses a request may get: results and the documented refusals, nothing else
ALLOWED = {200, 400, 404, 405, 413, 415, 422}


@pytest.fixture(scope="module")
def client(default_model_dir: Path) -> TestClient:
    predictor = Predictor.from_directory(default_model_dir)
    return TestClient(create_app(lambda: predictor))


def _check(response: Any) -> dict[str, Any] | None:
    """The answer is allowed; an error is ``{"error": text}``; returns the JSON if any."""
    assert response.status_code in ALLOWED, (response.status_code, response.text[:300])
    if response.headers.get("content-type", "").startswith("image/gif"):
        assert response.status_code == 200 and response.content.startswith(b"GIF8")
        return None
    body = response.json()
    if response.status_code >= 400:
        assert set(body) == {"error"} and isinstance(body["error"], str) and body["error"]
    return body


DIGITS = st.integers(0, 9)
CONTENT_TYPES = [
    "application/json",
    "text/plain",
    "application/x-www-form-urlencoded",
    "application/json; charset=latin-1",
    "application/problem+json",
    "",
]

layout_specs = st.one_of(
    st.sampled_from(["classic", "four-rooms", "example:five_rooms", "example:../../etc"]),
    st.builds("random:{}:{}:{}".format, st.integers(0, 10**9), st.integers(0, 12), DIGITS),
    layout_documents(),
    json_values,
)

wind_items = st.fixed_dictionaries(
    {
        "before_step": st.one_of(st.integers(-3, 40), json_values),
        "block": st.one_of(st.sampled_from(["block0", "block1", "chair"]), odd_text),
        "x": st.one_of(st.integers(-3, 12), st.sampled_from([10**9, -(10**9)])),
        "y": st.integers(-3, 12),
    }
)

run_requests = st.fixed_dictionaries(
    {"text": st.one_of(commands, json_values)},
    optional={
        "layout": layout_specs,
        "disturbances": st.one_of(st.lists(wind_items, max_size=4), json_values),
        "extra": json_values,
    },
)


@fuzz(120)
@given(request=run_requests, path=st.sampled_from(["/api/run", "/api/world"]))
def test_requests_of_any_shape_get_a_result_or_a_4xx(
    client: TestClient, request: dict[str, Any], path: str
) -> None:
    with time_bound():
        # sent as ASCII JSON: lone surrogates travel as \ud800 escapes, as a client may send
        body = json.dumps(request).encode("ascii")
        _check(client.post(path, content=body, headers={"content-type": "application/json"}))


@fuzz(60)
@given(
    body=st.one_of(
        st.binary(max_size=200),
        json_values.map(lambda v: json.dumps(v).encode()),
        st.integers(1, 5000).map(lambda n: b"[" * n + b"]" * n),
    ),
    kind=st.sampled_from(CONTENT_TYPES),
    path=st.sampled_from(["/api/run", "/api/world", "/api/run.gif", "/api/nothing", "/"]),
)
def test_bodies_of_any_bytes_get_a_result_or_a_4xx(
    client: TestClient, body: bytes, kind: str, path: str
) -> None:
    headers = {"content-type": kind} if kind else {}
    with time_bound():
        _check(client.post(path, content=body, headers=headers))


@pytest.mark.parametrize("text", ["take the basket to the green room", "go down three steps"])
@pytest.mark.parametrize(
    ("wind", "said"),
    [
        ({"before_step": 1, "block": "block0", "x": 0, "y": 0}, "that cell is a wall"),
        ({"before_step": 40, "block": "block0", "x": 0, "y": 0}, "that cell is a wall"),
        ({"before_step": 1, "block": "block0", "x": 50, "y": 2}, "outside the 9 x 9 grid"),
        ({"before_step": 1, "block": "chair", "x": 2, "y": 2}, "no block named 'chair'"),
        ({"before_step": 1, "block": "block0", "x": 6, "y": 5}, "the agent is there"),
    ],
)
def test_wind_the_world_cannot_take_is_a_400_for_every_command(
    client: TestClient, text: str, wind: dict[str, Any], said: str
) -> None:
    """A goal command once answered 200 'failed' where a movement command answered 400."""
    response = client.post("/api/run", json={"text": text, "disturbances": [wind]})
    assert response.status_code == 400
    assert response.json()["error"].startswith("disturbances[0]")
    assert said in response.json()["error"]


def test_a_world_too_large_for_a_gif_is_refused_before_it_runs(client: TestClient) -> None:
    big = world_to_dict(random_world(random.Random(1), 5, 3, side=40))
    assert MAX_GIF_CELLS < 40 * 40
    response = client.post("/api/run.gif", json={"text": "go to the red room", "layout": big})
    assert response.status_code == 400
    assert "too large to draw as a GIF" in response.json()["error"]
    small = client.post("/api/run.gif", json={"text": "go to the red room"})
    assert small.status_code == 200 and small.content.startswith(b"GIF8")
