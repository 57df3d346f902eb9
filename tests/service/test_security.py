"""API keys, CORS, and whose address the per-client session cap counts."""

from __future__ import annotations

import httpx
from fastapi.testclient import TestClient

from service.http.app import create_app
from service.http.schemas import RANK_EXAMPLES
from tests.live import free_port, make_settings, start_server, stop_server

KEY = "k" * 32


def test_api_key_required_everywhere_but_the_probes():
    with TestClient(create_app(make_settings(api_key=KEY))) as c:
        assert c.get("/healthz").status_code == 200
        assert c.get("/readyz").status_code == 200  # what a Docker HEALTHCHECK polls
        for path in ("/model", "/metrics", "/sessions/x"):
            r = c.get(path)
            assert (r.status_code, r.json()["detail"]) == (401, "missing or invalid API key")
        assert c.get("/model", headers={"X-API-Key": "wrong" * 8}).status_code == 401
        assert c.get("/model", headers={"Authorization": f"Bearer {KEY}"}).status_code == 200
        assert c.get("/model", headers={"X-API-Key": KEY}).status_code == 200


def test_no_api_key_means_open():
    with TestClient(create_app(make_settings())) as c:
        assert c.get("/readyz").status_code == 200


def test_cors_off_unless_configured():
    headers = {"Origin": "http://greenhouse.example", "Access-Control-Request-Method": "POST"}
    with TestClient(create_app(make_settings())) as c:
        r = c.options("/rank", headers=headers)
        assert "access-control-allow-origin" not in r.headers
    with TestClient(create_app(make_settings(cors_origins=["http://greenhouse.example"]))) as c:
        r = c.options("/rank", headers=headers)
        assert r.headers["access-control-allow-origin"] == "http://greenhouse.example"


def test_the_service_default_counts_a_forwarded_spoof_as_one_client(tmp_path, monkeypatch):
    """`python -m service` with FORWARDED_ALLOW_IPS unset (the service passes uvicorn no value
    of its own): only a loopback proxy's X-Forwarded-For counts, and from it the last entry,
    the one the proxy wrote. A robot naming a new address each time is still one client."""
    monkeypatch.delenv("FORWARDED_ALLOW_IPS", raising=False)
    port = free_port()
    server = start_server(port, tmp_path / "s.db", {"GLSEQ_MAX_SESSIONS_PER_CLIENT": "3"})
    try:
        cluster = RANK_EXAMPLES["xyxy"]["value"]
        with httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=30) as c:
            statuses = [
                c.post(
                    "/sessions", json=cluster, headers={"X-Forwarded-For": f"66.6.6.{i}, 10.0.0.7"}
                ).status_code
                for i in range(4)
            ]
    finally:
        stop_server(server)
    assert statuses == [201, 201, 201, 429]
