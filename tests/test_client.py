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

from service.app import create_app
from service.client import (
    Client,
    fruits_from_coco,
    fruits_from_supervision,
    fruits_from_ultralytics,
)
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
