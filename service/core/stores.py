"""The session store named by a URL (``GLSEQ_SESSION_STORE``): SQLite or Redis.

Apart from ``service.core.sessions`` so that the SQLite store and the Redis one (which shares its
serialization) never import each other."""

from __future__ import annotations

from service.core.sessions import SessionStore, SqliteStore


def open_store(
    url: str,
    ttl_s: float,
    max_sessions: int,
    max_per_client: int | None = None,
    sqlite_sync: str = "FULL",
) -> SessionStore:
    """The store at ``url``: ``sqlite:///relative/path``, ``sqlite:////absolute/path``,
    ``sqlite:///:memory:``, or ``redis://host:6379/0`` (``rediss://`` with TLS)."""
    if url.startswith("sqlite:///"):
        return SqliteStore(
            url.removeprefix("sqlite:///"), ttl_s, max_sessions, sqlite_sync, max_per_client
        )
    if url.startswith(("redis://", "rediss://", "unix://")):
        try:
            from service.core.store_redis import RedisStore
        except ImportError as exc:
            raise ImportError(
                "a redis:// session store needs the redis client: pip install 'glseqnet[redis]'"
            ) from exc
        return RedisStore(url, ttl_s, max_sessions, max_per_client)
    raise ValueError(f"session store {url!r}: expected sqlite:///path or redis://host:port/db")
