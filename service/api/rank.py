"""POST /rank: one cluster image and its fruit boxes -> scores and picking order."""

from __future__ import annotations

import json
import time
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request, Response
from starlette.concurrency import run_in_threadpool

from service.api.openapi import RANK_BODY
from service.deps import MetricsDep, PickerDep, SettingsDep
from service.render import ranking_png
from service.requests import read_cluster
from service.schemas import Problem, RankResponse

router = APIRouter(tags=["ranking"])

ERRORS = {
    200: {
        "content": {"image/png": {}},
        "description": "JSON, or with render=png the image "
        "with each fruit's box and rank drawn on it",
    },
    413: {"model": Problem},
    415: {"model": Problem},
    422: {"model": Problem},
}


def server_timing(timing: dict) -> str:
    return ", ".join(f"{k};dur={v:.3f}" for k, v in timing.items())


def json_answer(payload: dict, status: int = 200, timing: dict | None = None) -> Response:
    """The answer, serialized once. ``payload`` is built to the route's response model (the
    OpenAPI schema, which the schemathesis test holds every answer to); re-validating it
    through FastAPI cost about 0.3 ms a request."""
    headers = {"Server-Timing": server_timing(timing)} if timing else None
    body = json.dumps(payload, separators=(",", ":"), allow_nan=False).encode()
    return Response(body, status_code=status, media_type="application/json", headers=headers)


@router.post(
    "/rank",
    response_model=RankResponse,
    response_model_exclude_unset=True,
    responses=ERRORS,
    openapi_extra=RANK_BODY,
)
async def rank(
    request: Request,
    picker: PickerDep,
    settings: SettingsDep,
    metrics: MetricsDep,
    render: Annotated[
        Literal["json", "png"], Query(description="png: the image with the ranking drawn on it")
    ] = "json",
):
    """Rank the fruit of one cluster: the first in `order` is the one to pick now."""
    t0 = time.perf_counter()
    cluster = await read_cluster(
        request,
        settings.max_fruits,
        settings.max_image_bytes,
        max_json_bytes=settings.max_json_bytes,
    )
    ranked = await run_in_threadpool(picker.rank, cluster, t0)
    out = picker.rank_response(ranked, picker.ranker.info)
    metrics.observe_timing(out["timing_ms"])
    metrics.fruits.observe(len(out["fruits"]))
    timing = server_timing(out["timing_ms"])
    if render == "png":
        png = await run_in_threadpool(ranking_png, ranked.image, out["fruits"], ranked.scale)
        return Response(png, media_type="image/png", headers={"Server-Timing": timing})
    return json_answer(out, timing=out["timing_ms"])
