"""Reading a cluster from either content type, with one set of rules and stable messages.

``multipart/form-data``: an ``image`` file, a ``fruits`` JSON field, optional ``cluster_box``
JSON field and ``box_format`` (and, for harvest reports, ``fruit_id``, ``step``, ``outcome``).
``application/json``: the same fields, ``image`` as base64.

A fruit's box is ``box`` in ``box_format`` (default ``xyxy`` pixels; the same format applies
to ``cluster_box``), or ``bbox``, a ROS 2 ``vision_msgs/BoundingBox2D`` in pixels. Every box
becomes [x1, y1, x2, y2] in the image's pixels here, before anything else sees it.

This is where a request becomes the domain's types (``service.core.domain``), once; a box is
validated here only (``service.http.schemas`` documents the same rules for OpenAPI).
"""

from __future__ import annotations

import json
from typing import NamedTuple

import numpy as np
from starlette.datastructures import UploadFile
from starlette.requests import Request

from service.core.domain import (
    BOX_FORMATS,
    MAX_ID_LENGTH,
    OUTCOMES,
    Cluster,
    Fruit,
    Limits,
    Photo,
    Report,
)
from service.core.errors import BadInput, TooLarge, UnsupportedMedia
from service.runtime.imageio import check_image, decode_base64

MAX_STEP = 2**31 - 1  # far past any session's step limit; keeps messages and SQLite small
CLUSTER_FIELDS = ("image", "fruits", "cluster_box", "box_format")


# What each box_format's four numbers are; a trailing "n": fractions of the image's width and
# height (as YOLO and Ultralytics' xyxyn / xywhn write them) rather than pixels.
BOX_FORMAT_TEXT = {
    "xyxy": "[x1, y1, x2, y2]",
    "xywh": "[x, y, width, height]",  # COCO's bbox: the top-left corner and the size
    "cxcywh": "[cx, cy, width, height]",  # the centre and the size
}
ROTATED = "rotated boxes are not supported (theta must be 0)"


def _numbers(value, field: str, form: str) -> np.ndarray:
    """Four finite numbers, or BadInput naming ``field``."""
    expected = f"{field}: expected 4 numbers {form}"
    if not isinstance(value, list | tuple) or len(value) != 4:
        raise BadInput(expected)
    return np.array([_number(v, field, expected) for v in value], np.float64)


def _number(value, field: str, expected: str | None = None) -> float:
    if not isinstance(value, int | float) or isinstance(value, bool):
        raise BadInput(expected or f"{field}: expected a number")
    try:
        number = float(value)
    except OverflowError as exc:  # an integer of hundreds of digits
        raise BadInput(f"{field}: must be finite numbers") from exc
    if not np.isfinite(number):
        raise BadInput(f"{field}: must be finite numbers")
    return number


def parse_box(value, field: str, box_format: str = "xyxy") -> np.ndarray:
    """[x1, y1, x2, y2] of a box given in ``box_format`` (in its units: pixels, or fractions
    of the image for a normalized format, which ``to_pixels`` scales once the size is known)."""
    normalized = box_format.endswith("n")
    base = box_format.removesuffix("n")
    v = _numbers(value, field, BOX_FORMAT_TEXT[base])
    if normalized and (v.min() < 0 or v.max() > 1):
        raise BadInput(f"{field}: normalized values must be within 0 and 1 ({box_format})")
    if base == "xywh":
        v = np.array([v[0], v[1], v[0] + v[2], v[1] + v[3]])
    elif base == "cxcywh":
        v = np.array([v[0] - v[2] / 2, v[1] - v[3] / 2, v[0] + v[2] / 2, v[1] + v[3] / 2])
    if not np.all(np.isfinite(v)):  # a width of 1e308 added to x
        raise BadInput(f"{field}: must be finite numbers")
    if base == "xyxy" and (v[2] < v[0] or v[3] < v[1]):
        raise BadInput(_corners_reversed(field, normalized))
    if v[2] <= v[0] or v[3] <= v[1]:
        raise BadInput(f"{field}: must have positive width and height")
    return v


def _corners_reversed(field: str, normalized: bool) -> str:
    """The message for corners in the wrong order: almost always a COCO [x, y, w, h] box (a
    small box far from the origin) sent without box_format, so it names the fix."""
    fix = "xywhn" if normalized else "xywh"
    return f"{field}: x2 < x1 or y2 < y1; if these are [x, y, w, h], send box_format={fix}"


def _object(value, field: str, keys: str) -> dict:
    if not isinstance(value, dict):
        raise BadInput(f"{field}: expected an object with {keys}")
    return value


def parse_bbox(value, field: str) -> np.ndarray:
    """[x1, y1, x2, y2] pixels of a ROS 2 ``vision_msgs/BoundingBox2D`` as JSON: ``center``
    a Pose2D (``position.x/y`` since vision_msgs 4, ``x/y`` before), ``size_x``, ``size_y``."""
    bbox = _object(value, field, "center, size_x and size_y")
    center = _object(bbox.get("center"), f"{field}.center", "position {x, y} or x, y")
    where = f"{field}.center"
    if "position" in center:
        if "x" in center or "y" in center:
            raise BadInput(f"{where}: give position {{x, y}} or x, y, not both")
        where = f"{where}.position"
        point = _object(center["position"], where, "x and y")
    else:
        point = center
    if "x" not in point or "y" not in point:
        raise BadInput(f"{where}: expected an object with x and y")
    cx, cy = _number(point["x"], f"{where}.x"), _number(point["y"], f"{where}.y")
    if _number(center.get("theta", 0.0), f"{field}.center.theta") != 0:
        raise BadInput(f"{field}.center.theta: {ROTATED}")
    sizes = []
    for key in ("size_x", "size_y"):
        if key not in bbox:
            raise BadInput(f"{field}.{key}: required")
        size = _number(bbox[key], f"{field}.{key}")
        if size <= 0:
            raise BadInput(f"{field}.{key}: must be positive")
        sizes.append(size)
    w, h = sizes
    box = np.array([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2])
    if not np.all(np.isfinite(box)):
        raise BadInput(f"{field}: must be finite numbers")
    return box


def parse_box_format(value) -> str:
    if value is None:
        return "xyxy"
    if value not in BOX_FORMATS:
        raise BadInput(f"box_format: expected one of {', '.join(BOX_FORMATS)}")
    return value


def _fruit_box(item: dict, i: int, box_format: str) -> np.ndarray:
    """A fruit's box, from ``box`` (in ``box_format``) or a Detection2D ``bbox`` (pixels)."""
    if "box" in item and "bbox" in item:
        raise BadInput(f"fruits[{i}]: give box or bbox, not both")
    if "bbox" in item:
        if box_format.endswith("n"):
            raise BadInput(
                f"fruits[{i}].bbox: a Detection2D bbox is in pixels; box_format "
                f"{box_format} applies to box only"
            )
        return parse_bbox(item["bbox"], f"fruits[{i}].bbox")
    return parse_box(item["box"], f"fruits[{i}].box", box_format)


def parse_fruits(
    value, max_fruits: int, min_fruits: int = 1, box_format: str = "xyxy"
) -> list[Fruit]:
    if not isinstance(value, list):
        raise BadInput("fruits: expected a list of {id, box}")
    if not min_fruits <= len(value) <= max_fruits:
        raise BadInput(f"fruits: expected {min_fruits} to {max_fruits} fruits")
    fruits, seen = [], set()
    for i, item in enumerate(value):
        if not isinstance(item, dict) or ("box" not in item and "bbox" not in item):
            raise BadInput(f"fruits[{i}]: expected an object with a box")
        fid = item.get("id")
        if fid == "" and "bbox" in item:  # a Detection2D's default id: not tracked
            fid = None
        named = fid is not None
        if fid is None:
            fid = str(i)
        if not isinstance(fid, str) or not 1 <= len(fid) <= MAX_ID_LENGTH:
            raise BadInput(f"fruits[{i}].id: expected a string of 1 to {MAX_ID_LENGTH} characters")
        if fid in seen:
            raise BadInput(f"fruits: duplicate id {fid!r}")
        seen.add(fid)
        fruits.append(Fruit(fid, _fruit_box(item, i, box_format), named=named))
    return fruits


def parse_cluster_box(value, box_format: str = "xyxy") -> np.ndarray | None:
    return None if value is None else parse_box(value, "cluster_box", box_format)


def to_pixels(cluster: Cluster | Photo, limits: Limits) -> None:
    """Scales the normalized boxes of ``cluster`` to the pixels of its image as displayed, in
    place (a normalized box_format admits no Detection2D bbox: every box is a fraction)."""
    _, w, h = check_image(cluster.image, limits.max_image_bytes, limits.max_image_pixels)
    scale = np.array([w, h, w, h], np.float64)
    for f in cluster.fruits or []:
        f.box = f.box * scale
    if cluster.cluster_box is not None:
        cluster.cluster_box = cluster.cluster_box * scale


# json.loads holds the GIL from start to end, in a worker thread too: a 23 MB list of 480,000
# objects stalled the event loop for 1.5 s there, and took 270 MB. Counting first what a JSON
# text could hold (str/bytes.count is about 100 times faster than parsing) bounds the parse.
def too_many_values(raw: str | bytes, max_fruits: int) -> bool:
    """More values than ``max_fruits`` fruits could need (each id full of commas, and spare)?

    Each value of an array or object but the first follows a comma, so a text holds at most
    its commas plus its nesting depth (which the parser bounds) values. Base64 has no comma."""
    commas = raw.count(",") if isinstance(raw, str) else raw.count(b",")
    return commas > (max_fruits + 4) * (MAX_ID_LENGTH + 16)


def _json_field(raw, field: str, max_fruits: int):
    if raw is None:
        return None
    if not isinstance(raw, str):
        raise BadInput(f"{field}: expected a JSON text field")
    if too_many_values(raw, max_fruits):
        raise BadInput(f"{field}: too many JSON values (at most {max_fruits} fruits)")
    try:
        return json.loads(raw)
    except ValueError as exc:
        raise BadInput(f"{field}: invalid JSON") from exc
    except RecursionError as exc:
        raise BadInput(f"{field}: nested too deeply") from exc


class _Body(NamedTuple):
    """A request's cluster fields as sent (the image decoded, JSON fields parsed) and its
    other fields."""

    image: bytes | None
    fruits: object
    cluster_box: object
    box_format: object
    fields: dict


async def _read_body(request: Request, limits: Limits) -> _Body:
    max_fruits, max_image_bytes = limits.max_fruits, limits.max_image_bytes
    ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if ctype == "application/json":
        raw = await request.body()  # service.http.middleware.BodyGuard bounds it (max_json_bytes)
        if too_many_values(raw, max_fruits):
            raise BadInput(f"body: too many JSON values (at most {max_fruits} fruits)")
        try:
            body = json.loads(raw)
        except ValueError as exc:
            raise BadInput("body: invalid JSON") from exc
        except RecursionError as exc:
            raise BadInput("body: nested too deeply") from exc
        if not isinstance(body, dict):
            raise BadInput("body: expected a JSON object")
        image = body.get("image")
        return _Body(
            None if image is None else decode_base64(image, max_image_bytes),
            body.get("fruits"),
            body.get("cluster_box"),
            body.get("box_format"),
            {k: v for k, v in body.items() if k not in CLUSTER_FIELDS},
        )
    if ctype == "multipart/form-data":
        # Starlette's max_part_size bounds the text fields only: the image, a file part, is
        # spooled to a temporary file, bounded by the body limit, then by check_image.
        max_field = limits.max_field_bytes
        try:
            form = await request.form(max_files=1, max_fields=16, max_part_size=max_field)
        except Exception as exc:  # starlette raises its own MultiPartException and others
            if "exceeded maximum size" in str(exc):
                raise TooLarge(
                    f"multipart field exceeds {max_field} bytes (send the image as a file part)"
                ) from exc
            raise BadInput("body: invalid multipart form") from exc
        upload = form.get("image")
        if upload is not None and not isinstance(upload, UploadFile):
            raise BadInput("image: expected a file upload")
        return _Body(
            None if upload is None else await upload.read(),
            _json_field(form.get("fruits"), "fruits", max_fruits),
            _json_field(form.get("cluster_box"), "cluster_box", max_fruits),
            form.get("box_format"),
            {k: v for k, v in form.items() if k not in CLUSTER_FIELDS},
        )
    raise UnsupportedMedia("content type must be application/json or multipart/form-data")


async def read_cluster(request: Request, limits: Limits) -> Cluster:
    """The cluster a request to /rank or a session's opening sends: an image and its fruit."""
    body = await _read_body(request, limits)
    if body.image is None:
        raise BadInput("image: required")
    if body.fruits is None:
        raise BadInput("fruits: required")
    box_format = parse_box_format(body.box_format)
    fruits = parse_fruits(body.fruits, limits.max_fruits, 1, box_format)
    cluster = Cluster(body.image, fruits, parse_cluster_box(body.cluster_box, box_format))
    if box_format.endswith("n"):
        to_pixels(cluster, limits)
    return cluster


async def read_report(request: Request, limits: Limits) -> Report:
    """The harvest report a request sends, with its photo if it has an image (boxes only mean
    something with a new image; without one they are checked and dropped)."""
    body = await _read_body(request, limits)
    box_format = parse_box_format(body.box_format)
    fruits = None
    if body.fruits is not None:
        # They may be an empty list: a harvest's last photo shows none left.
        fruits = parse_fruits(body.fruits, limits.max_fruits, 0, box_format)
    cluster_box = parse_cluster_box(body.cluster_box, box_format)
    photo = None
    if body.image is not None:
        photo = Photo(body.image, fruits, cluster_box)
        if box_format.endswith("n"):
            to_pixels(photo, limits)
    return harvest_report(body.fields, photo)


def harvest_report(fields: dict, photo: Photo | None) -> Report:
    """The harvest report of a request's fields, after the photo they came with."""
    fid = fields.get("fruit_id")
    if not isinstance(fid, str) or not 1 <= len(fid) <= MAX_ID_LENGTH:
        raise BadInput(f"fruit_id: expected a string of 1 to {MAX_ID_LENGTH} characters")
    step = fields.get("step")
    if isinstance(step, str):  # a form field: ASCII digits only ("²" is a digit int() refuses)
        if not (step.isascii() and step.isdigit()):
            raise BadInput("step: expected a non-negative integer")
        step = int(step) if len(step.lstrip("0")) <= 10 else MAX_STEP + 1  # skip 4300+ digits
    if not isinstance(step, int) or isinstance(step, bool) or step < 0:
        raise BadInput("step: expected a non-negative integer")
    if step > MAX_STEP:
        raise BadInput(f"step: must be at most {MAX_STEP}")
    outcome = fields.get("outcome", "picked")
    if not isinstance(outcome, str) or outcome not in OUTCOMES:
        raise BadInput("outcome: expected 'picked', 'failed' or 'skipped'")
    return Report(fid, step, outcome, photo)
