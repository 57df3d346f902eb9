"""create_app(): the FastAPI application. The model loads once, in the lifespan."""

from __future__ import annotations

import asyncio
import hmac
import logging
import re
import secrets
import time
from contextlib import asynccontextmanager
from typing import ClassVar

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

from service.api import health, rank, sessions
from service.config import Settings, get_settings
from service.errors import ServiceError, SlowBody, TooLarge
from service.metrics import Metrics
from service.picking import Limits, Picker
from service.ranker import Ranker
from service.sessions import SessionStore

log = logging.getLogger("service")

_SESSION_PATH = re.compile(r"^/sessions/[^/]+(/harvest)?$")


def route_label(path: str) -> str:
    """Route template for metrics, so session ids do not become label values."""
    m = _SESSION_PATH.match(path)
    if m:
        return "/sessions/{id}" + (m.group(1) or "")
    return path if path in _KNOWN else "other"


_KNOWN = {
    "/rank",
    "/sessions",
    "/healthz",
    "/readyz",
    "/metrics",
    "/model",
    "/docs",
    "/openapi.json",
}


class Observe:
    """Counts and times every answer by route and status; tags it with the worker."""

    def __init__(self, app, metrics: Metrics, worker: str):
        self.app = app
        self.metrics = metrics
        self.worker = worker.encode()  # tells the worker processes apart, reveals nothing

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        t0 = time.perf_counter()
        status = 500

        async def tagged_send(message):
            nonlocal status
            if message["type"] == "http.response.start":
                status = message["status"]
                message["headers"] = [*message.get("headers", []), (b"x-worker", self.worker)]
            await send(message)

        try:
            await self.app(scope, receive, tagged_send)
        finally:
            label = route_label(scope["path"])
            self.metrics.requests.labels(label, scope["method"], str(status)).inc()
            self.metrics.latency.labels(label).observe(time.perf_counter() - t0)
            if status >= 400:
                self.metrics.errors.labels(label, str(status)).inc()


class ApiKey:
    """With a key configured, every route but /healthz needs it (compared in constant time)."""

    OPEN: ClassVar[set[str]] = {"/healthz"}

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


class BodyGuard:
    """Refuses a body over the byte limit before it is read whole (413), and one whose next
    chunk takes longer than the timeout to arrive (408): a slow client cannot hold a worker."""

    def __init__(self, app, limits_of):
        self.app = app
        self.limits_of = limits_of  # () -> (max_body_bytes, body_timeout_s)

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        limit, timeout = self.limits_of()
        too_big = TooLarge(f"request body exceeds {limit} bytes")
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            return await JSONResponse({"detail": too_big.detail}, 413)(scope, receive, send)
        seen, done = 0, False

        async def guarded_receive():
            nonlocal seen, done
            if done:
                return await receive()
            try:
                message = await asyncio.wait_for(receive(), timeout)
            except TimeoutError:
                raise SlowBody(f"request body not received within {timeout:g} s") from None
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                done = not message.get("more_body", False)
                if seen > limit:
                    raise too_big
            return message

        started = False

        async def tracking_send(message):
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, guarded_receive, tracking_send)
        except ServiceError as exc:
            if not started:
                await JSONResponse({"detail": exc.detail}, exc.status)(scope, receive, send)


def create_app(settings: Settings | None = None) -> FastAPI:
    @asynccontextmanager
    async def lifespan(app: FastAPI):
        s = app.dependency_overrides.get(get_settings, get_settings)()
        app.state.settings = s
        ranker = Ranker.from_files(
            s.model_path, s.card_path, s.backend, s.intra_threads, s.lanes, s.spin
        )
        ranker.warm_up(s.warmup_runs)
        store = SessionStore(
            s.session_db, s.session_ttl_s, s.max_sessions, s.session_sync, s.max_sessions_per_client
        )
        limits = Limits(
            s.max_fruits,
            s.max_image_bytes,
            s.max_image_pixels,
            s.session_steps_per_fruit,
            s.session_image_max_side,
        )
        app.state.picker = Picker(ranker, store, limits)
        app.state.ready = True
        log.info("ready: %s %s on %s", ranker.card.name, ranker.card.version, ranker.backend.name)
        yield
        app.state.ready = False
        store.close()

    app = FastAPI(
        title="GL-SeqNet harvest-order service",
        version="0.1.0",
        description="Which tomato of a cluster to pick first, then next, re-ranked after each "
        "harvest.",
        lifespan=lifespan,
    )
    if settings is not None:
        app.dependency_overrides[get_settings] = lambda: settings
    app.state.metrics = Metrics()
    app.state.ready = False
    app.include_router(rank.router)
    app.include_router(sessions.router)
    app.include_router(health.router)

    @app.exception_handler(ServiceError)
    async def service_error(request: Request, exc: ServiceError):
        return JSONResponse({"detail": exc.detail}, exc.status)

    @app.exception_handler(RequestValidationError)
    async def validation_error(request: Request, exc: RequestValidationError):
        err = exc.errors()[0] if exc.errors() else {"loc": ["body"], "msg": "invalid"}
        field = ".".join(str(p) for p in err.get("loc", ()) if p not in ("body", "path"))
        return JSONResponse({"detail": f"{field or 'body'}: {err.get('msg', 'invalid')}"}, 422)

    @app.exception_handler(Exception)
    async def unexpected(request: Request, exc: Exception):
        log.exception("unexpected error on %s", request.url.path)
        return JSONResponse({"detail": "internal error"}, 500)

    def current() -> Settings:
        return app.dependency_overrides.get(get_settings, get_settings)()

    def body_limits() -> tuple[int, float]:
        return current().max_body_bytes, current().body_timeout_s

    # Added inner first: Observe sees every answer, the API key is checked before the body.
    app.add_middleware(BodyGuard, limits_of=body_limits)
    app.add_middleware(ApiKey, key_of=lambda: current().api_key)
    app.add_middleware(Observe, metrics=app.state.metrics, worker=secrets.token_hex(4))
    origins = (settings or get_settings()).cors_origins
    if origins:
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(
            CORSMiddleware, allow_origins=origins, allow_methods=["*"], allow_headers=["*"]
        )
    return app
