"""Export: artifacts, model card, a TorchScript file that needs no repo, dynamic ONNX, parity."""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from export.export import export_all
from export.gates import ParityError, parity_check
from export.training.model import GLSeqNet
from service.config import REPO_WEIGHTS
from service.runtime.card import ModelCard, files_version
from service.runtime.preprocess import PreprocessConfig


def _card(weights) -> dict:
    return json.loads((weights / "model.json").read_text())


def test_export_writes_torchscript_onnx_and_model_card(exported_weights):
    for name in ("glseqnet.ts", "glseqnet.onnx", "glseqnet.pt", "model.json"):
        assert (exported_weights / name).is_file(), name
        assert (exported_weights / name).stat().st_size > 0, name


def test_model_card_describes_preprocess_inputs_and_digests(exported_weights):
    card = _card(exported_weights)
    assert card["preprocess"]["global_size"] == 112
    assert card["preprocess"]["local_size"] == 56
    assert ModelCard.load(exported_weights / "model.json").preprocess == PreprocessConfig()
    assert [i["name"] for i in card["inputs"]] == ["global", "local", "mask"]
    assert [o["name"] for o in card["outputs"]] == ["scores"]
    assert card["parity"]["passed"] is True
    assert card["parity"]["cases"] > 5  # random cases plus the dataset's real states
    files = {"glseqnet.ts", "glseqnet.onnx", "glseqnet.pt", "glseqnet-int8.onnx"}
    assert set(card["sha256"]) == files
    for name, digest in card["sha256"].items():
        assert hashlib.sha256((exported_weights / name).read_bytes()).hexdigest() == digest
    assert card["artifacts"] == {
        "onnx": "glseqnet.onnx",
        "torchscript": "glseqnet.ts",
        "checkpoint": "glseqnet.pt",
        "onnx_int8": "glseqnet-int8.onnx",
    }
    # The int8 model was calibrated and then held to the same gate as every reduced precision.
    assert card["quantization"]["states"] > 0
    gate = card["precision_gates"]["onnxruntime-int8"]
    assert gate["installed"] and gate["states"] > 0 and 0.0 <= gate["top1_agreement"] <= 1.0
    day, _, digest = card["version"].partition("+")
    assert card["version"] == files_version(card["sha256"], dt.date(*map(int, day.split("."))))
    assert len(digest) == 8


def test_export_without_int8_leaves_the_int8_model_to_quantize(tiny_run, tiny_dataset, tmp_path):
    """make weights calibrates the onnxruntime int8 model once, in export.quantize (on the real
    clusters too): the export before it makes none and gates none."""
    card = export_all(tiny_run / "best.pt", tmp_path, data=tiny_dataset, int8=False)
    assert not (tmp_path / "glseqnet-int8.onnx").exists()
    assert card.artifacts.onnx_int8 is None and card.quantization is None
    assert "onnxruntime-int8" not in card.precision_gates
    assert "openvino-bf16" in card.precision_gates
    assert set(card.sha256) == {"glseqnet.ts", "glseqnet.onnx", "glseqnet.pt"}


def test_a_fresh_card_has_the_keys_of_the_shipped_one(exported_weights):
    """The service, the tests and the robots' tooling read model.json by key."""
    card, shipped = _card(exported_weights), _card(REPO_WEIGHTS)
    # Written by the steps after the export (make weights): export.quantize (--runtime
    # openvino; the real clusters' calibration and its held-out check), export.prior, and
    # each gate's real-cluster check (export.gates --real-clusters).
    later = {"openvino_quantization", "openvino_int8", "harvest", "real_clusters", "held_out"}
    assert list(card) == [k for k in shipped if k not in later]
    optional = {"averaged_from", *later}  # averaged_from: where export.average made them
    for section in ("preprocess", "training", "validation", "artifacts", "quantization", "parity"):
        want = [k for k in shipped[section] if k not in optional]
        assert list(card[section]) == want, section
    # The tiny model takes no boxes: its three inputs against the shipped card's first three.
    pairs = [*zip(card["inputs"], shipped["inputs"][:3], strict=True)]
    for new, old in [*pairs, *zip(card["outputs"], shipped["outputs"], strict=True)]:
        assert list(new) == list(old)
    int8 = "onnxruntime-int8"
    want = [k for k in shipped["precision_gates"][int8] if k != "real"]
    assert list(card["precision_gates"][int8]) == want


_TS_SCRIPT = """
import sys

class _NoRepo:  # fail loudly if loading the model reaches for the project's code
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("export", "service"):
            raise ImportError("repo module imported: " + name)
        return None

sys.meta_path.insert(0, _NoRepo())
import torch

m = torch.jit.load(sys.argv[1], map_location="cpu").eval()
with torch.no_grad():
    out = m(torch.randn(1, 3, 112, 112), torch.randn(1, 5, 3, 56, 56), torch.ones(1, 5))
assert not any(k.split(".")[0] in ("export", "service") for k in sys.modules)
print(list(out.shape))
"""


def test_torchscript_loads_without_the_repository(exported_weights, tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["OMP_NUM_THREADS"] = "1"
    proc = subprocess.run(
        [sys.executable, "-c", _TS_SCRIPT, str(exported_weights / "glseqnet.ts")],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip().splitlines()[-1] == "[1, 5]"


def test_onnx_accepts_dynamic_batch_and_candidates(exported_weights):
    import onnxruntime as ort

    sess = ort.InferenceSession(
        str(exported_weights / "glseqnet.onnx"), providers=["CPUExecutionProvider"]
    )
    rng = np.random.default_rng(0)
    g = rng.standard_normal((2, 3, 112, 112)).astype(np.float32)
    loc = rng.standard_normal((2, 7, 3, 56, 56)).astype(np.float32)
    mask = np.ones((2, 7), np.float32)
    mask[1, 5:] = 0
    (scores,) = sess.run(["scores"], {"global": g, "local": loc, "mask": mask})
    assert scores.shape == (2, 7)
    assert np.all(scores[1, 5:] == GLSeqNet.PAD_SCORE)
    assert np.isfinite(scores).all() and np.all(scores[mask > 0] > GLSeqNet.PAD_SCORE)
    # Same answer as the TorchScript artifact.
    ts = torch.jit.load(str(exported_weights / "glseqnet.ts")).eval()
    with torch.no_grad():
        ref = ts(torch.from_numpy(g), torch.from_numpy(loc), torch.from_numpy(mask)).numpy()
    np.testing.assert_allclose(scores, ref, atol=1e-4)


def test_parity_check_raises_when_an_artifact_disagrees(exported_weights):
    torch.manual_seed(12345)
    other = GLSeqNet().eval()
    with pytest.raises(ParityError, match="parity failures"):
        parity_check(
            other,
            PreprocessConfig(),
            exported_weights / "glseqnet.ts",
            exported_weights / "glseqnet.onnx",
            data=None,
        )
