"""OpenVINO reads the caller's arrays in place and reuses its output tensor from run to run:
the scores a caller got must stay its own after the next run."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("openvino")

from service.config import REPO_WEIGHTS
from service.runtime.backends import OnnxRuntimeBackend, OpenVinoBackend
from service.runtime.card import ModelCard


@pytest.mark.parametrize("lane", [False, True], ids=["full", "lane"])
def test_scores_survive_the_next_run_and_match_onnxruntime(lane):
    card = ModelCard.load(REPO_WEIGHTS / "model.json")
    full = OpenVinoBackend(REPO_WEIGHTS / "glseqnet.onnx", "f32", threads=1)
    backend = full.lanes(2)[0] if lane else full
    ref = OnnxRuntimeBackend(REPO_WEIGHTS / "glseqnet.onnx", intra_threads=1)
    a, b = card.dummy_inputs(1, 5, seed=1), card.dummy_inputs(1, 5, seed=2)
    a_copy = {k: v.copy() for k, v in a.items()}
    first = backend.run(a)
    kept = first.copy()
    second = backend.run(b)
    assert np.array_equal(first, kept)  # not overwritten by the second run
    assert not np.allclose(first, second)
    for k, v in a.items():  # the inputs are read, never written
        assert np.array_equal(v, a_copy[k])
    np.testing.assert_allclose(first, ref.run(a), atol=1e-4)
    np.testing.assert_allclose(second, ref.run(b), atol=1e-4)
