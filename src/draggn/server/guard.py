"""The request body guard: a size cap enforced while the body arrives, then UTF-8 and JSON.

Every ``POST`` body is read in chunks and refused with 413 as soon as it passes
:data:`MAX_BODY_BYTES` (at once when its ``Content-Length`` says so), so an oversize body
is never held whole. A body within the cap must be a JSON document in UTF-8 nested at most
:data:`MAX_JSON_DEPTH` deep; anything else is refused with 400 (415 when it is declared as
something other than JSON). Refusals are ``{"error": message}`` like every other error of
the API. A body that passes is handed on unchanged.
"""

from __future__ import annotations

import json
from collections.abc import Awaitable, Callable, MutableMapping
from typing import Any

from starlette.responses import JSONResponse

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
