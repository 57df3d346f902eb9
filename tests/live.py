"""The tests' one helper module: settings for an app in the test process, and for tests
against the real server `python -m service` on a free loopback port, its memory as Linux
reports it, raw HTTP over a socket, and a /healthz poller in a process of its own (so the
test's own work cannot delay what it measures)."""

from __future__ import annotations

import http.client
import multiprocessing
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

from service.config import Settings

ROOT = Path(__file__).resolve().parent.parent
WEIGHTS = ROOT / "weights"


def make_settings(**kw) -> Settings:
    """Settings of the shipped weights, sessions in memory; ``kw`` overrides any."""
    kw.setdefault("backend", "onnxruntime")  # the fp32 reference the scores are checked against
    kw.setdefault("session_db", ":memory:")
    return Settings(model_path=WEIGHTS / "glseqnet.onnx", **kw)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(
    port: int, db: Path, env: dict[str, str] | None = None, workers: int = 1
) -> subprocess.Popen:
    """`python -m service` on ``port`` with ``workers`` processes, once /readyz answers 200."""
    env = {**os.environ, "GLSEQ_SESSION_DB": str(db), "PYTHONPATH": str(ROOT), **(env or {})}
    cmd = [sys.executable, "-m", "service", "--port", str(port), "--log-level", "warning"]
    cmd += ["--workers", str(workers)]
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=1).status_code == 200:
                return proc
        except httpx.HTTPError:
            pass
        if proc.poll() is not None:
            raise RuntimeError(f"server exited with {proc.returncode}")
        time.sleep(0.1)
    proc.kill()
    raise RuntimeError("server did not become ready")


def stop_server(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=10)


def _tree(pid: int) -> list[int]:
    """``pid`` and its descendants."""
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        for task in Path(f"/proc/{p}/task").glob("*/children"):
            todo += [int(c) for c in task.read_text().split()]
    return out


def _status_kb(pid: int, field: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    return 0


def rss_mb(pid: int) -> float:
    """Resident memory of the process and its children (VmRSS), MB."""
    return sum(_status_kb(p, "VmRSS") for p in _tree(pid)) / 1024


def peak_mb(pid: int) -> float:
    """Peak resident memory since the last reset_peak (VmHWM), MB."""
    return sum(_status_kb(p, "VmHWM") for p in _tree(pid)) / 1024


def reset_peak(pid: int) -> None:
    for p in _tree(pid):
        Path(f"/proc/{p}/clear_refs").write_text("5")  # VmHWM := VmRSS


def raw_answer(data: bytes) -> tuple[int | None, dict[str, str], bytes]:
    """(status, headers, body) of a raw HTTP/1.1 answer; status None if there was none."""
    head, _, body = data.partition(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    if not lines[0].startswith("HTTP/1.1 "):
        return None, {}, b""
    headers = dict(line.split(": ", 1) for line in lines[1:] if ": " in line)
    return int(lines[0].split()[1]), {k.lower(): v for k, v in headers.items()}, body


def read_until_closed(sock: socket.socket, timeout: float) -> tuple[bytes, bool]:
    """What the server sends until it closes the connection (True) or ``timeout`` passes."""
    sock.settimeout(timeout)
    data = b""
    try:
        while chunk := sock.recv(65536):
            data += chunk
    except TimeoutError:
        return data, False
    except ConnectionResetError:
        pass
    return data, True


def _poll(port: int, server_pid: int, stop, conn, every_s: float) -> None:
    """Child process: GET /healthz every ``every_s`` on one keep-alive connection."""
    latencies, failures, rss, slow = [], [], [], []
    http_conn = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
    while not stop.is_set():
        t0 = time.perf_counter()
        try:
            http_conn.request("GET", "/healthz")
            response = http_conn.getresponse()
            response.read()
            if response.status != 200:
                failures.append(f"status {response.status}")
        except (OSError, http.client.HTTPException) as exc:
            failures.append(repr(exc))
            http_conn.close()
            http_conn = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
        latencies.append(time.perf_counter() - t0)
        if latencies[-1] > 0.05:
            slow.append((time.time() - latencies[-1], 1e3 * latencies[-1]))
        if len(latencies) % 5 == 0:
            rss.append(rss_mb(server_pid))
        time.sleep(every_s)
    latencies.sort()
    conn.send(
        {
            "polls": len(latencies),
            "max_ms": 1e3 * latencies[-1],
            "p50_ms": 1e3 * latencies[len(latencies) // 2],
            "p99_ms": 1e3 * latencies[int(len(latencies) * 0.99)],
            "over_100ms": sum(t > 0.1 for t in latencies),
            "failures": failures[:10],
            "max_rss_mb": max(rss, default=0.0),
            "slow": slow,  # (time.time() at the poll, ms) of each poll over 50 ms
        }
    )


class HealthPoller:
    """Polls /healthz from a process of its own until ``stop()``, which returns the figures."""

    def __init__(self, port: int, server_pid: int, every_s: float = 0.02):
        ctx = multiprocessing.get_context("spawn")
        self._stop = ctx.Event()
        self._recv, send = ctx.Pipe(duplex=False)
        self._proc = ctx.Process(
            target=_poll, args=(port, server_pid, self._stop, send, every_s), daemon=True
        )
        self._proc.start()

    def stop(self) -> dict:
        self._stop.set()
        figures = self._recv.recv()
        self._proc.join(timeout=10)
        return figures
