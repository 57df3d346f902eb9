"""The edge of the application: unexpected errors, clients that go away, slow and oversized
bodies whatever the content type, the probes, and settings errors that name their variable."""

from __future__ import annotations

import time
from pathlib import Path

import anyio
import pytest
from fastapi.testclient import TestClient

from service.__main__ import main
from service.config import get_settings
from service.http.app import create_app
from service.http.middleware import RouteLabels
from tests.live import make_settings

WEIGHTS = Path(__file__).resolve().parents[2] / "weights"
KEY = "k" * 32
JSON = b"application/json"
MULTIPART = b"multipart/form-data; boundary=x"
START = {  # the first bytes of a body, after which a space is still valid
    JSON: b'{"fruits": ',
    MULTIPART: b'--x\r\nContent-Disposition: form-data; name="fruits"\r\n\r\n',
}


@pytest.fixture(scope="module")
def client():
    app = create_app(make_settings(body_timeout_s=0.3, request_timeout_s=1.0, max_body_bytes=4096))

    async def boom():
        raise RuntimeError("a bug")

    app.add_api_route("/boom", boom)
    with TestClient(app) as c:
        yield c


def drive(c: TestClient, ctype: bytes, chunks: list[bytes], then: str, every: float = 0.0):
    """POSTs ``chunks`` to /rank straight through ASGI, ``every`` seconds apart, then ``then``:
    "stall" (send nothing more), "gone" (the client disconnects) or "trickle" (a byte every
    ``every`` seconds, for ever). Returns (status, headers, body) of the answer, or None."""
    pending = list(chunks)
    answer: dict = {"status": None, "headers": {}, "body": b""}

    async def receive():
        if pending:
            await anyio.sleep(every)
            return {"type": "http.request", "body": pending.pop(0), "more_body": True}
        if then == "gone":
            return {"type": "http.disconnect"}
        if then == "trickle":
            await anyio.sleep(every)
            return {"type": "http.request", "body": b" ", "more_body": True}
        await anyio.sleep(3600)

    async def send(message):
        if message["type"] == "http.response.start":
            answer["status"] = message["status"]
            answer["headers"] = {k.decode(): v.decode() for k, v in message["headers"]}
        else:
            answer["body"] += message.get("body", b"")

    scope = {
        "type": "http",
        "asgi": {"version": "3.0"},
        "http_version": "1.1",
        "method": "POST",
        "scheme": "http",
        "path": "/rank",
        "raw_path": b"/rank",
        "query_string": b"",
        "root_path": "",
        "headers": [(b"host", b"testserver"), (b"content-type", ctype)],
        "client": ("127.0.0.1", 5000),
        "server": ("testserver", 80),
    }
    c.portal.call(c.app, scope, receive, send)
    return answer


def counted(c: TestClient, route: str, metric: str = "glseq_requests_total") -> dict[str, float]:
    """{status: count} of ``metric`` for ``route``."""
    out = {}
    for line in c.get("/metrics").text.splitlines():
        if line.startswith(metric + "{") and f'route="{route}"' in line:
            status = line.split('status="')[1].split('"')[0]
            out[status] = out.get(status, 0) + float(line.split()[-1])
    return out


def test_unexpected_error_is_500_and_closes_the_connection(client):
    r = client.get("/boom")
    assert (r.status_code, r.json()) == (500, {"detail": "internal error"})
    assert r.headers["connection"] == "close"
    assert counted(client, "other") == {"500": 1.0}


def test_metric_routes_are_the_apps_and_unknown_paths_fold_into_one(client):
    """A scanner's paths and random session ids add no label values."""
    before = counted(client, "other").get("404", 0), counted(client, "/sessions/{id}").get("404", 0)
    for k in range(20):
        assert client.get(f"/scan/{k}/wp-login.php").status_code == 404
        assert client.get(f"/sessions/no-{k}").status_code == 404
    assert counted(client, "other")["404"] - before[0] == 20
    assert counted(client, "/sessions/{id}")["404"] - before[1] == 20
    labels = {
        line.split('route="')[1].split('"')[0]
        for line in client.get("/metrics").text.splitlines()
        if line.startswith("glseq_requests_total{")
    }
    routes = {"/rank", "/sessions", "/sessions/{id}", "/sessions/{id}/harvest", "/healthz"}
    routes |= {"/readyz", "/metrics", "/model", "/docs", "/docs/oauth2-redirect", "/redoc"}
    assert labels <= routes | {"/openapi.json", "other"}


def test_route_labels_are_read_from_the_routes():
    label = RouteLabels(create_app(make_settings()))
    assert [label(p) for p in ("/rank", "/sessions", "/sessions/x", "/sessions/x/harvest")] == [
        "/rank",
        "/sessions",
        "/sessions/{id}",
        "/sessions/{id}/harvest",
    ]
    assert {label(p) for p in ("/sessions/x/y", "/rank/", "/", "/metrics.php")} == {"other"}


def test_client_gone_mid_body_counts_as_499_not_500(client):
    before = counted(client, "/rank"), counted(client, "/rank", "glseq_errors_total")
    for ctype in (JSON, MULTIPART):
        drive(client, ctype, [START[ctype]], then="gone")
    after = counted(client, "/rank"), counted(client, "/rank", "glseq_errors_total")
    assert after[0].get("499", 0) - before[0].get("499", 0) == 2
    assert after[0].get("500", 0) == before[0].get("500", 0)
    assert after[1] == before[1]  # not an error: no answer was given


@pytest.mark.parametrize("ctype", [JSON, MULTIPART])
def test_stalled_body_is_408_whatever_the_content_type(client, ctype):
    answer = drive(client, ctype, [START[ctype]], then="stall")
    assert answer["status"] == 408
    assert answer["body"] == b'{"detail":"request body not received within 0.3 s"}'
    assert answer["headers"]["connection"] == "close"


@pytest.mark.parametrize("ctype", [JSON, MULTIPART])
def test_trickled_body_is_cut_off_at_the_request_deadline(client, ctype):
    t0 = time.monotonic()
    answer = drive(client, ctype, [START[ctype]], then="trickle", every=0.1)
    assert answer["status"] == 408
    assert answer["body"] == b'{"detail":"request not received within 1 s"}'
    assert answer["headers"]["connection"] == "close"
    assert time.monotonic() - t0 < 3


@pytest.mark.parametrize("ctype", [JSON, MULTIPART])
def test_streamed_body_over_the_limit_is_413_whatever_the_content_type(client, ctype):
    answer = drive(client, ctype, [START[ctype] + b" " * 3000, b" " * 3000], then="stall")
    assert answer["status"] == 413
    assert answer["body"] == b'{"detail":"request body exceeds 4096 bytes"}'
    assert answer["headers"]["connection"] == "close"


def test_probes_answer_head_and_need_no_key():
    with TestClient(create_app(make_settings(api_key=KEY))) as c:
        for path in ("/healthz", "/livez", "/readyz"):
            for method in ("GET", "HEAD"):
                r = c.request(method, path)
                assert r.status_code == 200, (method, path)
                assert r.content == (b"" if method == "HEAD" else r.content)
        assert c.get("/model").status_code == 401


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("GLSEQ_API_KEY", "short", "GLSEQ_API_KEY: String should have at least 16 characters"),
        ("GLSEQ_CORS_ORIGINS", "http://a", "GLSEQ_CORS_ORIGINS: not valid JSON"),
        ("GLSEQ_MAX_CONNECTIONS", "0", "GLSEQ_MAX_CONNECTIONS: Input should be greater than"),
        ("GLSEQ_REQUEST_TIMEOUT_S", "soon", "GLSEQ_REQUEST_TIMEOUT_S: Input should be a valid"),
        ("GLSEQ_MAX_FRUITS", "abc", "GLSEQ_MAX_FRUITS: Input should be a valid integer"),
        ("GLSEQ_MAX_FAILURES_PER_FRUIT", "0", "GLSEQ_MAX_FAILURES_PER_FRUIT: Input should be"),
        ("GLSEQ_LOG_FORMAT", "xml", "GLSEQ_LOG_FORMAT: Input should be 'text' or 'json'"),
        ("GLSEQ_MODEL_PATH", "/nowhere/m.onnx", "GLSEQ_MODEL_PATH: model file /nowhere/m.onnx"),
        ("GLSEQ_MODEL_CARD", str(WEIGHTS / "glseqnet.onnx"), "GLSEQ_MODEL_CARD: model card"),
    ],
)
def test_settings_error_names_its_variable(monkeypatch, capsys, name, value, message):
    monkeypatch.setenv(name, value)
    get_settings.cache_clear()
    try:
        assert main([]) == 2
    finally:
        get_settings.cache_clear()
    assert message in capsys.readouterr().err
