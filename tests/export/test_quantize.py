"""OpenVINO int8 (NNCF) of the shipped model: it scores like fp32, ``export.quantize``
records it in the card through ``ModelCard`` with its gate, and ``auto`` considers it only
when that gate passed. Every file is written to a temporary copy of weights/."""

from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from export.dataset import load_states
from export.quantize import calibration_inputs, main, quantize_openvino
from service.config import REPO_WEIGHTS
from service.runtime import selection
from service.runtime.backends import BackendError
from service.runtime.card import ModelCard, PrecisionGate, file_sha256
from service.runtime.selection import (
    OPENVINO_INT8,
    auto_backend,
    auto_candidates,
    load_backend,
    openvino_int8_path,
)

pytest.importorskip("openvino")
pytest.importorskip("nncf")

CALIBRATION = 16  # of the tiny dataset's 23 states


@pytest.fixture(scope="module")
def weights(tmp_path_factory) -> Path:
    """A copy of the shipped fp32 ONNX model and its card."""
    out = tmp_path_factory.mktemp("weights")
    for name in ("glseqnet.onnx", "model.json"):
        shutil.copy(REPO_WEIGHTS / name, out / name)
    return out


@pytest.fixture(scope="module")
def quantized(weights, tiny_dataset) -> Path:
    """``weights`` after ``python -m export.quantize --runtime openvino --card``."""
    main(
        [
            "--model", str(weights / "glseqnet.onnx"),
            "--data", str(tiny_dataset),
            "--calibration", str(CALIBRATION),
            "--runtime", "openvino",
            "--card",
            "--runs", "3",
            "--threads", "1",
        ]
    )  # fmt: skip
    return weights


def test_openvino_int8_ir_scores_like_fp32(tmp_path, tiny_dataset):
    card = ModelCard.load(REPO_WEIGHTS / "model.json")
    inputs = calibration_inputs(tiny_dataset, card.preprocess, card.needs_boxes, CALIBRATION)
    onnx = tmp_path / "glseqnet.onnx"
    shutil.copy(REPO_WEIGHTS / "glseqnet.onnx", onnx)
    quantize_openvino(onnx, openvino_int8_path(onnx), inputs)
    assert openvino_int8_path(onnx).with_suffix(".bin").is_file()
    int8, fp32 = load_backend(OPENVINO_INT8, onnx, 1), load_backend("onnxruntime", onnx, 1)
    assert int8.name == OPENVINO_INT8
    x = card.dummy_inputs(2, 6, seed=4)
    x["mask"][1, 4:] = 0  # two padded slots
    got, want = int8.run(x), fp32.run(x)
    assert got.shape == want.shape == (2, 6) and got.dtype == np.float32
    np.testing.assert_array_equal(got[1, 4:], want[1, 4:])  # padded: the pad score
    real = x["mask"] > 0
    assert np.abs(got - want)[real].max() < 0.25 * np.abs(want[real]).max()


def test_quantize_records_the_ir_its_calibration_and_its_gate_in_the_card(quantized, tiny_dataset):
    card = ModelCard.load(quantized / "model.json")
    shipped = ModelCard.load(REPO_WEIGHTS / "model.json")
    assert card.artifacts.openvino_int8 == "glseqnet-int8.xml"
    for name in ("glseqnet-int8.xml", "glseqnet-int8.bin"):
        assert card.sha256[name] == file_sha256(quantized / name)
    assert card.openvino_quantization is not None
    assert card.openvino_quantization.states == CALIBRATION
    assert card.openvino_quantization.method and "nncf" in card.openvino_quantization.method
    gate = card.gate(OPENVINO_INT8)
    assert gate is not None and gate.installed
    assert gate.states == len(load_states(tiny_dataset))
    assert (
        0.0 <= (gate.top1_agreement or 0.0) <= 1.0
        and gate.rule == shipped.gate("onnxruntime-int8").rule
    )
    # What was there before is kept: the onnxruntime int8 model, its calibration and the
    # other gates (the shipped card's own openvino-int8 gate is the one rewritten).
    assert card.quantization == shipped.quantization
    for kind, old in shipped.precision_gates.items():
        if kind != OPENVINO_INT8:
            assert card.gate(kind) == old
    # The card reads back as it was written.
    text = json.loads((quantized / "model.json").read_text())
    assert ModelCard.from_dict(text).to_dict() == text


def test_a_card_without_openvino_int8_writes_none_of_its_keys():
    shipped = ModelCard.load(REPO_WEIGHTS / "model.json")
    card = dataclasses.replace(
        shipped,
        artifacts=dataclasses.replace(shipped.artifacts, openvino_int8=None),
        openvino_quantization=None,
    )
    d = card.to_dict()
    assert "openvino_quantization" not in d and "openvino_int8" not in d["artifacts"]
    assert ModelCard.from_dict(d) == card


REAL_OK = {"clusters": 35, "first_picks_changed": 0, "pairs_flipped": 0, "passed": True}


def serving(gate: PrecisionGate, passed: bool = True) -> PrecisionGate:
    """``gate`` passed (or not) on synthetic states and on real clusters alike."""
    return dataclasses.replace(gate, passed=passed, real=REAL_OK if passed else None)


def test_auto_considers_openvino_int8_only_when_its_gate_passed(quantized):
    card = ModelCard.load(quantized / "model.json")
    onnx = quantized / "glseqnet.onnx"
    gates = card.precision_gates
    for passed in (False, True):
        gate = serving(gates[OPENVINO_INT8], passed)
        trial = dataclasses.replace(card, precision_gates={**gates, OPENVINO_INT8: gate})
        names = [b.name for b in auto_candidates(trial, onnx, 1)]
        assert names[0] == "onnxruntime"  # the reference is always a candidate
        assert (OPENVINO_INT8 in names) is passed
    without = dataclasses.replace(
        card, precision_gates={k: v for k, v in gates.items() if k != OPENVINO_INT8}
    )
    assert OPENVINO_INT8 not in [b.name for b in auto_candidates(without, onnx, 1)]


def test_auto_times_only_when_it_has_a_choice(quantized, monkeypatch):
    """One candidate (no gate passed) is served untimed; two are timed and the faster kept."""
    card = ModelCard.load(quantized / "model.json")
    gates = {k: serving(g, k == OPENVINO_INT8) for k, g in card.precision_gates.items()}
    card = dataclasses.replace(card, precision_gates=gates)  # candidates: fp32 and int8 IR
    onnx = quantized / "glseqnet.onnx"
    timed: list[str] = []

    def fake_median(backend, inputs, runs, warmup):
        timed.append(backend.name)
        return 1.0 if backend.name == OPENVINO_INT8 else 2.0

    monkeypatch.setattr(selection, "median_ms", fake_median)
    assert auto_backend(card, onnx, 1).name == OPENVINO_INT8
    assert sorted(timed) == sorted(["onnxruntime", OPENVINO_INT8])
    timed.clear()
    failed = dataclasses.replace(card.precision_gates[OPENVINO_INT8], passed=False)
    alone = dataclasses.replace(
        card, precision_gates={**card.precision_gates, OPENVINO_INT8: failed}
    )
    assert auto_backend(alone, onnx, 1).name == "onnxruntime" and timed == []


def test_auto_leaves_out_a_gate_passed_on_synthetic_states_only(quantized):
    """A gate that passed on synthetic states but was never measured on real clusters (or
    changed an answer there) is not served: only the fp32 reference is left."""
    card = ModelCard.load(quantized / "model.json")
    changed = {**REAL_OK, "first_picks_changed": 1, "passed": False}
    for real in (None, changed):
        gate = dataclasses.replace(card.precision_gates[OPENVINO_INT8], passed=True, real=real)
        trial = dataclasses.replace(card, precision_gates={OPENVINO_INT8: gate})
        assert [b.name for b in auto_candidates(trial, quantized / "glseqnet.onnx", 1)] == [
            "onnxruntime"
        ]


def test_the_shipped_card_serves_fp32_where_reduced_precision_changed_real_answers():
    """The shipped gates were measured on real clusters (make gates); a backend that changed a
    first pick or flipped an annotated pair there is refused whatever the synthetic figures."""
    card = ModelCard.load(REPO_WEIGHTS / "model.json")
    for kind, gate in card.precision_gates.items():
        if gate.real is not None:
            changed = gate.real["first_picks_changed"] + gate.real["pairs_flipped"]
            assert gate.serves is (changed == 0 and gate.passed), kind


def test_a_passed_gate_without_the_ir_file_is_skipped_by_auto(tmp_path, caplog):
    """Skipped, and the log says why: a backend that fails to load (not installed, no file,
    a compiler that refuses the graph on this CPU) is left out in a line an integrator reads."""
    shutil.copy(REPO_WEIGHTS / "glseqnet.onnx", tmp_path / "glseqnet.onnx")
    card = ModelCard.load(REPO_WEIGHTS / "model.json")
    gate = serving(PrecisionGate(installed=True, passed=True, states=1))
    card = dataclasses.replace(card, precision_gates={OPENVINO_INT8: gate})
    with caplog.at_level("INFO", logger="service.runtime.selection"):
        names = [b.name for b in auto_candidates(card, tmp_path / "glseqnet.onnx", 1)]
    assert names == ["onnxruntime"]
    assert f"auto: {OPENVINO_INT8} left out: no OpenVINO int8 model" in caplog.text
    with pytest.raises(BackendError, match="no OpenVINO int8 model"):
        load_backend(OPENVINO_INT8, tmp_path / "glseqnet.onnx")


@pytest.mark.parametrize("computes_in", ["bf16", "f32"])
def test_auto_leaves_out_bf16_where_the_cpu_computes_it_in_f32(computes_in, monkeypatch):
    """A bf16 gate that passed (on a CPU with native bf16); on a CPU without it OpenVINO
    would run that request in f32, which is neither what the gate measured nor worth timing
    at every start."""
    from service.runtime.backends import OpenVinoBackend

    shipped = ModelCard.load(REPO_WEIGHTS / "model.json")
    gates = {k: serving(g) for k, g in shipped.precision_gates.items()}
    card = dataclasses.replace(shipped, precision_gates=gates)

    def fake(self):  # what this CPU would make of a bf16 request; f32 stays f32
        return computes_in if self.precision == "bf16" else self.precision

    monkeypatch.setattr(OpenVinoBackend, "computes_in", property(fake))
    names = [b.name for b in auto_candidates(card, REPO_WEIGHTS / "glseqnet.onnx", 1)]
    assert ("openvino-bf16" in names) is (computes_in == "bf16")
    assert OPENVINO_INT8 in names  # the int8 IR asks for f32 around its int8 layers
