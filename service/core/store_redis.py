"""Picking sessions in Redis: the store replicas share, with the semantics of the SQLite one
(``service.core.sessions``): one writer applies a step, expired sessions answer "expired" for one
more TTL, the same caps, idempotency keys per client.

Keys, all under ``glseq:``:

- ``s:{sid}``: a hash with the session's step, expiry, state document (the JSON of
  ``sessions.dump_state``), working image (PNG bytes, as they are: no base64), client,
  idempotency key and body fingerprint;
- ``a:{sid}``: a hash of the answer of each step (``sessions.dump_answer``), by step;
- ``live``: a sorted set of session ids by expiry (the session cap);
- ``c:{client}``, ``k:{client}``: a client's sessions by expiry (its cap), and its
  idempotency keys to session ids.

Every write is one Lua script, so it is atomic: the step is compared and set in Redis
itself, never read here and written back. The scripts build the key names of a session's
client from what the session holds, so the store needs one Redis (or a primary and its
replicas), not Redis Cluster.

A session's keys expire in Redis one TTL after the session does (as the SQLite store keeps
an expired row one more TTL), so a late client learns "expired" and nothing is left behind.

Durability is Redis's: an acknowledged step survives a Redis restart only with the
append-only file on and ``appendfsync always`` (docs/deployment.md); at start-up the store
logs a warning when the server it reaches has no AOF.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import secrets
import time
from collections.abc import Callable
from typing import ParamSpec, TypeVar

import redis
from redis.backoff import ExponentialBackoff
from redis.retry import Retry
from redis.typing import EncodableT

from service.core.domain import HarvestState, Session, StepAnswer
from service.core.errors import Conflict, NotFound, StoreFull, StoreUnavailable, TooManySessions
from service.core.sessions import (
    IDEMPOTENCY_REUSED,
    dump_answer,
    dump_state,
    load_answer,
    load_state,
    seconds_until,
)

log = logging.getLogger("service.store")

PREFIX = "glseq:"

# Room for one more session (KEYS[1] live, KEYS[2] the client's sessions; ARGV[1] now,
# ARGV[2] sessions at most, ARGV[3] per client): nil, or {kind, earliest expiry}. Entries
# of expired sessions leave the sets first.
_ROOM = """
local function room(live, mine, now, most, per_client)
  redis.call('ZREMRANGEBYSCORE', live, '-inf', '(' .. now)
  redis.call('ZREMRANGEBYSCORE', mine, '-inf', '(' .. now)
  if redis.call('ZCARD', live) >= tonumber(most) then
    return {'full', redis.call('ZRANGE', live, 0, 0, 'WITHSCORES')[2]}
  end
  if redis.call('ZCARD', mine) >= tonumber(per_client) then
    return {'client', redis.call('ZRANGE', mine, 0, 0, 'WITHSCORES')[2]}
  end
  return nil
end
"""

# A key of a client's lives at least until ``ms`` (unix ms).
_KEEP_UNTIL = """
local function keep_until(key, ms)
  local at = redis.call('PEXPIRETIME', key)
  if at < tonumber(ms) then redis.call('PEXPIREAT', key, ms) end
end
"""

CHECK_ROOM = _ROOM + "return room(KEYS[1], KEYS[2], ARGV[1], ARGV[2], ARGV[3]) or {'ok'}"

# KEYS: live, client's sessions, client's keys, session, answers.
# ARGV: now, most, per client, sid, expires, doc, image, client, key, fingerprint, answer,
# keep-until (ms), prefix.
INSERT = (
    _ROOM
    + _KEEP_UNTIL
    + """
local now = tonumber(ARGV[1])
if redis.call('EXISTS', KEYS[4]) == 1 then return {'new'} end  -- a resent insert
if ARGV[9] ~= '' then
  local earlier = redis.call('HGET', KEYS[3], ARGV[9])
  if earlier then
    local s = redis.call('HMGET', ARGV[13] .. 's:' .. earlier, 'expires', 'fingerprint')
    if s[1] and tonumber(s[1]) >= now then
      if s[2] ~= ARGV[10] then return {'conflict'} end
      return {'found', earlier}
    end
  end
end
local refused = room(KEYS[1], KEYS[2], ARGV[1], ARGV[2], ARGV[3])
if refused then return refused end
redis.call('HSET', KEYS[4], 'step', 0, 'expires', ARGV[5], 'doc', ARGV[6], 'image', ARGV[7],
  'client', ARGV[8], 'key', ARGV[9], 'fingerprint', ARGV[10])
redis.call('HSET', KEYS[5], 0, ARGV[11])
redis.call('PEXPIREAT', KEYS[4], ARGV[12])
redis.call('PEXPIREAT', KEYS[5], ARGV[12])
redis.call('ZADD', KEYS[1], ARGV[5], ARGV[4])
redis.call('ZADD', KEYS[2], ARGV[5], ARGV[4])
keep_until(KEYS[2], ARGV[12])
if ARGV[9] ~= '' then
  redis.call('HSET', KEYS[3], ARGV[9], ARGV[4])
  keep_until(KEYS[3], ARGV[12])
end
return {'new'}
"""
)

# The compare-and-set of a step. KEYS: session, answers, live. ARGV: the step read, sid,
# expires, doc, answer, keep-until (ms), prefix, image (absent: keep the stored one).
ADVANCE = (
    _KEEP_UNTIL
    + """
local step = redis.call('HGET', KEYS[1], 'step')
if not step or tonumber(step) ~= tonumber(ARGV[1]) then return 0 end
local next_step = tonumber(ARGV[1]) + 1
redis.call('HSET', KEYS[1], 'step', next_step, 'expires', ARGV[3], 'doc', ARGV[4])
if #ARGV >= 8 then redis.call('HSET', KEYS[1], 'image', ARGV[8]) end
redis.call('HSET', KEYS[2], next_step, ARGV[5])
redis.call('PEXPIREAT', KEYS[1], ARGV[6])
redis.call('PEXPIREAT', KEYS[2], ARGV[6])
redis.call('ZADD', KEYS[3], ARGV[3], ARGV[2])
local client = redis.call('HGET', KEYS[1], 'client')
local mine, keys = ARGV[7] .. 'c:' .. client, ARGV[7] .. 'k:' .. client
redis.call('ZADD', mine, ARGV[3], ARGV[2])
keep_until(mine, ARGV[6])
if redis.call('EXISTS', keys) == 1 then keep_until(keys, ARGV[6]) end
return 1
"""
)

# KEYS: session, answers, live. ARGV: sid, prefix.
DELETE = """
local s = redis.call('HMGET', KEYS[1], 'client', 'key')
redis.call('DEL', KEYS[1], KEYS[2])
redis.call('ZREM', KEYS[3], ARGV[1])
if s[1] then
  redis.call('ZREM', ARGV[2] .. 'c:' .. s[1], ARGV[1])
  local keys = ARGV[2] .. 'k:' .. s[1]
  if s[2] and s[2] ~= '' and redis.call('HGET', keys, s[2]) == ARGV[1] then
    redis.call('HDEL', keys, s[2])
  end
end
return 1
"""


P = ParamSpec("P")
R = TypeVar("R")


def _reachable(method: Callable[P, R]) -> Callable[P, R]:
    """Redis out of reach (down, restarting, a timeout) is a 503 the client may retry, not
    a 500: the step it sent was applied whole or not at all."""

    @functools.wraps(method)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        try:
            return method(*args, **kwargs)
        except (redis.ConnectionError, redis.TimeoutError) as exc:
            log.warning("session store unreachable: %s", exc)
            raise StoreUnavailable("session store unavailable") from exc

    return wrapper


def _stored(value: bytes | str | None) -> bytes:
    """A field the scripts wrote: bytes, as the client does not decode answers. The scripts
    write a session's fields together, so a missing one is a broken store, not a client's
    error."""
    if not isinstance(value, bytes):
        raise RuntimeError(f"session store answered {type(value).__name__}, not bytes")
    return value


class RedisStore:
    """Sessions in the Redis at ``url`` (``redis://host:6379/0``); what ``SqliteStore``
    does, for replicas that share it."""

    def __init__(
        self,
        url: str,
        ttl_s: float,
        max_sessions: int,
        max_per_client: int | None = None,
    ):
        self.ttl_s = ttl_s
        self.max_sessions = max_sessions
        self.max_per_client = max_per_client or max_sessions
        # A resent script is safe: an insert finds its session, a step its moved step, so a
        # connection lost after Redis applied it and before the answer came is retried.
        self._r = redis.Redis.from_url(
            url,
            socket_timeout=5,
            socket_connect_timeout=2,
            retry=Retry(ExponentialBackoff(cap=0.5, base=0.05), 3),
            retry_on_error=[redis.ConnectionError, redis.TimeoutError],
        )
        self._insert = self._r.register_script(INSERT)
        self._advance = self._r.register_script(ADVANCE)
        self._delete = self._r.register_script(DELETE)
        self._check_room = self._r.register_script(CHECK_ROOM)
        self._warn_without_aof(url)

    def _warn_without_aof(self, url: str) -> None:
        with contextlib.suppress(redis.RedisError):  # a managed Redis may hide INFO
            if not int(self._r.info("persistence").get("aof_enabled", 0)):
                log.warning(
                    "Redis at %s has no append-only file: a restart of Redis loses the "
                    "sessions and steps since its last snapshot (docs/deployment.md)",
                    redis.connection.parse_url(url).get("host", url),
                )

    def close(self) -> None:
        self._r.close()

    @staticmethod
    def _keys(sid: str) -> tuple[str, str]:
        return f"{PREFIX}s:{sid}", f"{PREFIX}a:{sid}"

    def _keep_until_ms(self, expires: float) -> int:
        return int((expires + self.ttl_s) * 1000) + 1

    @_reachable
    def count_live(self, now: float | None = None) -> int:
        now = time.time() if now is None else now
        return self._r.zcount(PREFIX + "live", now, "+inf")

    def _refuse(self, reply: list, now: float) -> None:
        """Raises what a refusal of the room check (``{kind, earliest expiry}``) means."""
        kind = reply[0].decode()
        if kind == "full":
            raise StoreFull(
                f"session store is full ({self.max_sessions} sessions)",
                seconds_until(float(reply[1]) - now),
            )
        if kind == "client":
            raise TooManySessions(
                f"this client has {self.max_per_client} open sessions, as many as a client may",
                seconds_until(float(reply[1]) - now),
            )

    @_reachable
    def check_room(self, client: str) -> None:
        """Refuses early, before the inference, when a new session would not fit now."""
        now = time.time()
        keys = [PREFIX + "live", f"{PREFIX}c:{client}"]
        self._refuse(
            self._check_room(keys, [repr(now), self.max_sessions, self.max_per_client]), now
        )

    @_reachable
    def find_key(self, client: str, key: str, fingerprint: str) -> str | None:
        """The live session this client opened with ``key``; Conflict if its body differed."""
        sid = self._r.hget(f"{PREFIX}k:{client}", key)
        if sid is None:
            return None
        sid = _stored(sid).decode()
        expires, fp = self._r.hmget(self._keys(sid)[0], "expires", "fingerprint")
        if expires is None or float(_stored(expires)) < time.time():
            return None
        if _stored(fp).decode() != fingerprint:
            raise Conflict(IDEMPOTENCY_REUSED)
        return sid

    @_reachable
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
        s = Session(sid, 0, now + self.ttl_s, state, image)
        keys = [
            PREFIX + "live",
            f"{PREFIX}c:{client}",
            f"{PREFIX}k:{client}",
            *self._keys(sid),
        ]
        args: list[EncodableT] = [
            repr(now),
            self.max_sessions,
            self.max_per_client,
            sid,
            repr(s.expires),
            dump_state(state),
            image,
            client,
            key or "",
            fingerprint or "",
            dump_answer(answer_of(s)),
            self._keep_until_ms(s.expires),
            PREFIX,
        ]
        reply = self._insert(keys, args)
        kind = reply[0].decode()
        if kind == "conflict":
            raise Conflict(IDEMPOTENCY_REUSED)
        if kind == "found":
            return self.get(reply[1].decode()), False
        self._refuse(reply, now)
        return s, True

    @_reachable
    def get(self, sid: str) -> Session:
        step, expires, doc, image = self._r.hmget(
            self._keys(sid)[0], "step", "expires", "doc", "image"
        )
        if step is None:
            raise NotFound(f"session {sid} not found")
        expires_at = float(_stored(expires))
        if expires_at < time.time():
            raise NotFound(f"session {sid} expired")
        return Session(
            sid, int(_stored(step)), expires_at, load_state(_stored(doc)), _stored(image)
        )

    @_reachable
    def answer(self, sid: str, step: int) -> StepAnswer | None:
        """The answer given when the session reached ``step`` (0: its opening)."""
        text = self._r.hget(self._keys(sid)[1], step)
        return None if text is None else load_answer(_stored(text))

    @_reachable
    def advance(
        self,
        s: Session,
        state: HarvestState,
        image: bytes | None,
        expires: float,
        answer: StepAnswer,
    ) -> bool:
        """Writes step ``s.step + 1`` and its answer if the session is still at ``s.step``;
        False if another request moved it first. ``image`` None keeps the stored one."""
        args: list[EncodableT] = [
            s.step,
            s.id,
            repr(expires),
            dump_state(state),
            dump_answer(answer),
            self._keep_until_ms(expires),
            PREFIX,
        ]
        if image is not None:
            args.append(image)
        return self._advance([*self._keys(s.id), PREFIX + "live"], args) == 1

    @_reachable
    def footprint(self, sid: str) -> dict[str, int]:
        """Bytes the session holds: its state, its working image, its stored answers."""
        skey, akey = self._keys(sid)
        with self._r.pipeline(transaction=False) as p:
            p.hstrlen(skey, "doc")
            p.hstrlen(skey, "image")
            p.hvals(akey)
            doc, image, answers = p.execute()
        return {
            "doc": doc,
            "image": image,
            "answers": sum(len(a) for a in answers),
            "answer_rows": len(answers),
        }

    @_reachable
    def delete(self, sid: str) -> None:
        self.get(sid)
        self._delete([*self._keys(sid), PREFIX + "live"], [sid, PREFIX])
