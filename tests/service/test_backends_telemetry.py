"""OpenVINO's usage telemetry stays off in the service unless the environment asks for it."""

from __future__ import annotations

import subprocess
import sys

import pytest

pytest.importorskip("openvino")

PROBE = (
    "import os, threading; from service.runtime.backends import OpenVinoBackend; "
    "OpenVinoBackend('weights/glseqnet.onnx', 'bf16'); "
    "print(os.environ['OPENVINO_TELEMETRY_OPTOUT'], "
    "sorted(t.name for t in threading.enumerate() if 'telemetry' in t.name))"
)


def test_loading_an_openvino_backend_starts_no_telemetry_sender(repo_env):
    env = {k: v for k, v in repo_env.items() if k != "OPENVINO_TELEMETRY_OPTOUT"}
    out = subprocess.run(
        [sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr[-1500:]
    assert out.stdout.strip().splitlines()[-1] == "1 []"
