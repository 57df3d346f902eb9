"""The model card: the shipped one loads, load -> save keeps every key, bad cards are refused
with one clear message, and the stand-in inputs match the card's input layout."""

from __future__ import annotations

import dataclasses
import datetime as dt
import hashlib
import json
import stat

import numpy as np
import pytest

from service.config import REPO_WEIGHTS
from service.runtime.card import (
    Artifacts,
    ModelCard,
    ModelCardError,
    PrecisionGate,
    TensorSpec,
    dummy_inputs,
    file_sha256,
    files_version,
    input_specs,
)
from service.runtime.preprocess import PreprocessConfig, input_names

SHIPPED = REPO_WEIGHTS / "model.json"


def _raw() -> dict:
    return json.loads(SHIPPED.read_text())


def _write(tmp_path, raw: dict):
    path = tmp_path / "model.json"
    path.write_text(json.dumps(raw))
    return path


def test_the_shipped_card_loads_into_typed_fields():
    card = ModelCard.load(SHIPPED)
    assert card.name == "glseqnet"
    assert card.preprocess == PreprocessConfig.from_dict(_raw()["preprocess"])
    assert card.input_names == ("global", "local", "mask", "boxes") and card.needs_boxes
    assert card.inputs[1].shape == ("batch", "candidates", 3, 56, 56)
    assert card.inputs[1].dynamic_axes == {0: "batch", 1: "candidates"}
    assert card.artifacts.onnx == "glseqnet.onnx"
    assert card.opset == 17 and card.parity.passed
    assert isinstance(card.gate("onnxruntime-int8"), PrecisionGate)
    assert card.gate("no-such-backend") is None


def test_saving_a_loaded_card_writes_the_same_json(tmp_path):
    ModelCard.load(SHIPPED).save(tmp_path / "model.json")
    saved = json.loads((tmp_path / "model.json").read_text())
    assert saved == _raw()
    assert list(saved) == list(_raw())  # in the export's key order


def test_unknown_keys_survive_load_and_save(tmp_path):
    raw = _raw()
    raw["licence"] = {"name": "CC-BY-4.0"}
    raw["artifacts"]["openvino_ir"] = "glseqnet.xml"
    raw["inputs"][0]["layout"] = "NCHW"
    raw["precision_gates"]["onnxruntime-int8"]["seconds"] = 12.5
    raw["training"]["notes"] = "phase 3"
    raw["preprocess"]["interpolation"] = "area"
    path = _write(tmp_path, raw)
    card = ModelCard.load(path)
    assert card.extra == {"licence": {"name": "CC-BY-4.0"}}
    card.save(path)
    assert json.loads(path.read_text()) == raw


def test_an_updated_card_saves_the_update_and_keeps_the_rest(tmp_path):
    path = tmp_path / "model.json"
    int8 = tmp_path / "other-int8.onnx"
    int8.write_bytes(b"not really a model")
    card = ModelCard.load(SHIPPED)
    gate = PrecisionGate(installed=False, passed=False, reason="not installed here")
    updated = dataclasses.replace(
        card.with_artifact("onnx_int8", int8),
        precision_gates={**card.precision_gates, "openvino-bf16": gate},
    )
    updated.save(path)
    raw = json.loads(path.read_text())
    assert raw["artifacts"]["onnx_int8"] == "other-int8.onnx"
    assert raw["sha256"]["other-int8.onnx"] == hashlib.sha256(int8.read_bytes()).hexdigest()
    assert raw["precision_gates"]["openvino-bf16"] == {
        "installed": False,
        "passed": False,
        "reason": "not installed here",
    }
    assert raw["training"] == _raw()["training"]
    assert ModelCard.load(path) == updated


def test_the_version_changes_with_any_file_and_only_with_a_file(tmp_path):
    """A robot's answer names the version that ranked it: an int8 model calibrated again
    must not go out under the old one."""
    card = ModelCard.load(SHIPPED)
    int8 = tmp_path / "glseqnet-int8.onnx"
    int8.write_bytes(b"one calibration")
    one = card.with_artifact("onnx_int8", int8)
    assert one.version != card.version
    assert card.with_artifact("onnx_int8", int8).version == one.version  # the same files
    int8.write_bytes(b"another calibration")
    assert card.with_artifact("onnx_int8", int8).version != one.version
    # the day is today's, the rest 8 hex digits
    day, _, digest = one.version.partition("+")
    assert day == f"{dt.date.today():%Y.%m.%d}" and len(digest) == 8
    int(digest, 16)


def test_the_shipped_version_names_the_shipped_files():
    card = ModelCard.load(SHIPPED)
    day = dt.date(*map(int, card.version.partition("+")[0].split(".")))
    for name, digest in card.sha256.items():
        assert file_sha256(SHIPPED.parent / name) == digest, name
    assert card.version == files_version(card.sha256, day)


def test_save_replaces_the_file_whole_and_leaves_nothing_beside_it(tmp_path):
    path = tmp_path / "model.json"
    path.write_text("old")
    ModelCard.load(SHIPPED).save(path)
    assert [p.name for p in tmp_path.iterdir()] == ["model.json"]
    assert path.stat().st_mode & stat.S_IROTH  # readable by the service's user
    assert ModelCard.load(path) == ModelCard.load(SHIPPED)


def test_an_old_card_with_only_the_required_keys_loads(tmp_path):
    raw = {k: _raw()[k] for k in ("name", "version", "preprocess", "inputs", "artifacts")}
    raw["inputs"] = raw["inputs"][:3]
    raw["artifacts"] = {"onnx": "glseqnet.onnx"}
    card = ModelCard.load(_write(tmp_path, raw))
    assert not card.needs_boxes and card.precision_gates == {} and card.parity is None
    assert card.artifacts == Artifacts(onnx="glseqnet.onnx")
    assert card.harvest is None and card.uncovered_weight == 0.0  # no harvest prior


def test_the_harvest_prior_loads_typed_and_saves_back(tmp_path):
    raw = _raw()
    raw.pop("harvest", None)
    raw["harvest"] = {"uncovered_weight": 6, "data": ["a", "b"], "states": 10, "top1": 0.9,
                      "top1_without": 0.8, "clusters": 600}  # fmt: skip
    path = _write(tmp_path, raw)
    card = ModelCard.load(path)
    assert card.uncovered_weight == 6.0 and card.harvest.data == ("a", "b")
    assert card.harvest.extra == {"clusters": 600}
    card.save(path)
    assert json.loads(path.read_text())["harvest"] == raw["harvest"]


@pytest.mark.parametrize(
    "harvest",
    [
        {"uncovered_weight": float("nan")},
        {"uncovered_weight": -1},
        {"uncovered_weight": 1, "data": "a"},
    ],
)
def test_a_harvest_prior_that_would_break_the_scores_is_refused(tmp_path, harvest):
    raw = {**_raw(), "harvest": {"states": 1, "top1": 0.5, "top1_without": 0.5, **harvest}}
    with pytest.raises(ModelCardError, match="unreadable: harvest"):
        ModelCard.load(_write(tmp_path, raw))


def test_a_missing_card_is_refused(tmp_path):
    with pytest.raises(ModelCardError, match=r"model card .* not found"):
        ModelCard.load(tmp_path / "model.json")


@pytest.mark.parametrize(
    "edit",
    [
        lambda raw: raw.pop("preprocess"),
        lambda raw: raw.update(inputs="global"),
        lambda raw: raw["preprocess"].update(global_size="big"),
        lambda raw: raw["inputs"][0].pop("shape"),
    ],
    ids=["no preprocess", "inputs not a list", "size not a number", "input without shape"],
)
def test_a_malformed_card_is_refused_as_unreadable(tmp_path, edit):
    raw = _raw()
    edit(raw)
    with pytest.raises(ModelCardError, match=r"model card .* is unreadable"):
        ModelCard.load(_write(tmp_path, raw))


def test_a_card_that_is_not_json_is_refused_as_unreadable(tmp_path):
    path = tmp_path / "model.json"
    path.write_text("{not json")
    with pytest.raises(ModelCardError, match=r"model card .* is unreadable"):
        ModelCard.load(path)


def test_a_card_with_unknown_inputs_is_refused(tmp_path):
    raw = _raw()
    raw["inputs"] = [i for i in raw["inputs"] if i["name"] != "mask"]
    with pytest.raises(ModelCardError, match="lists unknown inputs"):
        ModelCard.load(_write(tmp_path, raw))


@pytest.mark.parametrize("with_boxes", [False, True])
def test_dummy_inputs_follow_the_input_layout(with_boxes):
    cfg = PreprocessConfig(global_size=64, local_size=32)
    names = input_names(with_boxes)
    x = dummy_inputs(cfg, names, batch=2, n=3, seed=7)
    assert tuple(x) == names
    assert x["global"].shape == (2, 3, 64, 64) and x["local"].shape == (2, 3, 3, 32, 32)
    assert np.all(x["mask"] == 1) and x["mask"].shape == (2, 3)
    assert all(a.dtype == np.float32 for a in x.values())
    if with_boxes:
        boxes = x["boxes"]
        assert boxes.shape == (2, 3, 4)
        assert np.all(boxes >= 0) and np.all(boxes <= 1)
        assert np.all(boxes[..., 2:] > boxes[..., :2])
    # Seeded: the same seed gives the same arrays, another seed others.
    again = dummy_inputs(cfg, names, batch=2, n=3, seed=7)
    assert all(np.array_equal(x[n], again[n]) for n in names)
    assert not np.array_equal(x["global"], dummy_inputs(cfg, names, 2, 3, seed=8)["global"])


def test_the_cards_dummy_inputs_are_the_paper_case_for_its_model():
    card = ModelCard.load(SHIPPED)
    x = card.dummy_inputs()
    assert tuple(x) == card.input_names
    assert x["global"].shape == (1, 3, 112, 112) and x["local"].shape == (1, 5, 3, 56, 56)


def test_input_specs_match_the_dummy_inputs():
    cfg = PreprocessConfig()
    for with_boxes in (False, True):
        specs = input_specs(cfg, input_names(with_boxes))
        x = dummy_inputs(cfg, input_names(with_boxes), batch=1, n=5)
        for spec in specs:
            assert isinstance(spec, TensorSpec)
            concrete = tuple({"batch": 1, "candidates": 5}.get(d, d) for d in spec.shape)
            assert x[spec.name].shape == concrete
    assert input_specs(cfg, input_names(True))[3].to_dict() == _raw()["inputs"][3]
