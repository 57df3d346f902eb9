"""Dependency aliases shared by the routers."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Request

from service.config import Settings, get_settings
from service.metrics import Metrics
from service.picking import Picker


def get_picker(request: Request) -> Picker:
    return request.app.state.picker


def get_metrics(request: Request) -> Metrics:
    return request.app.state.metrics


SettingsDep = Annotated[Settings, Depends(get_settings)]
PickerDep = Annotated[Picker, Depends(get_picker)]
MetricsDep = Annotated[Metrics, Depends(get_metrics)]
