"""``python -m export.gates``: gating exported weights again on the machine that serves them.

A small untrained model exported by ``export.export.export_all`` into a temporary folder
(parity, int8 calibration, gates on the tiny dataset), then its card edited the way a card
exported on another CPU reads."""

from __future__ import annotations

import dataclasses
import json
import shutil

import pytest
import torch

from export import gates
from export.export import export_all
from export.training.checkpoint import save_checkpoint
from export.training.model import GLSeqNet, GLSeqNetConfig
from service.runtime.card import ModelCard, PrecisionGate
from service.runtime.preprocess import PreprocessConfig

PCFG = PreprocessConfig(global_size=56, local_size=28)
CFG = GLSeqNetConfig(widths=(8, 8, 8, 16, 16), head_hidden=16)
INT8 = "onnxruntime-int8"


@pytest.fixture(scope="module")
def exported(tmp_path_factory, tiny_dataset):
    torch.manual_seed(0)
    out = tmp_path_factory.mktemp("regate")
    meta = {"train_data": {"path": str(tiny_dataset)}}
    save_checkpoint(out / "untrained.pt", GLSeqNet(CFG).eval(), PCFG, meta)
    export_all(out / "untrained.pt", out / "weights", data=tiny_dataset)
    return out / "weights"


@pytest.fixture
def weights(exported, tmp_path):
    copy = tmp_path / "weights"
    shutil.copytree(exported, copy)
    return copy


def _edit_gates(weights, **gates_by_kind) -> None:
    card = ModelCard.load(weights / "model.json")
    gates_by_kind = {k.replace("_", "-"): v for k, v in gates_by_kind.items()}
    merged = {**card.precision_gates, **gates_by_kind}
    merged = {k: v for k, v in merged.items() if v is not None}
    dataclasses.replace(card, precision_gates=merged).save(weights / "model.json")


def test_a_gate_not_run_at_export_is_measured_and_recorded(weights, tiny_dataset, capsys):
    exported = ModelCard.load(weights / "model.json").gate(INT8)
    assert exported is not None and exported.states
    reason = "this CPU runs it in f32"
    _edit_gates(
        weights, onnxruntime_int8=PrecisionGate(installed=True, passed=False, reason=reason)
    )
    gates.main(["--weights", str(weights), "--data", str(tiny_dataset), "--kind", INT8])
    line = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert line["gate"] == INT8 and line["result"] == "measured"
    again = ModelCard.load(weights / "model.json").gate(INT8)
    assert again is not None and again.reason is None
    # The same states, models and rule as the export's own gate: the same verdict and figures.
    assert (again.passed, again.states, again.top1_agreement) == (
        exported.passed,
        exported.states,
        exported.top1_agreement,
    )


def test_a_machine_that_cannot_measure_keeps_the_measured_gate(weights, tiny_dataset, monkeypatch):
    measured = PrecisionGate(
        installed=True, passed=True, states=99, top1_agreement=1.0, top1=0.5, pmr=0.5
    )
    _edit_gates(weights, onnxruntime_int8=measured)
    monkeypatch.setattr(gates, "_not_reduced", lambda kind, backend: "no such unit here")
    card, what = gates.regate(weights, tiny_dataset, [INT8])
    assert what == {INT8: "kept"}
    assert ModelCard.load(weights / "model.json").gate(INT8) == measured == card.gate(INT8)


def test_refuses_weights_that_are_not_the_cards(weights, tiny_dataset, capsys):
    before = (weights / "model.json").read_text()
    with open(weights / "glseqnet.onnx", "ab") as f:
        f.write(b"\0")
    with pytest.raises(SystemExit):
        gates.main(["--weights", str(weights), "--data", str(tiny_dataset)])
    assert "sha256 differs" in capsys.readouterr().err
    assert (weights / "model.json").read_text() == before
