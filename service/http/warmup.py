"""A few requests made in-process, through the whole application, before it is ready.

A route's first request pays for what its libraries set up lazily, on the event loop: anyio
imports its asyncio backend on the first ``run_in_threadpool`` (about 20 ms), FastAPI reads
each endpoint's source lines once and builds its included routers' route tables, the
multipart parser and the error handlers load on their first use. On `python -m service` the
first ``POST /rank`` after the start took 156 to 280 ms against 40 to 60 for the next, and
held the loop long enough that a ``/healthz`` beside it took up to 80 ms (the AVX2-only AMD
EPYC, 2 cores); the model itself was already warm
(``Ranker.warm_up``). Made here, before uvicorn opens its socket, those costs are paid
before any client comes.

The requests carry the API key when one is set, are marked ``WARMUP`` in their scope so that
``service.http.middleware.Observe`` neither counts nor logs them, and touch no session (the
session route's request is a GET of an id that cannot exist: a 404).
"""

from __future__ import annotations

import base64
import gc
import json
import logging
import time
from typing import cast

from service.http.schemas import RANK_EXAMPLES
from service.loadgen import multipart

log = logging.getLogger("service")

WARMUP = "glseq.warmup"  # scope["extensions"] key of a warm-up request


def is_warmup(scope) -> bool:
    return WARMUP in scope.get("extensions", {})


def _requests() -> list[tuple[str, str, str, bytes]]:
    """(method, path, content type, body) of each warm-up request; the cluster is the
    OpenAPI example's, a /rank body the service takes as it stands."""
    example = cast(dict, RANK_EXAMPLES["xyxy"]["value"])
    image, fruits = base64.b64decode(example["image"]), example["fruits"]
    form, form_type = multipart(
        {"fruits": json.dumps(fruits)}, {"image": ("c.png", image, "image/png")}
    )
    return [
        ("GET", "/healthz", "", b""),
        ("POST", "/rank", "application/json", json.dumps(example).encode()),
        ("POST", "/rank", form_type, form),
        ("POST", "/rank", "application/json", b'{"fruits": []}'),  # a 422
        ("GET", "/sessions/warmup-none", "", b""),  # a 404
    ]


async def _call(app, api_key: str | None, method: str, path: str, ctype: str, body: bytes) -> int:
    headers = [(b"host", b"warmup"), (b"content-length", str(len(body)).encode())]
    if ctype:
        headers.append((b"content-type", ctype.encode()))
    if api_key:
        headers.append((b"x-api-key", api_key.encode()))
    scope = {
        "type": "http",
        "asgi": {"version": "3.0", "spec_version": "2.3"},
        "http_version": "1.1",
        "method": method,
        "scheme": "http",
        "path": path,
        "raw_path": path.encode(),
        "root_path": "",
        "query_string": b"",
        "headers": headers,
        "client": ("127.0.0.1", 0),
        "server": ("warmup", 0),
        "extensions": {WARMUP: {}},
        "state": {},
    }
    sent = False
    status = 0

    async def receive():
        nonlocal sent
        if sent:
            return {"type": "http.disconnect"}
        sent = True
        return {"type": "http.request", "body": body, "more_body": False}

    async def send(message):
        nonlocal status
        if message["type"] == "http.response.start":
            status = message["status"]

    await app(scope, receive, send)
    return status


async def warm_routes(app, api_key: str | None) -> list[int]:
    """Makes each warm-up request; their statuses (0: it raised). A failure is logged, never
    raised: a warm-up that goes wrong costs a slow first request, not the start."""
    t0 = time.perf_counter()
    statuses: list[int] = []
    for method, path, ctype, body in _requests():
        try:
            statuses.append(await _call(app, api_key, method, path, ctype, body))
        except Exception:
            log.exception("warm-up request %s %s failed", method, path)
            statuses.append(0)
    ms = (time.perf_counter() - t0) * 1e3
    log.info(
        "warm-up: %d requests (%s) in %.0f ms",
        len(statuses),
        " ".join(map(str, statuses)),
        ms,
    )
    return statuses


def freeze_heap() -> int:
    """Collects once, then moves what the start left (about 87,000 objects: the model's
    session, FastAPI's routes and schemas, the modules) into the collector's permanent
    generation; how many. A full collection scanned them all, 72 to 81 ms with the GIL held
    on the AMD EPYC, and one came along under 200 trickled requests: a /healthz beside them
    took 90 to 116 ms. What requests make is still collected."""
    gc.collect()
    gc.freeze()
    return gc.get_freeze_count()
