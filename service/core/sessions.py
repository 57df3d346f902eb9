"""Picking sessions: the store interface (``SessionStore``), the SQLite store, and the one
place a session is written as JSON and read back. The Redis store, for replicas that share
sessions, is ``service.core.store_redis``; ``service.core.stores.open_store`` picks one by its URL.

A row holds one session: its step, its expiry, its state as a JSON document (the fruit with
boxes in the client's image, the current order, the flat log of applied steps) and the
working image (the part of the client's image the model looks at, scaled down to what the
model needs, as PNG: ``service.runtime.working``), as bytes. The harvest logic is
``service.core.harvest``.

Writes are optimistic: the row is updated only if its step is still the one read, so two
workers (or a retry racing its original) can never apply a step twice.

The answer of each step is written once, beside the session (table ``answers``), without the
history it shows: a retry rebuilds it from the session's flat history, byte for byte, so a
step costs the same to write at step 400 as at step 1.
"""

from __future__ import annotations

import hashlib
import json
import math
import secrets
import sqlite3
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Protocol

import numpy as np

from service.core.domain import FruitState, HarvestState, RankedFruit, Session, Step, StepAnswer
from service.core.errors import Conflict, NotFound, StoreFull, TooManySessions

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


class SessionStore(Protocol):
    """What the use cases (``service.core.picking``) need of a store. Each store keeps one
    session's step, expiry, state and working image, and the answer of each of its steps;
    a step is written only if the session is still at the step it was read at."""

    ttl_s: float

    def close(self) -> None: ...

    def count_live(self, now: float | None = None) -> int: ...

    def check_room(self, client: str) -> None: ...

    def find_key(self, client: str, key: str, fingerprint: str) -> str | None: ...

    def insert(
        self,
        state: HarvestState,
        image: bytes,
        answer_of: Callable[[Session], StepAnswer],
        client: str,
        key: str | None = None,
        fingerprint: str | None = None,
    ) -> tuple[Session, bool]: ...

    def get(self, sid: str) -> Session: ...

    def answer(self, sid: str, step: int) -> StepAnswer | None: ...

    def advance(
        self,
        s: Session,
        state: HarvestState,
        image: bytes | None,
        expires: float,
        answer: StepAnswer,
    ) -> bool: ...

    def footprint(self, sid: str) -> dict[str, int]: ...

    def delete(self, sid: str) -> None: ...


class SqliteStore:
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
                f"session store is full ({self.max_sessions} sessions)", seconds_until(first - now)
            )
        mine, first = db.execute(
            "SELECT COUNT(*), MIN(expires) FROM sessions WHERE client = ? AND expires >= ?",
            (client, now),
        ).fetchone()
        if mine >= self.max_per_client:
            raise TooManySessions(
                f"this client has {self.max_per_client} open sessions, as many as a client may",
                seconds_until(first - now),
            )

    def check_room(self, client: str) -> None:
        """Refuses early, before the inference, when a new session would not fit now."""
        with self._lock:
            self._room(client, time.time())

    def find_key(self, client: str, key: str, fingerprint: str) -> str | None:
        """The live session this client opened with ``key``; Conflict if its body differed."""
        with self._lock:
            return self._find_key(client, key, fingerprint, time.time())

    def _find_key(self, client: str, key: str, fingerprint: str | None, now: float) -> str | None:
        # ``fingerprint`` None matches a row written without one (the column is nullable).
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
        state: HarvestState,
        image: bytes,
        answer_of: Callable[[Session], StepAnswer],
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
                    s = Session(sid, 0, now + self.ttl_s, state, image)
                    db.execute(
                        "INSERT INTO sessions VALUES (?, 0, ?, ?, ?, ?, ?, ?)",
                        (sid, s.expires, dump_state(state), image, client, key, fingerprint),
                    )
                    db.execute(
                        "INSERT INTO answers VALUES (?, 0, ?)", (sid, dump_answer(answer_of(s)))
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
        return Session(sid, row[0], row[1], load_state(row[2]), row[3])

    def answer(self, sid: str, step: int) -> StepAnswer | None:
        """The answer given when the session reached ``step`` (0: its opening)."""
        with self._lock:
            row = self._db.execute(
                "SELECT answer FROM answers WHERE id = ? AND step = ?", (sid, step)
            ).fetchone()
        return None if row is None else load_answer(row[0])

    def advance(
        self,
        s: Session,
        state: HarvestState,
        image: bytes | None,
        expires: float,
        answer: StepAnswer,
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
                    (s.step + 1, expires, dump_state(state), image, s.id, s.step),
                )
                if cur.rowcount == 1:
                    db.execute(
                        "INSERT INTO answers VALUES (?, ?, ?)",
                        (s.id, s.step + 1, dump_answer(answer)),
                    )
                db.execute("COMMIT")
            except BaseException:
                db.execute("ROLLBACK")
                raise
        return cur.rowcount == 1

    def footprint(self, sid: str) -> dict[str, int]:
        """Bytes the session's rows hold: its state, its working image, its stored answers."""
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


def seconds_until(dt: float) -> int:
    """Retry-After of a full store: whole seconds until its first session expires."""
    return max(1, math.ceil(dt))


def fingerprint(image: bytes, fruits: list, cluster_box) -> str:
    """What makes two opening requests the same, whatever their content type or boundary:
    the image bytes, each fruit's id and box as sent, and the cluster box."""
    h = hashlib.sha256(image)
    boxes = [[f.id, f.box.tolist()] for f in fruits]
    cb = None if cluster_box is None else np.asarray(cluster_box, np.float64).tolist()
    h.update(json.dumps([boxes, cb]).encode())
    return h.hexdigest()


# ------------------------------------------------------------------- the stored documents
# The JSON a row holds, written and read only here. Key names and nesting are those of every
# store so far: a store written by an earlier version opens and its sessions continue.


def dump_state(state: HarvestState) -> str:
    fruits = {
        fid: {"box": f.box, "clipped": f.clipped, "failed": f.failed, "score": f.score}
        for fid, f in state.fruits.items()
    }
    history = []
    for h in state.history:
        entry = {"step": h.step, "fruit_id": h.fruit_id, "outcome": h.outcome}
        if h.response is not None:
            entry["response"] = h.response
        history.append(entry)
    doc = {
        "scale": state.scale,
        "origin": state.origin,
        "size": state.size,
        "cluster_box": state.cluster_box,
        "fruits": fruits,
        "remaining": state.remaining,
        "harvested": state.harvested,
        "history": history,
        "model": state.model,
        "painted": state.painted,
    }
    if state.framed:  # written only when set: other sessions' documents read as before
        doc["framed"] = True
    return json.dumps(doc)


def load_state(text: str | bytes) -> HarvestState:
    doc = json.loads(text)
    return HarvestState(
        fruits={
            fid: FruitState(f["box"], f["clipped"], f["failed"], f["score"])
            for fid, f in doc["fruits"].items()
        },
        remaining=doc["remaining"],
        harvested=doc["harvested"],
        history=[
            Step(h["step"], h["fruit_id"], h["outcome"], h.get("response")) for h in doc["history"]
        ],
        scale=doc["scale"],
        origin=doc.get("origin", [0.0, 0.0]),  # none in older stores: the whole image
        size=doc["size"],
        cluster_box=doc["cluster_box"],
        model=doc["model"],
        # None in older stores, which do not say which picks came with a photo: every
        # harvested fruit counts as painted out, naming too many fruit rather than too few.
        painted=doc.get("painted", doc["harvested"]),
        framed=doc.get("framed", False),  # older stores framed nothing
    )


def dump_answer(a: StepAnswer) -> str:
    fruits = [
        {
            "id": f.id,
            "box": f.box,
            "score": f.score,
            "rank": f.rank,
            "clipped": f.clipped,
            "failed_picks": f.failed_picks,
        }
        for f in a.fruits
    ]
    doc = {"fruits": fruits, "expires_at": a.expires_at, "timing_ms": a.timing}
    return json.dumps({**doc, **a.later_fields()})


def load_answer(text: str | bytes) -> StepAnswer:
    doc = json.loads(text)
    fruits = [
        RankedFruit(f["id"], f["box"], f["score"], f["rank"], f["clipped"], f["failed_picks"])
        for f in doc["fruits"]
    ]
    # No "uncovered", "next_touches" or "cluster_box" in answers stored before them: a retry
    # of such a step gets the answer it got then, without them.
    return StepAnswer(
        fruits,
        doc["expires_at"],
        doc["timing_ms"],
        doc.get("uncovered"),
        doc.get("next_touches"),
        doc.get("cluster_box"),
    )
