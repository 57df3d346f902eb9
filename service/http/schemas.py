"""Request and response models. Requests are validated by service.http.requests (two content
types share one set of rules): the request models document those rules for OpenAPI. Every
answer is built through a response model (service.http.api.answers)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, Field

from service.core.domain import MAX_ID_LENGTH, BoxFormat, Outcome

Box = list[float]
ImageFrame = Annotated[
    Literal["exif-oriented"],
    Field(
        description="boxes are in the pixels of the image as displayed: its EXIF orientation "
        "applied, as OpenCV and Pillow's exif_transpose apply it"
    ),
]

# ---------------------------------------------------------------------------------- requests

# A 64 x 48 PNG of two fruit (drawn with OpenCV), so that every example is a request that
# succeeds as it stands; EXAMPLE_BOXES are its fruit in each box_format.
EXAMPLE_IMAGE = (
    "iVBORw0KGgoAAAANSUhEUgAAAEAAAAAwCAIAAAAuKetIAAAA/UlEQVRo3u2YPQ7DIAyFEyvn6JzDdOjUs+RMmTr0RD1J"
    "I3VBHYix8QOU5w0JpPf5F5jXbZ1GNpkGNwIQgAAEIAABnLa/WgIsVUSny+ejb4BTf/82wDAkKFtgeSVxuY5huEwXsrkT"
    "EATOAQIgADypHF0GKgDPVMqffX8aXSU89ic6Xd5v3ddA3uWGgEg/6m0MUiWVNaf0yooYpB/f2/aLzZ3RvSsqAnpNsPfA"
    "YkvrzHgCv8hm/+/0ARM0rTRjoUIRn7rcMJ70p3gbJcAYAKVloN+Pi4BeUxEtNIU0ykpjha6BvD5Dw23woElVHjPONiV6"
    "6UJO9WyjBCAAAQjgtS/10jonPOVD4AAAAABJRU5ErkJggg=="
)
EXAMPLE_BOXES: dict[str, dict[str, Box]] = {
    "xyxy": {"a": [12, 10, 32, 30], "b": [33, 21, 51, 39]},
    "xywh": {"a": [12, 10, 20, 20], "b": [33, 21, 18, 18]},
    "cxcywh": {"a": [22, 20, 20, 20], "b": [42, 30, 18, 18]},
    "xyxyn": {"a": [0.1875, 0.2083, 0.5, 0.625], "b": [0.515625, 0.4375, 0.796875, 0.8125]},
    "xywhn": {"a": [0.1875, 0.2083, 0.3125, 0.4167], "b": [0.515625, 0.4375, 0.28125, 0.375]},
    "cxcywhn": {"a": [0.34375, 0.4167, 0.3125, 0.4167], "b": [0.65625, 0.625, 0.28125, 0.375]},
}
BOX_FORMAT_TEXT = (
    "how each `box` (and `cluster_box`) is written: `xyxy` [x1, y1, x2, y2] corners (the "
    "default), `xywh` [x, y, width, height] (COCO's bbox), `cxcywh` [cx, cy, width, height]; "
    "each in pixels of the image as displayed, or, with a trailing `n` (`xyxyn`, `xywhn`, "
    "`cxcywhn`, as YOLO labels and Ultralytics' `xyxyn`/`xywhn` write them), in fractions of "
    "its width and height (0 to 1). Answers are always `xyxy` pixels."
)
BoxFormatField = Annotated[BoxFormat, Field(description=BOX_FORMAT_TEXT)]


class Point2D(BaseModel):
    x: float
    y: float


class Pose2D(BaseModel):
    """vision_msgs 4 (ROS 2 Humble on) writes the centre as `position: {x, y}`; older
    versions as `x`, `y`: either is taken, not both."""

    position: Point2D | None = None
    x: float | None = None
    y: float | None = None
    theta: float = Field(0.0, description="must be 0: rotated boxes are not supported")


class BoundingBox2D(BaseModel):
    """A ROS 2 `vision_msgs/BoundingBox2D`, in pixels of the image as displayed."""

    center: Pose2D
    size_x: float = Field(..., gt=0, description="width, pixels")
    size_y: float = Field(..., gt=0, description="height, pixels")


class FruitIn(BaseModel):
    """One fruit: `box` (in the request's `box_format`), or `bbox`, a ROS 2
    `vision_msgs/Detection2D`'s box; not both. A Detection2D's other fields (`header`,
    `results`) may come along and are ignored."""

    id: str | None = Field(
        None,
        max_length=MAX_ID_LENGTH,
        description="client's id, e.g. a tracker's (a Detection2D's `id`; an empty one with "
        "a bbox counts as none); default: its index",
    )
    box: Box | None = Field(None, min_length=4, max_length=4, description="4 numbers")
    bbox: BoundingBox2D | None = None


def _example(box_format: str, **extra) -> dict:
    boxes = EXAMPLE_BOXES[box_format]
    fruits = [{"id": k, "box": b} for k, b in boxes.items()]
    fmt = {} if box_format == "xyxy" else {"box_format": box_format}
    return {"image": EXAMPLE_IMAGE, **fmt, "fruits": fruits, **extra}


def _detection(fid: str, box: list[float]) -> dict:
    x1, y1, x2, y2 = box
    center = {"position": {"x": (x1 + x2) / 2, "y": (y1 + y2) / 2}, "theta": 0.0}
    return {"id": fid, "bbox": {"center": center, "size_x": x2 - x1, "size_y": y2 - y1}}


# Named examples of a cluster, one per way of writing its boxes (service.http.api.openapi).
RANK_EXAMPLES = {
    **{fmt: {"summary": f"boxes as {fmt}", "value": _example(fmt)} for fmt in EXAMPLE_BOXES},
    "detection2d": {
        "summary": "fruit as ROS 2 vision_msgs/Detection2D",
        "value": {
            "image": EXAMPLE_IMAGE,
            "fruits": [_detection(k, b) for k, b in EXAMPLE_BOXES["xyxy"].items()],
        },
    },
}


class RankJSON(BaseModel):
    """JSON body of POST /rank and POST /sessions."""

    image: str = Field(..., description="JPEG or PNG, base64")
    fruits: list[FruitIn]
    cluster_box: Box | None = Field(
        None, min_length=4, max_length=4, description="cut the global view from a camera frame"
    )
    box_format: BoxFormatField = "xyxy"

    model_config = {"json_schema_extra": {"examples": [_example("xyxy")]}}


class HarvestJSON(BaseModel):
    """JSON body of POST /sessions/{id}/harvest."""

    fruit_id: str = Field(..., max_length=MAX_ID_LENGTH)
    step: int = Field(..., ge=0, description="the session step the robot acted on")
    outcome: Outcome = Field(
        "picked",
        description="picked: the fruit leaves the truss; failed: it stays, behind the others, "
        "until its failures reach GLSEQ_MAX_FAILURES_PER_FRUIT and it is skipped; skipped: "
        "the robot gives up on it, it leaves the order",
    )
    image: str | None = Field(None, description="new JPEG/PNG (base64) taken after the pick")
    fruits: list[FruitIn] | None = Field(None, description="boxes in the new image")
    cluster_box: Box | None = Field(None, min_length=4, max_length=4)
    box_format: BoxFormatField = "xyxy"

    model_config = {
        "json_schema_extra": {"examples": [{"fruit_id": "a", "step": 0, "outcome": "picked"}]}
    }


# --------------------------------------------------------------------------------- responses


class FruitOut(BaseModel):
    id: str
    box: Box = Field(..., description="as sent, clipped to the image")
    score: float = Field(
        ...,
        description="higher is picked first; after a pick without a new image it includes "
        "the model card's harvest prior for what the pick may have uncovered",
    )
    rank: int = Field(..., description="1 = pick first")
    clipped: bool = Field(False, description="the box reached outside the image")
    failed_picks: int = 0


class ModelInfo(BaseModel):
    name: str
    version: str
    backend: str
    harvest_prior: float = Field(
        0.0,
        description="the card's harvest.uncovered_weight: what a pick without a new image "
        "adds to a score per share of its box the pick's painting reached (0: none)",
    )


class Timing(BaseModel):
    inpaint: float | None = Field(None, description="harvest without a new image: removal")
    decode: float
    preprocess: float
    inference: float
    total: float


# Answers name the region the global view was cut from, whether the client sent it or the
# service framed a camera frame (service.runtime.decode.frame_cluster).
ClusterBoxOut = Annotated[
    Box | None,
    Field(
        description="the region the global view was cut from, [x1, y1, x2, y2] pixels: the "
        "request's cluster_box clipped to the image or, for a camera frame sent without one "
        "(its largest fruit box under 5 % of the image's longer side), the union of the "
        "fruit boxes grown by the model card's box_margin on each side; absent when the "
        "global view is the whole image",
    ),
]


class RankResponse(BaseModel):
    order: list[str] = Field(..., description="fruit ids, best first")
    next: str
    fruits: list[FruitOut]
    model: ModelInfo
    image_frame: ImageFrame = "exif-oriented"
    cluster_box: ClusterBoxOut = None
    timing_ms: Timing


class HarvestRecord(BaseModel):
    step: int
    fruit_id: str
    outcome: Outcome


class SessionState(BaseModel):
    session_id: str
    step: int = Field(..., description="harvest reports applied so far")
    order: list[str]
    next: str | None = Field(..., description="fruit to pick now; null when none remains")
    fruits: list[FruitOut] = Field(..., description="fruit still on the truss, best first")
    remaining: int
    harvested: list[str] = Field(..., description="fruit picked, in order")
    skipped: list[str] = Field(
        [],
        description="fruit left out of the order, still on the truss, in order: reported "
        "skipped, or failed GLSEQ_MAX_FAILURES_PER_FRUIT times",
    )
    history: list[HarvestRecord]
    uncovered: list[str] = Field(
        [],
        description="fruit still on the truss, best first, that painting out a fruit picked "
        "since the last image reached: the stored image cannot show what the pick uncovered, "
        "so their scores rest on the last image's look (and the harvest prior)",
    )
    next_touches: list[str] = Field(
        [],
        description="fruit still on the truss, best first, that painting next out would "
        "reach: report the pick of next with a new image, or they will be uncovered",
    )
    done: bool = Field(..., description="no fruit left in the order")
    expires_at: float = Field(..., description="unix time")
    model: ModelInfo
    image_frame: ImageFrame = "exif-oriented"
    cluster_box: ClusterBoxOut = None
    timing_ms: Timing | None = None


class Health(BaseModel):
    status: str


class Problem(BaseModel):
    detail: str
