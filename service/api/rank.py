"""POST /rank: one cluster image and its fruit boxes -> scores and picking order."""

from __future__ import annotations

import time
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request, Response
from starlette.concurrency import run_in_threadpool

from service.api.answers import json_answer, rank_answer, server_timing
from service.api.openapi import RANK_BODY, Responses
from service.deps import MetricsDep, PickerDep
from service.render import ranking_png
from service.requests import read_cluster
from service.schemas import Problem, RankResponse

router = APIRouter(tags=["ranking"])

ERRORS: Responses = {
    200: {
        "content": {"image/png": {}},
        "description": "JSON, or with render=png the image "
        "with each fruit's box and rank drawn on it",
    },
    413: {"model": Problem},
    415: {"model": Problem},
    422: {"model": Problem},
}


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
    metrics: MetricsDep,
    render: Annotated[
        Literal["json", "png"], Query(description="png: the image with the ranking drawn on it")
    ] = "json",
):
    """Rank the fruit of one cluster: the first in `order` is the one to pick now."""
    t0 = time.perf_counter()
    cluster = await read_cluster(request, picker.limits)
    ranked = await run_in_threadpool(picker.rank, cluster, t0)
    metrics.observe_timing(ranked.timing)
    metrics.fruits.observe(len(ranked.fruits))
    if render == "png":
        png = await run_in_threadpool(ranking_png, ranked.image, ranked.ranked(), ranked.scale)
        headers = {"Server-Timing": server_timing(ranked.timing)}
        return Response(png, media_type="image/png", headers=headers)
    return json_answer(rank_answer(ranked, picker.ranker.info), timing=ranked.timing)
