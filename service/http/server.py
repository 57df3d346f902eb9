"""The HTTP protocol uvicorn runs: its httptools protocol, with the limits a hostile client needs.

uvicorn alone bounds neither the size of a request's headers (a 50 MB header was read whole
and answered 200), nor the time a request may take to arrive (its only timer is for idle
keep-alive connections), nor the sockets it holds open. Per worker process, here:

- a connection beyond ``max_connections`` open ones is answered 503 and closed at once;
- a request line and headers over ``max_header_bytes`` are answered 431, and closed;
- a request not whole ``request_timeout_s`` after its first byte (after the connection's
  opening, for its first request) is answered 408 and closed: here while its headers come,
  by ``service.http.middleware.BodyGuard`` (the deadline is stamped into the scope) while the
  application reads its body; one answered without reading its body is closed.
"""

from __future__ import annotations

import asyncio
import json
import time
from typing import Any

from uvicorn.config import Config
from uvicorn.protocols.http.httptools_impl import STATUS_LINE, HttpToolsProtocol
from uvicorn.server import ServerState

from service.config import get_settings
from service.http.logs import is_refusal, log_refusal

REQUEST_START = "glseq.request_start"  # scope["extensions"] key: {"monotonic": first byte}


def request_start(scope) -> float | None:
    """time.monotonic() at the request's first byte, where this protocol served it."""
    return scope.get("extensions", {}).get(REQUEST_START, {}).get("monotonic")


class LimitedHttpToolsProtocol(HttpToolsProtocol):
    def __init__(
        self,
        config: Config,
        server_state: ServerState,
        app_state: dict[str, Any],
        _loop: asyncio.AbstractEventLoop | None = None,
    ) -> None:
        super().__init__(config, server_state, app_state, _loop)
        s = get_settings()
        self.max_connections = s.max_connections
        self.max_header_bytes = s.max_header_bytes
        self.request_timeout = s.request_timeout_s
        self.reading_headers = True  # the bytes that arrive now belong to a request's headers
        self.header_bytes = 0
        self.started = 0.0
        self.timer: asyncio.TimerHandle | None = None  # the request's deadline

    # uvicorn's base takes a Transport where asyncio's protocol says BaseTransport, and
    # ignores the same check.
    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        if len(self.connections) > self.max_connections:
            detail = f"too many connections (at most {self.max_connections})"
            self.refuse(503, detail, b"retry-after: 1\r\n")
            return
        self._start_clock()

    def connection_lost(self, exc: Exception | None) -> None:
        self._stop_clock()
        super().connection_lost(exc)

    def data_received(self, data: bytes) -> None:
        # Counted before parsing: httptools buffers an unfinished header itself, so its
        # callbacks come too late to bound the memory it takes.
        if self.reading_headers:
            self.header_bytes += len(data)
        super().data_received(data)
        too_big = self.reading_headers and self.header_bytes > self.max_header_bytes
        if too_big and not self.transport.is_closing():
            self.refuse(431, f"request headers exceed {self.max_header_bytes} bytes")

    def on_message_begin(self) -> None:
        super().on_message_begin()
        self._start_clock()

    def on_headers_complete(self) -> None:
        self.reading_headers, self.header_bytes = False, 0
        self.scope["extensions"] = {REQUEST_START: {"monotonic": self.started}}
        super().on_headers_complete()

    def on_message_complete(self) -> None:
        super().on_message_complete()
        self._stop_clock()
        self.reading_headers = True

    def _start_clock(self) -> None:
        if self.timer is None:
            self.started = time.monotonic()
            self.timer = self.loop.call_later(self.request_timeout, self._late)

    def _stop_clock(self) -> None:
        if self.timer is not None:
            self.timer.cancel()
            self.timer = None

    def _late(self) -> None:
        """The request's deadline passed before all of it arrived."""
        self.timer = None
        cycle = self.cycle
        if self.transport.is_closing():
            return
        if self.reading_headers and (cycle is None or cycle.response_complete):
            self.refuse(408, f"request not received within {self.request_timeout:g} s")
        elif self.reading_headers:
            cycle.keep_alive = False  # a pipelined answer is under way: close after it
        elif cycle.response_complete:
            # Answered without its body (a 401, a 404), which is still trickling in: the
            # keep-alive timer never runs out while bytes arrive.
            self.transport.close()
        else:
            # The application refuses it at this same deadline (BodyGuard); if it has not
            # within a second, the connection goes anyway.
            cycle.keep_alive = False
            self.timer = self.loop.call_later(1.0, self.transport.close)

    def refuse(self, status: int, detail: str, extra_headers: bytes = b"") -> None:
        """Answers before (or instead of) the application, and closes the connection."""
        if is_refusal(status):  # the application never saw it: logged here as it would be
            log_refusal(status, detail)
        body = json.dumps({"detail": detail}, separators=(",", ":")).encode()  # as JSONResponse
        head = [STATUS_LINE[status]]
        for name, value in self.server_state.default_headers:
            head += [name, b": ", value, b"\r\n"]
        head += [
            b"content-type: application/json\r\ncontent-length: ",
            str(len(body)).encode(),
            b"\r\nconnection: close\r\n",
            extra_headers,
            b"\r\n",
            body,
        ]
        self.transport.write(b"".join(head))
        self.transport.close()
