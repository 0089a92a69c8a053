"""Layouts as a typed schema: /openapi.json says what a layout is, and a bad layout gets the
same message from the HTTP API (as an object or as pasted text) as from ``draggn show``."""

from __future__ import annotations

import copy
import json
import sys
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from draggn.cli.main import main
from draggn.constants import Color, Shape
from draggn.server.app import create_app
from draggn.world import classic_state
from draggn.world.io import LayoutDocument, world_to_dict

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "world"))
from test_layout_io import BROKEN, valid


def _no_model() -> Any:
    raise AssertionError("these requests never need the model")


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(create_app(_no_model))


@pytest.fixture(scope="module")
def schemas(client: TestClient) -> dict[str, Any]:
    return client.get("/openapi.json").json()["components"]["schemas"]


def _resolve(schemas: dict[str, Any], node: dict[str, Any]) -> dict[str, Any]:
    ref = node.get("$ref", "")
    return schemas[ref.rsplit("/", 1)[-1]] if ref else node


@pytest.mark.parametrize("request_model", ["RunRequest", "WorldRequest"])
def test_openapi_says_a_layout_is_a_name_or_a_layout_document(
    schemas: dict[str, Any], request_model: str
) -> None:
    layout = schemas[request_model]["properties"]["layout"]
    kinds = layout["anyOf"]
    assert {"type": "string"} in kinds
    document = next(_resolve(schemas, k) for k in kinds if "$ref" in k)
    assert document["additionalProperties"] is False
    assert set(document["required"]) == {"name", "rooms", "agent"}
    assert list(document["properties"]) == list(LayoutDocument.model_fields)


def test_openapi_spells_out_rooms_blocks_and_the_agent(schemas: dict[str, Any]) -> None:
    document = schemas["LayoutDocument"]["properties"]
    room = _resolve(schemas, document["rooms"]["items"])
    assert room["required"] == ["name", "top", "left", "bottom", "right", "color"]
    assert _resolve(schemas, room["properties"]["color"])["enum"] == [c.value for c in Color]
    block = _resolve(schemas, document["blocks"]["items"])
    assert _resolve(schemas, block["properties"]["shape"])["enum"] == [s.value for s in Shape]
    agent = _resolve(schemas, document["agent"])
    assert _resolve(schemas, agent["properties"]["direction"])["enum"] == [
        "north",
        "south",
        "east",
        "west",
    ]
    assert document["width"] == {
        "type": "integer",
        "minimum": 1,
        "title": "Width",
        "description": document["width"]["description"],
    }


def test_openapi_says_what_api_world_answers(client: TestClient, schemas: dict[str, Any]) -> None:
    paths = client.get("/openapi.json").json()["paths"]
    answer = paths["/api/world"]["post"]["responses"]["200"]["content"]["application/json"]
    world = _resolve(schemas, answer["schema"])["properties"]["world"]
    assert world["$ref"].endswith("/LayoutDocument")


def test_a_world_from_the_api_validates_against_the_schema(client: TestClient) -> None:
    answer = client.post("/api/world", json={"layout": "example:five_rooms"}).json()
    document = LayoutDocument.model_validate(answer["world"])
    assert document.name == "five_rooms" and len(document.rooms) == 5


@pytest.mark.parametrize(
    "mutate",
    [b[1] for b in BROKEN] + [lambda d: d.update(width=None)],
    ids=[b[0] for b in BROKEN] + ["null width"],
)
def test_the_api_and_the_cli_say_the_same_about_a_bad_layout(
    client: TestClient,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    mutate: Any,
) -> None:
    broken = copy.deepcopy(valid())
    mutate(broken)
    path = tmp_path / "layout.json"
    path.write_text(json.dumps(broken), encoding="utf-8")
    assert main(["show", "--layout", str(path)]) == 2
    cli = capsys.readouterr().err.removeprefix("error: ").rstrip("\n")
    assert cli.startswith(f"{path}: ") and "\n" not in cli
    said = cli.removeprefix(f"{path}: ")
    as_object = client.post("/api/world", json={"layout": broken})
    assert as_object.status_code in (400, 422)
    assert as_object.json()["error"] == f"request layout: {said}"
    as_text = client.post("/api/world", json={"layout_text": json.dumps(broken)})
    assert as_text.json()["error"] == f"pasted layout: {said}"
    run = client.post("/api/run", json={"text": "go up", "layout": broken})
    assert run.json()["error"] == f"request layout: {said}"


@pytest.mark.parametrize("layout", [3, None, ["classic"], True])
def test_a_layout_that_is_neither_a_name_nor_an_object(client: TestClient, layout: Any) -> None:
    response = client.post("/api/world", json={"layout": layout})
    assert response.status_code == 422
    assert response.json()["error"] == (
        "layout: expected a layout name (a string) or a layout document (an object)"
    )


def test_a_good_layout_object_still_round_trips(client: TestClient) -> None:
    world = world_to_dict(classic_state())
    assert client.post("/api/world", json={"layout": world}).json()["world"] == world


def test_the_examples_come_with_the_package(client: TestClient) -> None:
    from importlib.resources import files

    from draggn.server.layouts import EXAMPLES_DIR, example_layouts

    package = Path(str(files("draggn")))
    assert Path(str(EXAMPLES_DIR)).resolve().is_relative_to(package.resolve())
    assert list(example_layouts(EXAMPLES_DIR)) == ["classic", "five_rooms", "four_rooms"]
    checkout = Path(__file__).resolve().parents[2] / "examples" / "layouts"
    assert checkout.resolve() == Path(str(EXAMPLES_DIR)).resolve()  # one copy, linked
    listing = client.get("/api/layouts").json()["examples"]
    assert [e["file"] for e in listing] == ["classic.json", "five_rooms.json", "four_rooms.json"]
    assert all("error" not in e for e in listing)
