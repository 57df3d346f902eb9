"""The OpenAPI document: request bodies for routes that take JSON or multipart/form-data
(read by service.http.requests, so FastAPI does not see their models), with the models they
reference added to ``components``, and examples that are requests which succeed."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic.json_schema import models_json_schema

from service.core.domain import BOX_FORMATS, OUTCOMES
from service.http.schemas import BOX_FORMAT_TEXT, RANK_EXAMPLES, HarvestJSON, RankJSON

REF = "#/components/schemas/{model}"
_FRUITS_TEXT = (
    'JSON list, e.g. [{"id": "a", "box": [12, 10, 32, 30]}], or of Detection2D-shaped '
    'fruit [{"id": "a", "bbox": {"center": {"position": {"x": 22, "y": 20}}, '
    '"size_x": 20, "size_y": 20}}]'
)


def request_schemas() -> dict:
    """components/schemas of the JSON request bodies and every model they reference."""
    _, doc = models_json_schema(
        [(RankJSON, "validation"), (HarvestJSON, "validation")], ref_template=REF
    )
    return doc["$defs"]


def _multipart(extra: dict, required: list[str]) -> dict:
    props = {
        "image": {"type": "string", "format": "binary", "description": "JPEG or PNG"},
        "fruits": {"type": "string", "description": _FRUITS_TEXT},
        "cluster_box": {"type": "string", "description": "JSON list of 4 numbers"},
        "box_format": {"type": "string", "enum": list(BOX_FORMATS), "description": BOX_FORMAT_TEXT},
        **extra,
    }
    return {"type": "object", "properties": props, "required": required}


def _body(json_model, multipart: dict, examples: dict | None = None) -> dict:
    content = {"schema": {"$ref": REF.format(model=json_model.__name__)}}
    if examples:
        content["examples"] = examples
    return {
        "requestBody": {
            "required": True,
            "content": {
                "application/json": content,
                "multipart/form-data": {"schema": multipart},
            },
        }
    }


RANK_BODY = _body(RankJSON, _multipart({}, ["image", "fruits"]), RANK_EXAMPLES)
HARVEST_BODY = _body(
    HarvestJSON,
    _multipart(
        {
            "fruit_id": {"type": "string"},
            "step": {"type": "integer", "minimum": 0},
            "outcome": {"type": "string", "enum": list(OUTCOMES)},
        },
        ["fruit_id", "step"],
    ),
)


# What a route's ``responses=`` takes: extra answers by status code.
Responses = dict[int | str, dict[str, Any]]


class ServiceApp(FastAPI):
    """FastAPI, whose ``openapi()`` also lists the request models in components."""

    def openapi(self) -> dict[str, Any]:
        if self.openapi_schema is None:
            doc = get_openapi(
                title=self.title,
                version=self.version,
                description=self.description,
                routes=self.routes,
            )
            schemas = doc.setdefault("components", {}).setdefault("schemas", {})
            for name, schema in request_schemas().items():
                schemas.setdefault(name, schema)
            self.openapi_schema = doc
        return self.openapi_schema
