"""A model that needs the fruit boxes is exported with a fourth input and served with it.

Small untrained models (nothing is trained here), exported by ``export.export.export_all``
(parity on the tiny dataset's states, int8 calibration, precision gates) into a temporary
folder and loaded by ``service.runtime.ranker.Ranker`` as the service loads them."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
import torch

from export.export import export_all
from export.training.checkpoint import save_checkpoint
from export.training.model import GLSeqNet, GLSeqNetConfig
from service.runtime.card import ModelCard, ModelCardError
from service.runtime.preprocess import PreprocessConfig, global_boxes, prepare
from service.runtime.ranker import Ranker

PCFG = PreprocessConfig(global_size=56, local_size=28)
SMALL = {"widths": (8, 8, 8, 16, 16), "head_hidden": 16}
CONFIGS = {
    "global-stream": GLSeqNetConfig(streams="global", **SMALL),
    "geometry": GLSeqNetConfig(geometry=True, **SMALL),
    "box-mask-attention": GLSeqNetConfig(local_mask=True, attention=1, **SMALL),
}
BOXES = np.array(
    [[40, 30, 90, 85], [100, 40, 150, 100], [60, 90, 120, 150], [150, 110, 190, 160]],
    np.float64,
)
CLUSTER_BOX = np.array([20, 10, 210, 180], np.float64)


@pytest.fixture(scope="module", params=list(CONFIGS))
def exported(request, tmp_path_factory, tiny_dataset):
    """(eager model, weights folder) of one untrained model that needs the boxes."""
    torch.manual_seed(0)
    model = GLSeqNet(CONFIGS[request.param]).eval()
    out = tmp_path_factory.mktemp(request.param)
    meta = {"train_data": {"path": str(tiny_dataset)}}  # where the int8 model calibrates
    save_checkpoint(out / "untrained.pt", model, PCFG, meta)
    export_all(out / "untrained.pt", out / "weights", data=tiny_dataset)
    return model, out / "weights"


def _image() -> np.ndarray:
    rng = np.random.default_rng(3)
    image = rng.integers(20, 90, (200, 240, 3), dtype=np.uint8)
    for k, (x1, y1, x2, y2) in enumerate(BOXES.astype(int)):
        centre, axes = ((x1 + x2) // 2, (y1 + y2) // 2), ((x2 - x1) // 2, (y2 - y1) // 2)
        cv2.ellipse(image, centre, axes, 0, 0, 360, (40, 60 + 40 * k, 220 - 30 * k), -1)
    return image


def _eager(model: GLSeqNet, image: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    g, loc = prepare(image, boxes, PCFG, CLUSTER_BOX)
    frac = global_boxes(image.shape, boxes, CLUSTER_BOX)[None]
    mask = torch.ones(1, len(boxes))
    with torch.no_grad():
        scores = model(torch.from_numpy(g), torch.from_numpy(loc), mask, torch.from_numpy(frac))
    return scores[0].numpy()


def test_model_card_lists_the_boxes_input(exported):
    _, weights = exported
    card = ModelCard.load(weights / "model.json")
    assert card.input_names == ("global", "local", "mask", "boxes")
    boxes = card.inputs[3]
    assert boxes.shape == ("batch", "candidates", 4) and boxes.dtype == "float32"
    assert card.parity.passed is True
    assert card.parity.cases > 5  # random cases plus the dataset's real states
    assert card.quantization.states > 0
    assert card.precision_gates["onnxruntime-int8"].states > 0


def test_the_int8_model_takes_the_boxes_too(exported):
    _, weights = exported
    ranker = Ranker.from_files(weights / "glseqnet.onnx", backend="onnxruntime-int8")
    scores = ranker.score(_image(), BOXES, CLUSTER_BOX)
    assert scores.shape == (len(BOXES),) and np.isfinite(scores).all()


@pytest.mark.parametrize("backend", ["onnxruntime", "torchscript", "openvino"])
def test_ranker_scores_equal_the_eager_models(exported, backend):
    model, weights = exported
    if backend == "openvino":
        pytest.importorskip("openvino")
    ranker = Ranker.from_files(weights / "glseqnet.onnx", backend=backend)
    image = _image()
    np.testing.assert_allclose(
        ranker.score(image, BOXES, CLUSTER_BOX), _eager(model, image, BOXES), atol=1e-4
    )


def test_permuting_the_fruit_permutes_the_scores(exported):
    _, weights = exported
    ranker = Ranker.from_files(weights / "glseqnet.onnx", backend="onnxruntime")
    image = _image()
    scores = ranker.score(image, BOXES, CLUSTER_BOX)
    perm = np.array([2, 0, 3, 1])
    np.testing.assert_allclose(
        ranker.score(image, BOXES[perm], CLUSTER_BOX), scores[perm], atol=1e-4
    )


def test_lanes_feed_the_boxes_too(exported):
    model, weights = exported
    ranker = Ranker.from_files(weights / "glseqnet.onnx", backend="onnxruntime", lanes=2)
    ranker.warm_up(1)
    image = _image()
    inputs = ranker.inputs(image, BOXES, CLUSTER_BOX)
    for lane in ranker.lanes:
        np.testing.assert_allclose(lane.run(inputs)[0], _eager(model, image, BOXES), atol=1e-4)


def test_a_card_without_the_boxes_input_is_refused(exported, tmp_path):
    _, weights = exported
    card = json.loads((weights / "model.json").read_text())
    card["inputs"] = [i for i in card["inputs"] if i["name"] != "boxes"]  # a 3-input card
    (tmp_path / "model.json").write_text(json.dumps(card))
    with pytest.raises(ModelCardError, match="lists inputs"):
        Ranker.from_files(weights / "glseqnet.onnx", tmp_path / "model.json", "onnxruntime")
