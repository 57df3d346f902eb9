"""Tests that try to break the real server: many robots with lost answers and failed picks, a
kill -9 in the middle, abandoned sessions, slow clients. Bounded in count and time; loopback
only. Each test writes its figures to tests' output (run with -s to read them)."""

from __future__ import annotations

import json
import random
import socket
import threading
import time
from pathlib import Path

import httpx
import pytest

from export.synth import SynthParams, generate
from service.client import Client, ServiceError
from tests.live import free_port, start_server

ROBOTS = 16
STEPS = 50


@pytest.fixture(scope="module")
def clusters(tmp_path_factory):
    root = tmp_path_factory.mktemp("robust")
    generate(root, clusters=8, seed=202, params=SynthParams(mature=(3, 8)), workers=1)
    out = []
    for cid in json.loads((root / "dataset.json").read_text())["clusters"]:
        st = json.loads((root / cid / "annotations.json").read_text())["states"][0]
        out.append(
            (
                (root / cid / st["image"]).read_bytes(),
                [{"id": f["id"], "box": f["box"]} for f in st["fruits"]],
            )
        )
    return out


class FlakyNetwork(httpx.HTTPTransport):
    """Loses the answer to some harvest reports after the server handled them; counts all."""

    def __init__(self, rng: random.Random, drop: float, tally: dict, lock: threading.Lock):
        super().__init__()
        self.rng, self.drop, self.tally, self.lock = rng, drop, tally, lock

    def handle_request(self, request):
        try:
            response = super().handle_request(request)
        except httpx.HTTPError:
            with self.lock:
                self.tally["connection errors"] = self.tally.get("connection errors", 0) + 1
            raise
        with self.lock:
            self.tally["requests"] = self.tally.get("requests", 0) + 1
            key = str(response.status_code)
            self.tally[key] = self.tally.get(key, 0) + 1
        if request.url.path.endswith("/harvest") and self.rng.random() < self.drop:
            response.read()
            with self.lock:
                self.tally["dropped answers"] = self.tally.get("dropped answers", 0) + 1
            raise httpx.ReadTimeout("answer lost", request=request)
        return response


def robot_loop(url, clusters, seed, tally, lock, records, retries=3):
    rng = random.Random(seed)
    transport = FlakyNetwork(rng, 0.1, tally, lock)
    with Client(url, timeout=10, retries=retries, backoff_s=0.1, transport=transport) as client:
        session, record = None, None
        for _ in range(STEPS):
            if session is None or session.next is None:
                image, fruits = clusters[rng.randrange(len(clusters))]
                session = client.open_session(image, fruits)
                record = {"id": session.id, "acked": [], "picked": []}
                records.append(record)
                continue
            fid, step = session.next, session.step
            outcome = "failed" if rng.random() < 0.15 else "picked"
            state = session.report(fid, outcome)
            assert state["step"] == step + 1
            record["acked"].append({"step": step, "fruit_id": fid, "outcome": outcome})
            if outcome == "picked":
                record["picked"].append(fid)


def check_sessions(url, records) -> dict:
    lost = doubled = 0
    with httpx.Client(base_url=url, timeout=10) as http:
        for rec in records:
            state = http.get(f"/sessions/{rec['id']}").json()
            lost += max(0, len(rec["acked"]) - len(state["history"]))
            doubled += max(0, len(state["history"]) - len(rec["acked"]))
            assert state["history"] == rec["acked"]
            assert state["harvested"] == rec["picked"]
            assert state["step"] == len(rec["acked"])
    return {"sessions checked": len(records), "steps lost": lost, "steps applied twice": doubled}


def run_robots(url, clusters, retries=3, during=None):
    tally, lock, records, errors = {}, threading.Lock(), [], []

    def run(i):
        try:
            robot_loop(url, clusters, 1000 + i, tally, lock, records, retries)
        except Exception as exc:  # collected and asserted below
            errors.append(repr(exc))

    threads = [threading.Thread(target=run, args=(i,)) for i in range(ROBOTS)]
    for t in threads:
        t.start()
    extra = during() if during else None
    for t in threads:
        t.join(timeout=300)
    return tally, records, errors, extra


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def test_sixteen_robots_with_lost_answers(tmp_path, clusters):
    port = free_port()
    server = start_server(port, tmp_path / "s.db")
    url = f"http://127.0.0.1:{port}"
    try:
        tally, records, errors, _ = run_robots(url, clusters)
        assert errors == []
        assert not any(k.startswith("5") for k in tally), tally
        figures = {**tally, **check_sessions(url, records), "peak_rss_mb": rss_mb(server.pid)}
        print("\nload:", json.dumps(figures))
        assert figures["steps lost"] == 0 and figures["steps applied twice"] == 0
        assert figures["dropped answers"] > 0
    finally:
        server.kill()
        server.wait(timeout=10)


def test_kill_nine_mid_loops_loses_no_acknowledged_step(tmp_path, clusters):
    port, db = free_port(), tmp_path / "s.db"
    box = {"server": start_server(port, db)}
    url = f"http://127.0.0.1:{port}"

    def crash_and_restart():
        time.sleep(3.0)
        box["server"].kill()  # SIGKILL
        box["server"].wait(timeout=10)
        t0 = time.monotonic()
        box["server"] = start_server(port, db)
        return time.monotonic() - t0

    try:
        tally, records, errors, restart_s = run_robots(
            url, clusters, retries=12, during=crash_and_restart
        )
        assert errors == []
        assert not any(k.startswith("5") for k in tally), tally
        figures = {**tally, **check_sessions(url, records), "restart_s": round(restart_s, 2)}
        print("\ncrash:", json.dumps(figures))
        assert figures["steps lost"] == 0 and figures["steps applied twice"] == 0
        assert tally.get("connection errors", 0) > 0  # the kill really hit the robots
    finally:
        box["server"].kill()
        box["server"].wait(timeout=10)


def test_abandoned_sessions_stay_bounded(tmp_path, clusters, monkeypatch):
    monkeypatch.setenv("GLSEQ_SESSION_TTL_S", "1")
    monkeypatch.setenv("GLSEQ_MAX_SESSIONS", "40")
    port = free_port()
    server = start_server(port, tmp_path / "s.db")
    url = f"http://127.0.0.1:{port}"
    try:
        image, fruits = clusters[0]
        refused, opened, peak_live = 0, 0, 0
        rss = []
        deadline = time.monotonic() + 8
        with Client(url, retries=0) as client:
            while time.monotonic() < deadline:
                try:
                    client.open_session(image, fruits)
                    opened += 1
                except ServiceError as exc:
                    assert (exc.status, exc.detail) == (503, "session store is full (40 sessions)")
                    refused += 1
                    time.sleep(0.05)
                text = httpx.get(f"{url}/metrics").text
                live = next(
                    line for line in text.splitlines() if line.startswith("glseq_active_sessions ")
                )
                peak_live = max(peak_live, float(live.split()[1]))
                rss.append(rss_mb(server.pid))
        figures = {
            "opened": opened,
            "refused_503": refused,
            "peak_live": peak_live,
            "peak_rss_mb": max(rss),
            "rss_after_1s_mb": rss[len(rss) // 8],
        }
        print("\nabandon:", json.dumps(figures))
        assert peak_live <= 40 and opened > 40  # expiry made room again and again
        assert max(rss) < rss[len(rss) // 8] + 64
    finally:
        server.kill()
        server.wait(timeout=10)


def test_slow_client_is_cut_off_and_service_keeps_answering(tmp_path, monkeypatch):
    monkeypatch.setenv("GLSEQ_BODY_TIMEOUT_S", "1")
    port = free_port()
    server = start_server(port, tmp_path / "s.db")
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
            sock.sendall(
                b"POST /rank HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                b'Content-Length: 5000\r\n\r\n{"image": '
            )
            t0 = time.monotonic()
            answer = sock.recv(4096)
            waited = time.monotonic() - t0
        assert answer == b"" or b" 408 " in answer.split(b"\r\n")[0]
        assert waited < 5
        assert httpx.get(f"http://127.0.0.1:{port}/healthz").status_code == 200
    finally:
        server.kill()
        server.wait(timeout=10)


def test_ten_thousand_fruits_is_422(tmp_path, clusters):
    port = free_port()
    server = start_server(port, tmp_path / "s.db")
    try:
        image, _ = clusters[0]
        fruits = [{"id": str(i), "box": [1, 1, 20, 20]} for i in range(10_000)]
        with (
            Client(f"http://127.0.0.1:{port}", retries=0) as client,
            pytest.raises(ServiceError) as err,
        ):
            client.rank(image, fruits)
        # The client sends an image as multipart, whose fruits field is counted before parsing.
        assert (err.value.status, err.value.detail) == (
            422,
            "fruits: too many JSON values (at most 32 fruits)",
        )
    finally:
        server.kill()
        server.wait(timeout=10)
