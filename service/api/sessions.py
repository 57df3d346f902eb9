"""Picking sessions: open with a ranking, report each harvest, re-rank what is left."""

from __future__ import annotations

import time

from fastapi import APIRouter, Request, Response
from starlette.concurrency import run_in_threadpool

from service.api.openapi import HARVEST_BODY, RANK_BODY
from service.api.rank import json_answer
from service.deps import MetricsDep, PickerDep, SettingsDep
from service.requests import harvest_fields, read_cluster
from service.schemas import Problem, SessionState

router = APIRouter(prefix="/sessions", tags=["sessions"])

NOT_FOUND = {404: {"model": Problem}}
INPUT_ERRORS = {413: {"model": Problem}, 415: {"model": Problem}, 422: {"model": Problem}}


def _timed(state: dict, metrics, status: int = 200) -> Response:
    if state.get("timing_ms"):
        metrics.observe_timing(state["timing_ms"])
    return json_answer(state, status, state.get("timing_ms"))


@router.post(
    "",
    status_code=201,
    response_model=SessionState,
    response_model_exclude_unset=True,
    openapi_extra=RANK_BODY,
    responses={**INPUT_ERRORS, 503: {"model": Problem}},
)
async def open_session(
    request: Request,
    picker: PickerDep,
    settings: SettingsDep,
    metrics: MetricsDep,
) -> Response:
    """Open a picking session for one cluster (same input as /rank), at step 0."""
    t0 = time.perf_counter()
    cluster = await read_cluster(request, settings.max_fruits, settings.max_image_bytes)
    state = await run_in_threadpool(picker.open, cluster, t0)
    metrics.sessions.set(picker.store.count_live())
    return _timed(state, metrics, 201)


@router.get(
    "/{session_id}",
    response_model=SessionState,
    response_model_exclude_unset=True,
    responses=NOT_FOUND,
)
async def get_session(session_id: str, picker: PickerDep) -> dict:
    """The session's current state."""
    return await run_in_threadpool(picker.get, session_id)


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
    settings: SettingsDep,
    metrics: MetricsDep,
) -> Response:
    """Report a pick (or a failed pick) for `step`, optionally with a new image; re-rank."""
    t0 = time.perf_counter()
    cluster = await read_cluster(
        request,
        settings.max_fruits,
        settings.max_image_bytes,
        fruits_required=False,
        image_required=False,
    )
    fruit_id, step, outcome = harvest_fields(cluster.fields)
    if cluster.image is None and cluster.fruits is not None:
        cluster.fruits = None  # boxes only mean something with a new image
    state = await run_in_threadpool(
        picker.harvest, session_id, fruit_id, step, outcome, cluster, t0
    )
    return _timed(state, metrics)
