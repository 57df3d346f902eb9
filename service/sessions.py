"""Picking sessions: a SQLite store and the harvest-step logic.

A session holds one cluster: its fruit (boxes in the client's image), the working image
(the part of the client's image the model looks at, scaled down to what the model needs,
as PNG), the current order and the flat log of applied steps. Each harvest report names the
``step`` it acted on:

- ``step`` == the session's step: applied; the session moves to ``step + 1``.
- ``step`` < the session's step: a retry. The same fruit and outcome get the answer first
  given; anything else is 409.
- ``step`` > the session's step: 409.

Writes are optimistic: the row is updated only if its step is still the one read, so two
workers (or a retry racing its original) can never apply a step twice.

The answer of each step is written once, beside the session (table ``answers``), without the
history it shows: a retry rebuilds it from the session's flat history, byte for byte, so a
step costs the same to write at step 400 as at step 1.

Failed picks: a fruit whose pick failed stays on the truss and moves behind every fruit that
has failed fewer times; fruit with equal failure counts keep the model's order.
"""

from __future__ import annotations

import hashlib
import json
import math
import secrets
import sqlite3
import struct
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from service.errors import Conflict, NotFound, StoreFull, TooManySessions
from service.imageio import IMAGE_FRAME

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    id TEXT PRIMARY KEY,
    step INTEGER NOT NULL,
    expires REAL NOT NULL,
    doc TEXT NOT NULL,
    image BLOB NOT NULL,
    client TEXT,
    idem_key TEXT,
    fingerprint TEXT
);
CREATE INDEX IF NOT EXISTS sessions_expires ON sessions (expires);
CREATE TABLE IF NOT EXISTS answers (
    id TEXT NOT NULL,
    step INTEGER NOT NULL,
    answer TEXT NOT NULL,
    PRIMARY KEY (id, step)
) WITHOUT ROWID;
"""
# Columns a store written before them lacks; its sessions continue (client unknown).
ADDED_COLUMNS = ("client", "idem_key", "fingerprint")
INDEXES = """
CREATE INDEX IF NOT EXISTS sessions_client ON sessions (client, expires);
CREATE INDEX IF NOT EXISTS sessions_idem ON sessions (client, idem_key);
"""

IDEMPOTENCY_REUSED = "Idempotency-Key was already used with another body"


@dataclass
class Session:
    id: str
    step: int
    expires: float
    doc: dict  # fruits, remaining, harvested, history, scale, origin, size, cluster_box, model
    image: bytes  # the working image (encode_image); empty once nothing remains


class SessionStore:
    """Sessions in SQLite (a file, WAL journal) or in memory (``path=':memory:'``).

    At most ``max_sessions`` live sessions, and ``max_per_client`` of them opened by one
    client (its address), so that one client cannot lock the others out."""

    def __init__(
        self,
        path: str,
        ttl_s: float,
        max_sessions: int,
        synchronous: str = "FULL",
        max_per_client: int | None = None,
    ):
        self.ttl_s = ttl_s
        self.max_sessions = max_sessions
        self.max_per_client = max_per_client or max_sessions
        if path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db = sqlite3.connect(path, timeout=30, check_same_thread=False, isolation_level=None)
        if path != ":memory:":
            self._db.execute("PRAGMA journal_mode=WAL")
        self._db.execute(f"PRAGMA synchronous={synchronous}")
        self._db.executescript(SCHEMA)
        self._add_columns()
        self._db.executescript(INDEXES)

    def _add_columns(self) -> None:
        db = self._db
        db.execute("BEGIN IMMEDIATE")  # workers starting together add each column once
        try:
            have = {row[1] for row in db.execute("PRAGMA table_info(sessions)")}
            for name in ADDED_COLUMNS:
                if name not in have:
                    db.execute(f"ALTER TABLE sessions ADD COLUMN {name} TEXT")
            db.execute("COMMIT")
        except BaseException:
            db.execute("ROLLBACK")
            raise

    def close(self) -> None:
        with self._lock:
            self._db.close()

    def count_live(self, now: float | None = None) -> int:
        now = time.time() if now is None else now
        with self._lock:
            return self._db.execute(
                "SELECT COUNT(*) FROM sessions WHERE expires >= ?", (now,)
            ).fetchone()[0]

    def _room(self, client: str, now: float) -> None:
        """StoreFull or TooManySessions (with the seconds until one expires) when no room."""
        db = self._db
        live, first = db.execute(
            "SELECT COUNT(*), MIN(expires) FROM sessions WHERE expires >= ?", (now,)
        ).fetchone()
        if live >= self.max_sessions:
            raise StoreFull(
                f"session store is full ({self.max_sessions} sessions)", _seconds(first - now)
            )
        mine, first = db.execute(
            "SELECT COUNT(*), MIN(expires) FROM sessions WHERE client = ? AND expires >= ?",
            (client, now),
        ).fetchone()
        if mine >= self.max_per_client:
            raise TooManySessions(
                f"this client has {self.max_per_client} open sessions, as many as a client may",
                _seconds(first - now),
            )

    def check_room(self, client: str) -> None:
        """Refuses early, before the inference, when a new session would not fit now."""
        with self._lock:
            self._room(client, time.time())

    def find_key(self, client: str, key: str, fingerprint: str) -> str | None:
        """The live session this client opened with ``key``; Conflict if its body differed."""
        with self._lock:
            return self._find_key(client, key, fingerprint, time.time())

    def _find_key(self, client: str, key: str, fingerprint: str, now: float) -> str | None:
        row = self._db.execute(
            "SELECT id, fingerprint FROM sessions "
            "WHERE client = ? AND idem_key = ? AND expires >= ?",
            (client, key, now),
        ).fetchone()
        if row is None:
            return None
        if row[1] != fingerprint:
            raise Conflict(IDEMPOTENCY_REUSED)
        return row[0]

    def insert(
        self,
        doc: dict,
        image: bytes,
        answer_of: Callable[[Session], dict],
        client: str,
        key: str | None = None,
        fingerprint: str | None = None,
    ) -> tuple[Session, bool]:
        """(session, True) for a new session and its first answer ``answer_of(session)``;
        (the session opened earlier with ``key``, False) for a repeated key and body."""
        now = time.time()
        sid = secrets.token_urlsafe(16)  # 128 random bits
        with self._lock:
            db = self._db
            db.execute("BEGIN IMMEDIATE")
            try:
                # Expired rows are kept one more TTL so a late client learns "expired".
                old = (now - self.ttl_s,)
                db.execute(
                    "DELETE FROM answers WHERE id IN (SELECT id FROM sessions WHERE expires < ?)",
                    old,
                )
                db.execute("DELETE FROM sessions WHERE expires < ?", old)
                earlier = None if key is None else self._find_key(client, key, fingerprint, now)
                if earlier is None:
                    self._room(client, now)
                    s = Session(sid, 0, now + self.ttl_s, doc, image)
                    db.execute(
                        "INSERT INTO sessions VALUES (?, 0, ?, ?, ?, ?, ?, ?)",
                        (sid, s.expires, json.dumps(doc), image, client, key, fingerprint),
                    )
                    db.execute(
                        "INSERT INTO answers VALUES (?, 0, ?)", (sid, json.dumps(answer_of(s)))
                    )
                db.execute("COMMIT")
            except BaseException:
                db.execute("ROLLBACK")
                raise
        if earlier is not None:
            return self.get(earlier), False
        return s, True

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

    def answer(self, sid: str, step: int) -> dict | None:
        """The answer given when the session reached ``step`` (0: its opening)."""
        with self._lock:
            row = self._db.execute(
                "SELECT answer FROM answers WHERE id = ? AND step = ?", (sid, step)
            ).fetchone()
        return None if row is None else json.loads(row[0])

    def advance(
        self, s: Session, doc: dict, image: bytes | None, expires: float, answer: dict
    ) -> bool:
        """Writes step ``s.step + 1`` and its answer if the row is still at ``s.step``;
        False if another request moved it first. ``image`` None keeps the stored one."""
        with self._lock:
            db = self._db
            db.execute("BEGIN IMMEDIATE")
            try:
                cur = db.execute(
                    "UPDATE sessions SET step = ?, expires = ?, doc = ?, "
                    "image = COALESCE(?, image) WHERE id = ? AND step = ?",
                    (s.step + 1, expires, json.dumps(doc), image, s.id, s.step),
                )
                if cur.rowcount == 1:
                    db.execute(
                        "INSERT INTO answers VALUES (?, ?, ?)",
                        (s.id, s.step + 1, json.dumps(answer)),
                    )
                db.execute("COMMIT")
            except BaseException:
                db.execute("ROLLBACK")
                raise
        return cur.rowcount == 1

    def footprint(self, sid: str) -> dict[str, int]:
        """Bytes the session's rows hold: its doc, its working image, its stored answers."""
        with self._lock:
            doc, image = self._db.execute(
                "SELECT length(doc), length(image) FROM sessions WHERE id = ?", (sid,)
            ).fetchone()
            answers, n = self._db.execute(
                "SELECT COALESCE(SUM(length(answer)), 0), COUNT(*) FROM answers WHERE id = ?",
                (sid,),
            ).fetchone()
        return {"doc": doc, "image": image, "answers": answers, "answer_rows": n}

    def delete(self, sid: str) -> None:
        self.get(sid)
        with self._lock:
            db = self._db
            db.execute("BEGIN IMMEDIATE")
            try:
                db.execute("DELETE FROM answers WHERE id = ?", (sid,))
                db.execute("DELETE FROM sessions WHERE id = ?", (sid,))
                db.execute("COMMIT")
            except BaseException:
                db.execute("ROLLBACK")
                raise


def _seconds(dt: float) -> int:
    return max(1, math.ceil(dt))


def fingerprint(image: bytes, fruits: list, cluster_box) -> str:
    """What makes two opening requests the same, whatever their content type or boundary:
    the image bytes, each fruit's id and box as sent, and the cluster box."""
    h = hashlib.sha256(image)
    boxes = [[f.id, f.box.tolist()] for f in fruits]
    cb = None if cluster_box is None else np.asarray(cluster_box, np.float64).tolist()
    h.update(json.dumps([boxes, cb]).encode())
    return h.hexdigest()


# ------------------------------------------------------------------------- working image


def crop_square(box, margin: float) -> tuple[float, float, float, float]:
    """The square preprocess crops around ``box``: side ``max(w, h) * (1 + 2 * margin)``."""
    x1, y1, x2, y2 = (float(v) for v in box)
    half = max(x2 - x1, y2 - y1) * (1 + 2 * margin) / 2
    cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
    return cx - half, cy - half, cx + half, cy + half


def working_region(
    boxes: np.ndarray, cluster_box, width: int, height: int, margin: float
) -> tuple[int, int, int, int]:
    """The pixels the model reads, (x0, y0, x1, y1): the whole image for a global view of
    it; with a cluster box, its square and every fruit's crop square, in the image."""
    if cluster_box is None:
        return 0, 0, width, height
    squares = np.array([crop_square(cluster_box, 0.0), *(crop_square(b, margin) for b in boxes)])
    (x0, y0), (x1, y1) = squares[:, :2].min(0), squares[:, 2:].max(0)
    # A pixel of slack for preprocess's rounding of crop corners, and an even origin: round()
    # takes half pixels to even, so only an even shift leaves every crop where it was.
    x0, y0 = (max(0, math.floor(v) - 1) for v in (x0, y0))
    x1, y1 = min(width, math.ceil(x1) + 1), min(height, math.ceil(y1) + 1)
    return x0 - x0 % 2, y0 - y0 % 2, x1, y1


def working_scale(
    global_side: float,
    boxes: np.ndarray,
    global_size: int,
    local_size: int,
    margin: float,
    region_side: float,
    max_side: int,
) -> float:
    """The downscale that still gives the model full-resolution global and local views
    (1 at most), and keeps the working region's longest side within ``max_side``."""
    crop_sides = np.maximum(boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1]) * (1 + 2 * margin)
    need = max(global_size / max(global_side, 1.0), local_size / max(float(crop_sides.min()), 1.0))
    return min(1.0, need, max_side / max(region_side, 1.0))


_RAW = struct.Struct(">4sII")  # tag, height, width
PNG_LEVEL = 1  # a 174x138 working image: 27 KB in 1.1 ms (level 6: 23 KB in 3.6 ms)


def encode_image(image: np.ndarray) -> bytes:
    """The working image as PNG: lossless, so each re-rank reads the very pixels of the last
    step on any worker, and a third of the raw size (README, Picking sessions)."""
    ok, data = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, PNG_LEVEL])
    if not ok:
        raise ValueError("working image could not be encoded")
    return data.tobytes()


def decode_image(data: bytes) -> np.ndarray:
    """A stored working image: PNG, or the raw BGR of a store written before PNG."""
    if data[:4] == b"BGR1":
        _, h, w = _RAW.unpack_from(data)
        if len(data) == _RAW.size + h * w * 3:
            return np.frombuffer(data, np.uint8, offset=_RAW.size).reshape(h, w, 3).copy()
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    if image is None:
        raise ValueError("stored session image is damaged")
    return image


# -------------------------------------------------------------------------------- answers


def order_with_failures(scores: dict[str, float], failed: dict[str, int]) -> list[str]:
    """Fruit ids first to last: fewer failed picks first, then higher score, then id."""
    return sorted(scores, key=lambda k: (failed.get(k, 0), -scores[k], k))


def answer_record(doc: dict, expires: float, timing: dict | None) -> dict:
    """What an answer holds beyond the history: the fruit left, best first, and its times."""
    fruits = []
    for k, fid in enumerate(doc["remaining"]):
        f = doc["fruits"][fid]
        fruits.append(
            {
                "id": fid,
                "box": [round(v, 2) for v in f["box"]],
                "score": f["score"],
                "rank": k + 1,
                "clipped": f["clipped"],
                "failed_picks": f["failed"],
            }
        )
    return {"fruits": fruits, "expires_at": round(expires, 3), "timing_ms": timing}


def answer(sid: str, step: int, record: dict, doc: dict) -> dict:
    """The state answer at ``step``: ``record`` and the first ``step`` entries of the
    session's history (which only grows, so any later doc rebuilds the same answer)."""
    past = doc["history"][:step]
    order = [f["id"] for f in record["fruits"]]
    return {
        "session_id": sid,
        "step": step,
        "order": order,
        "next": order[0] if order else None,
        "fruits": record["fruits"],
        "remaining": len(order),
        "harvested": [h["fruit_id"] for h in past if h["outcome"] == "picked"],
        "history": [{k: h[k] for k in ("step", "fruit_id", "outcome")} for h in past],
        "done": not order,
        "expires_at": record["expires_at"],
        "model": doc["model"],
        "image_frame": IMAGE_FRAME,
        "timing_ms": record["timing_ms"],
    }


def check_retry(history: list[dict], step: int, fruit_id: str, outcome: str) -> dict | None:
    """Conflict if a retried step names another fruit or outcome; the answer a store written
    before the ``answers`` table kept in the history entry, if any."""
    entry = history[step]
    if entry["fruit_id"] != fruit_id or entry["outcome"] != outcome:
        raise Conflict(
            f"step {step} was already applied to fruit {entry['fruit_id']!r} ({entry['outcome']})"
        )
    return entry.get("response")
