"""OpenAPI request bodies for routes that take JSON or multipart/form-data."""

from __future__ import annotations

from service.schemas import HarvestJSON, RankJSON

_FRUITS_TEXT = 'JSON list, e.g. [{"id": "a", "box": [120, 80, 210, 170]}]'


def _multipart(extra: dict, required: list[str]) -> dict:
    props = {
        "image": {"type": "string", "format": "binary", "description": "JPEG or PNG"},
        "fruits": {"type": "string", "description": _FRUITS_TEXT},
        "cluster_box": {"type": "string", "description": "JSON [x1, y1, x2, y2]"},
        **extra,
    }
    return {"type": "object", "properties": props, "required": required}


def _body(json_model, multipart: dict) -> dict:
    return {
        "requestBody": {
            "required": True,
            "content": {
                "application/json": {
                    "schema": json_model.model_json_schema(
                        ref_template="#/components/schemas/{model}"
                    )
                },
                "multipart/form-data": {"schema": multipart},
            },
        }
    }


RANK_BODY = _body(RankJSON, _multipart({}, ["image", "fruits"]))
HARVEST_BODY = _body(
    HarvestJSON,
    _multipart(
        {
            "fruit_id": {"type": "string"},
            "step": {"type": "integer", "minimum": 0},
            "outcome": {"type": "string", "enum": ["picked", "failed"]},
        },
        ["fruit_id", "step"],
    ),
)
