"""The README walkthrough, from annotated images to a served model, on clusters the test
builds itself: synthetic clusters exported as COCO with the order as `rank`, imported back,
states rebuilt by inpainting, fine-tuned from the shipped weights, exported and served."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from fastapi.testclient import TestClient

from export.synth import SynthParams, generate
from service.config import Settings
from service.http.app import create_app

ROOT = Path(__file__).resolve().parent.parent


def run(args, env):
    p = subprocess.run(
        [sys.executable, "-m", *args],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert p.returncode == 0, p.stdout[-1500:] + p.stderr[-1500:]
    return p.stdout


def test_annotations_to_served_model(tmp_path, repo_env):
    generate(tmp_path / "greenhouse", clusters=6, seed=303, params=SynthParams(), workers=1)
    generate(tmp_path / "synthetic", clusters=4, seed=304, params=SynthParams(), workers=1)
    coco = tmp_path / "coco" / "annotations.json"
    run(
        [
            "export.dataset",
            "export",
            str(tmp_path / "greenhouse"),
            "--to",
            "coco",
            "--out",
            str(coco),
        ],
        repo_env,
    )
    mine = tmp_path / "mine"
    out = run(
        ["export.dataset", "import", str(coco), "--from", "coco", "--out", str(mine)], repo_env
    )
    assert out.strip().endswith("0 problem(s)")
    assert json.loads(run(["export.dataset", "states", str(mine)], repo_env))["clusters_built"] == 6
    run_dir = tmp_path / "run"
    run(
        [
            "export.train",
            "--init",
            str(ROOT / "weights" / "glseqnet.pt"),
            "--data",
            str(mine),
            str(tmp_path / "synthetic"),
            "--data-weight",
            "2",
            "1",
            "--val-fraction",
            "0.34",
            "--out",
            str(run_dir),
            "--epochs",
            "1",
            "--max-steps",
            "3",
            "--batch-size",
            "4",
            "--threads",
            "1",
            "--quiet",
        ],
        repo_env,
    )
    summary = json.loads((run_dir / "summary.json").read_text())
    assert 0.0 <= summary["init_top1"] <= 1.0  # the shipped weights, before fine-tuning
    metrics = json.loads((run_dir / "metrics.json").read_text())
    held = metrics["val_data"]["held_out_clusters"]
    assert held and metrics["train_data"][0]["weight"] == 2.0
    assert metrics["history"][0]["val"]["n"] > 0
    weights = tmp_path / "weights"
    run(
        [
            "export.export",
            "--checkpoint",
            str(run_dir / "best.pt"),
            "--out",
            str(weights),
            "--data",
            str(mine),
        ],
        repo_env,
    )
    st = json.loads((mine / "c00000" / "annotations.json").read_text())["states"][0]
    jpeg = (mine / "c00000" / st["image"]).read_bytes()
    fruits = [{"id": f["id"], "box": f["box"]} for f in st["fruits"]]
    settings = Settings(model_path=weights / "glseqnet.onnx", session_db=":memory:")
    with TestClient(create_app(settings)) as client:
        r = client.post(
            "/rank",
            files={"image": ("c.jpg", jpeg, "image/jpeg")},
            data={"fruits": json.dumps(fruits)},
        )
    assert r.status_code == 200
    assert sorted(r.json()["order"]) == sorted(f["id"] for f in fruits)
