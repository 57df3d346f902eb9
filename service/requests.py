"""Reading a cluster from either content type, with one set of rules and stable messages.

``multipart/form-data``: an ``image`` file, a ``fruits`` JSON field, optional ``cluster_box``
JSON field (and, for harvest reports, ``fruit_id``, ``step``, ``outcome``).
``application/json``: the same fields, ``image`` as base64.

This is where a request becomes the domain's types (``service.domain``), once; a box is
validated here only (``service.schemas`` documents the same rules for OpenAPI).
"""

from __future__ import annotations

import json

import numpy as np
from starlette.datastructures import UploadFile
from starlette.requests import Request

from service.domain import MAX_ID_LENGTH, Cluster, Fruit, Limits, Report
from service.errors import BadInput, TooLarge, UnsupportedMedia
from service.imageio import decode_base64

MAX_STEP = 2**31 - 1  # far past any session's step limit; keeps messages and SQLite small


def parse_box(value, field: str) -> np.ndarray:
    if not isinstance(value, list | tuple) or len(value) != 4:
        raise BadInput(f"{field}: expected 4 numbers [x1, y1, x2, y2]")
    if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in value):
        raise BadInput(f"{field}: expected 4 numbers [x1, y1, x2, y2]")
    try:
        box = np.array([float(v) for v in value], np.float64)
    except OverflowError as exc:  # an integer of hundreds of digits
        raise BadInput(f"{field}: must be finite numbers") from exc
    if not np.all(np.isfinite(box)):
        raise BadInput(f"{field}: must be finite numbers")
    if box[2] <= box[0] or box[3] <= box[1]:
        raise BadInput(f"{field}: must have positive width and height")
    return box


def parse_fruits(value, max_fruits: int, min_fruits: int = 1) -> list[Fruit]:
    if not isinstance(value, list):
        raise BadInput("fruits: expected a list of {id, box}")
    if not min_fruits <= len(value) <= max_fruits:
        raise BadInput(f"fruits: expected {min_fruits} to {max_fruits} fruits")
    fruits, seen = [], set()
    for i, item in enumerate(value):
        if not isinstance(item, dict) or "box" not in item:
            raise BadInput(f"fruits[{i}]: expected an object with a box")
        fid = item.get("id")
        named = fid is not None
        if fid is None:
            fid = str(i)
        if not isinstance(fid, str) or not 1 <= len(fid) <= MAX_ID_LENGTH:
            raise BadInput(f"fruits[{i}].id: expected a string of 1 to {MAX_ID_LENGTH} characters")
        if fid in seen:
            raise BadInput(f"fruits: duplicate id {fid!r}")
        seen.add(fid)
        fruits.append(Fruit(fid, parse_box(item["box"], f"fruits[{i}].box"), named=named))
    return fruits


def parse_cluster_box(value) -> np.ndarray | None:
    return None if value is None else parse_box(value, "cluster_box")


# json.loads holds the GIL from start to end, in a worker thread too: a 23 MB list of 480,000
# objects stalled the event loop for 1.5 s there, and took 270 MB. Counting first what a JSON
# text could hold (str/bytes.count is about 100 times faster than parsing) bounds the parse.
def too_many_values(raw: str | bytes, max_fruits: int) -> bool:
    """More values than ``max_fruits`` fruits could need (each id full of commas, and spare)?

    Each value of an array or object but the first follows a comma, so a text holds at most
    its commas plus its nesting depth (which the parser bounds) values. Base64 has no comma."""
    comma = "," if isinstance(raw, str) else b","
    return raw.count(comma) > (max_fruits + 4) * (MAX_ID_LENGTH + 16)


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


async def read_cluster(
    request: Request,
    limits: Limits,
    max_json_bytes: int,
    fruits_required: bool = True,
    image_required: bool = True,
) -> tuple[Cluster, dict]:
    """The cluster a request sends, and its other fields as sent."""
    max_fruits, max_image_bytes = limits.max_fruits, limits.max_image_bytes
    ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if ctype == "application/json":
        raw = await request.body()
        if len(raw) > max_json_bytes:
            raise TooLarge(f"JSON body exceeds {max_json_bytes} bytes: send the image as multipart")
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
        image_bytes = None if image is None else decode_base64(image, max_image_bytes)
        fruits_raw, box_raw = body.get("fruits"), body.get("cluster_box")
        fields = {k: v for k, v in body.items() if k not in ("image", "fruits", "cluster_box")}
    elif ctype == "multipart/form-data":
        try:
            form = await request.form(max_files=1, max_fields=16, max_part_size=max_image_bytes + 1)
        except Exception as exc:  # starlette raises its own MultiPartException and others
            if "size" in str(exc).lower():
                raise TooLarge(f"image exceeds {max_image_bytes} bytes") from exc
            raise BadInput("body: invalid multipart form") from exc
        upload = form.get("image")
        if upload is not None and not isinstance(upload, UploadFile):
            raise BadInput("image: expected a file upload")
        image_bytes = None if upload is None else await upload.read()
        fruits_raw = _json_field(form.get("fruits"), "fruits", max_fruits)
        box_raw = _json_field(form.get("cluster_box"), "cluster_box", max_fruits)
        fields = {k: v for k, v in form.items() if k not in ("image", "fruits", "cluster_box")}
    else:
        raise UnsupportedMedia("content type must be application/json or multipart/form-data")
    if image_bytes is None and image_required:
        raise BadInput("image: required")
    if fruits_raw is None and fruits_required:
        raise BadInput("fruits: required")
    # Optional fruits may be an empty list: a harvest's last photo shows none left.
    min_fruits = 1 if fruits_required else 0
    fruits = None if fruits_raw is None else parse_fruits(fruits_raw, max_fruits, min_fruits)
    return Cluster(image_bytes, fruits, parse_cluster_box(box_raw)), fields


def harvest_report(fields: dict, cluster: Cluster) -> Report:
    """The harvest report of a request's fields; ``cluster`` is its photo if it has an
    image (boxes only mean something with a new image)."""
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
    if outcome not in ("picked", "failed"):
        raise BadInput("outcome: expected 'picked' or 'failed'")
    return Report(fid, step, outcome, None if cluster.image is None else cluster)
