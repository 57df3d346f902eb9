"""POST /rank: one cluster image and its fruit boxes -> scores and picking order."""

from __future__ import annotations

import time
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request, Response
from starlette.concurrency import run_in_threadpool

from service.api.openapi import RANK_BODY
from service.deps import MetricsDep, PickerDep, SettingsDep
from service.render import draw_ranking, png_bytes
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


@router.post(
    "/rank",
    response_model=RankResponse,
    response_model_exclude_unset=True,
    responses=ERRORS,
    openapi_extra=RANK_BODY,
)
async def rank(
    request: Request,
    response: Response,
    picker: PickerDep,
    settings: SettingsDep,
    metrics: MetricsDep,
    render: Annotated[
        Literal["json", "png"], Query(description="png: the image with the ranking drawn on it")
    ] = "json",
):
    """Rank the fruit of one cluster: the first in `order` is the one to pick now."""
    t0 = time.perf_counter()
    cluster = await read_cluster(request, settings.max_fruits, settings.max_image_bytes)
    ranked = await run_in_threadpool(picker.rank, cluster, t0)
    out = picker.rank_response(ranked, picker.ranker.info)
    metrics.observe_timing(out["timing_ms"])
    metrics.fruits.observe(len(out["fruits"]))
    timing = server_timing(out["timing_ms"])
    if render == "png":
        image = await run_in_threadpool(draw_ranking, ranked.image, out["fruits"], ranked.scale)
        return Response(png_bytes(image), media_type="image/png", headers={"Server-Timing": timing})
    response.headers["Server-Timing"] = timing
    return out
