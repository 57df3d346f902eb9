"""The onnxruntime int8 model: what it quantizes (the convolutions but the two stems, as its
card says), and its calibration on real clusters with the check on photos left out of it
(``export.quantize --calibration-real --real-holdout``). The tests that read photos use
``../shared/real`` beside the repository and skip where it is absent."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import onnx
import pytest
from onnx import numpy_helper
from onnx.onnx_pb import TensorProto

from export.data.realdata import load_clusters
from export.quantize import (
    ONNXRUNTIME_METHOD,
    calibration_inputs,
    main,
    quantize,
    stem_convolutions,
)
from service.config import REPO_WEIGHTS
from service.runtime.card import ModelCard

ROOT = Path(__file__).resolve().parents[2]
REAL = ROOT.parent / "shared" / "real"
# The phone-camera and field clusters: four clusters in four photos, 9 annotated pairs.
FILES = [ROOT / "annotations" / "camera.json", ROOT / "annotations" / "field_farm1.json"]
CALIBRATION = 8  # of the tiny dataset's 23 states
INT8 = TensorProto.INT8

needs_real = pytest.mark.skipif(
    not (REAL / "camera").is_dir() or not (REAL / "field_farm1").is_dir(),
    reason=f"{REAL} has no camera/ or field_farm1/: the real photos are not here",
)


def int8_weighted(path: Path) -> dict[str, set[str]]:
    """{operator type: names of the nodes whose weights are int8}: those fed by a
    DequantizeLinear of a constant (an initializer)."""
    graph = onnx.load(str(path)).graph
    constants = {i.name for i in graph.initializer}
    weights = {
        o
        for n in graph.node
        if n.op_type == "DequantizeLinear" and n.input[0] in constants
        for o in n.output
    }
    out: dict[str, set[str]] = {}
    for n in graph.node:
        if n.op_type != "DequantizeLinear" and any(i in weights for i in n.input):
            out.setdefault(n.op_type, set()).add(n.name)
    return out


def check_convolutions_but_stems(fp32: Path, int8: Path) -> None:
    convs = {n.name for n in onnx.load(str(fp32)).graph.node if n.op_type == "Conv"}
    stems = set(stem_convolutions(fp32))
    assert len(stems) == 2  # the global and the local backbone's
    ops = int8_weighted(int8)
    assert set(ops) == {"Conv"}  # no matmul of the attention or the head in int8
    assert ops["Conv"] == convs - stems
    # 7-bit weights: uint8 activations times them, summed in pairs, fit 16 bits on a CPU
    # without VNNI (2 x 255 x 64 < 32768)
    graph = onnx.load(str(int8)).graph
    weights = [numpy_helper.to_array(i) for i in graph.initializer if i.data_type == INT8]
    assert weights and max(int(np.abs(w.astype(np.int32)).max()) for w in weights) <= 64


def test_quantize_leaves_all_but_the_convolutions_and_the_stems_in_fp32(tmp_path, tiny_dataset):
    onnx_path = tmp_path / "glseqnet.onnx"
    shutil.copy(REPO_WEIGHTS / "glseqnet.onnx", onnx_path)
    card = ModelCard.load(REPO_WEIGHTS / "model.json")
    inputs = calibration_inputs(tiny_dataset, card.preprocess, card.needs_boxes, CALIBRATION)
    quantize(onnx_path, tmp_path / "glseqnet-int8.onnx", inputs)
    check_convolutions_but_stems(onnx_path, tmp_path / "glseqnet-int8.onnx")


def test_the_shipped_int8_model_is_what_its_card_says():
    card = ModelCard.load(REPO_WEIGHTS / "model.json")
    assert card.artifacts.onnx_int8 is not None and card.quantization is not None
    assert card.quantization.method == ONNXRUNTIME_METHOD
    check_convolutions_but_stems(
        REPO_WEIGHTS / "glseqnet.onnx", REPO_WEIGHTS / card.artifacts.onnx_int8
    )


@needs_real
def test_real_holdout_counts_changes_on_photos_the_calibration_left_out(
    tmp_path, tiny_dataset, capsys
):
    for name in ("glseqnet.onnx", "model.json"):
        shutil.copy(REPO_WEIGHTS / name, tmp_path / name)
    clusters = [c for f in FILES for c in load_clusters(f)]
    pairs = sum(len({*c.before, *c.ripe_before, *c.free_pairs}) for c in clusters)
    main(
        [
            "--model", str(tmp_path / "glseqnet.onnx"),
            "--data", str(tiny_dataset),
            "--calibration", str(CALIBRATION),
            "--calibration-real", *map(str, FILES),
            "--real-holdout", "2",
            "--card", "--runs", "2", "--threads", "1",
        ]
    )  # fmt: skip
    said = capsys.readouterr().out
    assert f"on {len(clusters)} real clusters, each in a fold left out of calibration" in said
    q = ModelCard.load(tmp_path / "model.json").quantization
    assert q is not None
    assert q.states == CALIBRATION + len(clusters)  # the real views were calibrated on too
    assert q.real_clusters == tuple(map(str, FILES))
    held = q.held_out
    assert held is not None
    assert (held["folds"], held["clusters"], held["pairs"]) == (2, len(clusters), pairs)
    assert 0 <= held["first_picks_changed"] <= len(clusters)
    assert 0 <= held["pairs_flipped"] <= pairs


def test_real_holdout_needs_as_many_clusters_as_folds(tmp_path, tiny_dataset):
    for name in ("glseqnet.onnx", "model.json"):
        shutil.copy(REPO_WEIGHTS / name, tmp_path / name)
    with pytest.raises(SystemExit) as err:
        main(
            [
                "--model", str(tmp_path / "glseqnet.onnx"),
                "--data", str(tiny_dataset),
                "--real-holdout", "2",
            ]
        )  # fmt: skip
    assert err.value.code == 2
