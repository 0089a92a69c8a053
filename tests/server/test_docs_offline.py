"""/docs and /redoc render in Chromium from the server's own assets; nothing leaves it."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from cdp import Page

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.mark.parametrize(
    ("path", "rendered"),
    [
        ("docs", "document.querySelectorAll('.swagger-ui .opblock').length >= 3"),
        ("redoc", "document.body.textContent.includes('/api/run')"),
    ],
)
def test_docs_render_offline(
    server_url: str, browser: Callable[..., Page], path: str, rendered: str
) -> None:
    page = browser()
    page.open(f"{server_url}{path}", ready=rendered)
    assert page.evaluate("document.body.textContent.includes('/api/health')")
    page.evaluate("new Promise(r => setTimeout(r, 500))")
    urls = page.requested_urls()
    outside = [u for u in urls if not u.startswith((server_url, "data:", "blob:"))]
    assert urls and not outside, outside
    assert [r for r in page.responses() if r[1] >= 400] == []
