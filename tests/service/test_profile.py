"""python -m service.profile: a loaded server's CPU per /rank, by stage."""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter

import pytest

from service.profile import RUNTIME, by_stage, parse_raw, stage_of

RAW = (
    "thread (11): MainThread;run (uvicorn/server.py:87);handle (httptools_impl.py:5) 30\n"
    "thread (12): AnyIO worker thread;rank (service/core/ranking.py:80);"
    "crop_all (service/runtime/preprocess.py:40) 20\n"
    "thread (12): AnyIO worker thread;rank (service/core/ranking.py:80);"
    "decode_bgr (service/runtime/imageio.py:9) 10\n"
    "thread (12): AnyIO worker thread;run (service/runtime/lanes.py:50);"
    "wait (threading.py:320) 99\n"
    "thread (13): AnyIO worker thread;score (service/runtime/ranker.py:9);"
    "run (service/runtime/backends.py:100) 5\n"
)


def test_samples_go_to_the_innermost_stage_and_waits_are_dropped():
    samples = parse_raw(RAW)
    assert samples[11] == Counter({"HTTP, routing, middleware": 30})
    assert samples[12] == Counter({"crops and resize": 20, "decode": 10})  # the wait is gone
    assert samples[13] == Counter({"inference (calling thread)": 5})
    normalize = [
        ("rank", "service/core/ranking.py"),
        ("normalize", "service/runtime/preprocess.py"),
    ]
    assert stage_of(normalize) == "normalize"
    assert stage_of([("f", "elsewhere.py")]) == "other Python"


def test_each_threads_cpu_is_split_by_its_samples_and_unsampled_threads_are_the_runtimes():
    samples = parse_raw(RAW)
    cpu = {11: 0.3, 12: 0.6, 13: 0.1, 99: 1.0}  # 99: a runtime pool thread, never sampled
    rows = by_stage(samples, cpu, requests=100)
    assert rows[RUNTIME]["ms_per_request"] == pytest.approx(10.0)
    assert rows["crops and resize"]["ms_per_request"] == pytest.approx(4.0)
    assert rows["decode"]["ms_per_request"] == pytest.approx(2.0)
    assert rows["HTTP, routing, middleware"]["ms_per_request"] == pytest.approx(3.0)
    assert sum(r["share"] for r in rows.values()) == pytest.approx(1.0, abs=1e-3)
    assert next(iter(rows)) == RUNTIME  # largest first


def test_profile_of_a_live_server_reports_every_request_and_its_cpu(tmp_path, repo_env):
    out = tmp_path / "profile.json"
    cmd = [sys.executable, "-m", "service.profile", "--seconds", "2", "--concurrency", "2"]
    done = subprocess.run(
        [*cmd, "--json", str(out)], env=repo_env, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr[-2000:]
    rep = json.loads(out.read_text())
    assert rep["requests"] > 0 and rep["errors"] == 0
    assert rep["server_cpu_ms_per_request"] > 0
    stages = rep["stages"]
    assert sum(r["share"] for r in stages.values()) == pytest.approx(1.0, abs=1e-2)
    assert {"decode", "crops and resize"} & set(stages)  # the worker threads were sampled
    assert "| stage | CPU ms per request | share |" in done.stdout
