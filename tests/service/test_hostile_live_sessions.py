"""Issue 12's session cases (items 2, 3, 4, 9 and 13) and the cases it found already handled
(the API key on every route, CORS, one step reported by racing clients, retried steps),
replayed over HTTP against `python -m service` on the shipped weights.

The server is started as tests/service/test_hostile_live.py starts its own (tests/live.py
HostileServer: HOSTILE_ENV, an API key, a /healthz poller in a process of its own from the
start), with the session limits set where a test can reach them (SESSION_ENV). Each client
is its own address (X-Forwarded-For, which uvicorn takes from a loopback peer), as robots on
a network are. Every case asserts its status and exact message; the last test asserts that
/healthz answered within HEALTHZ_MS throughout and that the server's RSS stayed under
RSS_CEILING_MB. The inputs are tests/service/test_hostile_sessions.py's (the same synthetic
clusters); ``pytest -s`` prints the figures.
"""

from __future__ import annotations

import base64
import itertools
import json
import re
import socket
import threading
import time

import cv2
import httpx
import numpy as np
import pytest

from service.client import Client
from service.runtime.imageio import PNG_MAGIC
from service.runtime.working import decode_working_image
from tests.live import (
    HEALTHZ_MS,
    HOSTILE_ENV,
    HOSTILE_KEY,
    RSS_CEILING_MB,
    HostileServer,
    LoseFirstAnswer,
    live_sessions,
    raw_answer,
    read_until_closed,
    session_footprint,
    stored_image,
    synth_clusters,
)
from tests.live import multipart_body as multipart

MAX_SESSIONS = 24
PER_CLIENT = 3
STEPS_PER_FRUIT = 50  # 100 steps for 2 fruit: item 3's growth over a hundred steps
ORIGIN = "http://greenhouse.example"
SESSION_ENV = {
    **HOSTILE_ENV,
    "GLSEQ_MAX_SESSIONS": str(MAX_SESSIONS),
    "GLSEQ_MAX_SESSIONS_PER_CLIENT": str(PER_CLIENT),
    "GLSEQ_SESSION_STEPS_PER_FRUIT": str(STEPS_PER_FRUIT),
    "GLSEQ_MAX_FAILURES_PER_FRUIT": "60",  # past the step limit: the step cap comes first
    "GLSEQ_CORS_ORIGINS": json.dumps([ORIGIN]),
}
TTL_S = 15 * 60  # GLSEQ_SESSION_TTL_S's default
AUTH = {"X-API-Key": HOSTILE_KEY}
JSON = "application/json"
ADDRESSES = (f"10.12.{i // 250}.{i % 250 + 1}" for i in itertools.count())


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    hostile = HostileServer(tmp_path_factory.mktemp("hostile_sessions"), SESSION_ENV)
    yield hostile
    hostile.close()


@pytest.fixture(autouse=True)
def window(request, server):
    """When each test ran, to tell which one a slow /healthz answer fell in."""
    with server.window(request.node.name):
        yield


@pytest.fixture
def peer() -> str:
    """The test's own client address."""
    return next(ADDRESSES)


@pytest.fixture(scope="module")
def clusters(tmp_path_factory):
    """tests/service/test_hostile_sessions.py's three synthetic clusters."""
    return synth_clusters(tmp_path_factory.mktemp("hostile_clusters"), 3, 41, (3, 5))


def b64(data: bytes) -> str:
    return base64.b64encode(data).decode()


def png(image: np.ndarray) -> bytes:
    return cv2.imencode(".png", image)[1].tobytes()


def post(server, path: str, peer: str, body, headers=None) -> httpx.Response:
    """POST ``body`` (a dict, sent as JSON, or (content type, bytes)) as client ``peer``."""
    ctype, content = (JSON, json.dumps(body).encode()) if isinstance(body, dict) else body
    sent = {**AUTH, "X-Forwarded-For": peer, "Content-Type": ctype, **(headers or {})}
    return httpx.post(server.url + path, content=content, headers=sent, timeout=60)


def open_json(server, peer: str, image: bytes, fruits, headers=None, **extra) -> httpx.Response:
    body = {"image": b64(image), "fruits": fruits, **extra}
    return post(server, "/sessions", peer, body, headers)


def harvest(server, peer, sid, fruit_id, step, outcome="picked", **extra) -> httpx.Response:
    body = {"fruit_id": fruit_id, "step": step, "outcome": outcome, **extra}
    return post(server, f"/sessions/{sid}/harvest", peer, body)


def state(server, sid: str) -> dict:
    r = httpx.get(f"{server.url}/sessions/{sid}", headers=AUTH, timeout=30)
    assert r.status_code == 200, r.text[:200]
    return r.json()


def close(server, sid: str) -> httpx.Response:
    return httpx.delete(f"{server.url}/sessions/{sid}", headers=AUTH, timeout=30)


def refused(r: httpx.Response, status: int, detail: str) -> None:
    assert (r.status_code, r.json()["detail"]) == (status, detail), r.text[:300]


def opened(r: httpx.Response) -> dict:
    assert r.status_code == 201, r.text[:300]
    return r.json()


# ------------------------------------------------------------------ item 2: working image


def test_huge_image_with_tiny_box_stores_a_small_png(server, peer):
    """A 4096 x 4096 PNG (about 50 KB) with a 2-pixel box stored 50 MB raw per session,
    rewritten at each harvest (0.6 s each)."""
    big = png(np.zeros((4096, 4096, 3), np.uint8))
    # b, 300 px, makes it a cluster photo: with small fruit only, the service would frame
    # their cluster (decode.frame_cluster) and store that region, not the whole image.
    fruits = [{"id": "tiny", "box": [10, 10, 12, 12]}, {"id": "b", "box": [100, 100, 400, 400]}]
    case = f"POST /sessions, a 4096x4096 PNG ({len(big) // 1024} KB) with a 2-pixel box"
    st = opened(server.measured(case, lambda: open_json(server, peer, big, fruits)))
    sid = st["session_id"]
    image = stored_image(server.db, sid)
    assert image.startswith(PNG_MAGIC)
    assert decode_working_image(image).shape == (1024, 1024, 3)  # GLSEQ_SESSION_IMAGE_MAX_SIDE
    size = session_footprint(server.db, sid)
    assert size["image"] < 100_000
    r = server.measured(
        "a harvest of that session", lambda: harvest(server, peer, sid, st["next"], 0)
    )
    assert r.status_code == 200 and r.json()["remaining"] == 1
    assert decode_working_image(stored_image(server.db, sid)).shape == (1024, 1024, 3)
    server.figures["item 2, a 4096x4096 PNG's session"] = {
        "stored_image_bytes": size["image"],
        "doc_bytes": size["doc"],
        "harvest_s": round(server.peaks["a harvest of that session"]["seconds"], 3),
    }


# --------------------------------------------------------------- item 3: history, step cap


def test_steps_grow_the_rows_linearly_and_past_the_limit_are_409(server, peer, clusters):
    """Every history entry embedded the whole answer, history included: quadratic growth
    (7.9 MB, a harvest 5 ms -> 143 ms by step 400). Now one flat entry a step, one stored
    answer of one size a step, and a limit of STEPS_PER_FRUIT reports per fruit."""
    c = clusters[1]
    st = opened(open_json(server, peer, c["jpeg"], c["fruits"][:2]))
    sid, limit = st["session_id"], STEPS_PER_FRUIT * 2
    sizes, seconds, answers = {0: session_footprint(server.db, sid)}, [], []
    for step in range(limit):
        t0 = time.perf_counter()
        r = harvest(server, peer, sid, st["next"], step, "failed")
        seconds.append(time.perf_counter() - t0)
        assert r.status_code == 200, (step, r.text[:200])
        answers.append(r.content)
        st = r.json()
        if step + 1 in (limit // 2, limit):
            sizes[step + 1] = session_footprint(server.db, sid)
    half = limit // 2
    per_step = [(sizes[b]["doc"] - sizes[a]["doc"]) / half for a, b in ((0, half), (half, limit))]
    assert max(per_step) < 80 and max(per_step) - min(per_step) < 2, per_step
    assert sizes[limit]["answer_rows"] == limit + 1
    per_answer = sizes[limit]["answers"] / (limit + 1)
    assert per_answer < 1.1 * sizes[0]["answers"], (per_answer, sizes[0])

    before = state(server, sid)
    r = server.measured(
        f"a report past the limit of {limit} steps",
        lambda: harvest(server, peer, sid, st["next"], limit, "failed"),
    )
    refused(r, 409, f"session reached its limit of {limit} steps")
    r = harvest(server, peer, sid, st["next"], limit)
    refused(r, 409, f"session reached its limit of {limit} steps")
    assert state(server, sid) == before
    last = before["history"][limit - 1]
    retry = harvest(server, peer, sid, last["fruit_id"], limit - 1, "failed")
    assert retry.content == answers[-1]  # an applied step still answers, byte for byte
    server.figures[f"item 3, {limit} failed picks of 2 fruit"] = {
        "doc_bytes": {k: v["doc"] for k, v in sizes.items()},
        "doc_bytes_per_step": per_step,
        "answer_bytes_per_step": round(per_answer, 1),
        "harvest_ms_first_10_median": round(1e3 * float(np.median(seconds[:10])), 1),
        "harvest_ms_last_10_median": round(1e3 * float(np.median(seconds[-10:])), 1),
    }


# ------------------------------------------------------------- item 9: fruit across frames


def test_new_image_without_ids_is_422(server, peer, clusters):
    """Boxes in another order without ids would silently give ids to other fruit."""
    c = clusters[0]
    st = opened(open_json(server, peer, c["jpeg"], [{"box": f["box"]} for f in c["fruits"]]))
    sid, nxt = st["session_id"], st["next"]
    rest = [{"box": f["box"]} for f in reversed(st["fruits"]) if f["id"] != nxt]
    r = server.measured(
        "a new image without ids",
        lambda: harvest(server, peer, sid, nxt, 0, image=b64(c["jpeg"]), fruits=rest),
    )
    refused(r, 422, "fruits[0].id: required with a new image")
    assert state(server, sid) == {**st, "timing_ms": None}


def test_new_image_leaving_fruit_out_is_422_naming_them(server, peer, clusters):
    c = clusters[0]
    st = opened(open_json(server, peer, c["jpeg"], c["fruits"]))
    sid, nxt = st["session_id"], st["next"]
    rest = [f for f in c["fruits"] if f["id"] != nxt]
    r = server.measured(
        "a new image leaving a fruit out",
        lambda: harvest(server, peer, sid, nxt, 0, image=b64(c["jpeg"]), fruits=rest[1:]),
    )
    refused(r, 422, f"fruits: missing from the new image: {rest[0]['id']!r}")
    r = harvest(server, peer, sid, nxt, 0, image=b64(c["jpeg"]), fruits=[])
    left = ", ".join(repr(f) for f in st["order"] if f != nxt)
    refused(r, 422, f"fruits: missing from the new image: {left}")
    assert state(server, sid) == {**st, "timing_ms": None}


def test_new_image_in_another_order_keeps_each_fruit_its_box(server, peer, clusters):
    c = clusters[0]
    st = opened(open_json(server, peer, c["jpeg"], c["fruits"]))
    sid, nxt = st["session_id"], st["next"]
    moved = [
        {"id": f["id"], "box": np.add(f["box"], 2).tolist()}
        for f in reversed(c["fruits"])
        if f["id"] != nxt
    ]
    r = server.measured(
        "a new image, its fruit in another order",
        lambda: harvest(server, peer, sid, nxt, 0, image=b64(c["jpeg"]), fruits=moved),
    )
    assert r.status_code == 200, r.text[:200]
    assert {f["id"]: f["box"] for f in r.json()["fruits"]} == {f["id"]: f["box"] for f in moved}


@pytest.mark.parametrize("last_frame", [{"fruits": []}, {}], ids=["no-fruit-left", "no-fruits"])
def test_photo_after_the_last_pick_finishes_the_session(server, clusters, last_frame):
    c, peer = clusters[0], next(ADDRESSES)
    st = opened(open_json(server, peer, c["jpeg"], c["fruits"][:2]))
    sid = st["session_id"]
    r = harvest(server, peer, sid, st["next"], 0)
    assert r.status_code == 200, r.text[:200]
    last = r.json()["next"]
    r = server.measured(
        f"a photo after the last pick ({'fruits: []' if last_frame else 'no fruits'})",
        lambda: harvest(server, peer, sid, last, 1, image=b64(c["jpeg"]), **last_frame),
    )
    assert r.status_code == 200, r.text[:200]
    done = r.json()
    assert done["done"] and done["next"] is None and done["remaining"] == 0
    assert done["harvested"][-1] == last and len(done["harvested"]) == 2
    assert session_footprint(server.db, sid)["image"] == 0  # nothing is ranked again


def test_photo_after_the_last_pick_is_still_checked(server, peer, clusters):
    c = clusters[0]
    st = opened(open_json(server, peer, c["jpeg"], c["fruits"][:1]))
    sid, last = st["session_id"], st["next"]
    r = harvest(server, peer, sid, last, 0, image=b64(b"GIF89a..."))
    refused(r, 415, "image must be JPEG or PNG")
    r = harvest(server, peer, sid, last, 0, image=b64(c["jpeg"]), fruits=c["fruits"][:1])
    refused(r, 422, f"fruits[0].id: {last!r} was just picked")
    assert state(server, sid) == {**st, "timing_ms": None}


# ------------------------------------------------------------- item 13: Idempotency-Key


def test_same_idempotency_key_and_body_returns_the_first_session(server, peer, clusters):
    c = clusters[2]
    key = {"Idempotency-Key": "robot-7/cluster-12"}
    live = live_sessions(server.db)
    first = open_json(server, peer, c["jpeg"], c["fruits"], key)
    form = multipart({"image": c["jpeg"], "fruits": json.dumps(c["fruits"])})
    again = server.measured(
        "a retried POST /sessions, as multipart",
        lambda: post(server, "/sessions", peer, form, key),  # the same body, another encoding
    )
    assert first.status_code == again.status_code == 201, again.text[:200]
    assert again.content == first.content
    assert again.headers["idempotent-replayed"] == "true"
    assert "idempotent-replayed" not in first.headers
    assert live_sessions(server.db) == live + 1


def test_same_idempotency_key_with_another_body_is_409(server, peer, clusters):
    c = clusters[2]
    key = {"Idempotency-Key": "reused-key"}
    st = opened(open_json(server, peer, c["jpeg"], c["fruits"], key))
    live = live_sessions(server.db)
    r = open_json(server, peer, c["jpeg"], c["fruits"][:1], key)
    refused(r, 409, "Idempotency-Key was already used with another body")
    assert live_sessions(server.db) == live
    assert state(server, st["session_id"]) == {**st, "timing_ms": None}


@pytest.mark.parametrize("key", ["k" * 256, "two words"], ids=["256-characters", "a-space"])
def test_odd_idempotency_key_is_422(server, peer, clusters, key):
    c = clusters[2]
    live = live_sessions(server.db)
    r = open_json(server, peer, c["jpeg"], c["fruits"], {"Idempotency-Key": key})
    refused(r, 422, "Idempotency-Key: expected 1 to 255 visible ASCII characters")
    assert live_sessions(server.db) == live


def test_idempotency_key_with_a_control_character_never_reaches_the_app(server, peer):
    """test_hostile_sessions' third odd key, "\x7f", is no valid header value: httpx will
    not send it, and sent raw, uvicorn's HTTP parser answers 400 before the app sees it."""
    live = live_sessions(server.db)
    with socket.create_connection(("127.0.0.1", server.port), timeout=10) as s:
        s.sendall(
            f"POST /sessions HTTP/1.1\r\nHost: x\r\nX-API-Key: {HOSTILE_KEY}\r\n".encode()
            + f"X-Forwarded-For: {peer}\r\n".encode()
            + b"Idempotency-Key: \x7f\r\nContent-Type: application/json\r\n"
            + b"Content-Length: 2\r\n\r\n{}"
        )
        data, closed = read_until_closed(s, 10)
    status, head, _ = raw_answer(data)
    assert (status, head["connection"], closed) == (400, "close", True)
    assert live_sessions(server.db) == live


def test_client_retrying_a_lost_opening_opens_one_session(server, peer, clusters):
    c = clusters[2]
    live = live_sessions(server.db)
    transport = LoseFirstAnswer(httpx.HTTPTransport())
    with Client(server.url, transport=transport, api_key=HOSTILE_KEY, backoff_s=0.01) as robot:
        robot.http.headers["X-Forwarded-For"] = peer
        session = robot.open_session(c["jpeg"], c["fruits"])
    assert transport.lost == 1
    assert live_sessions(server.db) == live + 1
    assert state(server, session.id)["session_id"] == session.id


# ----------------------------------------------- already handled: racing and retried steps


def test_racing_reports_of_one_step_apply_it_once_with_one_answer(server, peer, clusters):
    """Eight robots report the same step at once: one writer, one answer for all."""
    c = clusters[1]
    st = opened(open_json(server, peer, c["jpeg"], c["fruits"]))
    sid, nxt = st["session_id"], st["next"]
    answers: list[tuple[int, bytes]] = []
    go = threading.Barrier(8)

    def report():
        go.wait()
        r = harvest(server, peer, sid, nxt, 0)
        answers.append((r.status_code, r.content))

    threads = [threading.Thread(target=report) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert {status for status, _ in answers} == {200}, answers
    assert len({body for _, body in answers}) == 1
    after = state(server, sid)
    assert after["step"] == 1
    assert after["history"] == [{"step": 0, "fruit_id": nxt, "outcome": "picked"}]
    assert harvest(server, peer, sid, nxt, 0).content == answers[0][1]  # a retry, later
    other = after["next"]
    refused(
        harvest(server, peer, sid, other, 0),
        409,
        f"step 0 was already applied to fruit {nxt!r} (picked)",
    )
    r = harvest(server, peer, sid, other, 5)
    refused(r, 409, "step 5 is ahead of the session, which is at step 1")
    assert state(server, sid) == after


# ---------------------------------------------------- already handled: API key and CORS


ROUTES = [
    ("GET", "/model"),
    ("GET", "/metrics"),
    ("GET", "/openapi.json"),
    ("GET", "/docs"),
    ("POST", "/rank"),
    ("POST", "/sessions"),
    ("GET", "/sessions/x"),
    ("DELETE", "/sessions/x"),
    ("POST", "/sessions/x/harvest"),
]


def test_api_key_required_everywhere_but_the_probes(server):
    with httpx.Client(base_url=server.url, timeout=30) as http:
        for method, path in ROUTES:
            for headers in ({}, {"X-API-Key": "wrong" * 8}, {"Authorization": "Bearer wrong"}):
                r = http.request(method, path, headers=headers)
                assert (r.status_code, r.json()) == (401, {"detail": "missing or invalid API key"})
                assert r.headers["www-authenticate"] == "Bearer"
        for path in ("/healthz", "/livez", "/readyz"):
            for method in ("GET", "HEAD"):
                assert http.request(method, path).status_code == 200, (method, path)
        assert http.get("/model", headers=AUTH).status_code == 200
        bearer = {"Authorization": f"Bearer {HOSTILE_KEY}"}
        assert http.get("/model", headers=bearer).status_code == 200


def test_cors_allows_only_the_configured_origin(server):
    preflight = {"Access-Control-Request-Method": "POST"}
    preflight["Access-Control-Request-Headers"] = "x-api-key"
    with httpx.Client(base_url=server.url, timeout=30) as http:
        r = http.options("/rank", headers={"Origin": ORIGIN, **preflight})
        assert r.status_code == 200
        assert r.headers["access-control-allow-origin"] == ORIGIN
        r = http.options("/rank", headers={"Origin": "http://elsewhere.example", **preflight})
        assert "access-control-allow-origin" not in r.headers
        r = http.get("/model", headers={"Origin": ORIGIN, **AUTH})
        assert (r.status_code, r.headers["access-control-allow-origin"]) == (200, ORIGIN)
        r = http.get("/model", headers={"Origin": "http://elsewhere.example", **AUTH})
        assert "access-control-allow-origin" not in r.headers


# ---------------------------------------------------------------------- item 4: capacity


def inferences(server) -> float:
    """Inferences the server has run (its glseq_stage_seconds histogram's count)."""
    text = httpx.get(server.url + "/metrics", headers=AUTH, timeout=30).text
    found = re.findall(r'^glseq_stage_seconds_count\{stage="inference"\} (\S+)$', text, re.M)
    assert found, "no inference count in /metrics"
    return float(found[0])


def test_one_client_cannot_fill_the_store_and_a_full_store_is_503_before_inference(
    server, clusters
):
    """2000 openings from one client filled the store (1000) and locked everyone out for the
    TTL, each refusal after a full inference. Now PER_CLIENT per address (429), and a full
    store is 503 before any inference, both with Retry-After. The sessions this test opens
    are closed at its end."""
    c, one = clusters[0], next(ADDRESSES)
    mine = [opened(open_json(server, one, c["jpeg"], c["fruits"]))["session_id"]]
    mine += [opened(open_json(server, one, c["jpeg"], c["fruits"]))["session_id"]]
    mine += [opened(open_json(server, one, c["jpeg"], c["fruits"]))["session_id"]]
    assert len(mine) == PER_CLIENT
    r = server.measured(
        "a client's opening past its bound", lambda: open_json(server, one, c["jpeg"], c["fruits"])
    )
    refused(r, 429, f"this client has {PER_CLIENT} open sessions, as many as a client may")
    assert 1 <= int(r.headers["retry-after"]) <= TTL_S

    others = []  # one session per other client, until the store is full
    while (r := open_json(server, next(ADDRESSES), c["jpeg"], c["fruits"])).status_code == 201:
        others.append(r.json()["session_id"])
        assert len(others) <= MAX_SESSIONS
    refused(r, 503, f"session store is full ({MAX_SESSIONS} sessions)")
    assert live_sessions(server.db) == MAX_SESSIONS
    ran = inferences(server)
    r = server.measured(
        "an opening with the store full",
        lambda: open_json(server, next(ADDRESSES), c["jpeg"], c["fruits"]),
    )
    refused(r, 503, f"session store is full ({MAX_SESSIONS} sessions)")
    assert 1 <= int(r.headers["retry-after"]) <= TTL_S
    assert inferences(server) == ran  # refused before any inference

    for sid in mine + others:
        assert close(server, sid).status_code == 204
    st = opened(open_json(server, one, c["jpeg"], c["fruits"]))  # room again
    assert close(server, st["session_id"]).status_code == 204
    server.figures["item 4"] = {"others_opened_until_full": len(others)}


def test_healthz_answered_fast_and_memory_bounded_throughout(server):
    """Last in the module: what the poller saw while every case above ran."""
    figures = server.finish()
    print("\nhostile sessions:", json.dumps(server.figures, indent=1, default=float))
    assert figures["failures"] == []
    assert figures["max_rss_mb"] < RSS_CEILING_MB
    assert figures["max_ms"] < HEALTHZ_MS, figures
