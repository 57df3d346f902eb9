"""Logging: the request id of the request being answered on every record, and either text
lines or one JSON object a line (GLSEQ_LOG_FORMAT=json), for uvicorn's loggers too.

The id lives in a context variable, set by service.http.middleware.Observe; worker threads
(run_in_threadpool) copy the context, so their records carry it as well.

With JSON logs, what native libraries write straight to file descriptor 2 is made JSON too
(``capture_native_stderr``)."""

from __future__ import annotations

import atexit
import contextlib
import json
import logging
import os
import re
import secrets
import sys
import threading
import time
from contextvars import ContextVar
from typing import TextIO

request_id: ContextVar[str | None] = ContextVar("glseq_request_id", default=None)
refusals = logging.getLogger("service.refusals")

# What a client's X-Request-ID may be, else the service makes one: bounded, and safe to put
# in a log line and a header as it is.
REQUEST_ID = re.compile(r"^[A-Za-z0-9._:@/+=-]{1,128}$")


def new_request_id() -> str:
    return secrets.token_hex(16)


def client_request_id(value: bytes | None) -> str:
    """The client's X-Request-ID if it is one we may echo, else a new one."""
    if value:
        text = value.decode("latin-1")
        if REQUEST_ID.match(text):
            return text
    return new_request_id()


MAX_LOGGED_DETAIL = 300  # ours are far shorter; one quoting a client's id is cut here


def one_line(text: str) -> str:
    """``text``, bounded, with control characters escaped: some details quote a client's id or
    a session id from the path (decoded, so %0A is a newline), which must not forge a line."""
    if len(text) > MAX_LOGGED_DETAIL:
        text = text[:MAX_LOGGED_DETAIL] + "..."
    return "".join(c if c.isprintable() else ascii(c)[1:-1] for c in text)


def is_refusal(status: int | None) -> bool:
    """4xx, and 503: what the service declines to do now (a full store, too many
    connections), which a client retries."""
    return status is not None and (400 <= status < 500 or status == 503)


def log_refusal(status: int, detail: str | None, method: str = "-", route: str = "-") -> None:
    """One INFO line for a refused request (4xx, 503), access log or not: a client's "why 422?" is
    the question an operator gets first. It carries what the client was answered (``detail``)
    and the route's template, never the request's body, headers or path."""
    shown = "-" if detail is None else one_line(detail)
    refusals.info(
        "refused %s %s %d: %s",
        method,
        route,
        status,
        shown,
        extra={"method": method, "route": route, "status": status, "detail": shown},
    )


class RequestIdFilter(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        record.request_id = request_id.get() or "-"
        return True


# LogRecord attributes every record has: the rest came through ``extra=``.
_STANDARD = set(vars(logging.LogRecord("", 0, "", 0, "", None, None))) | {
    "message",
    "asctime",
    "request_id",
    "color_message",  # uvicorn's coloured copy of the message
}


class JsonFormatter(logging.Formatter):
    """One JSON object a line: time (UTC, ISO 8601), level, logger, message, request_id,
    any ``extra=`` fields, and the traceback as ``exc``."""

    def format(self, record: logging.LogRecord) -> str:
        doc = {
            "time": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(record.created))
            + f".{int(record.msecs):03d}Z",
            "level": record.levelname,
            "logger": record.name,
            "message": record.getMessage(),
            "request_id": getattr(record, "request_id", "-"),
        }
        for key, value in vars(record).items():
            if key not in _STANDARD and key not in doc:
                doc[key] = value
        if record.exc_info:
            doc["exc"] = self.formatException(record.exc_info)
        return json.dumps(doc, default=str)


TEXT_FORMAT = "%(asctime)s %(levelname)s %(name)s [%(request_id)s] %(message)s"


def log_config(level: str, fmt: str) -> dict:
    """A logging.config.dictConfig for the service and uvicorn (which applies it in every
    worker process): text lines, or JSON with ``fmt == "json"``."""
    formatter = {"()": JsonFormatter} if fmt == "json" else {"format": TEXT_FORMAT}
    handler = {
        "class": "service.http.logs.LogHandler",
        "formatter": "default",
        "filters": ["request_id"],
    }
    level = level.upper()
    return {
        "version": 1,
        "disable_existing_loggers": False,
        "filters": {"request_id": {"()": RequestIdFilter}},
        "formatters": {"default": formatter},
        "handlers": {"default": handler},
        "root": {"handlers": ["default"], "level": level},
        "loggers": {
            name: {"handlers": [], "level": level, "propagate": True}
            for name in ("uvicorn", "uvicorn.error", "uvicorn.access")
        },
    }


# ------------------------------------------------------ native libraries' stderr (issue 30)
#
# libjpeg and libpng, inside OpenCV's decoder, write plain lines straight to file descriptor 2
# ("Corrupt JPEG data: 509 extraneous bytes before marker 0xd9", "libpng warning: ..."), one
# per request whose image makes them, so a JSON log stream would no longer be all JSON. No
# Python object sits in between to reformat them: fd 2 itself is made a pipe, whose reader
# thread turns each line into a JSON record, and the log handler writes to a copy of the
# original fd 2. Worker processes (--workers) inherit the pipe as their fd 2: their JSON
# records come through the reader as they are, their libraries' lines become records too.

native = logging.getLogger("service.native")
MAX_PIPE_LINE = 256 * 1024  # longer than any record of ours (a traceback's): cut into pieces
_original_stderr: TextIO | None = None  # fd 2 as it was before capture_native_stderr


class LogHandler(logging.StreamHandler):
    """The service's one handler: stderr, or once ``capture_native_stderr`` has run, what
    stderr was before (fd 2 is then the pipe this handler's records would loop through)."""

    def __init__(self) -> None:
        super().__init__(_original_stderr or sys.stderr)


def capture_native_stderr() -> None:
    """Makes fd 2 a pipe whose lines are logged as JSON records of ``service.native``, at
    WARNING (those already JSON, a worker's records, are passed on as they are). Call it
    before the JSON logging config is applied, so that its LogHandler writes where stderr
    was; once a process. The reader is a daemon thread blocked in os.read, off the event
    loop; at exit fd 2 is put back and what the pipe still holds is logged."""
    global _original_stderr
    if _original_stderr is not None:
        return
    sys.stderr.flush()
    saved = os.dup(2)
    read_end, write_end = os.pipe()
    os.dup2(write_end, 2)  # the process's and its children's fd 2, C libraries' included
    os.close(write_end)
    # Line-buffered, as sys.stderr is: each record reaches the stream whole, at once.
    _original_stderr = os.fdopen(saved, "w", 1, "utf-8", "backslashreplace")
    reader = threading.Thread(target=_pump, args=(read_end,), name="native-stderr", daemon=True)
    reader.start()
    atexit.register(_restore, saved, reader)


def _restore(saved: int, reader: threading.Thread) -> None:
    """At exit: fd 2 back to the original, which closes this process's end of the pipe, so
    the reader logs what is left and ends (a worker still holding the pipe delays it 2 s)."""
    sys.stderr.flush()
    os.dup2(saved, 2)
    reader.join(timeout=2)


def _pump(fd: int) -> None:
    """The reader: the pipe, line by line, to the log, until every writer has closed it."""
    pending = b""
    while chunk := os.read(fd, 65536):
        *lines, pending = (pending + chunk).split(b"\n")
        for line in lines:
            _forward_safely(line)
        if len(pending) > MAX_PIPE_LINE:  # no newline in sight: never hold it all
            _forward_safely(pending)
            pending = b""
    if pending:
        _forward_safely(pending)
    os.close(fd)


def _forward_safely(raw: bytes) -> None:
    """``_forward``, which must not end the reader: a pipe nobody reads fills up (64 KiB),
    and then every thread that writes to fd 2 (libjpeg in a decode) waits forever."""
    with contextlib.suppress(Exception):  # nowhere left to report it: the line is dropped
        _forward(raw)


def _forward(raw: bytes) -> None:
    """One line from the pipe to the original stderr: a JSON object as it is, anything else
    as a ``service.native`` record. Written to the stream directly, never through the
    logging tree, so that no configuration (none yet, lastResort's sys.stderr) sends it back
    into the pipe."""
    text = raw.decode("utf-8", "backslashreplace").rstrip("\r")
    if not text.strip() or _original_stderr is None:
        return
    if not _is_json_object(text):
        if not native.isEnabledFor(logging.WARNING):
            return
        record = native.makeRecord(
            native.name, logging.WARNING, "(fd 2)", 0, "%s", (one_line(text),), None
        )
        text = JsonFormatter().format(record)
    _original_stderr.write(text + "\n")


def _is_json_object(text: str) -> bool:
    if not text.startswith("{"):
        return False
    try:
        return isinstance(json.loads(text), dict)
    except ValueError:
        return False
