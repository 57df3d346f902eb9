"""Replicas sharing one session store (issue 16): two apps over one store, for SQLite and
Redis alike, then a fleet of `python -m service` processes over one real Redis, one of
them killed with SIGKILL mid-loop and Redis crashed and restarted, with no step lost and
none applied twice."""

from __future__ import annotations

import json
import signal
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest
from fastapi.testclient import TestClient

from export.synth import SynthParams, generate
from service.http.app import create_app
from tests.live import free_port, make_settings, start_server, stop_server


@pytest.fixture(scope="module")
def clusters(tmp_path_factory):
    """Small clusters of four fruit: (JPEG bytes, fruit boxes)."""
    root = tmp_path_factory.mktemp("fleet")
    params = SynthParams(mature=(4, 4), immature=(0, 0), size=(250, 320))
    generate(root, clusters=3, seed=61, params=params, workers=1)
    out = []
    for cid in json.loads((root / "dataset.json").read_text())["clusters"]:
        st = json.loads((root / cid / "annotations.json").read_text())["states"][0]
        fruits = [{"id": f["id"], "box": f["box"]} for f in st["fruits"]]
        out.append(((root / cid / st["image"]).read_bytes(), fruits))
    return out


def open_body(cluster) -> dict:
    jpeg, fruits = cluster
    return {
        "files": {"image": ("c.jpg", jpeg, "image/jpeg")},
        "data": {"fruits": json.dumps(fruits)},
    }


# ------------------------------------------------------------- two replicas, one store


@pytest.fixture(params=["sqlite", "redis"])
def replicas(request, tmp_path):
    """Two apps (as two replicas) over one store: an SQLite file, or a real Redis."""
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'sessions.db'}"
    else:
        url = request.getfixturevalue("redis_url")
    settings = make_settings(session_store=url, max_sessions=2, warmup_runs=1)
    with TestClient(create_app(settings)) as a, TestClient(create_app(settings)) as b:
        yield a, b


def test_replicas_share_steps_retries_caps_and_deletes(replicas, clusters):
    a, b = replicas
    r = a.post("/sessions", **open_body(clusters[0]))
    assert r.status_code == 201
    sid, first = r.json()["session_id"], r.json()["next"]
    step = {"fruit_id": first, "step": 0, "outcome": "picked"}
    answers = []
    barrier = threading.Barrier(2)

    def send(c):
        barrier.wait()
        answers.append(c.post(f"/sessions/{sid}/harvest", json=step))

    threads = [threading.Thread(target=send, args=(c,)) for c in (a, b)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [x.status_code for x in answers] == [200, 200]
    assert answers[0].content == answers[1].content  # one applied it, one got its answer
    retry = a.post(f"/sessions/{sid}/harvest", json=step)
    assert retry.content == answers[0].content
    state = b.get(f"/sessions/{sid}").json()
    assert state["step"] == 1 and [h["fruit_id"] for h in state["history"]] == [first]

    assert b.post("/sessions", **open_body(clusters[1])).status_code == 201
    full = a.post("/sessions", **open_body(clusters[2]))
    assert full.status_code == 503 and full.json()["detail"] == "session store is full (2 sessions)"
    assert int(full.headers["retry-after"]) >= 1

    assert b.delete(f"/sessions/{sid}").status_code == 204
    gone = a.get(f"/sessions/{sid}")
    assert (gone.status_code, gone.json()["detail"]) == (404, f"session {sid} not found")
    assert a.post("/sessions", **open_body(clusters[2])).status_code == 201


def test_a_step_sent_while_redis_is_down_is_a_503_to_retry_and_lands_once_it_is_back(
    own_redis, clusters
):
    settings = make_settings(session_store=own_redis.url, warmup_runs=1)
    with TestClient(create_app(settings)) as c:
        r = c.post("/sessions", **open_body(clusters[0]))
        sid, first = r.json()["session_id"], r.json()["next"]
        step = {"fruit_id": first, "step": 0, "outcome": "picked"}
        own_redis.kill()
        for down in (
            c.post(f"/sessions/{sid}/harvest", json=step),
            c.get(f"/sessions/{sid}"),
            c.post("/sessions", **open_body(clusters[1])),
        ):
            assert (down.status_code, down.json()) == (503, {"detail": "session store unavailable"})
            assert down.headers["retry-after"] == "1"
        own_redis.start()  # the same port and append-only file
        back = c.post(f"/sessions/{sid}/harvest", json=step)
        assert back.status_code == 200 and back.json()["step"] == 1
        assert [h["fruit_id"] for h in c.get(f"/sessions/{sid}").json()["history"]] == [first]


def test_the_redis_store_warns_at_start_up_when_redis_keeps_no_append_only_file(own_redis, caplog):
    import redis

    from service.core.store_redis import RedisStore

    caplog.set_level("WARNING", logger="service.store")
    RedisStore(own_redis.url, ttl_s=60, max_sessions=10).close()
    assert "append-only" not in caplog.text  # the fixture runs Redis as deploy/ does
    with redis.Redis.from_url(own_redis.url) as r:
        r.config_set("appendonly", "no")
    RedisStore(own_redis.url, ttl_s=60, max_sessions=10).close()
    assert "has no append-only file" in caplog.text


# ---------------------------------------------------------- a fleet of real processes


class Fleet:
    """Replicas by port; a robot's request goes to the next one that is up."""

    def __init__(self, ports: list[int]):
        self.ports = ports
        self.down: set[int] = set()
        self.lock = threading.Lock()
        self.requests = 0
        self.errors: dict[str, int] = {}
        self.acknowledged = 0

    def send(self, turn: int, method: str, path: str, **kw) -> httpx.Response:
        """Tries the replicas from ``turn`` on until one answers 2xx; counts every try."""
        for attempt in range(200):
            up = [p for p in self.ports if p not in self.down]
            port = up[(turn + attempt) % len(up)]
            try:
                r = httpx.request(method, f"http://127.0.0.1:{port}{path}", timeout=10, **kw)
                status = str(r.status_code)
            except httpx.HTTPError as exc:
                r, status = None, type(exc).__name__
                if isinstance(exc, httpx.ConnectError):
                    self.down.add(port)  # as a load balancer's passive check takes it out
            with self.lock:
                self.requests += 1
                if r is not None and r.is_success:
                    return r
                self.errors[status] = self.errors.get(status, 0) + 1
            assert r is None or r.status_code >= 500, r.text  # a 4xx is a bug, not an outage
            time.sleep(0.05)
        raise AssertionError(f"{method} {path}: no replica answered")


def robot(fleet: Fleet, cluster, robot_id: int, sessions: int) -> list[tuple[str, list]]:
    """Harvests ``sessions`` clusters, each step to another replica, a failed pick first;
    returns each session's id and the steps acknowledged to it."""
    out, turn = [], robot_id
    for k in range(sessions):
        key = {"Idempotency-Key": f"robot-{robot_id}-{k}"}  # a resent open finds its session
        state = fleet.send(turn, "POST", "/sessions", headers=key, **open_body(cluster)).json()
        acked = []
        while state["next"] is not None:
            turn += 1
            outcome = "failed" if state["step"] == 0 else "picked"
            body = {"fruit_id": state["next"], "step": state["step"], "outcome": outcome}
            state = fleet.send(turn, "POST", f"/sessions/{state['session_id']}/harvest", json=body)
            state = state.json()
            acked.append([body["step"], body["fruit_id"], outcome])
            with fleet.lock:
                fleet.acknowledged += 1
        out.append((state["session_id"], acked))
    return out


def wait_for(fleet: Fleet, steps: int, deadline_s: float = 60) -> None:
    deadline = time.monotonic() + deadline_s
    while fleet.acknowledged < steps and time.monotonic() < deadline:
        time.sleep(0.02)


def test_fleet_survives_a_replica_kill_and_a_redis_restart(own_redis, clusters, tmp_path):
    env = {
        "GLSEQ_SESSION_STORE": own_redis.url,
        "GLSEQ_BACKEND": "onnxruntime",
        "GLSEQ_WARMUP_RUNS": "1",
        "GLSEQ_INTRA_THREADS": "1",
        "GLSEQ_LANES": "1",
    }
    ports = [free_port() for _ in range(3)]
    with ThreadPoolExecutor(3) as pool:
        procs = list(pool.map(lambda p: start_server(p, tmp_path / "unused.db", env), ports))
    fleet = Fleet(ports)
    try:
        with ThreadPoolExecutor(3) as pool:
            loops = [pool.submit(robot, fleet, clusters[i], i, 2) for i in range(3)]
            wait_for(fleet, 4)
            procs[0].send_signal(signal.SIGKILL)  # mid-loop, maybe mid-request
            procs[0].wait(timeout=10)
            wait_for(fleet, fleet.acknowledged + 4)
            own_redis.kill()  # SIGKILL: only what the AOF fsynced survives
            time.sleep(1.5)  # longer than the store's own retries: the replicas answer 503
            own_redis.start()
            harvested = [s for loop in loops for s in loop.result(timeout=120)]
        lost = twice = 0
        for sid, acked in harvested:
            history = fleet.send(0, "GET", f"/sessions/{sid}").json()["history"]
            applied = [[h["step"], h["fruit_id"], h["outcome"]] for h in history]
            lost += sum(step not in applied for step in acked)
            twice += len(applied) - len({tuple(h) for h in applied})
            twice += max(0, len(applied) - len(acked))
        report = {
            "replicas": len(ports),
            "sessions": len(harvested),
            "steps": fleet.acknowledged,
            "requests": fleet.requests,
            "errors_by_status": fleet.errors,
            "replicas_killed": 1,
            "redis_restarts": 1,
            "steps_lost": lost,
            "steps_applied_twice": twice,
        }
        print("fleet:", json.dumps(report))
        assert (lost, twice) == (0, 0), report
        assert fleet.acknowledged == 3 * 2 * 5  # 3 robots, 2 sessions, 1 failure + 4 picks
    finally:
        for p in procs[1:]:
            stop_server(p)
