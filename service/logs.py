"""Logging: the request id of the request being answered on every record, and either text
lines or one JSON object a line (GLSEQ_LOG_FORMAT=json), for uvicorn's loggers too.

The id lives in a context variable, set by service.middleware.Observe; worker threads
(run_in_threadpool) copy the context, so their records carry it as well."""

from __future__ import annotations

import json
import logging
import re
import secrets
import time
from contextvars import ContextVar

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


def log_refusal(status: int, detail: str | None, method: str = "-", route: str = "-") -> None:
    """One INFO line for a refused request (4xx), access log or not: a client's "why 422?" is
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
        "class": "logging.StreamHandler",
        "formatter": "default",
        "filters": ["request_id"],
        "stream": "ext://sys.stderr",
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
