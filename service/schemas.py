"""Request and response models. Requests are validated by service.requests (two content
types share one set of rules): the request models document those rules for OpenAPI. Every
answer is built through a response model (service.api.answers)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, Field

from service.domain import MAX_ID_LENGTH

Box = list[float]
ImageFrame = Annotated[
    Literal["exif-oriented"],
    Field(
        description="boxes are in the pixels of the image as displayed: its EXIF orientation "
        "applied, as OpenCV and Pillow's exif_transpose apply it"
    ),
]

# ---------------------------------------------------------------------------------- requests


class FruitIn(BaseModel):
    id: str | None = Field(
        None, max_length=MAX_ID_LENGTH, description="client's id; default: its index"
    )
    box: Box = Field(
        ...,
        min_length=4,
        max_length=4,
        description="[x1, y1, x2, y2], pixels of the image as displayed",
    )


class RankJSON(BaseModel):
    """JSON body of POST /rank and POST /sessions."""

    image: str = Field(..., description="JPEG or PNG, base64")
    fruits: list[FruitIn]
    cluster_box: Box | None = Field(
        None, min_length=4, max_length=4, description="cut the global view from a camera frame"
    )

    model_config = {
        "json_schema_extra": {
            "examples": [
                {
                    "image": "<base64 JPEG>",
                    "fruits": [
                        {"id": "a", "box": [120, 80, 210, 170]},
                        {"id": "b", "box": [200, 150, 290, 236]},
                    ],
                }
            ]
        }
    }


class HarvestJSON(BaseModel):
    """JSON body of POST /sessions/{id}/harvest."""

    fruit_id: str = Field(..., max_length=MAX_ID_LENGTH)
    step: int = Field(..., ge=0, description="the session step the robot acted on")
    outcome: Literal["picked", "failed"] = "picked"
    image: str | None = Field(None, description="new JPEG/PNG (base64) taken after the pick")
    fruits: list[FruitIn] | None = Field(None, description="boxes in the new image")
    cluster_box: Box | None = Field(None, min_length=4, max_length=4)

    model_config = {
        "json_schema_extra": {"examples": [{"fruit_id": "a", "step": 0, "outcome": "picked"}]}
    }


# --------------------------------------------------------------------------------- responses


class FruitOut(BaseModel):
    id: str
    box: Box = Field(..., description="as sent, clipped to the image")
    score: float
    rank: int = Field(..., description="1 = pick first")
    clipped: bool = Field(False, description="the box reached outside the image")
    failed_picks: int = 0


class ModelInfo(BaseModel):
    name: str
    version: str
    backend: str


class Timing(BaseModel):
    inpaint: float | None = Field(None, description="harvest without a new image: removal")
    decode: float
    preprocess: float
    inference: float
    total: float


class RankResponse(BaseModel):
    order: list[str] = Field(..., description="fruit ids, best first")
    next: str
    fruits: list[FruitOut]
    model: ModelInfo
    image_frame: ImageFrame = "exif-oriented"
    timing_ms: Timing


class HarvestRecord(BaseModel):
    step: int
    fruit_id: str
    outcome: Literal["picked", "failed"]


class SessionState(BaseModel):
    session_id: str
    step: int = Field(..., description="harvest reports applied so far")
    order: list[str]
    next: str | None = Field(..., description="fruit to pick now; null when none remains")
    fruits: list[FruitOut] = Field(..., description="fruit still on the truss, best first")
    remaining: int
    harvested: list[str] = Field(..., description="fruit picked, in order")
    history: list[HarvestRecord]
    done: bool
    expires_at: float = Field(..., description="unix time")
    model: ModelInfo
    image_frame: ImageFrame = "exif-oriented"
    timing_ms: Timing | None = None


class Health(BaseModel):
    status: str


class Problem(BaseModel):
    detail: str
