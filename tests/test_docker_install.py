"""What the Dockerfile installs, proven without a Docker engine: a fresh virtual environment
gets exactly the Dockerfile's requirement (no torch), and the service it runs answers."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import cv2
import httpx
import numpy as np

from tests.live import free_port

ROOT = Path(__file__).resolve().parent.parent


def dockerfile_build_context(dest: Path) -> Path:
    """Copies what the Dockerfile's build stage copies; returns the folder it installs."""
    build = (ROOT / "Dockerfile").read_text().split("\nFROM python:3.11-slim\n")[0]
    assert "pip install --no-cache-dir --prefix=/install ." in build
    for line in re.findall(r"^COPY (?!--from).*$", build, re.M):
        *sources, target = line.split()[1:]
        for src in sources:
            if (ROOT / src).is_dir():
                shutil.copytree(
                    ROOT / src,
                    dest / target,
                    dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns("__pycache__"),
                )
                continue
            out = dest / target / Path(src).name if target.endswith("/") else dest / target
            out.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(ROOT / src, out)
    return dest


def test_serving_install_has_no_torch_and_serves(tmp_path):
    ctx = dockerfile_build_context(tmp_path / "ctx")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    subprocess.run(
        [str(py), "-m", "pip", "install", "-q", str(ctx)], check=True, timeout=900, cwd=tmp_path
    )
    code = (
        "import importlib.util as u, json; print(json.dumps([u.find_spec(m) is not None "
        "for m in ('torch', 'onnx', 'onnxruntime', 'cv2', 'fastapi')]))"
    )
    probe = subprocess.run(
        [str(py), "-c", code], capture_output=True, text=True, check=True, cwd=tmp_path
    )
    assert json.loads(probe.stdout) == [False, False, True, True, True]
    port = free_port()
    env = {
        "PATH": os.environ["PATH"],
        "GLSEQ_MODEL_PATH": str(ROOT / "weights" / "glseqnet.onnx"),
        "GLSEQ_SESSION_DB": str(tmp_path / "s.db"),
        "HOME": str(tmp_path),
    }
    server = subprocess.Popen(
        [str(py), "-m", "service", "--port", str(port), "--log-level", "warning"],
        cwd=tmp_path,
        env=env,
    )
    try:
        url = f"http://127.0.0.1:{port}"
        for _ in range(600):
            try:
                if httpx.get(f"{url}/readyz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            assert server.poll() is None, "server exited"
            time.sleep(0.1)

        img = np.full((200, 240, 3), 90, np.uint8)
        cv2.circle(img, (80, 100), 40, (30, 30, 200), -1)
        cv2.circle(img, (160, 100), 40, (40, 80, 210), -1)
        jpeg = cv2.imencode(".jpg", img)[1].tobytes()
        fruits = [{"id": "a", "box": [40, 60, 120, 140]}, {"id": "b", "box": [120, 60, 200, 140]}]
        r = httpx.post(
            f"{url}/rank",
            files={"image": ("c.jpg", jpeg, "image/jpeg")},
            data={"fruits": json.dumps(fruits)},
            timeout=30,
        )
        assert r.status_code == 200 and sorted(r.json()["order"]) == ["a", "b"]
    finally:
        server.kill()
        server.wait(timeout=10)
