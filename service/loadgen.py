"""A lean keep-alive HTTP/1.1 client for the benchmark's load generator.

On a 2-core machine the load generator shares the cores with the server it measures. httpx
spends about a millisecond of CPU per request (measured with ``--client httpx``), which the
server then lacks; this client builds the same requests (multipart or JSON) on the standard
library's ``http.client``, with one persistent connection per sender. It implements only what
``service.bench`` sends.
"""

from __future__ import annotations

import http.client
import json as jsonlib
import urllib.parse
import uuid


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
