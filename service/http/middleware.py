"""The edge of the application, as ASGI middleware: metrics and the last word on errors
(Observe), the API key (ApiKey), and bounded, timely request bodies (BodyGuard); and the
exception handlers that turn domain errors into answers."""

from __future__ import annotations

import asyncio
import hmac
import json
import logging
import re
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.core.errors import ServiceError, SlowBody, TooLarge
from service.http.logs import client_request_id, is_refusal, log_refusal, request_id
from service.http.metrics import Metrics
from service.http.server import request_start
from service.http.warmup import is_warmup

log = logging.getLogger("service")
access = logging.getLogger("service.access")


def _routes(app: FastAPI) -> list[tuple[str | None, set[str]]]:
    """(path, methods) of every route of ``app``."""
    try:  # FastAPI 0.16x keeps an included router as one lazy entry of app.routes
        from fastapi.routing import iter_route_contexts
    except ImportError:
        return [_path_methods(r) for r in app.routes]
    return [_path_methods(rc) for rc in iter_route_contexts(app.routes)]


def _path_methods(route: object) -> tuple[str | None, set[str]]:
    return getattr(route, "path", None), set(getattr(route, "methods", None) or ())


class RouteLabels:
    """Metric labels of a request: the template of the route its path names
    (``/sessions/{id}`` rather than a session id) and its method if some route serves it, else
    ``other``, so a scanner cannot grow the label sets. The routes are read from the app
    once, when it is built."""

    OTHER = "other"

    def __init__(self, app: FastAPI):
        self.fixed: set[str] = set()
        self.templates: dict[str, re.Pattern] = {}  # label: the paths it stands for
        self.methods: set[str] = set()  # what some route serves (HEAD with GET: Starlette's)
        for path, methods in _routes(app):
            self.methods |= methods
            if path is None:
                continue
            parts = re.split(r"\{[^}]*\}", path)
            if len(parts) == 1:
                self.fixed.add(path)
                continue
            # Any path parameter shows as {id}, as the labels always have.
            pattern = re.compile("^" + "[^/]+".join(map(re.escape, parts)) + "$")
            self.templates["{id}".join(parts)] = pattern

    def __call__(self, path: str) -> str:
        if path in self.fixed:
            return path
        for label, pattern in self.templates.items():
            if pattern.match(path):
                return label
        return self.OTHER

    def method(self, method: str) -> str:
        """The method label: any token is a valid HTTP method, so each new one a client
        sends ("FOO") would be a new series; and it goes in log lines as it is."""
        return method if method in self.methods else self.OTHER


MAX_DETAIL_BODY = 4096  # an error answer of ours is a short {"detail": ...}; more is not one


def answered_detail(body: bytes) -> str | None:
    """The ``detail`` of a JSON error answer (every refusal of ours, and Starlette's), else
    None: read from the answer, so every refusal is logged alike wherever it was made."""
    if len(body) > MAX_DETAIL_BODY:
        return None
    try:
        doc = json.loads(body)
    except ValueError:
        return None
    detail = doc.get("detail") if isinstance(doc, dict) else None
    return detail if isinstance(detail, str) else None


class Observe:
    """Counts and times every answer by route and status, tags it with the worker and with
    its request id (the client's ``X-Request-ID``, or a new one), which every log record of
    the request carries (service.http.logs). A refusal (4xx, or 503 with a ``detail``) is
    logged with its ``detail``.

    The edge of the application: an unexpected error is logged once and answered 500 with
    ``Connection: close`` (what the connection holds after it is unknown); a client that went
    away before its answer counts as status 499, never as an error of ours."""

    def __init__(
        self, app, metrics: Metrics, worker: str, label_of: RouteLabels, access_log_of=None
    ):
        self.app = app
        self.metrics = metrics
        self.label_of = label_of
        self.worker = worker.encode()  # tells the worker processes apart, reveals nothing
        self.access_log_of = access_log_of or (lambda: False)

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or is_warmup(scope):  # service.http.warmup's: not counted
            return await self.app(scope, receive, send)
        t0 = time.perf_counter()
        status, gone, recorded = None, False, False
        answer = bytearray()  # a refusal's body, for its detail
        rid = client_request_id(dict(scope.get("headers") or []).get(b"x-request-id"))
        token = request_id.set(rid)
        self.metrics.in_flight.inc()

        def record() -> None:
            nonlocal recorded
            recorded = True
            label, method = self.label_of(scope["path"]), self.label_of.method(scope["method"])
            code = "499" if gone else str(status or 500)
            seconds = time.perf_counter() - t0
            self.metrics.in_flight.dec()
            self.metrics.requests.labels(label, method, code).inc()
            self.metrics.latency.labels(label).observe(seconds)
            if not gone and (status or 500) >= 400:
                self.metrics.errors.labels(label, code).inc()
            if not gone and is_refusal(status):
                detail = answered_detail(bytes(answer))
                # /readyz's 503 before the model is warm is a state, not a refusal: no detail.
                if status != 503 or detail is not None:
                    log_refusal(int(code), detail, method, label)
            if self.access_log_of():
                # The route's template, not the path: no session id or client text in logs.
                access.info(
                    "%s %s %s %.1f ms",
                    method,
                    label,
                    code,
                    seconds * 1e3,
                    extra={"method": method, "route": label, "status": int(code)},
                )

        async def watched_receive():
            nonlocal gone
            message = await receive()
            if message["type"] == "http.disconnect" and status is None:
                gone = True
            return message

        async def tagged_send(message):
            nonlocal status
            if message["type"] == "http.response.start":
                status = message["status"]
                tags = [(b"x-worker", self.worker), (b"x-request-id", rid.encode())]
                message["headers"] = [*message.get("headers", []), *tags]
            else:
                if is_refusal(status) and len(answer) <= MAX_DETAIL_BODY:
                    answer.extend(message.get("body", b""))
                if not message.get("more_body", False) and not recorded:
                    # Counted before its last byte goes: a client that has its answer and
                    # scrapes /metrics at once (any worker) finds it counted.
                    record()
            await send(message)

        try:
            await self.app(scope, watched_receive, tagged_send)
        except Exception:
            if status is not None:
                raise  # the answer has begun: uvicorn closes the connection
            if not gone:
                log.exception("unexpected error on %s", scope["path"])
                answer = JSONResponse(
                    {"detail": "internal error"}, 500, headers={"Connection": "close"}
                )
                await answer(scope, receive, tagged_send)
        finally:
            if not recorded:
                record()
            request_id.reset(token)


class ApiKey:
    """With a key configured, every route but the probes needs it (compared in
    constant time). Both reveal nothing, and probes (a Docker HEALTHCHECK, a load balancer)
    seldom carry secrets."""

    OPEN: ClassVar[set[str]] = {"/healthz", "/livez", "/readyz"}

    def __init__(self, app, key_of):
        self.app = app
        self.key_of = key_of

    async def __call__(self, scope, receive, send):
        key = self.key_of() if scope["type"] == "http" else None
        if key is None or scope["path"] in self.OPEN:
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        given = headers.get(b"x-api-key", b"")
        auth = headers.get(b"authorization", b"")
        if auth[:7].lower() == b"bearer ":
            given = auth[7:].strip()
        if not hmac.compare_digest(given, key.encode()):
            response = JSONResponse(
                {"detail": "missing or invalid API key"},
                401,
                headers={"WWW-Authenticate": "Bearer"},
            )
            return await response(scope, receive, send)
        return await self.app(scope, receive, send)


@dataclass(frozen=True)
class BodyLimits:
    max_bytes: int  # the whole body
    max_json_bytes: int  # a JSON body (parsed on the event loop), its base64 image included
    chunk_timeout_s: float  # the longest wait for its next chunk
    request_timeout_s: float  # the whole request, from its first byte


class BodyGuard:
    """Refuses a body over the byte limit (a JSON one over its own, lower limit: parsing it
    holds the event loop) before it is read whole (413), one whose next chunk
    is slow to come, and one not complete by the request's deadline (408; see
    service.http.server): a slow client cannot hold a worker, nor a socket for long.

    Its refusal is the answer whatever the route made of it (a multipart parser that reports
    any failure as an invalid form, say), and closes the connection: the rest of the body
    is not read."""

    def __init__(self, app: ASGIApp, limits_of: Callable[[], BodyLimits]) -> None:
        self.app = app
        self.limits_of = limits_of

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        limits = self.limits_of()
        headers = dict(scope.get("headers") or [])
        ctype = headers.get(b"content-type", b"").split(b";")[0].strip().lower()
        json_cap = limits.max_json_bytes if ctype == b"application/json" else limits.max_bytes

        def too_big(size: int) -> TooLarge | None:
            if size > limits.max_bytes:
                return TooLarge(f"request body exceeds {limits.max_bytes} bytes")
            if size > json_cap:
                return TooLarge(f"JSON body exceeds {json_cap} bytes: send the image as multipart")
            return None

        declared = headers.get(b"content-length")
        if declared is not None and declared.isdigit() and (over := too_big(int(declared))):
            return await refusal(over)(scope, receive, send)
        deadline = (request_start(scope) or time.monotonic()) + limits.request_timeout_s
        seen, done = 0, False
        refused: ServiceError | None = None
        answered = False

        async def guarded_receive() -> Message:
            nonlocal seen, done, refused
            if done:
                return await receive()
            if refused is not None:
                raise refused
            left = deadline - time.monotonic()
            wait = min(limits.chunk_timeout_s, left)
            try:
                if wait <= 0:
                    raise TimeoutError
                # A timeout scope, not asyncio.wait_for: on Python 3.11 wait_for makes a task
                # per call, which 200 trickled bodies made a fifth of the event loop's work.
                async with asyncio.timeout(wait):
                    message = await receive()
            except TimeoutError:
                late = f"request not received within {limits.request_timeout_s:g} s"
                slow = f"request body not received within {limits.chunk_timeout_s:g} s"
                refused = SlowBody(late if wait == left else slow)
                raise refused from None
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                done = not message.get("more_body", False)
                if over := too_big(seen):
                    refused = over
                    raise refused
            return message

        async def guarded_send(message: Message) -> None:
            nonlocal answered
            if refused is None:
                return await send(message)
            if message["type"] == "http.response.start" and not answered:
                answered = True
                await refusal(refused)(scope, receive, send)

        try:
            await self.app(scope, guarded_receive, guarded_send)
        except Exception:
            if refused is None or answered:
                raise
            answered = True
            await refusal(refused)(scope, receive, send)


def refusal(exc: ServiceError) -> JSONResponse:
    return JSONResponse({"detail": exc.detail}, exc.status, headers={"Connection": "close"})


def install_error_handlers(app: FastAPI) -> None:
    """Domain errors and request-validation errors as ``{"detail": ...}`` answers."""

    @app.exception_handler(ServiceError)
    async def service_error(request: Request, exc: ServiceError):
        retry = getattr(exc, "retry_after", None)  # a full store says when to come back
        headers = None if retry is None else {"Retry-After": str(retry)}
        return JSONResponse({"detail": exc.detail}, exc.status, headers=headers)

    @app.exception_handler(RequestValidationError)
    async def validation_error(request: Request, exc: RequestValidationError):
        err = exc.errors()[0] if exc.errors() else {"loc": ["body"], "msg": "invalid"}
        field = ".".join(str(p) for p in err.get("loc", ()) if p not in ("body", "path"))
        return JSONResponse({"detail": f"{field or 'body'}: {err.get('msg', 'invalid')}"}, 422)
