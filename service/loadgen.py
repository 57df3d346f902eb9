"""A lean keep-alive HTTP/1.1 client for the benchmark's load generator, and the local
server it is aimed at (``start_server``: `python -m service` on a free loopback port; the
tests start theirs with it too).

On a 2-core machine the load generator shares the cores with the server it measures. httpx
spends about a millisecond of CPU per request (measured with ``--client httpx``), which the
server then lacks; this client builds the same requests (multipart or JSON) on the standard
library's ``http.client``, with one persistent connection per sender. It implements only what
``service.bench`` sends.
"""

from __future__ import annotations

import http.client
import json as jsonlib
import os
import socket
import subprocess
import sys
import time
import urllib.parse
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


class LoadError(Exception):
    """A request that got no HTTP answer (refused, reset, timed out)."""


class Response:
    def __init__(self, status: int, headers: dict[str, str], content: bytes):
        self.status_code = status
        self.headers = headers
        self.content = content

    def json(self):
        return jsonlib.loads(self.content)

    def raise_for_status(self) -> None:
        if self.status_code >= 400:
            raise LoadError(f"HTTP {self.status_code}: {self.content[:200]!r}")


def multipart(data: dict[str, str], files: dict[str, tuple[str, bytes, str]]) -> tuple[bytes, str]:
    """(body, content type) of a multipart/form-data request."""
    boundary = uuid.uuid4().hex
    parts = []
    for name, value in data.items():
        parts.append(
            f'--{boundary}\r\nContent-Disposition: form-data; name="{name}"\r\n\r\n'.encode()
            + str(value).encode()
            + b"\r\n"
        )
    for name, (filename, blob, ctype) in files.items():
        head = (
            f'--{boundary}\r\nContent-Disposition: form-data; name="{name}"; '
            f'filename="{filename}"\r\nContent-Type: {ctype}\r\n\r\n'
        )
        parts.append(head.encode() + blob + b"\r\n")
    parts.append(f"--{boundary}--\r\n".encode())
    return b"".join(parts), f"multipart/form-data; boundary={boundary}"


class Client:
    """``get`` / ``post`` as ``httpx.Client`` takes them, for the requests the bench sends."""

    def __init__(self, base_url: str, timeout: float = 30):
        url = urllib.parse.urlsplit(base_url)
        if url.hostname is None:
            raise ValueError(f"base URL without a host: {base_url!r} (e.g. http://127.0.0.1:8000)")
        self.host, self.port = url.hostname, url.port or 80
        self.timeout = timeout
        self.conn: http.client.HTTPConnection | None = None

    def _request(self, method: str, path: str, body: bytes, headers: dict) -> Response:
        for attempt in (0, 1):
            if self.conn is None:
                self.conn = http.client.HTTPConnection(self.host, self.port, timeout=self.timeout)
            try:
                self.conn.request(method, path, body=body, headers=headers)
                r = self.conn.getresponse()
                content = r.read()
            except (OSError, http.client.HTTPException) as exc:
                self.close()
                # A keep-alive connection the server closed while idle: one fresh try.
                if attempt == 0 and isinstance(exc, http.client.RemoteDisconnected):
                    continue
                raise LoadError(str(exc) or type(exc).__name__) from exc
            if r.getheader("connection", "").lower() == "close":
                self.close()
            return Response(r.status, {k.lower(): v for k, v in r.getheaders()}, content)
        raise AssertionError("unreachable")

    def get(self, path: str) -> Response:
        return self._request("GET", path, b"", {})

    def delete(self, path: str) -> Response:
        return self._request("DELETE", path, b"", {})

    def post(self, path: str, files=None, data=None, json=None) -> Response:
        if json is not None:
            body, ctype = jsonlib.dumps(json).encode(), "application/json"
        else:
            body, ctype = multipart(data or {}, files or {})
        return self._request("POST", path, body, {"Content-Type": ctype})

    def close(self) -> None:
        if self.conn is not None:
            self.conn.close()
            self.conn = None

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# ---------------------------------------------------------------------- a local server


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(
    port: int,
    db: Path | str,
    env: dict[str, str] | None = None,
    workers: int = 1,
    timeout_s: float = 120,
) -> subprocess.Popen:
    """`python -m service` on ``port`` with ``workers`` processes and its SQLite sessions in
    ``db`` (``env`` may name another store), once /readyz answers 200."""
    env = {**os.environ, "GLSEQ_SESSION_DB": str(db), "PYTHONPATH": str(ROOT), **(env or {})}
    cmd = [sys.executable, "-m", "service", "--port", str(port), "--log-level", "warning"]
    proc = subprocess.Popen([*cmd, "--workers", str(workers)], cwd=ROOT, env=env)
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            with Client(f"http://127.0.0.1:{port}", timeout=1) as client:
                if client.get("/readyz").status_code == 200:
                    return proc
        except LoadError:
            pass
        if proc.poll() is not None:
            raise RuntimeError(f"server exited with {proc.returncode}")
        time.sleep(0.02)  # the benchmark's cold start is timed by this loop
    proc.kill()
    raise RuntimeError(f"server did not become ready in {timeout_s:.0f} s")


def stop_server(proc: subprocess.Popen) -> None:
    """SIGTERM (the supervisor of several workers stops them), then SIGKILL after 10 s."""
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=10)
