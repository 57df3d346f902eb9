"""Dependency aliases shared by the routers.

They are ``async`` on purpose: FastAPI runs a plain ``def`` dependency in a worker thread,
which cost every request a dozen thread hand-offs on the 2-core box."""

from __future__ import annotations

from typing import Annotated, cast

from fastapi import Depends, Request

from service.core.picking import Picker
from service.http.metrics import UNRECORDED, Metrics
from service.http.warmup import is_warmup


async def get_picker(request: Request) -> Picker:
    return request.app.state.picker


async def get_metrics(request: Request) -> Metrics:
    if is_warmup(request.scope):  # service.http.warmup's requests leave the metrics alone
        return cast(Metrics, UNRECORDED)
    return request.app.state.metrics


PickerDep = Annotated[Picker, Depends(get_picker)]
MetricsDep = Annotated[Metrics, Depends(get_metrics)]
