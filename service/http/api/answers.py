"""Answers, built once from the domain's types through the response models (the OpenAPI
schema) and serialized once."""

from __future__ import annotations

import json

from fastapi import Response
from pydantic import BaseModel

from service.core.domain import KeptAnswer, RankedFruit, Ranking, SessionView, Timing
from service.http.schemas import RankResponse, SessionState
from service.runtime.imageio import IMAGE_FRAME


def server_timing(timing: Timing) -> str:
    return ", ".join(f"{k};dur={v:.3f}" for k, v in timing.items())


def _fruit(f: RankedFruit) -> dict:
    out = {"id": f.id, "box": f.box, "score": f.score, "rank": f.rank, "clipped": f.clipped}
    if f.failed_picks is not None:
        out["failed_picks"] = f.failed_picks
    return out


def rank_answer(r: Ranking, model: dict) -> RankResponse:
    fruits = r.ranked()
    # An answer of the whole image has no cluster_box (json_answer leaves unset fields out),
    # so it reads as it did before the field.
    cb = {}
    if r.cluster_box is not None:
        cb = {"cluster_box": [round(float(v), 2) for v in r.cluster_box]}
    return RankResponse.model_validate(
        {
            "order": [f.id for f in fruits],
            "next": fruits[0].id,
            "fruits": [_fruit(f) for f in fruits],
            "model": model,
            "image_frame": IMAGE_FRAME,
            **cb,
            "timing_ms": r.timing,
        }
    )


def session_answer(v: SessionView) -> SessionState:
    order, a = v.order, v.answer
    # A retry of a step answered before uncovered, next_touches and cluster_box gets the
    # answer as it was given (json_answer leaves unset fields out).
    return SessionState.model_validate(
        {
            **a.later_fields(),
            "session_id": v.session_id,
            "step": v.step,
            "order": order,
            "next": order[0] if order else None,
            "fruits": [_fruit(f) for f in a.fruits],
            "remaining": len(order),
            "harvested": v.harvested,
            "skipped": v.skipped,
            "history": [
                {"step": h.step, "fruit_id": h.fruit_id, "outcome": h.outcome} for h in v.history
            ],
            "done": not order,
            "expires_at": a.expires_at,
            "model": v.model,
            "image_frame": IMAGE_FRAME,
            "timing_ms": a.timing,
        }
    )


def json_answer(answer: BaseModel, status: int = 200, timing: Timing | None = None) -> Response:
    """``answer`` as JSON, without the fields it was not given (``timing_ms.inpaint``,
    ``failed_picks`` in a ranking); FastAPI's own response path is skipped, as it would
    validate the answer a second time."""
    headers = {"Server-Timing": server_timing(timing)} if timing else None
    body = answer.model_dump_json(exclude_unset=True)
    return Response(body, status_code=status, media_type="application/json", headers=headers)


def session_response(v: SessionView | KeptAnswer, status: int = 200) -> Response:
    if isinstance(v, SessionView):
        return json_answer(session_answer(v), status, v.timing)
    headers = {"Server-Timing": server_timing(v.timing)} if v.timing else None
    body = json.dumps(v.doc, separators=(",", ":"))  # given again as it was first given
    return Response(body, status_code=status, media_type="application/json", headers=headers)
