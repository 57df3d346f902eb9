"""POST /rank: one cluster image and its fruit boxes -> scores and picking order."""

from __future__ import annotations

import time
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request, Response
from starlette.concurrency import run_in_threadpool

from service.http.api.answers import json_answer, rank_answer, server_timing
from service.http.api.openapi import RANK_BODY, Responses
from service.http.deps import MetricsDep, PickerDep
from service.http.render import render_ranking
from service.http.requests import read_cluster
from service.http.schemas import Problem, RankResponse

router = APIRouter(tags=["ranking"])

MEDIA_TYPES = {"png": "image/png", "jpeg": "image/jpeg"}
ERRORS: Responses = {
    200: {
        "content": {media: {} for media in MEDIA_TYPES.values()},
        "description": "JSON, or with render=png or render=jpeg the image with each fruit's "
        "box and rank drawn on it, its longest side at most GLSEQ_RENDER_MAX_SIDE",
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
        Literal["json", "png", "jpeg"],
        Query(description="png or jpeg: the image with the ranking drawn on it"),
    ] = "json",
):
    """Rank the fruit of one cluster: the first in `order` is the one to pick now."""
    t0 = time.perf_counter()
    cluster = await read_cluster(request, picker.limits)
    ranked = await run_in_threadpool(picker.rank, cluster, t0)
    metrics.observe_timing(ranked.timing)
    metrics.fruits.observe(len(ranked.fruits))
    if render != "json":
        image = await run_in_threadpool(
            render_ranking,
            ranked.image,
            ranked.ranked(),
            ranked.scale,
            render,
            picker.limits.render_max_side,
        )
        headers = {"Server-Timing": server_timing(ranked.timing)}
        return Response(image, media_type=MEDIA_TYPES[render], headers=headers)
    return json_answer(rank_answer(ranked, picker.ranker.info), timing=ranked.timing)
