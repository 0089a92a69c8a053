"""Export of a run from the page: the API's JSON answer and the server's GIF."""

from __future__ import annotations

import io
import json
from collections.abc import Callable
from urllib.parse import quote
from urllib.request import Request, urlopen

import pytest
from cdp import Page
from PIL import Image

pytestmark = pytest.mark.xdist_group("default_model")

TEXT = "go to the red room"

#: records what the page hands the browser to download: the link's name and its bytes
#: (read from the Blob itself: the page's Content-Security-Policy forbids fetching blob: URLs)
CAPTURE = """(() => {
  window.downloads = [];
  const blobs = new Map(), made = URL.createObjectURL;
  URL.createObjectURL = blob => { const url = made(blob); blobs.set(url, blob); return url; };
  HTMLAnchorElement.prototype.click = function () {
    const name = this.download;
    window.downloads.push(blobs.get(this.href).arrayBuffer().then(b =>
      ({ name, bytes: [...new Uint8Array(b)] })));
  };
})()"""


def _download(page: Page, button: str) -> tuple[str, bytes]:
    page.evaluate(CAPTURE)
    page.click(button)
    page.wait_for("window.downloads.length === 1")
    got = page.evaluate("window.downloads[0]")
    return got["name"], bytes(got["bytes"])


@pytest.mark.parametrize(("width", "height"), [(1280, 900), (400, 800)])
def test_export_json_and_gif(
    server_url: str, browser: Callable[..., Page], width: int, height: int
) -> None:
    page = browser(width, height)
    page.open(f"{server_url}?step=0&command={quote(TEXT)}")
    page.wait_for("document.body.dataset.outcome")
    assert page.evaluate("document.getElementById('export').hidden") is False
    name, data = _download(page, "#export-json")
    assert name == "draggn-run.json"
    exported = json.loads(data)
    body = json.dumps({"text": TEXT, "layout": "classic"}).encode()
    request = Request(
        f"{server_url}api/run", data=body, headers={"Content-Type": "application/json"}
    )
    with urlopen(request, timeout=60) as response:
        assert exported == json.loads(response.read())
    name, data = _download(page, "#export-gif")
    assert name == "draggn-run.gif"
    with Image.open(io.BytesIO(data)) as gif:
        assert gif.format == "GIF"
        assert gif.n_frames == len(exported["trace"])


def test_no_export_before_a_run(server_url: str, browser: Callable[..., Page]) -> None:
    page = browser()
    page.open(server_url)
    assert page.evaluate("document.getElementById('export').hidden") is True
