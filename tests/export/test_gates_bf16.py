"""A bf16 gate is never passed on fp32 arithmetic: on a CPU without native bf16, OpenVINO
runs a bf16 request in f32, and the gate says so instead of measuring it."""

from __future__ import annotations

import pytest

from export.gates import _not_reduced
from service.config import REPO_WEIGHTS


class Fake:
    def __init__(self, computes_in: str):
        self.computes_in = computes_in


def test_a_bf16_request_computed_in_f32_is_not_gated():
    reason = _not_reduced("openvino-bf16", Fake("f32"))
    assert reason is not None and "no AVX512-BF16 or AMX" in reason
    assert _not_reduced("openvino-bf16", Fake("bf16")) is None
    assert _not_reduced("onnxruntime-int8", object()) is None  # no such property: measured


def test_openvino_says_what_it_computes_in_as_torch_sees_the_cpu():
    pytest.importorskip("openvino")
    from export.train import bf16_supported
    from service.runtime.backends import OpenVinoBackend

    b = OpenVinoBackend(REPO_WEIGHTS / "glseqnet.onnx", "bf16")
    assert b.computes_in == ("bf16" if bf16_supported() else "f32")
    assert OpenVinoBackend(REPO_WEIGHTS / "glseqnet.onnx", "f32").computes_in == "f32"
