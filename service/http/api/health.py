"""Liveness, readiness, metrics and the model card."""

from __future__ import annotations

from fastapi import APIRouter, Request, Response
from prometheus_client import CONTENT_TYPE_LATEST

from service.http.deps import MetricsDep, PickerDep
from service.http.schemas import Health

router = APIRouter(tags=["operations"])


# HEAD too, for probes that ask for no body. They answer on the event loop itself (a plain
# def would wait for a worker thread, behind any rendering or parsing there), and are open
# with an API key configured: they reveal nothing. /livez is /healthz under the name
# Kubernetes and BentoML give a liveness probe.
@router.get("/healthz", response_model=Health)
@router.head("/healthz", response_model=Health, include_in_schema=False)
@router.get("/livez", response_model=Health)
@router.head("/livez", response_model=Health, include_in_schema=False)
async def healthz() -> dict:
    """The process is up (liveness)."""
    return {"status": "ok"}


@router.get("/readyz", response_model=Health, responses={503: {"model": Health}})
@router.head("/readyz", response_model=Health, include_in_schema=False)
async def readyz(request: Request, response: Response) -> dict:
    """200 once the model is loaded and warmed up, 503 before."""
    if not getattr(request.app.state, "ready", False):
        response.status_code = 503
        return {"status": "starting"}
    return {"status": "ready"}


@router.get("/metrics", response_class=Response)
def metrics(metrics: MetricsDep, picker: PickerDep) -> Response:
    """Prometheus metrics in text format."""
    metrics.sessions.set(picker.store.count_live())
    return Response(metrics.exposition(), media_type=CONTENT_TYPE_LATEST)


@router.get("/model")
def model(picker: PickerDep) -> dict:
    """The model card (weights/model.json), the backend in use and how many inferences it
    runs at once while requests overlap (``lanes``; 1: one at a time)."""
    ranker = picker.ranker
    card = ranker.card.to_dict()
    return {**card, "backend": ranker.backend.name, "lanes": max(1, len(ranker.lanes))}
