"""Picking sessions: a SQLite store and the harvest-step logic.

A session holds one cluster: its fruit (boxes in the client's image), the working image
(the client's image scaled down to what the model needs), the current order and the
log of applied steps. Each harvest report names the ``step`` it acted on:

- ``step`` == the session's step: applied; the session moves to ``step + 1``.
- ``step`` < the session's step: a retry. The same fruit and outcome get the answer first
  given; anything else is 409.
- ``step`` > the session's step: 409.

Writes are optimistic: the row is updated only if its step is still the one read, so two
workers (or a retry racing its original) can never apply a step twice.

Failed picks: a fruit whose pick failed stays on the truss and moves behind every fruit that
has failed fewer times; fruit with equal failure counts keep the model's order.
"""

from __future__ import annotations

import json
import secrets
import sqlite3
import struct
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from service.errors import Conflict, NotFound, StoreFull

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    id TEXT PRIMARY KEY,
    step INTEGER NOT NULL,
    expires REAL NOT NULL,
    doc TEXT NOT NULL,
    image BLOB NOT NULL
);
CREATE INDEX IF NOT EXISTS sessions_expires ON sessions (expires);
"""


@dataclass
class Session:
    id: str
    step: int
    expires: float
    doc: dict  # fruits, order, history, scale, cluster_box, model
    image: bytes  # the working image, raw (encode_image)


class SessionStore:
    """Sessions in SQLite (a file, WAL journal) or in memory (``path=':memory:'``)."""

    def __init__(self, path: str, ttl_s: float, max_sessions: int, synchronous: str = "FULL"):
        self.ttl_s = ttl_s
        self.max_sessions = max_sessions
        if path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db = sqlite3.connect(path, timeout=30, check_same_thread=False, isolation_level=None)
        if path != ":memory:":
            self._db.execute("PRAGMA journal_mode=WAL")
        self._db.execute(f"PRAGMA synchronous={synchronous}")
        self._db.executescript(SCHEMA)

    def close(self) -> None:
        with self._lock:
            self._db.close()

    def count_live(self, now: float | None = None) -> int:
        now = time.time() if now is None else now
        with self._lock:
            return self._db.execute(
                "SELECT COUNT(*) FROM sessions WHERE expires >= ?", (now,)
            ).fetchone()[0]

    def insert(self, doc: dict, image: bytes) -> Session:
        now = time.time()
        sid = secrets.token_urlsafe(16)  # 128 random bits
        with self._lock:
            db = self._db
            db.execute("BEGIN IMMEDIATE")
            try:
                # Expired rows are kept one more TTL so a late client learns "expired".
                db.execute("DELETE FROM sessions WHERE expires < ?", (now - self.ttl_s,))
                live = db.execute(
                    "SELECT COUNT(*) FROM sessions WHERE expires >= ?", (now,)
                ).fetchone()[0]
                if live >= self.max_sessions:
                    raise StoreFull(f"session store is full ({self.max_sessions} sessions)")
                expires = now + self.ttl_s
                db.execute(
                    "INSERT INTO sessions VALUES (?, 0, ?, ?, ?)",
                    (sid, expires, json.dumps(doc), image),
                )
                db.execute("COMMIT")
            except BaseException:
                db.execute("ROLLBACK")
                raise
        return Session(sid, 0, expires, doc, image)

    def get(self, sid: str) -> Session:
        with self._lock:
            row = self._db.execute(
                "SELECT step, expires, doc, image FROM sessions WHERE id = ?", (sid,)
            ).fetchone()
        if row is None:
            raise NotFound(f"session {sid} not found")
        if row[1] < time.time():
            raise NotFound(f"session {sid} expired")
        return Session(sid, row[0], row[1], json.loads(row[2]), row[3])

    def advance(self, s: Session, doc: dict, image: bytes) -> Session | None:
        """Writes step ``s.step + 1`` if the row is still at ``s.step``; None if it moved."""
        expires = time.time() + self.ttl_s
        with self._lock:
            cur = self._db.execute(
                "UPDATE sessions SET step = ?, expires = ?, doc = ?, image = ? "
                "WHERE id = ? AND step = ?",
                (s.step + 1, expires, json.dumps(doc), image, s.id, s.step),
            )
        if cur.rowcount != 1:
            return None
        return Session(s.id, s.step + 1, expires, doc, image)

    def delete(self, sid: str) -> None:
        self.get(sid)
        with self._lock:
            self._db.execute("DELETE FROM sessions WHERE id = ?", (sid,))


def working_scale(
    global_side: float, boxes: np.ndarray, global_size: int, local_size: int, margin: float
) -> float:
    """The largest downscale that still gives the model full-resolution global and local views."""
    crop_sides = np.maximum(boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1]) * (1 + 2 * margin)
    need = max(global_size / max(global_side, 1.0), local_size / max(float(crop_sides.min()), 1.0))
    return min(1.0, need)


_RAW = struct.Struct(">4sII")  # tag, height, width


def encode_image(image: np.ndarray) -> bytes:
    """The working image as raw BGR bytes: it is small, and PNG would cost ~14 ms a step."""
    h, w = image.shape[:2]
    return _RAW.pack(b"BGR1", h, w) + np.ascontiguousarray(image, np.uint8).tobytes()


def decode_image(data: bytes) -> np.ndarray:
    tag, h, w = _RAW.unpack_from(data)
    if tag != b"BGR1" or len(data) != _RAW.size + h * w * 3:
        raise ValueError("stored session image is damaged")
    return np.frombuffer(data, np.uint8, offset=_RAW.size).reshape(h, w, 3).copy()


def order_with_failures(scores: dict[str, float], failed: dict[str, int]) -> list[str]:
    """Fruit ids first to last: fewer failed picks first, then higher score, then id."""
    return sorted(scores, key=lambda k: (failed.get(k, 0), -scores[k], k))


def conflict_for_retry(history: list[dict], step: int, fruit_id: str, outcome: str) -> dict:
    """The stored answer for a retried step, or Conflict if the retry differs."""
    entry = history[step]
    if entry["fruit_id"] != fruit_id or entry["outcome"] != outcome:
        raise Conflict(
            f"step {step} was already applied to fruit {entry['fruit_id']!r} ({entry['outcome']})"
        )
    return entry["response"]
