"""The tests' one helper module: settings for an app in the test process, and for tests
against the real server `python -m service` on a free loopback port, its memory as Linux
reports it, raw HTTP over a socket, a /healthz poller in a process of its own (so the
test's own work cannot delay what it measures), and a real redis-server. For issue 12's
hostile clients, the live server they share (``HostileServer``) and the hostile inputs that
the in-process tests and the live replay both send (EXIF orientations, cut and padded
files, base64 forms), so that no test module imports another."""

from __future__ import annotations

import base64
import contextlib
import http.client
import json
import multiprocessing
import os
import socket
import sqlite3
import struct
import subprocess
import sys
import time
import zlib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

from service.config import Settings
from service.loadgen import free_port, start_server, stop_server

ROOT = Path(__file__).resolve().parent.parent
WEIGHTS = ROOT / "weights"


def make_settings(**kw) -> Settings:
    """Settings of the shipped weights, sessions in memory; ``kw`` overrides any."""
    kw.setdefault("backend", "onnxruntime")  # the fp32 reference the scores are checked against
    kw.setdefault("session_db", ":memory:")
    return Settings(model_path=WEIGHTS / "glseqnet.onnx", **kw)


def json_logged_server(
    folder: Path, workers: int, env: dict[str, str] | None = None
) -> tuple[subprocess.Popen, str, Path]:
    """`python -m service --workers N` with JSON logs and the access log (and ``env``), its
    stderr in folder/stderr.log: (process, url, log), once /readyz answers 200."""
    port, log = free_port(), folder / "stderr.log"
    full = {**os.environ, "PYTHONPATH": str(ROOT), "GLSEQ_SESSION_DB": str(folder / "s.db")}
    full |= {"GLSEQ_LOG_FORMAT": "json", "GLSEQ_ACCESS_LOG": "true", **(env or {})}
    full.pop("PROMETHEUS_MULTIPROC_DIR", None)
    cmd = [sys.executable, "-m", "service", "--port", str(port), "--workers", str(workers)]
    with log.open("wb") as err:
        proc = subprocess.Popen(cmd, cwd=ROOT, env=full, stderr=err)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 120
    while True:
        try:
            if httpx.get(f"{url}/readyz", timeout=1).status_code == 200:
                return proc, url, log
        except httpx.HTTPError:
            pass
        if proc.poll() is not None or time.monotonic() > deadline:
            stop_server(proc)
            raise AssertionError(log.read_text()[-2000:])
        time.sleep(0.1)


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


def _poll(port: int, server_pid: int, stop, started, conn, every_s: float) -> None:
    """Child process: GET /healthz every ``every_s`` on one keep-alive connection; sets
    ``started`` once its first poll is done."""
    latencies, failures, rss, slow = [], [], [], []
    overshoot = 0.0  # how much later than asked the poller's last sleep ended: a stalled machine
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
            # The poller's own sleeps before and after, beside the answer's time, tell a
            # server that stalled (they end on time) from a machine that stalled every process.
            slow.append([time.time() - latencies[-1], 1e3 * latencies[-1], 1e3 * overshoot, None])
        if len(latencies) % 5 == 1:  # the first poll's too
            rss.append(rss_mb(server_pid))
        started.set()
        t1 = time.perf_counter()
        time.sleep(every_s)
        overshoot = time.perf_counter() - t1 - every_s
        if slow and slow[-1][3] is None:
            slow[-1][3] = 1e3 * overshoot
    latencies.sort()
    n = len(latencies)
    conn.send(
        {
            "polls": n,
            "max_ms": 1e3 * latencies[-1] if n else 0.0,
            "p50_ms": 1e3 * latencies[n // 2] if n else 0.0,
            "p99_ms": 1e3 * latencies[int(n * 0.99)] if n else 0.0,
            "over_100ms": sum(t > 0.1 for t in latencies),
            "failures": failures[:10],
            "max_rss_mb": max(rss, default=0.0),
            # (time.time() at the poll, ms, how late the poller's sleeps before and after it
            # ended, ms) of each poll over 50 ms
            "slow": slow,
        }
    )


class HealthPoller:
    """Polls /healthz from a process of its own until ``stop()``, which returns the figures.

    The constructor returns once the child has made its first poll, so what follows is
    measured from its start, and a ``stop()`` at once still finds one poll (a child stopped
    before its first had no figures to send)."""

    def __init__(self, port: int, server_pid: int, every_s: float = 0.02, start_s: float = 60):
        ctx = multiprocessing.get_context("spawn")
        self._stop, started = ctx.Event(), ctx.Event()
        self._recv, send = ctx.Pipe(duplex=False)
        self._proc = ctx.Process(
            target=_poll, args=(port, server_pid, self._stop, started, send, every_s), daemon=True
        )
        self._proc.start()
        deadline = time.monotonic() + start_s
        while not started.wait(0.1):
            if not self._proc.is_alive() or time.monotonic() > deadline:
                self._proc.kill()
                raise RuntimeError(f"/healthz poller did not start (exit {self._proc.exitcode})")

    def stop(self, timeout_s: float = 30) -> dict:
        self._stop.set()
        if not self._recv.poll(timeout_s):
            self._proc.kill()
            raise RuntimeError(f"/healthz poller sent no figures (exit {self._proc.exitcode})")
        figures = self._recv.recv()
        self._proc.join(timeout=10)
        return figures


# ------------------------------------------------------------- hostile clients (issue 12)

RSS_CEILING_MB = 500  # a hostile module's server, children included, at any moment
HEALTHZ_MS = 100  # the longest /healthz answer its poller may see, at any moment
HOSTILE_KEY = "hostile-test-key-0123456789"
HOSTILE_DEADLINE_S = 4  # GLSEQ_REQUEST_TIMEOUT_S there (30 s by default)
HOSTILE_ENV = {  # a hardened deployment: an API key, a short request deadline (a quick test)
    "GLSEQ_API_KEY": HOSTILE_KEY,
    "GLSEQ_REQUEST_TIMEOUT_S": str(HOSTILE_DEADLINE_S),
    "GLSEQ_BODY_TIMEOUT_S": "3",  # longer than a trickle's 1 s gaps: only the deadline cuts
    "GLSEQ_MAX_CONNECTIONS": "300",
}


class HostileServer:
    """`python -m service` for a module of hostile requests (started by ``start_server``,
    its sessions in ``folder``/sessions.db), with a /healthz poller in a process of its own
    from the start; ``measured`` records each request's peak server memory (VmHWM, reset
    before it) and asserts it under RSS_CEILING_MB; ``finish`` stops the poller and gives
    what it saw."""

    def __init__(self, folder: Path, env: dict[str, str]):
        self.db = folder / "sessions.db"
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc = start_server(self.port, self.db, env)
        try:
            self.poller = HealthPoller(self.port, self.proc.pid)
        except BaseException:
            stop_server(self.proc)
            raise
        self.peaks: dict[str, dict] = {}  # case -> memory figures of its request
        self.figures: dict[str, object] = {}
        self.windows: dict[str, tuple[float, float]] = {}  # test -> time.time() at start, end

    @property
    def pid(self) -> int:
        return self.proc.pid

    @contextlib.contextmanager
    def window(self, name: str):
        """When a test ran, to tell which one a slow /healthz answer fell in."""
        t0 = time.time()
        try:
            yield
        finally:
            self.windows[name] = (t0, time.time())

    def measured(self, case: str, request):
        """``request()``, with the server's peak memory during it recorded under ``case``."""
        reset_peak(self.pid)
        before = rss_mb(self.pid)
        t0 = time.perf_counter()
        result = request()
        seconds = time.perf_counter() - t0
        peak = peak_mb(self.pid)
        self.peaks[case] = {"rss_before_mb": before, "peak_mb": peak, "added_mb": peak - before}
        self.peaks[case]["seconds"] = seconds
        assert peak < RSS_CEILING_MB, (case, self.peaks[case])
        return result

    def finish(self) -> dict:
        """Stops the poller: its figures (each slow poll named by the test it fell in), the
        largest single request and every request's memory, under figures["healthz"] etc."""
        self.figures["healthz"] = figures = self.poller.stop()
        figures["slow"] = [
            {
                "ms": round(ms, 1),
                "test": next((n for n, (a, b) in self.windows.items() if a <= t <= b), "-"),
                "poller_sleep_late_ms": [round(v, 1) for v in late if v is not None],
            }
            for t, ms, *late in figures["slow"]
        ]
        worst = max(self.peaks.items(), key=lambda kv: kv[1]["added_mb"], default=("none", {}))
        self.figures["largest_single_request"] = {"input": worst[0], **worst[1]}
        self.figures["per_request"] = self.peaks
        return figures

    def close(self) -> None:
        if "healthz" not in self.figures:
            self.figures["healthz"] = self.poller.stop()
        stop_server(self.proc)


def multipart_body(fields: dict[str, str | bytes]) -> tuple[str, bytes]:
    """(content type, body) of a multipart/form-data request; a bytes value is a JPEG file."""
    out = b""
    for name, value in fields.items():
        out += f'--x\r\nContent-Disposition: form-data; name="{name}"'.encode()
        if isinstance(value, bytes):
            out += b'; filename="c.jpg"\r\nContent-Type: image/jpeg\r\n\r\n' + value + b"\r\n"
        else:
            out += b"\r\n\r\n" + value.encode() + b"\r\n"
    return "multipart/form-data; boundary=x", out + b"--x--\r\n"


def session_footprint(db: Path, sid: str) -> dict[str, int]:
    """What SqliteStore.footprint gives, read from the live server's store file."""
    with contextlib.closing(sqlite3.connect(db, timeout=10)) as con:
        doc, image = con.execute(
            "SELECT length(doc), length(image) FROM sessions WHERE id = ?", (sid,)
        ).fetchone()
        answers, n = con.execute(
            "SELECT COALESCE(SUM(length(answer)), 0), COUNT(*) FROM answers WHERE id = ?", (sid,)
        ).fetchone()
    return {"doc": doc, "image": image, "answers": answers, "answer_rows": n}


def live_sessions(db: Path) -> int:
    """Live sessions in the live server's store file."""
    with contextlib.closing(sqlite3.connect(db, timeout=10)) as con:
        query = "SELECT COUNT(*) FROM sessions WHERE expires >= ?"
        return con.execute(query, (time.time(),)).fetchone()[0]


def stored_image(db: Path, sid: str) -> bytes:
    """A session's stored working image, read from the live server's store file."""
    with contextlib.closing(sqlite3.connect(db, timeout=10)) as con:
        return con.execute("SELECT image FROM sessions WHERE id = ?", (sid,)).fetchone()[0]


# ----------------------------------------------- hostile inputs, in-process and live alike


def synth_clusters(root: Path, clusters: int, seed: int, mature: tuple[int, int]) -> list[dict]:
    """Synthetic clusters' first states: [{"jpeg": bytes, "fruits": [{id, box}]}]."""
    from export.synth import SynthParams, generate

    generate(root, clusters=clusters, seed=seed, params=SynthParams(mature=mature), workers=1)
    out = []
    for cid in json.loads((root / "dataset.json").read_text())["clusters"]:
        st = json.loads((root / cid / "annotations.json").read_text())["states"][0]
        jpeg = (root / cid / st["image"]).read_bytes()
        fruits = [{"id": f["id"], "box": f["box"]} for f in st["fruits"]]
        out.append({"jpeg": jpeg, "fruits": fruits})
    return out


def tiff_orientation(o: int) -> bytes:
    """A big-endian TIFF block whose IFD0 holds one entry: Orientation (SHORT) = o."""
    entry = struct.pack(">HHIHH", 0x0112, 3, 1, o, 0)
    return b"MM\x00\x2a" + struct.pack(">IH", 8, 1) + entry + struct.pack(">I", 0)


def with_exif(data: bytes, o: int) -> bytes:
    """``data`` (JPEG or PNG) carrying EXIF orientation ``o``: an APP1 segment after SOI, or
    an eXIf chunk after IHDR."""
    if data.startswith(b"\xff\xd8"):
        payload = b"Exif\x00\x00" + tiff_orientation(o)
        return data[:2] + b"\xff\xe1" + struct.pack(">H", len(payload) + 2) + payload + data[2:]
    tiff = tiff_orientation(o)
    chunk = struct.pack(">I", len(tiff)) + b"eXIf" + tiff
    chunk += struct.pack(">I", zlib.crc32(b"eXIf" + tiff))
    return data[:33] + chunk + data[33:]


def stored_for(displayed, o: int):
    """The pixels (an H x W x 3 array) a camera stores with orientation ``o`` for a picture
    that shows as ``displayed``: the inverse of what EXIF orientation ``o`` does on display."""
    t = displayed.transpose(1, 0, 2)
    return {
        1: displayed,
        2: displayed[:, ::-1],
        3: displayed[::-1, ::-1],
        4: displayed[::-1],
        5: t,
        6: t[::-1],  # displayed = stored turned 90 degrees clockwise
        7: t[::-1, ::-1],
        8: t[:, ::-1],  # displayed = stored turned 90 degrees counter-clockwise
    }[o]


def cut_with_end(data: bytes, at: int) -> bytes:
    """A JPEG cut at ``at`` with an end marker appended."""
    return data[:at] + b"\xff\xd9"


def png_chunks(data: bytes) -> list[bytes]:
    i, out = 8, []
    while i < len(data):
        (n,) = struct.unpack(">I", data[i : i + 4])
        out.append(data[i : i + 12 + n])
        i += 12 + n
    return out


def png_cut_in_idat(data: bytes) -> bytes:
    """A PNG cut inside its image data, with its IEND chunk appended."""
    return data[: len(data) // 2] + png_chunks(data)[-1]


def png_missing_idat(data: bytes) -> bytes:
    """A PNG of whole chunks with too little image data: its IDAT stream in 4 KiB chunks,
    the last half of them left out (the chunk walk passes, libpng refuses)."""
    chunks = png_chunks(data)
    idat = b"".join(c[8:-4] for c in chunks if c[4:8] == b"IDAT")
    parts = [idat[k : k + 4096] for k in range(0, len(idat), 4096)]
    kept = [struct.pack(">I", len(p)) + b"IDAT" + p + struct.pack(">I", zlib.crc32(b"IDAT" + p))
            for p in parts[: len(parts) // 2]]  # fmt: skip
    return PNG_SIGNATURE + chunks[0] + b"".join(kept) + chunks[-1]


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MOTION_VIDEO = b"\x00\x00\x00\x18ftypmp42" + bytes(range(256)) * 64 + b"moov"  # after EOI
BASE64_FORMS = {  # the common ways a client writes base64
    "wrapped-lf": lambda b: base64.encodebytes(b).decode(),  # MIME: 76 columns, \n
    "wrapped-crlf": lambda b: base64.encodebytes(b).decode().replace("\n", "\r\n"),
    "unpadded": lambda b: base64.b64encode(b).decode().rstrip("="),
    "urlsafe": lambda b: base64.urlsafe_b64encode(b).decode(),
    "urlsafe-unpadded": lambda b: base64.urlsafe_b64encode(b).decode().rstrip("="),
    "data-url": lambda b: "data:image/png;base64," + base64.encodebytes(b).decode(),
}
BASE64_GARBAGE = ["not base64 !!", "abcde", "ab=cd", "Zm9v\u00e9"]


def base64_ready(data: bytes) -> bytes:
    """A PNG that base64 pads with "==" and whose urlsafe form holds "-" and "_": zero
    bytes after IEND, which a decoder ignores."""
    return data + b"\x00" * ((1 - len(data)) % 3)


class LoseFirstAnswer(httpx.BaseTransport):
    """The request reaches the service, its answer never reaches the robot (once)."""

    def __init__(self, inner: httpx.BaseTransport):
        self.inner, self.lost = inner, 0

    def handle_request(self, request):
        response = self.inner.handle_request(request)
        if not self.lost:
            self.lost += 1
            response.read()
            raise httpx.ReadTimeout("answer lost", request=request)
        return response
