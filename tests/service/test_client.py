"""The client's detector helpers, on objects the detector packages construct themselves:
supervision (the dev extra) always; Ultralytics where it is installed (it needs torchvision,
so no extra carries it)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from fastapi.testclient import TestClient

from service.client import (
    Client,
    ServiceError,
    fruits_from_coco,
    fruits_from_supervision,
    fruits_from_ultralytics,
)
from service.http.app import create_app
from tests.live import ROOT, make_settings

EXAMPLES = ROOT / "examples"
SAMPLE = json.loads((EXAMPLES / "cluster.json").read_text())
BOXES = np.array([f["box"] for f in SAMPLE["fruits"]], np.float32)  # [5, 4]
CLASSES = np.array([0, 1, 0, 0, 0])  # fruit 1 is "leaf", the rest "ripe"
TRACKS = np.array([7, 3, 12, 5, 9])
NAMES = {0: "ripe", 1: "leaf"}

# Ultralytics reads torchvision's version when imported. --no-deps keeps pip from replacing
# the CPU torch and opencv-python-headless; torchvision 0.28.0 is the one of torch 2.13.0
# (its CUDA-built ops do not load with the CPU torch, which Results never calls).
ULTRALYTICS_MISSING = (
    "ultralytics is not installed; to run this test: "
    ".venv/bin/pip install --no-deps ultralytics==8.4.190 torchvision==0.28.0"
)


def boxes_of(fruits):
    return np.array([f["box"] for f in fruits], np.float32).reshape(-1, 4)


def test_supervision_detections_give_tracker_ids_and_xyxy_boxes():
    sv = pytest.importorskip("supervision")
    det = sv.Detections(xyxy=BOXES, class_id=CLASSES, tracker_id=TRACKS)
    fruits = fruits_from_supervision(det, classes=[0])
    assert [f["id"] for f in fruits] == ["7", "12", "5", "9"]
    np.testing.assert_array_equal(boxes_of(fruits), BOXES[CLASSES == 0])


def test_supervision_detections_without_a_tracker_give_their_indices():
    sv = pytest.importorskip("supervision")
    det = sv.Detections(
        xyxy=BOXES, class_id=CLASSES, data={"class_name": np.array([NAMES[c] for c in CLASSES])}
    )
    fruits = fruits_from_supervision(det, classes="ripe")
    assert [f["id"] for f in fruits] == ["0", "2", "3", "4"]
    assert fruits_from_supervision(det[np.array([], int)], classes="ripe") == []
    unnamed = sv.Detections(xyxy=BOXES, class_id=CLASSES)
    with pytest.raises(ValueError, match="'ripe' given by name, but no class names are known"):
        fruits_from_supervision(unnamed, classes="ripe")
    assert len(fruits_from_supervision(unnamed, classes="ripe", names=NAMES)) == 4
    with pytest.raises(ValueError, match="'stem' is not among"):
        fruits_from_supervision(det, classes=["stem"])


def test_coco_written_by_supervision_gives_its_boxes(tmp_path):
    sv = pytest.importorskip("supervision")
    (tmp_path / "a.jpg").write_bytes((EXAMPLES / "cluster.jpg").read_bytes())
    det = sv.Detections(xyxy=BOXES, class_id=CLASSES)
    image = str(tmp_path / "a.jpg")
    dataset = sv.DetectionDataset(["ripe", "leaf"], [image], {image: det})
    dataset.as_coco(annotations_path=str(tmp_path / "coco.json"))
    doc = json.loads((tmp_path / "coco.json").read_text())
    fruits = fruits_from_coco(doc, classes="ripe", image_id=doc["images"][0]["id"])
    np.testing.assert_allclose(boxes_of(fruits), BOXES[CLASSES == 0], atol=1e-4)
    assert len({f["id"] for f in fruits}) == 4
    assert fruits_from_coco(doc, image_id=-1) == []


def test_coco_detection_results_without_ids_give_their_indices():
    results = [
        {"image_id": 1, "category_id": 3, "bbox": [10, 20, 30, 40], "score": 0.9},
        {"image_id": 1, "category_id": 3, "bbox": [50, 20, 30, 40], "score": 0.8},
    ]
    assert fruits_from_coco(results) == [
        {"id": "0", "box": [10.0, 20.0, 40.0, 60.0]},
        {"id": "1", "box": [50.0, 20.0, 80.0, 60.0]},
    ]


def ultralytics_results(with_tracks: bool):
    pytest.importorskip("ultralytics", reason=ULTRALYTICS_MISSING)
    import torch
    from ultralytics.engine.results import Results

    conf = np.linspace(0.9, 0.5, len(BOXES))[:, None]
    columns = [BOXES, TRACKS[:, None]] if with_tracks else [BOXES]
    data = np.hstack([*columns, conf, CLASSES[:, None]]).astype(np.float32)
    image = np.zeros((384, 363, 3), np.uint8)
    return Results(image, "cluster.jpg", NAMES, boxes=torch.from_numpy(data))


def test_ultralytics_results_give_track_ids_when_tracking():
    results = ultralytics_results(with_tracks=True)
    assert results.boxes.is_track
    fruits = fruits_from_ultralytics([results], classes=["ripe"])
    assert [f["id"] for f in fruits] == ["7", "12", "5", "9"]
    np.testing.assert_allclose(boxes_of(fruits), BOXES[CLASSES == 0])


def test_ultralytics_results_agree_with_supervision_reading_them():
    sv = pytest.importorskip("supervision")
    results = ultralytics_results(with_tracks=False)
    fruits = fruits_from_ultralytics(results)
    assert [f["id"] for f in fruits] == [str(i) for i in range(len(BOXES))]
    assert fruits == fruits_from_supervision(sv.Detections.from_ultralytics(results))
    assert fruits_from_ultralytics(results.cpu().numpy(), classes=1) == [fruits[1]]


def test_helper_fruits_are_a_request_the_service_ranks():
    sv = pytest.importorskip("supervision")
    fruits = fruits_from_supervision(sv.Detections(xyxy=BOXES, tracker_id=TRACKS))
    image = (EXAMPLES / "cluster.jpg").read_bytes()
    with (
        TestClient(create_app(make_settings())) as app,
        Client("http://testserver", transport=app._transport) as client,
    ):
        answer = client.rank(image, fruits)
    assert sorted(answer["order"]) == sorted(str(t) for t in TRACKS)


def xywh_of(fruits):
    """The fruits' boxes as COCO writes them, NumPy arrays (the client sends them as lists)."""
    return [{"id": f["id"], "box": np.array(box_xywh(f["box"]), np.float32)} for f in fruits]


def box_xywh(box):
    x1, y1, x2, y2 = box
    return [x1, y1, x2 - x1, y2 - y1]


def detection2d_of(fruits):
    """The fruits as ROS 2 vision_msgs/Detection2D JSON (with the fields the API ignores)."""
    out = []
    for f in fruits:
        x1, y1, x2, y2 = f["box"]
        center = {"position": {"x": (x1 + x2) / 2, "y": (y1 + y2) / 2}, "theta": 0.0}
        bbox = {"center": center, "size_x": x2 - x1, "size_y": y2 - y1}
        out.append({"header": {"frame_id": "camera"}, "results": [], "id": f["id"], "bbox": bbox})
    return out


def scores(answer):
    return {f["id"]: f["score"] for f in answer["fruits"]}


def test_client_sends_detection2d_fruit_and_box_formats_as_xyxy_ranks_them():
    """Through the Client: a Detection2D ``bbox`` fruit, and ``box_format="xywh"`` boxes given
    as NumPy arrays, rank, open a session and report a new photo as the xyxy boxes do."""
    image = (EXAMPLES / "cluster.jpg").read_bytes()
    xyxy = SAMPLE["fruits"]
    forms = [(xywh_of(xyxy), "xywh"), (detection2d_of(xyxy), None)]
    with (
        TestClient(create_app(make_settings())) as app,
        Client("http://testserver", transport=app._transport) as client,
    ):
        base = client.rank(image, xyxy)
        assert sorted(base["order"]) == sorted(f["id"] for f in xyxy)
        for fruits, box_format in forms:
            answer = client.rank(image, fruits, box_format=box_format)
            assert answer["order"] == base["order"], box_format
            assert scores(answer) == pytest.approx(scores(base), abs=1e-6)

        # A session's opening, then a harvest with a new photo (the same picture, its boxes
        # without the picked fruit), each form against the xyxy session.
        sessions = [client.open_session(image, xyxy)]
        sessions += [client.open_session(image, f, box_format=fmt) for f, fmt in forms]
        assert [s.state["order"] for s in sessions] == [base["order"]] * 3
        first = base["order"][0]
        rest = [f for f in xyxy if f["id"] != first]
        after = [sessions[0].report(first, "picked", image, rest)]
        after.append(sessions[1].report(first, "picked", image, xywh_of(rest), box_format="xywh"))
        after.append(sessions[2].report(first, "picked", image, detection2d_of(rest)))
        assert after[0]["harvested"] == [first]
        assert sorted(after[0]["order"]) == sorted(f["id"] for f in rest)
        for state in after[1:]:
            assert state["order"] == after[0]["order"]
            assert state["harvested"] == [first]
            assert scores(state) == pytest.approx(scores(after[0]), abs=1e-6)

        # box_format goes in the JSON body of a report without an image too: the service
        # checks it there, and names it.
        with pytest.raises(ServiceError, match="box_format") as refused:
            sessions[0].report(after[0]["next"], "failed", fruits=rest, box_format="yxyx")
        assert refused.value.status == 422


def test_client_import_without_httpx_names_the_extra():
    code = (
        "import sys; sys.modules['httpx'] = None\n"
        "try:\n    import service.client\n"
        "except ImportError as exc:\n    print(exc)\n"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60
    )
    assert p.stdout.strip() == "service.client needs httpx: pip install 'glseqnet[client]'"
