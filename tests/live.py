"""The tests' one helper module: settings for an app in the test process, and for tests
against the real server `python -m service` on a free loopback port, its memory as Linux
reports it, raw HTTP over a socket, a /healthz poller in a process of its own (so the
test's own work cannot delay what it measures), and a real redis-server."""

from __future__ import annotations

import contextlib
import http.client
import multiprocessing
import socket
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

from service.config import Settings
from service.loadgen import free_port, start_server, stop_server  # noqa: F401 (tests use them)

ROOT = Path(__file__).resolve().parent.parent
WEIGHTS = ROOT / "weights"


def make_settings(**kw) -> Settings:
    """Settings of the shipped weights, sessions in memory; ``kw`` overrides any."""
    kw.setdefault("backend", "onnxruntime")  # the fp32 reference the scores are checked against
    kw.setdefault("session_db", ":memory:")
    return Settings(model_path=WEIGHTS / "glseqnet.onnx", **kw)


def clients_per_worker(url: str, want: int = 2, deadline_s: float = 60) -> dict[str, httpx.Client]:
    """{worker tag: keep-alive client}: a connection stays with the worker that accepted it,
    so connect until ``want`` workers (``X-Worker``) are reached or ``deadline_s`` passes."""
    found: dict[str, httpx.Client] = {}
    spare = []
    deadline = time.monotonic() + deadline_s
    with ThreadPoolExecutor(16) as pool:
        while len(found) < want and time.monotonic() < deadline:
            batch = [httpx.Client(base_url=url, timeout=30) for _ in range(16)]
            tags = pool.map(lambda c: c.get("/livez").headers["x-worker"], batch)
            for client, tag in zip(batch, tags, strict=True):
                if tag in found:
                    spare.append(client)
                else:
                    found[tag] = client
    for client in spare:
        client.close()
    return found


class RedisServer:
    """A real redis-server on a free loopback port with its own data folder: AOF on and
    fsynced at every write, as docs/deployment.md runs it, and no snapshots. ``kill()``
    then ``start()`` is a crash and restart of Redis on the same port and data."""

    def __init__(self, folder: Path, exe: str):
        self.folder, self.exe, self.port = folder, exe, free_port()
        self.proc: subprocess.Popen | None = None

    @property
    def url(self) -> str:
        return f"redis://127.0.0.1:{self.port}/0"

    def start(self) -> RedisServer:
        self.folder.mkdir(parents=True, exist_ok=True)
        cmd = [self.exe, "--port", str(self.port), "--bind", "127.0.0.1", "--dir"]
        cmd += [str(self.folder), "--save", "", "--appendonly", "yes", "--appendfsync", "always"]
        cmd += ["--logfile", str(self.folder / "redis.log")]
        self.proc = subprocess.Popen(cmd)
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            with (
                contextlib.suppress(OSError),
                socket.create_connection(("127.0.0.1", self.port), timeout=1) as sock,
            ):
                sock.sendall(b"PING\r\n")
                if sock.recv(64).startswith(b"+PONG"):
                    return self
            if self.proc.poll() is not None:
                break
            time.sleep(0.05)
        log = (self.folder / "redis.log").read_text(errors="replace")[-2000:]
        self.stop()
        raise RuntimeError(f"redis-server did not start on port {self.port}:\n{log}")

    def kill(self) -> None:
        """SIGKILL: what an acknowledged write must survive."""
        if self.proc is not None:
            self.proc.kill()
            self.proc.wait(timeout=10)
            self.proc = None

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.kill()
            self.proc = None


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
