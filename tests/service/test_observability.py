"""What an operator sees: request ids (echoed, made, on every log record), JSON logs, and
metrics in Prometheus' conventions that add up over ``--workers 2``."""

from __future__ import annotations

import json
import logging
import os
import re
import time

import pytest
from fastapi.testclient import TestClient

from service.http.app import create_app
from service.http.logs import JsonFormatter, RequestIdFilter
from service.http.schemas import RANK_EXAMPLES
from tests.live import clients_per_worker, json_logged_server, make_settings, stop_server

RANK = RANK_EXAMPLES["xyxy"]["value"]  # a cluster of two fruit that /rank takes


@pytest.fixture(scope="module")
def client():
    app = create_app(make_settings(access_log=True))

    async def boom():
        logging.getLogger("service").warning("about to fail")
        raise RuntimeError("a bug")

    def threaded() -> dict:  # a plain def: FastAPI runs it in a worker thread
        logging.getLogger("service").warning("from a thread")
        return {}

    app.add_api_route("/boom", boom)
    app.add_api_route("/thread", threaded)
    with TestClient(app) as c:
        yield c


class Records(logging.Handler):
    """The records of the ``service`` loggers, with the request id the filter adds."""

    def __init__(self):
        super().__init__()
        self.addFilter(RequestIdFilter())
        self.records: list[logging.LogRecord] = []

    def emit(self, record):
        self.records.append(record)

    def __enter__(self):
        logger = logging.getLogger("service")
        self.level = logger.level
        logger.setLevel(logging.INFO)  # setLevel, not .level: it clears the loggers' caches
        logger.addHandler(self)
        return self

    def __exit__(self, *exc):
        logger = logging.getLogger("service")
        logger.removeHandler(self)
        logger.setLevel(self.level)


def samples(text: str, name: str) -> dict[str, float]:
    """{label text: value} of metric ``name``'s samples."""
    out = {}
    for m in re.finditer(rf"^{re.escape(name)}(\{{[^}}]*\}})? (\S+)$", text, re.M):
        out[m.group(1) or ""] = float(m.group(2))
    return out


def total(text: str, name: str, **labels: str) -> float:
    want = [f'{k}="{v}"' for k, v in labels.items()]
    return sum(v for k, v in samples(text, name).items() if all(w in k for w in want))


# ------------------------------------------------------------------------------ request ids


def test_request_id_is_echoed_or_made(client):
    assert client.get("/healthz", headers={"X-Request-ID": "robot-7:step-3"}).headers[
        "x-request-id"
    ] == ("robot-7:step-3")
    made = client.get("/healthz").headers["x-request-id"]
    assert re.fullmatch(r"[0-9a-f]{32}", made)
    for odd in ("x" * 129, "two words", "tab\there", "é".encode(), 'a"b'):
        echoed = client.get("/healthz", headers={"X-Request-ID": odd}).headers["x-request-id"]
        assert re.fullmatch(r"[0-9a-f]{32}", echoed), odd  # replaced, never echoed
    assert client.get("/healthz").headers["x-request-id"] != made


def test_request_id_is_on_every_log_record_of_the_request(client):
    with Records() as logs:
        r = client.get("/boom", headers={"X-Request-ID": "trace-1"})
        assert r.status_code == 500 and r.headers["x-request-id"] == "trace-1"
        client.post("/rank", json=RANK, headers={"X-Request-ID": "trace-2"})
        client.get("/thread", headers={"X-Request-ID": "trace-3"})
    by_id = {}
    for rec in logs.records:
        by_id.setdefault(rec.request_id, []).append(rec.getMessage())
    assert "about to fail" in by_id["trace-1"]
    assert "unexpected error on /boom" in by_id["trace-1"]
    assert any(m.startswith("GET other 500") for m in by_id["trace-1"]), by_id  # access log
    assert any(m.startswith("POST /rank 200") for m in by_id["trace-2"])
    assert "from a thread" in by_id["trace-3"]


def test_json_log_lines_carry_the_fields():
    record = logging.LogRecord("service.access", logging.INFO, "f", 1, "GET %s", ("/x",), None)
    record.request_id, record.status = "abc", 200
    line = json.loads(JsonFormatter().format(record))
    assert line["message"] == "GET /x" and line["request_id"] == "abc"
    assert (line["level"], line["logger"], line["status"]) == ("INFO", "service.access", 200)
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z", line["time"])


# ---------------------------------------------------------------------------------- refusals

KEY = "refusal-test-key-0123456789"


@pytest.fixture(scope="module")
def quiet():
    """The service as it ships: no access log; an API key, so a 401 can be tried too."""
    with TestClient(create_app(make_settings(api_key=KEY)), headers={"X-API-Key": KEY}) as c:
        yield c


def refused(caplog) -> list[logging.LogRecord]:
    return [r for r in caplog.records if r.name == "service.refusals"]


def test_a_refusal_is_logged_with_its_status_and_detail_without_the_access_log(quiet, caplog):
    caplog.set_level(logging.INFO, logger="service")
    image = RANK["image"]
    body = {"image": image, "fruits": [{"id": "private-fruit-7", "box": [30, 10, 20, 40]}]}
    r = quiet.post("/rank", json=body)
    detail = "fruits[0].box: x2 < x1 or y2 < y1; if these are [x, y, w, h], send box_format=xywh"
    assert (r.status_code, r.json()["detail"]) == (422, detail)
    [line] = refused(caplog)
    assert line.levelno == logging.INFO
    assert line.getMessage() == f"refused POST /rank 422: {detail}"
    assert (line.status, line.detail, line.route) == (422, detail, "/rank")  # JSON log fields
    assert not [r for r in caplog.records if r.name == "service.access"]
    for record in caplog.records:  # never the request's body
        assert "private-fruit-7" not in record.getMessage()
        assert image[:40] not in record.getMessage()


def test_every_refusal_is_logged_and_an_answer_is_not(quiet, caplog):
    caplog.set_level(logging.INFO, logger="service")
    assert quiet.post("/rank", json=RANK).status_code == 200
    assert quiet.get("/healthz").status_code == 200
    assert refused(caplog) == []
    answers = [
        quiet.get("/model", headers={"X-API-Key": "wrong"}),  # ApiKey
        quiet.get("/nowhere"),  # Starlette's 404
        quiet.get("/rank"),  # 405
        quiet.get("/sessions/s0123"),  # a domain error
        quiet.post("/rank", content=b"{", headers={"content-type": "application/json"}),
    ]
    got = [(r.status, r.detail) for r in refused(caplog)]
    assert got == [(a.status_code, a.json()["detail"]) for a in answers]
    assert [s for s, _ in got] == [401, 404, 405, 404, 422]


def test_a_full_store_is_logged_as_a_refusal(caplog):
    """503 for a full store is a refusal a client retries: logged as a 4xx is, with its
    detail; /readyz answering 503 before the model is warm carries no detail and is not."""
    caplog.set_level(logging.INFO, logger="service")
    with TestClient(create_app(make_settings(max_sessions=1))) as c:
        assert c.post("/sessions", json=RANK).status_code == 201
        r = c.post("/sessions", json=RANK)
        assert r.status_code == 503, r.text
        [line] = refused(caplog)
        assert (line.status, line.detail, line.route) == (503, r.json()["detail"], "/sessions")
        assert line.getMessage() == f"refused POST /sessions 503: {r.json()['detail']}"
        c.app.state.ready = False  # as before the warm-up ends
        assert c.get("/readyz").status_code == 503
        assert len(refused(caplog)) == 1


def test_a_refusal_quoting_the_path_cannot_forge_a_log_line(quiet, caplog):
    caplog.set_level(logging.INFO, logger="service")
    r = quiet.get("/sessions/x%0A2026-01-01 INFO service forged")
    assert r.status_code == 404
    [line] = refused(caplog)
    assert "\n" in r.json()["detail"]  # decoded from the path: the client sees what it sent
    assert "\n" not in line.getMessage() and "x\\n2026" in line.getMessage()


# ----------------------------------------------------------------------------------- metrics


def test_metric_names_follow_prometheus_conventions(client):
    text = client.get("/metrics").text
    types = dict(re.findall(r"^# TYPE (glseq_\w+) (\w+)$", text, re.M))
    assert types, text[:500]
    for name, kind in types.items():
        if kind == "counter":
            assert f"{name}_total" in text or name.endswith("_total"), name
        if kind == "histogram" and name != "glseq_fruits_per_request":
            assert name.endswith("_seconds"), name
    assert {"glseq_requests_in_flight", "glseq_lane_wait_seconds", "glseq_model_info"} <= set(types)
    assert "process_cpu_seconds_total" in text and "process_resident_memory_bytes" in text


def test_a_method_no_route_serves_is_counted_as_other(client):
    before = client.get("/metrics").text
    for method in ("FOO", "PROPFIND", "BREW-COFFEE"):
        assert client.request(method, "/rank").status_code == 405
    assert client.request("FOO", "/healthz").status_code == 405
    text = client.get("/metrics").text
    methods = set(re.findall(r'^glseq_requests_total\{[^}]*method="([^"]*)"', text, re.M))
    assert methods <= {"GET", "HEAD", "POST", "DELETE", "other"}, methods
    other = total(text, "glseq_requests_total", method="other", status="405")
    assert other - total(before, "glseq_requests_total", method="other", status="405") == 4
    assert total(text, "glseq_requests_total", method="GET", route="/metrics") >= 1


def test_model_info_names_model_version_backend_and_replica(client):
    model = client.get("/model").json()
    info = samples(client.get("/metrics").text, "glseq_model_info")
    assert len(info) == 1
    labels, value = next(iter(info.items()))
    assert value == 1.0
    for key, want in (
        ("model", model["name"]),
        ("version", model["version"]),
        ("backend", "onnxruntime"),
        ("replica", os.uname().nodename),
    ):
        assert f'{key}="{want}"' in labels, (key, labels)


def test_fruits_per_request_counts_rank_session_opens_and_harvests(client):
    before = client.get("/metrics").text
    count, lanes = "glseq_fruits_per_request_count", "glseq_lane_wait_seconds_count"
    assert client.post("/rank", json=RANK).status_code == 200
    opened = client.post("/sessions", json=RANK).json()
    report = {"fruit_id": opened["next"], "step": 0}  # a pick: the one left is ranked again
    assert client.post(f"/sessions/{opened['session_id']}/harvest", json=report).status_code == 200
    after = client.get("/metrics").text
    assert total(after, count) - total(before, count) == 3
    assert total(after, "glseq_fruits_per_request_sum") - total(
        before, "glseq_fruits_per_request_sum"
    ) == (2 + 2 + 1)
    assert total(after, lanes) - total(before, lanes) == 3  # each inference took a lane
    assert total(after, "glseq_requests_in_flight") == 1.0  # the scrape itself


def test_the_start_warms_the_routes_up_and_counts_none_of_it():
    """service.http.warmup: the requests made before the first client's (with the API key where one
    is set) are answered as a client's would be, and leave no trace in /metrics."""
    key = "warmup-test-key-0123456789"
    with TestClient(create_app(make_settings(api_key=key))) as c:
        assert c.app.state.warmup == [200, 200, 200, 422, 404]  # /healthz, /rank x3, a session
        text = c.get("/metrics", headers={"X-API-Key": key}).text
    for name in (
        "glseq_requests_total",
        "glseq_errors_total",
        "glseq_stage_seconds_count",
        "glseq_fruits_per_request_count",
        "glseq_lane_wait_seconds_count",
    ):
        assert total(text, name) == 0, name


# ------------------------------------------------------------------- a live server, 2 workers


@pytest.fixture(scope="module")
def workers(tmp_path_factory):
    """`python -m service --workers 2` with JSON logs and the access log, its stderr in a file."""
    folder = tmp_path_factory.mktemp("observability")
    proc, url, log = json_logged_server(folder, 2, {"GLSEQ_REPLICA": "replica-a"})
    clients = clients_per_worker(url)
    assert len(clients) == 2, "did not reach two workers"
    yield clients, log
    for c in clients.values():
        c.close()
    stop_server(proc)


def test_metrics_add_up_over_two_workers(workers):
    clients, _ = workers
    (w1, c1), (w2, c2) = clients.items()
    before = c1.get("/metrics").text
    for c, tag in ((c1, w1), (c2, w2)):
        for _ in range(10):
            assert c.get("/healthz").headers["x-worker"] == tag
        r = c.post("/rank", json=RANK)
        assert r.status_code == 200 and r.headers["x-worker"] == tag
    one, two = c1.get("/metrics").text, c2.get("/metrics").text
    for text in (one, two):  # whichever worker answers the scrape, it sums both
        healthz = total(text, "glseq_requests_total", route="/healthz")
        assert healthz - total(before, "glseq_requests_total", route="/healthz") == 20
        rank = total(text, "glseq_requests_total", route="/rank", status="200")
        assert rank - total(before, "glseq_requests_total", route="/rank", status="200") == 2
        assert total(text, "glseq_fruits_per_request_count") == 2
        assert total(text, "glseq_lane_wait_seconds_count") >= 2
        pids = re.findall(r'^process_cpu_seconds_total\{pid="(\d+)"\}', text, re.M)
        assert len(set(pids)) == 2, pids
        info = samples(text, "glseq_model_info")
        assert len(info) == 1 and 'replica="replica-a"' in next(iter(info))


def test_json_logs_carry_the_request_id_in_every_worker(workers):
    clients, log = workers
    for k, c in enumerate(clients.values()):
        assert c.get("/model", headers={"X-Request-ID": f"probe-{k}"}).status_code == 200
    deadline = time.monotonic() + 10
    lines: list[dict] = []
    while time.monotonic() < deadline:
        text = log.read_text()
        lines = [json.loads(line) for line in text.splitlines() if line.strip()]  # all JSON
        ids = {line.get("request_id") for line in lines if line["logger"] == "service.access"}
        if {"probe-0", "probe-1"} <= ids:
            break
        time.sleep(0.1)
    access = {line["request_id"]: line for line in lines if line["logger"] == "service.access"}
    assert {"probe-0", "probe-1"} <= set(access), lines[-5:]
    assert access["probe-0"]["status"] == 200 and access["probe-0"]["route"] == "/model"
    assert any(line["message"].startswith("ready:") for line in lines)  # each worker's start
