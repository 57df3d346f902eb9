"""The benchmark runs and reports every field of its schema (never how fast the machine is)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from service.bench import write_plot

ROOT = Path(__file__).resolve().parents[2]


def test_bench_quick_reports_full_schema(tmp_path, repo_env, redis_url):
    out = tmp_path / "bench.json"
    cmd = [sys.executable, "-m", "service.bench", "--quick", "--json", str(out)]
    p = subprocess.run(
        [*cmd, "--store", "sqlite", "--store", redis_url],
        cwd=ROOT,
        env=repo_env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert p.returncode == 0, p.stderr[-2000:]
    rep = json.loads(out.read_text())
    assert rep["model"]["onnxruntime"]["p50_ms"] > 0
    assert rep["model"]["onnxruntime"]["floor_ms"] > 0
    assert rep["model"]["onnxruntime-16-fruit"]["p50_ms"] > 0  # a full cluster beside five
    card = json.loads((ROOT / "weights" / "model.json").read_text())["precision_gates"]
    for kind, gate in card.items():  # and each backend auto may serve, at sixteen fruit too
        served = gate["passed"] and (gate.get("real") or {}).get("passed")
        if served and kind in rep["model"] and kind != "openvino-bf16":  # bf16: native only
            assert rep["model"][f"{kind}-16-fruit"]["p50_ms"] > 0, kind
    int8 = card["onnxruntime-int8"]
    assert rep["model"]["onnxruntime-int8"]["gate"] == ("passed" if int8["passed"] else "failed")
    assert rep["model"]["onnxruntime"]["gate"] == "fp32"
    if "openvino-bf16" in rep["model"]:  # its floor is at the precision it computes in
        flags = Path("/proc/cpuinfo").read_text().split()
        native = "avx512_bf16" in flags or "amx_bf16" in flags
        assert rep["model"]["openvino-bf16"]["floor_precision"] == ("bf16" if native else "fp32")
    for kind in ("rank", "harvest", "harvest_image"):
        for level in ("c1", "c2", "c4", "c8", "open"):
            row = rep["http"][kind][level]
            assert row["n"] > 0 and row["p99_ms"] >= row["p50_ms"] > 0
            assert row["errors"] == 0
    assert rep["http"]["rank"]["c4"]["rps"] > 0
    assert set(rep["http"]["rank"]["c1"]["server_timing_p50_ms"]) >= {"decode", "inference"}
    assert rep["cold_start_s"] > 0 and rep["first_request_ms"] > 0
    assert rep["served_backend"] in rep["model"]  # auto chose one of the timed backends
    assert rep["served_lanes"] == 3  # the service's default
    c1 = rep["http"]["rank"]["c1"]
    assert c1["server_cpu_ms_per_request"] > 0 and c1["client_cpu_ms_per_request"] > 0
    assert 0 <= c1["server_loop_cpu_ms_per_request"] <= c1["server_cpu_ms_per_request"]
    assert rep["environment"]["cores"] >= 1 and "onnxruntime" in rep["environment"]["versions"]
    assert out.with_suffix(".png").stat().st_size > 1000
    assert "PASS" in p.stdout or "FAIL" in p.stdout
    # The harvest step with each store from the one run, and /rank (no store) beside it.
    assert list(rep["stores"]) == ["sqlite", "redis"] and rep["store_urls"]["redis"] == redis_url
    for store in ("sqlite", "redis"):
        for kind in ("rank", "harvest", "harvest_image"):
            row = rep["stores"][store][kind]["c1"]
            assert row["errors"] == 0 and row["p99_ms"] >= row["p50_ms"] > 0
    assert "store redis" in p.stdout


def test_bench_without_matplotlib_skips_the_plot_with_a_note(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # the serving install has none
    note = write_plot({"model onnxruntime": [1.0, 2.0]}, tmp_path / "cdf.png")
    assert note == "no plot: matplotlib is not installed (the train extra has it)"
    assert not (tmp_path / "cdf.png").exists()


def test_the_openvino_int8_model_is_timed_when_it_was_built(tmp_path):
    pytest.importorskip("openvino")
    from service.bench import installed_backends

    (tmp_path / "glseqnet.onnx").write_bytes(b"onnx")
    assert "openvino-int8" not in installed_backends(tmp_path)
    (tmp_path / "glseqnet-int8.xml").write_text("<net/>")
    assert installed_backends(tmp_path)["openvino-int8"] == tmp_path / "glseqnet.onnx"


def test_harvest_rows_give_back_each_finished_session(tmp_path, repo_env):
    """A full run opens more sessions than a client may hold: each done one is deleted."""
    from service import bench, loadgen

    clusters = bench.load_clusters(bench.make_clusters(tmp_path / "clusters", 3))
    port = loadgen.free_port()
    env = {"GLSEQ_MAX_SESSIONS_PER_CLIENT": "2", "OMP_NUM_THREADS": "1"}
    proc = loadgen.start_server(port, tmp_path / "s.db", env)
    try:
        load = bench.Load(f"http://127.0.0.1:{port}", clusters, "harvest_image")
        row = bench.run_closed(load, 1, 40)  # about eight sessions, one after another
    finally:
        loadgen.stop_server(proc)
    assert row["errors"] == 0 and len(row["_samples"]) == 40
