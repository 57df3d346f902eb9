"""Domain errors, turned into HTTP answers only at the edge (service.http.middleware)."""

from __future__ import annotations


class ServiceError(Exception):
    """An error a client caused or must know about; ``detail`` is short and stable."""

    status = 400

    def __init__(self, detail: str):
        super().__init__(detail)
        self.detail = detail


class BadInput(ServiceError):
    status = 422


class UnsupportedMedia(ServiceError):
    status = 415


class TooLarge(ServiceError):
    status = 413


class NotFound(ServiceError):
    status = 404


class Conflict(ServiceError):
    status = 409


class StoreFull(ServiceError):
    status = 503

    def __init__(self, detail: str, retry_after: int):
        super().__init__(detail)
        self.retry_after = retry_after  # seconds until a session expires and frees a place


class TooManySessions(StoreFull):
    """One client holds as many sessions as a client may."""

    status = 429


class StoreUnavailable(ServiceError):
    """The session store is out of reach (Redis down or restarting); nothing was written."""

    status = 503
    retry_after = 1


class SlowBody(ServiceError):
    status = 408
