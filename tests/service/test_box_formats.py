"""Box formats at the API: the same scene written in each box_format, and as ROS 2
Detection2D fruit, is ranked to the same order with the same scores as [x1, y1, x2, y2]; an
ambiguous or inconsistent box is 422 naming its field."""

from __future__ import annotations

import base64
import json

import cv2
import numpy as np
import pytest
from fastapi.testclient import TestClient

from export.synth import SynthParams, generate
from service.http.app import create_app
from tests.live import make_settings

# The scene on a 512 x 512 canvas, with whole-pixel boxes: every conversion (halves, and
# fractions of a power of two) is exact in binary, so each format names the very same pixels.
SIDE = 512


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    root = tmp_path_factory.mktemp("box_formats")
    generate(root, clusters=1, seed=31, params=SynthParams(mature=(4, 6)), workers=1)
    cid = json.loads((root / "dataset.json").read_text())["clusters"][0]
    state = json.loads((root / cid / "annotations.json").read_text())["states"][0]
    image = cv2.imread(str(root / cid / state["image"]))
    h, w = image.shape[:2]
    canvas = np.zeros((SIDE, SIDE, 3), np.uint8)
    canvas[:h, :w] = image
    boxes = {f["id"]: [float(round(v)) for v in f["box"]] for f in state["fruits"]}
    png = cv2.imencode(".png", canvas)[1].tobytes()
    return {"png": png, "boxes": boxes, "cluster_box": [0.0, 0.0, float(w), float(h)]}


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(make_settings())) as c:
        yield c


def written(box: list[float], box_format: str) -> list[float]:
    """``box`` ([x1, y1, x2, y2] pixels) as ``box_format`` writes it."""
    x1, y1, x2, y2 = box
    base = box_format.removesuffix("n")
    if base == "xywh":
        out = [x1, y1, x2 - x1, y2 - y1]
    elif base == "cxcywh":
        out = [(x1 + x2) / 2, (y1 + y2) / 2, x2 - x1, y2 - y1]
    else:
        out = [x1, y1, x2, y2]
    return [v / SIDE for v in out] if box_format.endswith("n") else out


def detection(fid: str, box: list[float], legacy: bool = False) -> dict:
    """A vision_msgs/Detection2D as a ROS 2 node would turn it into JSON."""
    x1, y1, x2, y2 = box
    cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
    center = {"x": cx, "y": cy, "theta": 0.0} if legacy else {"position": {"x": cx, "y": cy}}
    return {
        "header": {"frame_id": "camera"},
        "results": [{"hypothesis": {"class_id": "ripe", "score": 0.9}}],
        "bbox": {"center": center, "size_x": x2 - x1, "size_y": y2 - y1},
        "id": fid,
    }


FORMATS = ["xywh", "cxcywh", "xyxyn", "xywhn", "cxcywhn"]
FORMS = [*FORMATS, "detection2d", "detection2d-legacy"]


def body(scene, form: str, cluster_box: bool = True) -> dict:
    """The scene's request fields with its boxes in ``form``."""
    boxes = scene["boxes"]
    out: dict = {}
    if form.startswith("detection2d"):
        out["fruits"] = [detection(k, b, form.endswith("legacy")) for k, b in boxes.items()]
        fmt = "xyxy"
    else:
        fmt = form
        out["fruits"] = [{"id": k, "box": written(b, fmt)} for k, b in boxes.items()]
        if fmt != "xyxy":
            out["box_format"] = fmt
    if cluster_box:
        out["cluster_box"] = written(scene["cluster_box"], fmt)
    return out


def post(c: TestClient, path: str, scene, fields: dict, multipart: bool):
    if not multipart:
        return c.post(path, json={"image": base64.b64encode(scene["png"]).decode(), **fields})
    data = {k: v if isinstance(v, str) else json.dumps(v) for k, v in fields.items()}
    return c.post(path, files={"image": ("c.png", scene["png"], "image/png")}, data=data)


def scores(answer: dict) -> dict[str, float]:
    return {f["id"]: f["score"] for f in answer["fruits"]}


@pytest.fixture(scope="module")
def reference(client, scene) -> dict:
    r = post(client, "/rank", scene, body(scene, "xyxy"), multipart=False)
    assert r.status_code == 200, r.text
    return r.json()


@pytest.mark.parametrize("multipart", [False, True], ids=["json", "multipart"])
@pytest.mark.parametrize("form", FORMS)
def test_each_box_form_ranks_as_xyxy(client, scene, reference, form, multipart):
    r = post(client, "/rank", scene, body(scene, form), multipart)
    assert r.status_code == 200, r.text
    answer = r.json()
    assert answer["order"] == reference["order"]
    assert scores(answer) == pytest.approx(scores(reference), abs=1e-6)
    # Answers are always [x1, y1, x2, y2] pixels, whatever the request's form.
    assert {f["id"]: f["box"] for f in answer["fruits"]} == scene["boxes"]


@pytest.mark.parametrize("form", FORMS)
def test_each_box_form_opens_the_same_session(client, scene, reference, form):
    r = post(client, "/sessions", scene, body(scene, form), multipart=form.endswith("n"))
    assert r.status_code == 201, r.text
    state = r.json()
    assert state["order"] == reference["order"]
    assert scores(state) == pytest.approx(scores(reference), abs=1e-6)


def harvest_with_photo(client, scene, form: str) -> dict:
    """A session's first pick reported with a new photo of the rest, its boxes in ``form``."""
    opened = post(client, "/sessions", scene, body(scene, "xyxy"), multipart=False).json()
    sid, first = opened["session_id"], opened["next"]
    rest = {k: b for k, b in scene["boxes"].items() if k != first}
    photo = body({**scene, "boxes": rest}, form, cluster_box=False)
    report = {"fruit_id": first, "step": "0", **photo}
    r = post(client, f"/sessions/{sid}/harvest", scene, report, multipart=True)
    assert r.status_code == 200, r.text
    assert r.json()["harvested"] == [first]
    return r.json()


@pytest.mark.parametrize("form", ["xywh", "cxcywhn", "detection2d"])
def test_a_new_photo_takes_a_box_format_too(client, scene, form):
    expected = harvest_with_photo(client, scene, "xyxy")
    answer = harvest_with_photo(client, scene, form)
    assert answer["order"] == expected["order"]
    assert scores(answer) == pytest.approx(scores(expected), abs=1e-6)


def test_a_detection_without_a_tracker_id_gets_its_index(client, scene):
    fruits = [detection("", b) for b in scene["boxes"].values()]
    r = post(client, "/rank", scene, {"fruits": fruits}, multipart=False)
    assert r.status_code == 200, r.text
    assert sorted(r.json()["order"]) == [str(i) for i in range(len(fruits))]


BBOX = {"center": {"position": {"x": 60, "y": 60}}, "size_x": 40, "size_y": 40}
REFUSED = [
    (
        {"fruits": [{"box": [40, 40, 80, 80], "bbox": BBOX}]},
        "fruits[0]: give box or bbox, not both",
    ),
    (
        {"box_format": "xyxyn", "fruits": [{"box": [0.1, 0.1, 1.2, 0.5]}]},
        "fruits[0].box: normalized values must be within 0 and 1 (xyxyn)",
    ),
    (
        {"box_format": "cxcywhn", "fruits": [{"box": [0.5, 0.5, -0.1, 0.2]}]},
        "fruits[0].box: normalized values must be within 0 and 1 (cxcywhn)",
    ),
    (
        {"box_format": "xywh", "fruits": [{"box": [10, 10, -5, 20]}]},
        "fruits[0].box: must have positive width and height",
    ),
    (
        {"fruits": [{"box": [300, 40, 60, 50]}]},
        "fruits[0].box: x2 < x1 or y2 < y1; if these are [x, y, w, h], send box_format=xywh",
    ),
    (
        {"fruits": [{"box": [40, 300, 60, 50]}]},
        "fruits[0].box: x2 < x1 or y2 < y1; if these are [x, y, w, h], send box_format=xywh",
    ),
    (
        {"box_format": "xyxyn", "fruits": [{"box": [0.6, 0.1, 0.2, 0.3]}]},
        "fruits[0].box: x2 < x1 or y2 < y1; if these are [x, y, w, h], send box_format=xywhn",
    ),
    (
        {"fruits": [{"box": [40, 40, 40, 80]}]},
        "fruits[0].box: must have positive width and height",
    ),
    (
        {"fruits": [{"box": [10, 10, 60, 60]}], "cluster_box": [200, 0, 100, 100]},
        "cluster_box: x2 < x1 or y2 < y1; if these are [x, y, w, h], send box_format=xywh",
    ),
    (
        {"box_format": "xywh", "fruits": [{"box": [10, 10, 20]}]},
        "fruits[0].box: expected 4 numbers [x, y, width, height]",
    ),
    (
        {"box_format": "xywh_abs", "fruits": [{"box": [10, 10, 20, 20]}]},
        "box_format: expected one of xyxy, xywh, cxcywh, xyxyn, xywhn, cxcywhn",
    ),
    (
        {"box_format": "xywhn", "fruits": [{"bbox": BBOX}]},
        "fruits[0].bbox: a Detection2D bbox is in pixels; box_format xywhn applies to box only",
    ),
    (
        {"fruits": [{"bbox": {**BBOX, "center": {"position": {"x": 60, "y": 60}, "theta": 0.3}}}]},
        "fruits[0].bbox.center.theta: rotated boxes are not supported (theta must be 0)",
    ),
    (
        {"fruits": [{"bbox": {**BBOX, "center": {"position": {"x": 60, "y": 60}, "x": 60}}}]},
        "fruits[0].bbox.center: give position {x, y} or x, y, not both",
    ),
    (
        {"fruits": [{"bbox": {**BBOX, "center": {"position": {"x": 60}}}}]},
        "fruits[0].bbox.center.position: expected an object with x and y",
    ),
    (
        {"fruits": [{"bbox": {"center": {"x": 60, "y": 60}, "size_x": 40}}]},
        "fruits[0].bbox.size_y: required",
    ),
    (
        {"fruits": [{"bbox": {**BBOX, "size_x": -3}}]},
        "fruits[0].bbox.size_x: must be positive",
    ),
    (
        {"fruits": [{"bbox": {**BBOX, "size_x": "40"}}]},
        "fruits[0].bbox.size_x: expected a number",
    ),
    (
        {
            "box_format": "xyxyn",
            "fruits": [{"box": [0.1, 0.1, 0.5, 0.5]}],
            "cluster_box": [0, 0, 2, 1],
        },
        "cluster_box: normalized values must be within 0 and 1 (xyxyn)",
    ),
]


@pytest.mark.parametrize("multipart", [False, True], ids=["json", "multipart"])
@pytest.mark.parametrize(("fields", "detail"), REFUSED)
def test_an_ambiguous_or_inconsistent_box_is_422_naming_its_field(
    client, scene, fields, detail, multipart
):
    r = post(client, "/rank", scene, fields, multipart)
    assert (r.status_code, r.json()["detail"]) == (422, detail)
