"""Picking sessions: open with a ranking, report each harvest, re-rank what is left."""

from __future__ import annotations

import time
from typing import Annotated

from fastapi import APIRouter, Header, Request, Response
from starlette.concurrency import run_in_threadpool

from service.core.domain import KeptAnswer, SessionView
from service.core.errors import BadInput
from service.http.api.answers import session_response
from service.http.api.openapi import HARVEST_BODY, RANK_BODY, Responses
from service.http.deps import MetricsDep, PickerDep
from service.http.metrics import Metrics
from service.http.requests import read_cluster, read_report
from service.http.schemas import Problem, SessionState

router = APIRouter(prefix="/sessions", tags=["sessions"])

MAX_KEY_LENGTH = 255
KEY_TEXT = (
    "any 1 to 255 visible ASCII characters, new for each new session: a retry with the same "
    "key and body gets the session it opened, with the same answer (201, header "
    "Idempotent-Replayed: true); the same key with another body gets 409"
)

NOT_FOUND: Responses = {404: {"model": Problem}}
INPUT_ERRORS: Responses = {
    413: {"model": Problem},
    415: {"model": Problem},
    422: {"model": Problem},
}


def _timed(view: SessionView | KeptAnswer, metrics: Metrics, status: int = 200) -> Response:
    metrics.observe_timing(view.timing)
    order = view.order if isinstance(view, SessionView) else []  # a kept answer counts none
    if view.timing and view.timing.get("inference", 0) > 0 and order:
        metrics.fruits.observe(len(order))  # the fruit this answer ranked
    return session_response(view, status)


def client_of(request: Request) -> str:
    """Who opened a session, for the per-client bound and the scope of idempotency keys: the
    peer's address (behind a proxy, uvicorn's --proxy-headers makes it the forwarded one)."""
    return request.client.host if request.client else "unknown"


def idempotency_key(value: str | None) -> str | None:
    if value is None:
        return None
    if not 1 <= len(value) <= MAX_KEY_LENGTH or not all(" " < c <= "~" for c in value):
        raise BadInput(f"Idempotency-Key: expected 1 to {MAX_KEY_LENGTH} visible ASCII characters")
    return value


@router.post(
    "",
    status_code=201,
    response_model=SessionState,
    response_model_exclude_unset=True,
    openapi_extra=RANK_BODY,
    responses={
        **INPUT_ERRORS,
        409: {"model": Problem},
        429: {"model": Problem, "description": "this client holds its most sessions"},
        503: {"model": Problem, "description": "the store is full"},
    },
)
async def open_session(
    request: Request,
    picker: PickerDep,
    metrics: MetricsDep,
    key: Annotated[str | None, Header(alias="Idempotency-Key", description=KEY_TEXT)] = None,
) -> Response:
    """Open a picking session for one cluster (same input as /rank), at step 0."""
    t0 = time.perf_counter()
    key = idempotency_key(key)
    cluster = await read_cluster(request, picker.limits)
    # A full store is 503 or 429, with the seconds until a session expires
    # (service.http.middleware).
    view, created = await run_in_threadpool(picker.open, cluster, t0, client_of(request), key)
    metrics.sessions.set(picker.store.count_live())
    response = _timed(view, metrics, 201)
    if not created:
        response.headers["Idempotent-Replayed"] = "true"
    return response


@router.get(
    "/{session_id}",
    response_model=SessionState,
    response_model_exclude_unset=True,
    responses=NOT_FOUND,
)
async def get_session(session_id: str, picker: PickerDep) -> Response:
    """The session's current state."""
    return session_response(await run_in_threadpool(picker.get, session_id))


@router.delete("/{session_id}", status_code=204, responses=NOT_FOUND)
async def delete_session(session_id: str, picker: PickerDep, metrics: MetricsDep) -> Response:
    """Close a session and forget it."""
    await run_in_threadpool(picker.delete, session_id)
    metrics.sessions.set(picker.store.count_live())
    return Response(status_code=204)


@router.post(
    "/{session_id}/harvest",
    response_model=SessionState,
    response_model_exclude_unset=True,
    openapi_extra=HARVEST_BODY,
    responses={**NOT_FOUND, **INPUT_ERRORS, 409: {"model": Problem}},
)
async def harvest(
    session_id: str,
    request: Request,
    picker: PickerDep,
    metrics: MetricsDep,
) -> Response:
    """Report a pick, a failed pick or a skip for `step`, maybe with a new image; re-rank."""
    t0 = time.perf_counter()
    report = await read_report(request, picker.limits)
    view = await run_in_threadpool(picker.harvest, session_id, report, t0)
    return _timed(view, metrics)
