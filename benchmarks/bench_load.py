"""A bounded load test of the HTTP API on loopback, with a heavy request in flight.

Starts ``draggn serve``'s application with uvicorn in a thread on 127.0.0.1 (a free port;
nothing leaves the machine), then runs ``--clients`` concurrent clients (httpx, one
connection each) that send ``--requests`` requests in all: ``POST /api/run`` with commands
of every kind in the classic and four-room worlds, ``POST /api/world`` and
``GET /api/health``. Meanwhile one more client keeps sending heavy requests: a block delivery
across a world at the layout limit (100 x 100 cells), one after another.
Prints throughput, p50/p90/p99/max latency, the failures (any status but 200, or no answer)
for the light requests, and the heavy requests' latencies and answers.

    .venv/bin/python benchmarks/bench_load.py [--clients 50] [--requests 5000] [--model DIR]

Without ``--model`` it uses the embedded default model (trained on first use, about a
minute and a half). The figures are wall-clock on a shared machine: read, do not assert.
"""

from __future__ import annotations

import argparse
import asyncio
import random
import socket
import statistics
import threading
import time
from dataclasses import dataclass, field
from typing import Any

import httpx
import uvicorn

from draggn.pipeline import Predictor
from draggn.server.app import create_app
from draggn.world import random_world
from draggn.world.io import world_to_dict

LIGHT: list[tuple[str, str, dict[str, Any] | None]] = [
    ("POST", "/api/run", {"text": "take the basket to the green room"}),
    ("POST", "/api/run", {"text": "go to the red room"}),
    ("POST", "/api/run", {"text": "go up three steps"}),
    ("POST", "/api/run", {"text": "walk two steps west then go to the blue room"}),
    ("POST", "/api/run", {"text": "go to the red room but avoid the green room",
                          "layout": "four-rooms"}),
    ("POST", "/api/run", {"text": "bring the chair to the red room"}),
    ("POST", "/api/world", {"layout": "four-rooms"}),
    ("GET", "/api/health", None),
]  # fmt: skip


@dataclass
class Tally:
    latencies: list[float] = field(default_factory=list)
    failures: dict[str, int] = field(default_factory=dict)

    def fail(self, why: str) -> None:
        self.failures[why] = self.failures.get(why, 0) + 1


def heavy_request() -> dict[str, Any]:
    """A block delivery across a world at the layout limit (100 x 100 cells; one room of
    each colour, so the command grounds): about 2 s of planning on its own."""
    state = random_world(random.Random(2), 5, 1, side=100)
    block = state.blocks[0]
    start = state.layout.room_at(block.x, block.y)
    room = next(room for room in state.layout.rooms if room != start)
    text = f"take the {block.shape.value} to the {room.color.value} room"
    return {"text": text, "layout": world_to_dict(state)}


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def start_server(predictor: Predictor, port: int) -> uvicorn.Server:
    config = uvicorn.Config(
        create_app(lambda: predictor), host="127.0.0.1", port=port, log_level="warning"
    )
    server = uvicorn.Server(config)
    threading.Thread(target=server.run, daemon=True).start()
    deadline = time.monotonic() + 30
    while not server.started:
        if time.monotonic() > deadline:
            raise SystemExit("the server did not start within 30 s")
        time.sleep(0.05)
    return server


async def light_client(
    client: httpx.AsyncClient, queue: asyncio.Queue[int], tally: Tally, rng: random.Random
) -> None:
    while True:
        try:
            queue.get_nowait()
        except asyncio.QueueEmpty:
            return
        method, path, body = rng.choice(LIGHT)
        start = time.perf_counter()
        try:
            response = await client.request(method, path, json=body)
        except httpx.HTTPError as error:
            tally.fail(type(error).__name__)
            continue
        tally.latencies.append(time.perf_counter() - start)
        if response.status_code != 200:
            tally.fail(f"status {response.status_code}")


async def heavy_client(base: str, stop: asyncio.Event, tally: Tally, body: dict[str, Any]) -> None:
    async with httpx.AsyncClient(base_url=base, timeout=120) as client:
        while not stop.is_set():
            start = time.perf_counter()
            try:
                response = await client.post("/api/run", json=body)
            except httpx.HTTPError as error:
                tally.fail(type(error).__name__)
                continue
            tally.latencies.append(time.perf_counter() - start)
            outcome = response.json().get("outcome") or response.json().get("error", "?")
            tally.fail(f"status {response.status_code}: {outcome}")  # what it answered


async def load(base: str, clients: int, requests: int, heavy: bool) -> tuple[Tally, Tally, float]:
    queue: asyncio.Queue[int] = asyncio.Queue()
    for index in range(requests):
        queue.put_nowait(index)
    light, weighty = Tally(), Tally()
    stop = asyncio.Event()
    limits = httpx.Limits(max_connections=clients + 1)
    heavy_task = (
        asyncio.create_task(heavy_client(base, stop, weighty, heavy_request())) if heavy else None
    )
    if heavy:
        await asyncio.sleep(0.5)  # the heavy request is in flight before the load starts
    start = time.perf_counter()
    async with httpx.AsyncClient(base_url=base, timeout=60, limits=limits) as client:
        await asyncio.gather(
            *(light_client(client, queue, light, random.Random(i)) for i in range(clients))
        )
    elapsed = time.perf_counter() - start
    stop.set()
    if heavy_task is not None:
        await heavy_task
    return light, weighty, elapsed


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def report(light: Tally, heavy: Tally, elapsed: float, clients: int) -> None:
    done = len(light.latencies)
    print(f"{clients} clients, {done} answered in {elapsed:.1f} s: {done / elapsed:.0f} requests/s")
    if done:
        ms = [1000 * v for v in light.latencies]
        print(
            f"latency ms: p50 {percentile(ms, 0.50):.0f}, p90 {percentile(ms, 0.90):.0f}, "
            f"p99 {percentile(ms, 0.99):.0f}, max {max(ms):.0f}, mean {statistics.mean(ms):.0f}"
        )
    failed = sum(light.failures.values())
    print(f"failures: {failed}" + (f" {light.failures}" if failed else ""))
    if heavy.latencies or heavy.failures:
        seconds = sorted(heavy.latencies)
        summary = (
            f"first {heavy.latencies[0]:.2f} s (cold), median {statistics.median(seconds):.2f} s, "
            f"max {seconds[-1]:.2f} s"
            if seconds
            else "none answered"
        )
        print(
            f"heavy requests (100 x 100), one always in flight: {len(seconds)}, {summary}; "
            f"answers: {heavy.failures}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--requests", type=int, default=5000)
    parser.add_argument("--model", help="model directory (default: the embedded model)")
    parser.add_argument("--no-heavy", action="store_true", help="without the heavy request")
    args = parser.parse_args()
    predictor = Predictor.load(args.model, progress=True)
    port = free_port()
    server = start_server(predictor, port)
    try:
        light, heavy, elapsed = asyncio.run(
            load(f"http://127.0.0.1:{port}", args.clients, args.requests, not args.no_heavy)
        )
    finally:
        server.should_exit = True
    report(light, heavy, elapsed, args.clients)


if __name__ == "__main__":
    main()
