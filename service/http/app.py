"""create_app(): the FastAPI application. The model loads once, in the lifespan."""

from __future__ import annotations

import gc
import logging
import secrets
from contextlib import asynccontextmanager

from fastapi import FastAPI

from service.config import Settings, get_settings
from service.core.picking import Picker
from service.core.stores import open_store
from service.http.api import docs, health, rank, sessions
from service.http.api.openapi import ServiceApp
from service.http.metrics import Metrics
from service.http.middleware import (
    ApiKey,
    BodyGuard,
    BodyLimits,
    Observe,
    RouteLabels,
    install_error_handlers,
)
from service.http.warmup import freeze_heap, warm_routes
from service.runtime.backends import BackendError
from service.runtime.ranker import Ranker

log = logging.getLogger("service")


def build_picker(s: Settings) -> Picker:
    """The ranker (loaded and warmed up), the session store and the limits of ``s``."""
    ranker = Ranker.from_files(
        s.model_path,
        s.card_path,
        s.backend,
        s.intra_threads,
        s.lanes,
        s.spin,
        s.max_batch,
        s.batch_wait_ms / 1e3,
    )
    ranker.warm_up(s.warmup_runs)
    store = open_store(
        s.store_url, s.session_ttl_s, s.max_sessions, s.max_sessions_per_client, s.session_sync
    )
    return Picker(ranker, store, s.limits())


@asynccontextmanager
async def lifespan(app: FastAPI):
    s = app.dependency_overrides.get(get_settings, get_settings)()
    try:
        app.state.picker = picker = build_picker(s)
    except BackendError as exc:  # the file or the backend the settings name
        log.error("configuration error: GLSEQ_MODEL_PATH or GLSEQ_BACKEND: %s", exc)
        raise
    metrics: Metrics = app.state.metrics
    ranker = picker.ranker
    metrics.describe_model(ranker.info, s.replica)
    app.state.warmup = await warm_routes(app, s.api_key)  # before lane waits are observed
    frozen = freeze_heap()
    ranker.scheduler.on_wait = metrics.lane_wait.observe
    app.state.ready = True
    log.info(
        "ready: %s %s on %s (%d objects frozen)",
        ranker.card.name,
        ranker.card.version,
        ranker.backend.name,
        frozen,
    )
    yield
    app.state.ready = False
    gc.unfreeze()  # an app made in-process (tests, tools) can be collected once it stops
    picker.store.close()
    metrics.close()


def create_app(settings: Settings | None = None) -> FastAPI:
    app = ServiceApp(
        title="GL-SeqNet harvest-order service",
        version="0.1.0",
        description="Which tomato of a cluster to pick first, then next, re-ranked after each "
        "harvest.",
        lifespan=lifespan,
        docs_url=None,  # served from local files by service.http.api.docs
        redoc_url=None,
    )
    if settings is not None:
        app.dependency_overrides[get_settings] = lambda: settings
    app.state.metrics = Metrics()
    app.state.ready = False
    for router in (rank.router, sessions.router, health.router, docs.router):
        app.include_router(router)
    install_error_handlers(app)

    def current() -> Settings:
        return app.dependency_overrides.get(get_settings, get_settings)()

    def body_limits() -> BodyLimits:
        s = current()
        return BodyLimits(s.max_body_bytes, s.max_json_bytes, s.body_timeout_s, s.request_timeout_s)

    # Added inner first: Observe sees every answer, the API key is checked before the body.
    app.add_middleware(BodyGuard, limits_of=body_limits)
    app.add_middleware(ApiKey, key_of=lambda: current().api_key)
    labels = RouteLabels(app)  # the routes above; one added later counts as "other"
    app.add_middleware(
        Observe,
        metrics=app.state.metrics,
        worker=secrets.token_hex(4),
        label_of=labels,
        access_log_of=lambda: current().access_log,
    )
    origins = (settings or get_settings()).cors_origins
    if origins:
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(
            CORSMiddleware, allow_origins=origins, allow_methods=["*"], allow_headers=["*"]
        )
    return app
