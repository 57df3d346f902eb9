"""Where a ``/rank`` spends the server's CPU, by stage, under closed-loop load.

    python -m service.profile [--concurrency 8] [--seconds 20] [--json profile.json]

A server on the given weights (a free loopback port, or ``--url`` with ``--pid``) answers
``/rank`` from ``--concurrency`` senders while py-spy (the ``dev`` extra) samples every
Python thread of it, ``--rate`` times a second, without pausing it. Each Python thread's CPU
over the window (``/proc``) is split over the stages by that thread's own samples (those
waiting on a lock or a poll dropped), a sample going to the stage of its innermost frame
that one of ``STAGES`` knows: time in OpenCV, numpy or a runtime counts for the Python
function that called it. The inference runtimes also compute on threads of their own that
Python never sees (OpenVINO's and onnxruntime's pools): their CPU is reported as
``inference (runtime threads)``. Per request: the window's CPU over the requests answered
in it.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

from service import bench
from service.config import REPO_WEIGHTS

# (stage, path fragments of a frame's file, function names or None for any), innermost
# frame first: the first rule that matches a frame, from the leaf up, names the sample.
STAGES: list[tuple[str, tuple[str, ...], tuple[str, ...] | None]] = [
    (
        "inference (calling thread)",
        ("service/runtime/backends.py", "openvino", "onnxruntime"),
        None,
    ),
    ("normalize", ("service/runtime/preprocess.py",), ("normalize", "normalize_into", "to_planes")),
    ("crops and resize", ("service/runtime/preprocess.py",), None),
    ("decode", ("service/runtime/imageio.py", "service/runtime/decode.py"), None),
    ("lanes and batching", ("service/runtime/lanes.py", "service/runtime/batching.py"), None),
    ("answer JSON", ("service/http/api/answers.py", "json/encoder.py"), None),
    (
        "multipart and JSON parsing",
        ("service/http/requests.py", "multipart", "json/decoder.py"),
        None,
    ),
    (
        "ranking glue",
        ("service/core/ranking.py", "service/core/picking.py", "service/runtime/ranker.py"),
        None,
    ),
    (
        "HTTP, routing, middleware",
        ("uvicorn", "httptools", "starlette", "fastapi", "service/http/middleware.py", "pydantic"),
        None,
    ),
    ("metrics and logs", ("prometheus_client", "service/http/metrics.py", "logging"), None),
]
OTHER = "other Python"
RUNTIME = "inference (runtime threads)"


def _frame(text: str) -> tuple[str, str]:
    """(function, file) of one py-spy raw frame, ``function (file:line)``."""
    func, _, rest = text.partition(" (")
    return func.strip(), rest.rsplit(":", 1)[0]


def stage_of(stack: list[tuple[str, str]]) -> str:
    """The stage of a sample, its frames root first."""
    for func, path in reversed(stack):
        for stage, paths, funcs in STAGES:
            if any(p in path for p in paths) and (funcs is None or func in funcs):
                return stage
    return OTHER


WAITS = ("wait", "acquire", "_await_turn", "select", "poll", "_wait_for_tstate_lock")


def parse_raw(text: str) -> dict[int, Counter]:
    """{thread id: {stage: samples}} of py-spy's ``--format raw --threads`` output
    (``thread (tid): name;frame;... count``); samples waiting on a lock or poll dropped."""
    out: dict[int, Counter] = {}
    for line in text.splitlines():
        stack, _, count = line.rpartition(" ")
        head, _, rest = stack.partition(";")
        if not head.startswith("thread (") or not count.isdigit():
            continue
        tid = int(head[len("thread (") :].split(")", 1)[0])
        frames = [_frame(f) for f in rest.split(";") if f and not f.startswith("process ")]
        if not frames or frames[-1][0] in WAITS:
            continue
        out.setdefault(tid, Counter())[stage_of(frames)] += int(count)
    return out


def thread_cpu_s(pid: int) -> dict[int, float]:
    """{thread id: CPU seconds} of every thread of ``pid``."""
    out = {}
    for task in Path(f"/proc/{pid}/task").iterdir():
        cpu = bench.process_cpu_s(pid, int(task.name))
        if cpu is not None:
            out[int(task.name)] = cpu
    return out


def by_stage(samples: dict[int, Counter], cpu: dict[int, float], requests: int) -> dict:
    """{stage: {"ms_per_request", "share"}}: each sampled thread's CPU (``cpu``, seconds in
    the window, every thread of the process) split by its samples; the CPU of threads never
    sampled is the runtimes'."""
    n = max(requests, 1)
    ms: dict[str, float] = {}
    for tid, seconds in cpu.items():
        counts = samples.get(tid)
        if not counts:
            ms[RUNTIME] = ms.get(RUNTIME, 0.0) + seconds * 1e3 / n
            continue
        total = sum(counts.values())
        for stage, k in counts.items():
            ms[stage] = ms.get(stage, 0.0) + seconds * k / total * 1e3 / n
    grand = sum(ms.values()) or 1.0
    ordered = sorted(ms.items(), key=lambda kv: -kv[1])
    return {k: {"ms_per_request": round(v, 3), "share": round(v / grand, 4)} for k, v in ordered}


def drive(
    url: str, clusters: list[dict], concurrency: int, stop: threading.Event, counts: list[int]
) -> None:
    """``/rank`` from ``concurrency`` senders until ``stop``, counted in ``counts``
    ([answered, errors]) as they come."""
    load = bench.Load(url, clusters, "rank")
    lock = threading.Lock()

    def loop(seed: int) -> None:
        k = seed * 7919
        with load.client() as client:
            while not stop.is_set():
                r = load.rank(client, k)
                k += 1
                with lock:
                    counts[0 if r.status_code == 200 else 1] += 1

    bench.run_threads(loop, concurrency)


def profile(
    url: str,
    pid: int,
    clusters: list[dict],
    concurrency: int,
    seconds: float,
    rate: float,
    py_spy: str,
    raw_out: Path | None = None,
) -> dict:
    bench.run_closed(bench.Load(url, clusters, "rank"), 1, 20)  # warm-up, not counted
    stop = threading.Event()
    counts = [0, 0]
    sender = threading.Thread(target=drive, args=(url, clusters, concurrency, stop, counts))
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "raw.txt"
        sender.start()
        time.sleep(0.5)  # the senders are connected and the lanes busy
        cpu0, before = thread_cpu_s(pid), list(counts)
        cmd = [py_spy, "record", "--pid", str(pid), "--format", "raw", "--threads"]
        cmd += ["--nonblocking", "--rate", str(int(rate)), "--duration", str(int(seconds))]
        t0 = time.perf_counter()
        done = subprocess.run([*cmd, "-o", str(raw)], capture_output=True, text=True, check=False)
        elapsed = time.perf_counter() - t0
        cpu1, after = thread_cpu_s(pid), list(counts)
        stop.set()
        sender.join()
        if done.returncode != 0 or not raw.is_file():
            raise SystemExit(f"py-spy failed ({done.returncode}): {done.stderr.strip()[-400:]}")
        samples = parse_raw(raw.read_text())
        if raw_out:
            shutil.copy(raw, raw_out)
    requests = max(1, after[0] - before[0])  # answered within the window
    errors = after[1] - before[1]
    cpu = {tid: cpu1[tid] - cpu0.get(tid, 0.0) for tid in cpu1}
    return {
        "concurrency": concurrency,
        "seconds": round(elapsed, 2),
        "requests": requests,
        "errors": errors,
        "requests_per_s": round(requests / elapsed, 1),
        "server_cpu_ms_per_request": round(sum(cpu.values()) * 1e3 / requests, 3),
        "samples": sum(sum(c.values()) for c in samples.values()),
        "rate_hz": rate,
        "stages": by_stage(samples, cpu, requests),
    }


def format_table(rep: dict) -> str:
    lines = [
        f"/rank at concurrency {rep['concurrency']}: {rep['requests_per_s']} requests/s, "
        f"server CPU {rep['server_cpu_ms_per_request']} ms per request "
        f"({rep['samples']} samples at {rep['rate_hz']:g} Hz over {rep['seconds']} s)",
        "",
        "| stage | CPU ms per request | share |",
        "| --- | --- | --- |",
    ]
    for stage, row in rep["stages"].items():
        lines.append(f"| {stage} | {row['ms_per_request']:.3f} | {row['share']:.1%} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--weights", type=Path, default=REPO_WEIGHTS)
    ap.add_argument("--url", default=None, help="a server already running (needs --pid)")
    ap.add_argument("--pid", type=int, default=None, help="that server's process id")
    ap.add_argument("--concurrency", type=int, default=8)
    ap.add_argument("--seconds", type=float, default=20.0, help="sampled window")
    ap.add_argument("--rate", type=float, default=200.0, help="samples per second per thread")
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument(
        "--raw", type=Path, default=None, help="keep py-spy's samples (flamegraph input)"
    )
    args = ap.parse_args(argv)
    py_spy = shutil.which("py-spy") or str(Path(sys.executable).parent / "py-spy")
    if not Path(py_spy).is_file():
        raise SystemExit("py-spy is not installed: pip install -e '.[dev]'")
    if args.url and not args.pid:
        raise SystemExit("--url needs --pid, the server's process id")
    with contextlib.ExitStack() as stack:
        tmp = Path(stack.enter_context(tempfile.TemporaryDirectory()))
        clusters = bench.load_clusters(bench.make_clusters(tmp / "clusters", 12))
        if args.url:
            url, pid = args.url, args.pid
        else:
            url, proc, _ = stack.enter_context(bench.local_server(args.weights, "sqlite", tmp))
            pid = proc.pid
        rep = profile(
            url, pid, clusters, args.concurrency, args.seconds, args.rate, py_spy, args.raw
        )
    print(format_table(rep))
    if args.json:
        args.json.write_text(json.dumps(rep, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
