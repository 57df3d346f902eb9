"""The latency benchmark: model only, end to end over HTTP, and cold start.

    python -m service.bench --json bench.json [--quick] [--url http://127.0.0.1:8000] \
        [--store sqlite --store redis://127.0.0.1:6379/0]

Model only: every installed backend at the paper's configuration (one 112x112 global and five
56x56 local images, batch 1), warm-up excluded, then timed runs; beside it the compute floor,
the model's FLOPs over the matrix-multiply rate measured in the same run. End to end: a
server on a free loopback port (or ``--url``), real JPEG clusters from the synthetic
generator, closed loops at concurrency 1, 2, 4, 8 and one open loop at a fixed rate, for
``/rank`` and for a session harvest step with and without a new image. Every row is marked
PASS or FAIL against the paper's 22.6 ms. ``--quick`` runs the same shape with fewer runs.

Session stores: the first ``--store`` (default ``sqlite``) serves every row; each further
one gets a server of its own for the ``/rank`` and harvest rows again, so the report
(``stores``) holds each store's p50 and p99 from one run: the harvest step's cost, and
``/rank``, which touches no store, as the run's own noise.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import importlib.util
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np

from service import loadgen
from service.config import REPO_WEIGHTS
from service.runtime.backends import Backend, OnnxRuntimeBackend
from service.runtime.card import ModelCard
from service.runtime.selection import int8_path, load_backend, not_reduced, openvino_int8_path
from service.runtime.timing import time_backend

HARVEST_KINDS = ("harvest", "harvest_image")
STORE_KINDS = ("rank", *HARVEST_KINDS)  # timed again with each further --store

TARGET_MS = 22.6  # the paper's time per inference on a desktop GPU
ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Plan:
    model_runs: int
    model_warmup: int
    http_requests: int  # per closed-loop level
    open_rate: float  # requests per second
    open_seconds: float
    concurrency: tuple[int, ...] = (1, 2, 4, 8)


FULL = Plan(model_runs=500, model_warmup=50, http_requests=200, open_rate=40, open_seconds=10)
QUICK = Plan(model_runs=120, model_warmup=15, http_requests=24, open_rate=30, open_seconds=2)


def summarize(ms: list[float]) -> dict:
    a = np.asarray(ms, np.float64)
    if a.size == 0:
        return {"n": 0}
    return {
        "n": int(a.size),
        "p50_ms": float(np.percentile(a, 50)),
        "p90_ms": float(np.percentile(a, 90)),
        "p95_ms": float(np.percentile(a, 95)),
        "p99_ms": float(np.percentile(a, 99)),
        "max_ms": float(a.max()),
        "mean_ms": float(a.mean()),
        "sd_ms": float(a.std(ddof=1)) if a.size > 1 else 0.0,
    }


# ---------------------------------------------------------------------------------- model


def installed_backends(weights: Path) -> dict[str, Path]:
    found = {"onnxruntime": weights / "glseqnet.onnx"}
    if importlib.util.find_spec("torch") is not None:
        found["torchscript"] = weights / "glseqnet.ts"
    if int8_path(found["onnxruntime"]).is_file():  # load_backend finds it from the fp32 path
        found["onnxruntime-int8"] = found["onnxruntime"]
    if importlib.util.find_spec("openvino") is not None:
        found["openvino"] = found["openvino-bf16"] = weights / "glseqnet.onnx"
        if openvino_int8_path(found["onnxruntime"]).is_file():  # export.quantize --runtime openvino
            found["openvino-int8"] = found["onnxruntime"]
    return {k: p for k, p in found.items() if p.is_file()}


def matmul_gflops(dtype: str = "fp32", threads: int = 1, n: int = 1024, repeats: int = 10) -> float:
    """Measured dense matrix-multiply rate on this machine with ``threads`` threads, GFLOP/s
    (2 n^3 per product): torch (oneDNN) when installed, else numpy's BLAS; bf16 needs torch."""
    if importlib.util.find_spec("torch") is not None:
        import torch

        torch.set_num_threads(threads)
        kind = torch.bfloat16 if dtype == "bf16" else torch.float32
        ta, tb = torch.randn(n, n).to(kind), torch.randn(n, n).to(kind)
        best = _fastest(lambda: ta @ tb, repeats)
    else:
        rng = np.random.default_rng(0)
        na = rng.standard_normal((n, n), np.float32)
        nb = rng.standard_normal((n, n), np.float32)
        best = _fastest(lambda: na @ nb, repeats)
    return 2 * n**3 / best / 1e9


def _fastest(product: Callable[[], object], repeats: int) -> float:
    """The shortest of ``repeats`` runs of ``product``, seconds, after 3 to warm up."""
    for _ in range(3):
        product()
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        product()
        best = min(best, time.perf_counter() - t0)
    return best


def gate_status(card: ModelCard, backend: str) -> str:
    """What the card says of a reduced-precision backend's gate, which ``auto`` obeys:
    passed, failed (measured), not run (measured nowhere, e.g. bf16 without native bf16) or
    none; ``fp32`` for the full-precision ones, which need none."""
    if not backend.endswith(("bf16", "int8")):
        return "fp32"
    gate = card.gate(backend)
    if gate is None:
        return "none"
    if gate.passed:
        return "passed"
    return "failed" if gate.top1_agreement is not None else "not run"


def add_floor(stats: dict, gmac: float, gflops: float, precision: str) -> None:
    """A model row's compute floor: its MACs at the measured matrix-multiply rate."""
    stats["floor_ms"] = 2 * gmac / gflops * 1e3  # 2 FLOP per MAC
    stats["floor_ratio"] = stats["p50_ms"] / stats["floor_ms"]
    stats["floor_precision"] = precision


def model_stats(
    card: ModelCard, name: str, backend: Backend, samples, gmac: float | None, rates: dict
) -> dict:
    """A model row: the samples' statistics, the card's gate and the compute floor."""
    stats = {**summarize(samples), "gate": gate_status(card, name), "_samples": samples}
    # No int8 floor: the matrix-multiply rate is measured for fp32 and bf16 only. The
    # floor is the precision the backend computes in: OpenVINO runs a bf16 request in f32
    # on a CPU without native bf16, where torch's bf16 matmul rate is an emulation's.
    precision = name.rsplit("-", 1)[-1] if name.endswith(("bf16", "int8")) else "fp32"
    emulated = precision == "bf16" and getattr(backend, "computes_in", "bf16") == "f32"
    computes = "fp32" if emulated else precision
    if gmac and computes in rates:
        add_floor(stats, gmac, rates[computes], computes)
    return stats


def sixteen_fruit_backends(card: ModelCard, backends: Mapping[str, object]) -> list[str]:
    """fp32 onnxruntime, then each timed reduced-precision backend whose gate lets ``auto``
    serve it (``PrecisionGate.serves``)."""
    served = [n for n in backends if (gate := card.gate(n)) is not None and gate.serves]
    return ["onnxruntime", *served]


def bench_model(weights: Path, plan: Plan, threads: int) -> tuple[dict, dict]:
    card = ModelCard.load(weights / "model.json")
    inputs = card.dummy_inputs()  # the paper's: 1 global, 5 local
    gmac = (card.flops_gmac or {}).get("one_global_five_local")
    rates = {"fp32": matmul_gflops("fp32", threads)}
    if importlib.util.find_spec("torch") is not None:
        rates["bf16"] = matmul_gflops("bf16", threads)
    results = {}
    backends: dict[str, Callable[[], Backend]] = {
        name: functools.partial(load_backend, name, path, threads)
        for name, path in installed_backends(weights).items()
    }
    # fp32 onnxruntime whose worker threads sleep between operators (GLSEQ_SPIN=off): what
    # the service's default (spinning during a run only) saves.
    backends["onnxruntime-nospin"] = lambda: OnnxRuntimeBackend(
        weights / "glseqnet.onnx", intra_threads=threads, spin="off"
    )
    big = (card.flops_gmac or {}).get("one_global_sixteen_local")
    made: dict[str, Backend] = {}  # kept for the sixteen-fruit rows: each compiled once
    for name, make in backends.items():
        backend = made[name] = make()
        samples = time_backend(backend, inputs, plan.model_runs, plan.model_warmup)
        results[name] = model_stats(card, name, backend, samples, gmac, rates)
    # The local stream runs once per fruit: fp32 onnxruntime and each backend ``auto`` may
    # serve, at the card's largest recorded fruit count, show what a full cluster costs
    # beside the paper's five.
    for name in sixteen_fruit_backends(card, made):
        backend = made[name]
        if not_reduced(name, backend):  # bf16 computed in f32 here: auto leaves it out
            continue
        samples = time_backend(backend, card.dummy_inputs(n=16), plan.model_runs, plan.model_warmup)
        results[f"{name}-16-fruit"] = model_stats(card, name, backend, samples, big, rates)
    floor = {"gmac": gmac, "gmac_16_fruit": big, "matmul_gflops": rates}
    return results, floor


# ----------------------------------------------------------------------------------- http


def load_clusters(data: Path) -> list[dict]:
    """Every cluster with its states' JPEG bytes and boxes."""
    clusters = []
    for cid in json.loads((data / "dataset.json").read_text())["clusters"]:
        ann = json.loads((data / cid / "annotations.json").read_text())
        states = [
            {
                "jpeg": (data / cid / st["image"]).read_bytes(),
                "fruits": [{"id": f["id"], "box": f["box"]} for f in st["fruits"]],
                "harvested": st["harvested"],
            }
            for st in ann["states"]
        ]
        clusters.append({"id": cid, "states": states})
    return clusters


def make_clusters(out: Path, n: int) -> Path:
    """Synthetic clusters at about 640x480 from the project's own generator."""
    subprocess.run(
        [
            sys.executable,
            "-m",
            "export.synth",
            "--out",
            str(out),
            "--clusters",
            str(n),
            "--seed",
            "777",
            "--size",
            "480",
            "640",
        ],
        check=True,
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
    )
    return out


def parse_server_timing(header: str | None) -> dict[str, float]:
    out = {}
    for part in (header or "").split(","):
        name, _, rest = part.strip().partition(";dur=")
        with contextlib.suppress(ValueError):
            out[name] = float(rest)
    return out


class Load:
    """One kind of request: call(client, k) sends request number k and returns the response."""

    def __init__(self, url: str, clusters: list[dict], kind: str, client: str = "light"):
        self.url = url
        self.clusters = clusters
        self.kind = kind
        self.client_kind = client
        # What a request that got no HTTP answer raises, with this client.
        self.errors: tuple[type[BaseException], ...] = (loadgen.LoadError, OSError)
        if client == "httpx":
            import httpx

            self.errors += (httpx.HTTPError,)

    def client(self):
        """A new connection of the chosen client kind (see ``service.loadgen``)."""
        if self.client_kind == "httpx":
            import httpx

            return httpx.Client(base_url=self.url, timeout=30)
        return loadgen.Client(self.url, timeout=30)

    def rank(self, client, k: int):
        st = self.clusters[k % len(self.clusters)]["states"][0 if k % 3 else -1]
        files = {"image": ("c.jpg", st["jpeg"], "image/jpeg")}
        return client.post("/rank", files=files, data={"fruits": json.dumps(st["fruits"])})


class Worker:
    """A robot loop: /rank requests, or a session harvested step by step (timed steps only)."""

    def __init__(self, load: Load, seed: int):
        self.load = load
        self.k = seed
        self.session = None

    def _open(self, client):
        c = self.load.clusters[self.k % len(self.load.clusters)]
        self.k += 1
        st = c["states"][0]
        r = client.post(
            "/sessions",
            files={"image": ("c.jpg", st["jpeg"], "image/jpeg")},
            data={"fruits": json.dumps(st["fruits"])},
        )
        r.raise_for_status()
        # In step with the cluster's rendered states while every pick was the annotated one;
        # after another pick no rendered image shows the session's fruit, so none is sent.
        self.session = {"cluster": c, "state": r.json(), "in_step": True}

    def next_request(self, client):
        if self.load.kind == "rank":
            self.k += 1
            return lambda: self.load.rank(client, self.k)
        if self.session is None or self.session["state"]["next"] is None:
            if self.session is not None:  # done: its place goes back (a client may hold
                # GLSEQ_MAX_SESSIONS_PER_CLIENT, and a full run opens more than that)
                client.delete(f"/sessions/{self.session['state']['session_id']}")
            self._open(client)
        s = self.session
        state, c = s["state"], s["cluster"]
        fid, step = state["next"], state["step"]
        body = {"fruit_id": fid, "step": step, "outcome": "picked"}
        nxt = step + 1
        s["in_step"] = s["in_step"] and nxt < len(c["states"])
        s["in_step"] = s["in_step"] and c["states"][step]["harvested"] == fid
        use_image = self.load.kind == "harvest_image" and s["in_step"]

        def send():
            if use_image:
                files = {"image": ("n.jpg", c["states"][nxt]["jpeg"], "image/jpeg")}
                data = {**body, "step": str(step), "fruits": json.dumps(c["states"][nxt]["fruits"])}
                r = client.post(f"/sessions/{state['session_id']}/harvest", files=files, data=data)
            else:
                r = client.post(f"/sessions/{state['session_id']}/harvest", json=body)
            if r.status_code == 200:
                s["state"] = r.json()
            return r

        return send


class Tally:
    """Latencies, server stage timings and errors of one run, shared by its sender threads."""

    def __init__(self) -> None:
        self.lat: list[float] = []
        self.stages: list[dict] = []
        self.errors: dict[str, int] = {}
        self.lock = threading.Lock()

    def send(self, send, since: float, errors: tuple) -> None:
        """Sends one request; its latency counts from ``since`` (a perf_counter time); an
        exception in ``errors`` counts as a failed request."""
        try:
            r = send()
            status = r.status_code
        except errors:
            r, status = None, "exception"
        ms = (time.perf_counter() - since) * 1e3
        with self.lock:
            if status == 200:
                self.lat.append(ms)
                self.stages.append(parse_server_timing(r.headers.get("server-timing")))
            else:
                self.errors[str(status)] = self.errors.get(str(status), 0) + 1

    def report(self, wall_s: float, **extra) -> dict:
        return {
            **summarize(self.lat),
            "rps": len(self.lat) / wall_s,
            **extra,
            "errors": sum(self.errors.values()),
            "errors_by_status": self.errors,
            "server_timing_p50_ms": stage_medians(self.stages),
            "_samples": self.lat,
        }


def run_threads(target, n: int) -> None:
    threads = [threading.Thread(target=target, args=(i,)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def run_closed(load: Load, concurrency: int, total: int) -> dict:
    """``concurrency`` senders, each sending its next request when the last one answered."""
    tally = Tally()
    counter = iter(range(total))

    def loop(seed: int):
        worker = Worker(load, seed * 7919)
        with load.client() as client:
            while True:
                with tally.lock:
                    if next(counter, None) is None:
                        return
                send = worker.next_request(client)
                tally.send(send, time.perf_counter(), load.errors)

    t0 = time.perf_counter()
    run_threads(loop, concurrency)
    return tally.report(time.perf_counter() - t0)


def run_open(load: Load, rate: float, seconds: float) -> dict:
    """Requests sent on a fixed schedule; latency counts from the scheduled time."""
    n = max(1, int(rate * seconds))
    tally = Tally()
    pool_size = 16
    # Clients are made (and connected) before the clock starts: a sender's own set-up is not
    # the server's latency.
    clients = [load.client() for _ in range(pool_size)]
    for c in clients:
        c.get("/healthz")
    start = time.perf_counter() + 0.2

    def loop(slot: int):
        worker = Worker(load, slot * 104729)
        for k in range(slot, n, pool_size):
            send = worker.next_request(clients[slot])  # may open a new session: not timed
            due = start + k / rate
            time.sleep(max(0.0, due - time.perf_counter()))
            tally.send(send, due, load.errors)

    run_threads(loop, pool_size)
    for c in clients:
        c.close()
    return tally.report(time.perf_counter() - start, rate=rate)


def stage_medians(stages: list[dict]) -> dict:
    keys = sorted({k for s in stages for k in s})
    return {k: statistics.median(s[k] for s in stages if k in s) for k in keys}


def process_cpu_s(pid: int, thread: int | None = None) -> float | None:
    """User + system CPU seconds of a process and its threads, or of one of its threads
    (Linux /proc), or None."""
    path = f"/proc/{pid}/stat" if thread is None else f"/proc/{pid}/task/{thread}/stat"
    try:
        fields = Path(path).read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return None


def with_cpu(run, server_pid: int | None) -> dict:
    """``run()``'s report plus the CPU each request cost the server, its event-loop thread
    (HTTP parsing, routing, answers; the rest is worker and inference threads) and the load
    generator: with C cores, no loop can go past C / (server + client CPU) requests/s."""

    def server():
        if not server_pid:
            return None, None
        return process_cpu_s(server_pid), process_cpu_s(server_pid, server_pid)

    (s0, l0), c0 = server(), time.process_time()
    row = run()
    n = max(1, len(row["_samples"]) + row["errors"])
    row["client_cpu_ms_per_request"] = (time.process_time() - c0) * 1e3 / n
    s1, l1 = server()
    if s0 is not None and s1 is not None:
        row["server_cpu_ms_per_request"] = (s1 - s0) * 1e3 / n
    if l0 is not None and l1 is not None:
        row["server_loop_cpu_ms_per_request"] = (l1 - l0) * 1e3 / n
    return row


def bench_http(
    url: str,
    clusters: list[dict],
    plan: Plan,
    client: str = "light",
    server_pid=None,
    kinds: tuple[str, ...] = ("rank", *HARVEST_KINDS),
) -> dict:
    out = {}
    for kind in kinds:
        load = Load(url, clusters, kind, client)
        run_closed(load, 1, max(4, plan.http_requests // 8))  # warm-up, not reported
        rows = {
            f"c{c}": with_cpu(
                lambda c=c, load=load: run_closed(load, c, plan.http_requests), server_pid
            )
            for c in plan.concurrency
        }
        rows["open"] = with_cpu(
            lambda load=load: run_open(load, plan.open_rate, plan.open_seconds), server_pid
        )
        out[kind] = rows
    return out


def first_request_ms(url: str, clusters: list[dict], client: str = "light") -> float:
    load = Load(url, clusters, "rank", client)
    with load.client() as c:
        t0 = time.perf_counter()
        load.rank(c, 0).raise_for_status()
        return (time.perf_counter() - t0) * 1e3


# -------------------------------------------------------------------------------- report


def environment(threads: int, client: str = "light") -> dict:
    cpu = platform.processor()
    with contextlib.suppress(OSError):
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    versions = {}
    for pkg in (
        "onnxruntime",
        "numpy",
        "opencv-python-headless",
        "fastapi",
        "uvicorn",
        "torch",
        "openvino",
    ):
        with contextlib.suppress(metadata.PackageNotFoundError):
            versions[pkg] = metadata.version(pkg)
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "versions": versions,
        "model_threads": threads,
        "load_client": client,
        "server_env": {k: v for k, v in os.environ.items() if k.startswith("GLSEQ_")},
    }


def verdict(ms: float | None) -> str:
    return "PASS" if ms is not None and ms <= TARGET_MS else "FAIL"


ROW = 33  # the row name's column: "model onnxruntime-int8-16-fruit" and a space


def format_report(rep: dict) -> str:
    lines = [
        f"cpu: {rep['environment']['cpu']}, {rep['environment']['cores']} cores; "
        f"versions: {rep['environment']['versions']}",
        f"matmul rate: {rep['floor']['matmul_gflops']} GFLOP/s; model {rep['floor']['gmac']}"
        f" GMAC at 112/56 x5, {rep['floor'].get('gmac_16_fruit')} x16",
        f"{'row':<{ROW}}{'p50':>8}{'p90':>8}{'p99':>8}{'max':>8}{'rps':>8}{'err':>5}  vs 22.6 ms",
    ]
    for name, s in rep["model"].items():
        extra = (
            f"  floor {s['floor_ms']:.2f} ms ({s['floor_precision']}), x{s['floor_ratio']:.1f}"
            if "floor_ms" in s
            else ""
        ) + (f"  gate {s['gate']}" if s.get("gate", "fp32") != "fp32" else "")
        lines.append(
            f"{'model ' + name:<{ROW}}{s['p50_ms']:>8.2f}{s['p90_ms']:>8.2f}"
            f"{s['p99_ms']:>8.2f}{s['max_ms']:>8.2f}{'':>8}{'':>5}  "
            f"{verdict(s['p50_ms'])}{extra}"
        )
    for kind, rows in rep["http"].items():
        for level, s in rows.items():
            lines.append(
                f"{'http ' + kind + ' ' + level:<{ROW}}{s.get('p50_ms', float('nan')):>8.2f}"
                f"{s.get('p90_ms', float('nan')):>8.2f}{s.get('p99_ms', float('nan')):>8.2f}"
                f"{s.get('max_ms', float('nan')):>8.2f}{s['rps']:>8.1f}{s['errors']:>5}  "
                f"{verdict(s.get('p50_ms'))}"
                + (
                    f"  cpu/request: server {s['server_cpu_ms_per_request']:.1f} ms "
                    f"(event loop {s.get('server_loop_cpu_ms_per_request', float('nan')):.1f}), "
                    f"client {s['client_cpu_ms_per_request']:.1f} ms"
                    if "server_cpu_ms_per_request" in s
                    else ""
                )
            )
    for store, kinds in rep.get("stores", {}).items():
        for kind, rows in kinds.items():
            cells = "  ".join(
                f"{level} {s.get('p50_ms', float('nan')):.2f}/{s.get('p99_ms', float('nan')):.2f}"
                for level, s in rows.items()
            )
            lines.append(f"store {store:<14}{kind:<14}p50/p99 ms: {cells}")
    lines.append(
        f"cold start {rep['cold_start_s']:.2f} s to /readyz, first /rank "
        f"{rep['first_request_ms']:.1f} ms; the server ran on {rep.get('served_backend')} "
        f"with {rep.get('served_lanes')} lane(s)"
    )
    return "\n".join(lines)


def pop_samples(rep: dict) -> dict[str, list[float]]:
    """Removes the raw latencies from the report; returns them keyed by row."""
    out = {f"model {k}": v.pop("_samples") for k, v in rep["model"].items()}
    for kind, rows in rep["http"].items():
        for level, row in rows.items():
            out[f"http {kind} {level}"] = row.pop("_samples")
    for store, kinds in rep.get("stores", {}).items():
        for kind, rows in kinds.items():
            for level, row in rows.items():
                samples = row.pop("_samples", None)  # the first store's rows are http's
                if samples is not None:
                    out[f"store {store} {kind} {level}"] = samples
    return out


def plot_cdf(samples: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for label, ms in samples.items():
        if ms:
            xs = np.sort(ms)
            ax.plot(xs, np.arange(1, len(xs) + 1) / len(xs), label=label)
    ax.axvline(TARGET_MS, color="k", ls="--", lw=1, label="paper 22.6 ms")
    ax.set_xscale("log")
    ax.set_xlabel("latency, ms")
    ax.set_ylabel("fraction of requests")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def store_label(store: str) -> str:
    return "redis" if store.startswith(("redis://", "rediss://", "unix://")) else store


@contextlib.contextmanager
def local_server(weights: Path, store: str, folder: Path):
    """(URL, server process, seconds to /readyz) of a server on a free loopback port with
    its sessions in ``store``: ``sqlite`` (a file in ``folder``) or a Redis URL."""
    port, db = loadgen.free_port(), folder / "sessions.db"
    env = {"GLSEQ_MODEL_PATH": str(weights / "glseqnet.onnx")}
    if store != "sqlite":
        env["GLSEQ_SESSION_STORE"] = store
    t0 = time.perf_counter()
    proc = loadgen.start_server(port, db, env)
    try:
        yield f"http://127.0.0.1:{port}", proc, time.perf_counter() - t0
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def write_plot(samples: dict, plot: Path) -> str:
    """The CDF plot when matplotlib is installed (the serving install has none); says what
    was written."""
    try:
        plot_cdf(
            {
                k: v
                for k, v in samples.items()
                if k.startswith("model") or " c1" in k or " c4" in k or "open" in k
            },
            plot,
        )
    except ImportError:
        return "no plot: matplotlib is not installed (the train extra has it)"
    return f"wrote {plot}"


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--json", type=Path, default=Path("bench.json"))
    ap.add_argument("--plot", type=Path, default=None, help="CDF PNG (default: beside --json)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--url", default=None, help="a server already running")
    ap.add_argument("--weights", type=Path, default=REPO_WEIGHTS)
    ap.add_argument("--data", type=Path, default=None, help="dataset (default: generated)")
    ap.add_argument("--threads", type=int, default=2, help="model-only threads (the service: 2)")
    ap.add_argument(
        "--client",
        choices=["light", "httpx"],
        default="light",
        help="load generator's HTTP client (light: service.loadgen, less CPU per request)",
    )
    ap.add_argument(
        "--store",
        action="append",
        default=None,
        help="session store of a server: sqlite or redis://host:port/db; again for another "
        "store, whose /rank and harvest rows are run on a server of its own (default: sqlite)",
    )
    args = ap.parse_args(argv)
    args.store = args.store or ["sqlite"]
    if args.url is not None and len(args.store) > 1:
        ap.error("--url serves one store: give --store once, or no --url")
    return args


def measure(args: argparse.Namespace) -> dict:
    """One whole run: the model alone, then each server's rows; the report's dict."""
    stores = args.store
    plan = QUICK if args.quick else FULL
    model, floor = bench_model(args.weights, plan, args.threads)
    with tempfile.TemporaryDirectory() as tmp, contextlib.ExitStack() as servers:
        data = args.data or make_clusters(Path(tmp) / "clusters", 12 if args.quick else 40)
        clusters = load_clusters(data)
        if args.url is None:
            server = local_server(args.weights, stores[0], Path(tmp))
            url, proc, cold = servers.enter_context(server)
        else:
            url, proc, cold = args.url, None, float("nan")
        first = first_request_ms(url, clusters, args.client)
        with loadgen.Client(url) as c:
            card = c.get("/model").json()
            served, lanes = card.get("backend"), card.get("lanes")
        http = bench_http(url, clusters, plan, args.client, proc.pid if proc else None)
        by_store = {store_label(stores[0]): {k: http[k] for k in STORE_KINDS}}
        for k, store in enumerate(stores[1:]):
            folder = Path(tmp) / f"store{k}"
            with local_server(args.weights, store, folder) as (other, other_proc, _):
                rows = bench_http(other, clusters, plan, args.client, other_proc.pid, STORE_KINDS)
            by_store[store_label(store)] = rows
    return {
        "target_ms": TARGET_MS,
        "quick": args.quick,
        "environment": environment(args.threads, args.client),
        "floor": floor,
        "model": model,
        "http": http,
        "stores": by_store,
        "store_urls": {store_label(s): s for s in stores},
        "cold_start_s": cold,
        "first_request_ms": first,
        "served_backend": served,
        "served_lanes": lanes,
    }


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    rep = measure(args)
    samples = pop_samples(rep)
    args.json.write_text(json.dumps(rep, indent=1))  # the report first, whatever the plot does
    print(format_report(rep))
    print(f"wrote {args.json}; " + write_plot(samples, args.plot or args.json.with_suffix(".png")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
